#pragma once
// The written times a post-processing utility runs on, chosen as OpenFOAM's timeSelector chooses
// them (postProcess, foamToVTK, sample):
//   -time 'ranges'   a comma-separated list of times and ranges: "0.1", "0.1,0.3", "0.1:0.4",
//                    ":0.2" (up to), "0.3:" (from); a time matches a value within 1e-9 of the
//                    larger of 1 and |value| (OpenFOAM compares time names the same loose way)
//   -latestTime      the last time only
//   -noZero          without time 0
// With none of them every time directory is selected.

#include "time/TimeList.H"

#include <optional>
#include <string>
#include <vector>

namespace scour::functionObjects
{

struct TimeSelectionOptions
{
    std::optional<std::string> time; // -time ranges
    bool latestTime = false;         // -latestTime
    bool noZero = false;             // -noZero
};

// The selected times of "all" (sorted, as listTimes gives them).  FatalError for a malformed
// -time list ("-time 0.1:abc: ...").
std::vector<TimeInstant> selectTimes(const std::vector<TimeInstant>& all,
                                     const TimeSelectionOptions& options);

} // namespace scour::functionObjects
