#include "ArgList.H"

#include "errors/FatalError.H"

#include <charconv>
#include <iostream>
#include <sstream>

namespace scour
{

ArgList::ArgList(std::string executable, std::string synopsis)
    : executable_(std::move(executable)), synopsis_(std::move(synopsis))
{
    // The options every OpenFOAM application has.
    addOption("case", "dir", "Specify case directory to use (instead of the cwd)");
    addBoolOption("help", "Print the usage");
}

void ArgList::addOption(const std::string& name, const std::string& parameter,
                        const std::string& usage)
{
    options_[name] = Option{parameter, usage};
}

void ArgList::addBoolOption(const std::string& name, const std::string& usage)
{
    options_[name] = Option{"", usage};
}

void ArgList::addNote(const std::string& note)
{
    notes_.push_back(note);
}

bool ArgList::parse(int argc, const char* const argv[])
{
    commandLine_ = executable_;
    for (int i = 1; i < argc; ++i)
    {
        commandLine_ += std::string(" ") + argv[i];
    }
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        // OpenFOAM accepts -option and, for convenience, --option.
        std::string name = arg;
        if (name.rfind("--", 0) == 0)
        {
            name.erase(0, 2);
        }
        else if (name.rfind('-', 0) == 0)
        {
            name.erase(0, 1);
        }
        else
        {
            throw FatalError("Wrong argument '" + arg + "': " + executable_ +
                             " takes no positional arguments\n\n" + usage());
        }
        if (name == "help" || name == "help-full" || name == "h")
        {
            std::cout << usage() << std::flush;
            return false;
        }
        const auto opt = options_.find(name);
        if (opt == options_.end())
        {
            throw FatalError("Wrong option: " + arg + "\n\n" + usage());
        }
        if (opt->second.parameter.empty())
        {
            given_[name] = "";
        }
        else
        {
            if (i + 1 >= argc)
            {
                throw FatalError("Expected argument <" + opt->second.parameter +
                                 "> after option -" + name);
            }
            given_[name] = argv[++i];
        }
    }
    std::filesystem::path casePath =
        found("case") ? std::filesystem::path(*value("case")) : std::filesystem::current_path();
    casePath_ = std::filesystem::absolute(casePath).lexically_normal();
    if (casePath_.has_filename() == false && casePath_.has_parent_path())
    {
        casePath_ = casePath_.parent_path(); // drop a trailing '/'
    }
    if (!std::filesystem::is_directory(casePath_))
    {
        throw FatalError("Case directory \"" + casePath_.string() + "\" does not exist");
    }
    return true;
}

bool ArgList::found(const std::string& name) const
{
    return given_.count(name) != 0;
}

std::optional<std::string> ArgList::value(const std::string& name) const
{
    const auto it = given_.find(name);
    if (it == given_.end())
    {
        return std::nullopt;
    }
    return it->second;
}

std::optional<long> ArgList::intValue(const std::string& name) const
{
    const auto text = value(name);
    if (!text)
    {
        return std::nullopt;
    }
    long result = 0;
    const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), result);
    if (ec != std::errc() || end != text->data() + text->size())
    {
        throw FatalError("Option -" + name + ": expected an integer, found '" + *text + "'");
    }
    return result;
}

std::string ArgList::usage() const
{
    std::ostringstream os;
    os << "\nUsage: " << executable_ << " [OPTIONS]\n";
    os << "Options:\n";
    for (const auto& [name, opt] : options_)
    {
        std::string left = "  -" + name;
        if (!opt.parameter.empty())
        {
            left += " <" + opt.parameter + ">";
        }
        os << left;
        os << std::string(left.size() < 24 ? 24 - left.size() : 1, ' ') << opt.usage << "\n";
    }
    os << "\n" << synopsis_ << "\n";
    for (const auto& note : notes_)
    {
        os << note << "\n";
    }
    os << "\nUsing: ScourSPH (an SPH solver for OpenFOAM cases)\n";
    return os.str();
}

} // namespace scour
