#include "time/TimeList.H"

#include "errors/FatalError.H"
#include "time/TimeName.H"

#include <algorithm>

namespace scour
{

namespace fs = std::filesystem;

std::vector<TimeInstant> listTimes(const fs::path& caseDir)
{
    std::vector<TimeInstant> times;
    std::error_code ec;
    fs::directory_iterator it(caseDir, ec);
    if (ec)
    {
        throw FatalError("cannot list the time directories of \"" + caseDir.string() +
                         "\": " + ec.message());
    }
    for (const fs::directory_iterator end; it != end; it.increment(ec))
    {
        if (ec)
        {
            throw FatalError("cannot list the time directories of \"" + caseDir.string() +
                             "\": " + ec.message());
        }
        std::error_code typeError;
        if (!it->is_directory(typeError))
        {
            continue;
        }
        const std::string name = it->path().filename().string();
        if (const auto value = readTimeName(name))
        {
            times.push_back(TimeInstant{*value, name});
        }
    }
    // By value as OpenFOAM's instant ordering; equal values ("1" and "1.0") by name so that the
    // order does not depend on the directory listing.
    std::sort(times.begin(), times.end(),
              [](const TimeInstant& a, const TimeInstant& b)
              { return a.value < b.value || (a.value == b.value && a.name < b.name); });
    return times;
}

} // namespace scour
