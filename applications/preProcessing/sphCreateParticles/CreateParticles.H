#pragma once
// sphCreateParticles as a function (the executable's main and the tests call it): reads the
// case (system/sphDict, constant/sphProperties, constant/g through sphCase; system/particlesDict;
// system/setFieldsDict with "setFields yes"; constant/polyMesh when present), places the wall
// and fluid particles, sets the hydrostatic density and pressure, prints the summary and writes
// the initial state into <case>/0 as the SPH cloud (SPHCASE_API: lagrangian/<cloud> with owner
// cells, and uniform/lagrangian/<cloud>/sphParticles).
//
// Nothing is written unless everything succeeded: 0/ is built in a staging directory with the
// files of an existing 0/ (interFoam's fields of the same case folder are kept) and swapped into
// place in one rename (TimeDirectoryWriter).

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace scour::particles
{

struct CreateSummary
{
    std::vector<std::string> phaseNames;
    std::vector<std::size_t> phaseCount; // fluid particles per phase
    std::vector<double> phaseC0;         // speed of sound per phase
    std::vector<double> phaseRho0;       // reference density per phase (sediment: saturated)
    std::vector<std::string> wallNames;
    std::vector<std::size_t> wallCount;
    std::size_t total = 0;
    std::size_t inCloud = 0;              // in lagrangian/<cloud> (inside the mesh)
    double h = 0, c0 = 0, dtEstimate = 0; // c0: phase 0's
    std::size_t bytes = 0;
};

// Throws FatalError / FatalIOError on any problem, before anything is written.  With
// dryRun, nothing is written at all.
CreateSummary createParticles(const std::filesystem::path& caseDir, std::ostream& log,
                              bool dryRun = false);

} // namespace scour::particles
