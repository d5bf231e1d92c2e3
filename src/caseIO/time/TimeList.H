#pragma once
// The time directories of a case, as OpenFOAM's findTimes sees them (the list startFrom
// firstTime/latestTime choose from, and what foamListTimes -withZero prints): every directory
// whose whole name reads as a number, sorted by value.  "constant", "system", hidden staging
// directories (".0.5.writing") and files are not times.

#include <filesystem>
#include <string>
#include <vector>

namespace scour
{

struct TimeInstant
{
    double value = 0;
    std::string name;
};

// FatalError if caseDir cannot be read.
std::vector<TimeInstant> listTimes(const std::filesystem::path& caseDir);

} // namespace scour
