#include "errors/FatalError.H"

#include <iostream>

namespace scour
{

FatalError::FatalError(const std::string& message)
    : std::runtime_error("--> FOAM FATAL ERROR: " + message), message_(message)
{
}

static std::string formatIOError(const std::string& message, const std::string& file, int line)
{
    std::string text = "--> FOAM FATAL IO ERROR: " + message;
    if (!file.empty() && message.find(file) == std::string::npos)
    {
        text += " in file \"" + file + "\"";
    }
    if (line > 0)
    {
        text += " at line " + std::to_string(line);
    }
    return text;
}

FatalIOError::FatalIOError(const std::string& message, const std::string& file, int line,
                           const std::string& keyword)
    : std::runtime_error(formatIOError(message, file, line)), message_(message), file_(file),
      line_(line), keyword_(keyword)
{
}

void printFatal(const std::exception& e)
{
    std::cerr << "\n" << e.what() << "\n\nFOAM exiting\n" << std::endl;
}

} // namespace scour
