#pragma once
// OpenFOAM's command line for ScourSPH applications: the same option spelling (-case, -help,
// -parallel, -noFunctionObjects, ...), the same usage text and the same "Wrong option" errors, so a
// user's OpenFOAM habits carry over.  Applications declare their own options, then parse().

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace scour
{

class ArgList
{
public:
    // "executable" is the application name used in the usage text and banner; "synopsis" is one
    // line describing what the application does.
    ArgList(std::string executable, std::string synopsis);

    // An option taking a value, e.g. addOption("device", "cpu|cuda", "Compute backend").
    void addOption(const std::string& name, const std::string& parameter, const std::string& usage);
    // A switch without a value, e.g. addBoolOption("noFunctionObjects", "Do not execute ...").
    void addBoolOption(const std::string& name, const std::string& usage);
    // A note printed at the end of -help.
    void addNote(const std::string& note);

    // Parses argv.  Returns false when -help was given (the usage has been printed and the
    // application should exit 0).  Throws FatalError for an unknown option or a missing value.
    bool parse(int argc, const char* const argv[]);

    bool found(const std::string& name) const;
    // The value of an option; nullopt when absent.
    std::optional<std::string> value(const std::string& name) const;
    // The value converted to an integer; FatalError naming the option when it is not one.
    std::optional<long> intValue(const std::string& name) const;

    // The case directory: -case <dir> or the current directory, as an absolute path.
    const std::filesystem::path& casePath() const { return casePath_; }
    const std::string& executable() const { return executable_; }
    // The full command line, for the banner.
    const std::string& commandLine() const { return commandLine_; }

    // Writes the usage text (what -help prints).
    std::string usage() const;

private:
    struct Option
    {
        std::string parameter; // empty for a switch
        std::string usage;
    };
    std::string executable_;
    std::string synopsis_;
    std::map<std::string, Option> options_;
    std::vector<std::string> notes_;
    std::map<std::string, std::string> given_;
    std::filesystem::path casePath_;
    std::string commandLine_;
};

} // namespace scour
