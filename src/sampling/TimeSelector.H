#pragma once
// OpenFOAM's time selection for post-processing utilities (timeSelector): which time
// directories of a case a utility processes.
//   (no option)      every time, 0 included
//   -time <ranges>   comma- or blank-separated values and ranges: "0.5", "0.1:0.3" (inclusive),
//                    ":0.3" (up to), "0.3:" (from); a single value selects the time nearest to
//                    it, as OpenFOAM does, a range the times inside it
//   -latestTime      the last time (added to -time's selection when both are given)
//   -noZero          leaves time 0 out (unless -time names it)

#include "time/TimeList.H"

#include <optional>
#include <string>
#include <vector>

namespace scour
{
class ArgList;
}

namespace scour::sampling
{

struct TimeSelection
{
    std::optional<std::string> ranges; // -time
    bool latestTime = false;
    bool noZero = false;
};

// Declares -time, -latestTime and -noZero.
void addTimeSelectionOptions(ArgList& args);
TimeSelection timeSelection(const ArgList& args);

// The selected times, in order.  FatalError for a malformed range ("-time: cannot read
// '0.1:x'").
std::vector<TimeInstant> selectTimes(const std::vector<TimeInstant>& times,
                                     const TimeSelection& selection);

} // namespace scour::sampling
