#include "TimeSelection.H"

#include "errors/FatalError.H"
#include "time/TimeName.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace scour::functionObjects
{

namespace
{

struct Range
{
    double lo;
    double hi;
};

double parseTime(const std::string& text, const std::string& spec)
{
    const auto v = readTimeName(text);
    if (!v)
    {
        throw FatalError("-time " + spec + ": \"" + text +
                         "\" is not a time (give times and ranges like 0.1,0.2:0.4,0.5:)");
    }
    return *v;
}

std::string trimmed(const std::string& s)
{
    const std::size_t b = s.find_first_not_of(" \t");
    if (b == std::string::npos)
    {
        return "";
    }
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

} // namespace

std::vector<TimeInstant> selectTimes(const std::vector<TimeInstant>& all,
                                     const TimeSelectionOptions& options)
{
    std::vector<TimeInstant> times = all;
    if (options.noZero)
    {
        times.erase(std::remove_if(times.begin(), times.end(),
                                   [](const TimeInstant& t) { return t.value == 0; }),
                    times.end());
    }
    if (options.time)
    {
        const std::string spec = *options.time;
        std::vector<Range> ranges;
        std::istringstream in(spec);
        std::string item;
        while (std::getline(in, item, ','))
        {
            item = trimmed(item);
            if (item.empty())
            {
                continue;
            }
            const std::size_t colon = item.find(':');
            if (colon == std::string::npos)
            {
                const double v = parseTime(item, spec);
                ranges.push_back({v, v});
                continue;
            }
            const std::string a = trimmed(item.substr(0, colon));
            const std::string b = trimmed(item.substr(colon + 1));
            ranges.push_back(
                {a.empty() ? -1e300 : parseTime(a, spec), b.empty() ? 1e300 : parseTime(b, spec)});
        }
        if (ranges.empty())
        {
            throw FatalError("-time \"" + spec + "\": no time or range given");
        }
        std::vector<TimeInstant> chosen;
        for (const TimeInstant& t : times)
        {
            const double tol = 1e-9 * std::max(1.0, std::fabs(t.value));
            for (const Range& r : ranges)
            {
                if (t.value >= r.lo - tol && t.value <= r.hi + tol)
                {
                    chosen.push_back(t);
                    break;
                }
            }
        }
        times = std::move(chosen);
    }
    if (options.latestTime && !times.empty())
    {
        times = {times.back()};
    }
    return times;
}

} // namespace scour::functionObjects
