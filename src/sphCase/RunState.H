#pragma once
// <t>/uniform/sphState: what an exact restart needs besides the particles (SphCloud.H
// sphParticles): the engine time and step count (the time directory's name is rounded to
// timePrecision), the last time step, the origin of the write times, the 2-D plane coordinate,
// and how the run computed (backend, precision) so that a restart can say when it differs.
// Scalars are written with the shortest text that reads back exactly.

#include "output/TimeDirectoryWriter.H"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace scour::sphCase
{

struct RunState
{
    double time = 0;
    std::uint64_t steps = 0;
    double lastDeltaT = 0;
    double writeOrigin = 0; // write times are writeOrigin + k writeInterval
    double normalCoordinate = 0;
    std::uint64_t excluded = 0; // particles excluded so far
    // What completeParameters derived from the initial particles (engine coordinates): kept so
    // that a restart computes with the same speed of sound and cell grid.
    double c0 = 0;
    std::array<double, 3> domainMin{0, 0, 0};
    std::array<double, 3> domainMax{0, 0, 0};
    std::string backend = "cpu";
    bool doublePrecision = false;
};

void writeRunState(TimeDirectoryWriter& dir, const RunState& state);

// nullopt when <timeDir>/uniform/sphState does not exist.
std::optional<RunState> readRunState(const std::filesystem::path& timeDir);

} // namespace scour::sphCase
