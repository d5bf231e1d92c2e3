#pragma once
// Errors in OpenFOAM's style.  Every bad input ends in one of these exceptions; applications catch
// them in main(), print what() and exit non-zero, so nothing is half-written after a fatal error.
//
//   --> FOAM FATAL IO ERROR: keyword endTime is undefined in dictionary "/case/system/controlDict"
//   at line 17
//   --> FOAM FATAL ERROR: <message>

#include <stdexcept>
#include <string>

namespace scour
{

// An error not tied to a place in an input file.
class FatalError : public std::runtime_error
{
public:
    explicit FatalError(const std::string& message);
    // The message as given, without the "--> FOAM FATAL ERROR: " prefix.
    const std::string& message() const { return message_; }

private:
    std::string message_;
};

// An error at a place in an input file: the file, the line (0 when unknown) and the keyword
// (empty when none) are kept so that tests and callers can check them.
class FatalIOError : public std::runtime_error
{
public:
    FatalIOError(const std::string& message, const std::string& file, int line,
                 const std::string& keyword = "");
    const std::string& message() const { return message_; }
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& keyword() const { return keyword_; }

private:
    std::string message_;
    std::string file_;
    int line_;
    std::string keyword_;
};

// Prints an exception in OpenFOAM's style on stderr, followed by "FOAM exiting".
void printFatal(const std::exception& e);

// Runs an application's body, turning scour errors (and any other exception) into an OpenFOAM-style
// message on stderr and exit code 1.  Usage: int main(int c, char** v) { return
// runGuarded([&]{...}); }
template <class Body> int runGuarded(Body&& body)
{
    try
    {
        return body();
    }
    catch (const std::exception& e)
    {
        printFatal(e);
        return 1;
    }
}

} // namespace scour
