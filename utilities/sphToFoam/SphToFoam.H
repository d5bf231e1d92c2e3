#pragma once
// sphToFoam: the SPH cloud of every selected time directory mapped onto a polyMesh as Eulerian
// fields (volScalarField / volVectorField, one value per cell centre), written into the time
// directories of the case (or of -targetCase):
//   alpha.water      SPH phase fraction of the liquid phases      (sampling/PhaseFraction.H)
//   alpha.sediment   SPH phase fraction of the sediment phases
//   U.sph            Shepard-interpolated particle velocity        (sampling/ParticleSampler.H)
//   p.sph            Shepard-interpolated particle pressure
//   <f>.sph          the same for every particle field asked for (-fields '(rho ...)')
// The Shepard fields run over the fluid particles (water and sediment, not the wall particles);
// a cell with no fluid particle within 2h gets 0.  Every patch of the mesh gets the boundary
// entry OpenFOAM expects: its constraint type (empty, symmetryPlane, symmetry, wedge, cyclic),
// zeroGradient otherwise.

#include "TimeSelector.H"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace scour::sphToFoam
{

struct Options
{
    std::filesystem::path caseDir;   // the SPH case (its dictionaries and cloud)
    std::filesystem::path targetDir; // the case whose mesh and time directories get the fields
    sampling::TimeSelection times;
    std::vector<std::string> fields; // particle fields besides U and p
    std::string alphaSuffix;         // appended to alpha.water and alpha.sediment
    bool overwrite = false;          // replace alpha fields sphToFoam did not write
};

// The particle field names of a -fields value, "(rho mass)" (an OpenFOAM word list; a single
// word is accepted without parentheses).  FatalIOError for anything else.
std::vector<std::string> parseFieldList(const std::string& text);

// Runs the mapping; the log goes to "log".  Returns the number of time directories written.
// FatalError for a missing mesh, cloud or field, or an existing alpha field that sphToFoam did
// not write (its FoamFile header has no note "written by sphToFoam") without "overwrite".
int run(const Options& options, std::ostream& log);

} // namespace scour::sphToFoam
