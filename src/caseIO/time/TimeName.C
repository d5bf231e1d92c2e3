#include "time/TimeName.H"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace scour
{

std::string formatTime(double t, TimeFormat format, int precision)
{
    std::ostringstream buf;
    if (format == TimeFormat::fixed)
    {
        buf.setf(std::ios_base::fixed, std::ios_base::floatfield);
    }
    else if (format == TimeFormat::scientific)
    {
        buf.setf(std::ios_base::scientific, std::ios_base::floatfield);
    }
    buf.precision(precision);
    buf << t;
    return buf.str();
}

std::optional<double> readTimeName(std::string_view name)
{
    if (name.empty() || std::isspace(static_cast<unsigned char>(name.front())))
    {
        return std::nullopt;
    }
    const std::string text(name);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    {
        return std::nullopt;
    }
    return value;
}

std::optional<TimeFormat> timeFormatFromName(std::string_view name)
{
    if (name == "general")
    {
        return TimeFormat::general;
    }
    if (name == "fixed")
    {
        return TimeFormat::fixed;
    }
    if (name == "scientific")
    {
        return TimeFormat::scientific;
    }
    return std::nullopt;
}

const char* timeFormatName(TimeFormat format)
{
    switch (format)
    {
    case TimeFormat::fixed:
        return "fixed";
    case TimeFormat::scientific:
        return "scientific";
    case TimeFormat::general:
        break;
    }
    return "general";
}

} // namespace scour
