#pragma once
// The case dictionaries of an SPH run mapped onto the engine:
//   system/sphDict          numerics: dp, kernel, time scheme, density diffusion, viscosity
//                           model, shifting, wall treatment, CFL, limits, domain, motions,
//                           cloud name, device, precision, output
//   constant/sphProperties  the phases (1 to sph::maxPhases, the first a liquid) and their
//                           properties (liquid: rho0, c0 or coefSound, nu, gamma,
//                           referenceDepth; sediment: porosity, grainDensity or rho0,
//                           frictionAngle, cohesion, rheology, permeability, suspension, its
//                           own EOS), and porePressure
//   constant/g              gravity (uniformDimensionedVectorField, case coordinates)
// Every entry has a default (etc/caseDicts/annotated/ documents them all); the files must
// exist (they may be empty).  Unknown keywords are FatalIOErrors naming the nearest valid one,
// out-of-range values (dp <= 0, CFL outside (0, 1], ...) FatalIOErrors at the entry's line.
//
//   sphCase::SphCase c = sphCase::readSphCase(caseDir);
//   ... read the particles (SphCloud.H), map them to engine coordinates (c.axes) ...
//   sphCase::completeParameters(c, particles); // c0, domain; finaliseParameters
//   auto solver = sph::makeSolver({c.settings.device, c.settings.doublePrecision},
//                                 c.parameters, particles);

#include "CaseAxes.H"
#include "CaseSettings.H"
#include "RunState.H"
#include "core/Parameters.H"
#include "core/ParticleSet.H"

#include <filesystem>

namespace scour
{
class Dictionary;
}

namespace scour::sphCase
{

struct SphCase
{
    sph::Parameters<double>
        parameters; // engine coordinates; derived members after completeParameters
    CaseSettings settings;
    CaseAxes axes{2, Plane::xy};
    bool completed = false;
};

// Reads <caseDir>/system/sphDict, <caseDir>/constant/sphProperties and <caseDir>/constant/g.
// FatalError when a file is missing, FatalIOError for a bad entry.
SphCase readSphCase(const std::filesystem::path& caseDir);

// The same from dictionaries already read (tests; any of them may be empty).
SphCase parseSphCase(const Dictionary& sphDict, const Dictionary& sphProperties,
                     const Dictionary& gravity);

// The parameters that depend on the particles (engine coordinates): the speed of sound of every
// phase from coefSound and the depth of the fluid when c0 is not given (a sediment phase with
// neither takes the liquid's), the domain when sphDict gives none;
// then the engine's finaliseParameters (h, B, ...).  FatalError when there is no fluid particle
// and c0 is not given, or when a particle lies outside a given domain.
// With "restart" (the start time's uniform/sphState), its c0 and domain are used instead, so
// that a restarted run computes exactly as the uninterrupted one.
void completeParameters(SphCase& c, const sph::ParticleSet& particles,
                        const RunState* restart = nullptr);

// The backend a run uses ("cpu", "cuda": sphDict's device, or the -device option that overrides
// it), set before completeParameters: settings.device and, with cellSize auto (the default),
// the neighbour cells that suit that backend (autoCellSize).
void applyDevice(SphCase& c, const std::string& device);
// cellSize auto: cells of h on "cuda", of 2h on "cpu" (the same pairs; the faster walk of each).
sph::CellSizeMode autoCellSize(const std::string& device);

} // namespace scour::sphCase
