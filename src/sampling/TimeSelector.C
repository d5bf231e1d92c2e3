#include "TimeSelector.H"

#include "ArgList.H"
#include "errors/FatalError.H"
#include "time/TimeName.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scour::sampling
{

namespace
{

struct Range
{
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool exact = false;
};

double readBound(const std::string& text, const std::string& item)
{
    const std::optional<double> v = readTimeName(text);
    if (!v)
    {
        throw FatalError("-time: cannot read '" + item +
                         "' (expected a time, or a range a:b, "
                         ":b or a:)");
    }
    return *v;
}

std::vector<Range> parseRanges(const std::string& spec)
{
    std::vector<Range> ranges;
    std::string item;
    const auto flush = [&]()
    {
        if (item.empty())
        {
            return;
        }
        Range r;
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos)
        {
            r.lo = r.hi = readBound(item, item);
            r.exact = true;
        }
        else
        {
            const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
            if (a.empty() && b.empty())
            {
                throw FatalError("-time: cannot read '" + item + "' (a range needs a bound)");
            }
            if (!a.empty())
            {
                r.lo = readBound(a, item);
            }
            if (!b.empty())
            {
                r.hi = readBound(b, item);
            }
        }
        ranges.push_back(r);
        item.clear();
    };
    for (char ch : spec)
    {
        if (ch == ',' || ch == ' ' || ch == '\t' || ch == '\n')
        {
            flush();
        }
        else
        {
            item += ch;
        }
    }
    flush();
    if (ranges.empty())
    {
        throw FatalError("-time: no time or range given");
    }
    return ranges;
}

} // namespace

void addTimeSelectionOptions(ArgList& args)
{
    args.addOption("time", "ranges",
                   "List of ranges, e.g. '0:100', '0.5', ':0.5', '0.1:0.3,0.5'; a single value "
                   "selects the nearest time");
    args.addBoolOption("latestTime", "Select the latest time");
    args.addBoolOption("noZero", "Exclude the 0 directory");
}

TimeSelection timeSelection(const ArgList& args)
{
    TimeSelection s;
    s.ranges = args.value("time");
    s.latestTime = args.found("latestTime");
    s.noZero = args.found("noZero");
    return s;
}

std::vector<TimeInstant> selectTimes(const std::vector<TimeInstant>& times,
                                     const TimeSelection& selection)
{
    std::vector<char> chosen(times.size(), 0);
    bool explicitZero = false;
    if (selection.ranges)
    {
        for (const Range& r : parseRanges(*selection.ranges))
        {
            if (r.exact)
            {
                // The nearest time (OpenFOAM's Time::findClosestTimeIndex).
                std::size_t best = times.size();
                for (std::size_t i = 0; i < times.size(); ++i)
                {
                    if (best == times.size() ||
                        std::abs(times[i].value - r.lo) < std::abs(times[best].value - r.lo))
                    {
                        best = i;
                    }
                }
                if (best < times.size())
                {
                    chosen[best] = 1;
                    explicitZero = explicitZero || times[best].value == 0;
                }
                continue;
            }
            for (std::size_t i = 0; i < times.size(); ++i)
            {
                if (times[i].value >= r.lo && times[i].value <= r.hi)
                {
                    chosen[i] = 1;
                }
            }
        }
    }
    else if (!selection.latestTime)
    {
        std::fill(chosen.begin(), chosen.end(), 1);
    }
    if (selection.latestTime && !times.empty())
    {
        chosen.back() = 1;
    }
    std::vector<TimeInstant> out;
    for (std::size_t i = 0; i < times.size(); ++i)
    {
        if (chosen[i] && !(selection.noZero && times[i].value == 0 && !explicitZero))
        {
            out.push_back(times[i]);
        }
    }
    return out;
}

} // namespace scour::sampling
