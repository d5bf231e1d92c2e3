#pragma once
// The numbers a run summary prints before the first step: smoothing length, speed of sound and
// Tait constant of every phase, the time step the criteria give at rest, the cell grid and the
// memory the engine needs per particle.

#include "core/Parameters.H"

#include <cstddef>
#include <string>
#include <vector>

namespace scour::sphCase
{

struct PhaseNumbers
{
    std::string name;
    double rho0 = 0; // sediment: the saturated density
    double c0 = 0;
    double B = 0; // Tait constant c0^2 rho0 / gamma
    bool sediment = false;
    double dtViscous = 0; // sediment: 0.125 h^2 rho0 / muMax; 0 for liquids
};

struct DerivedNumbers
{
    double h = 0;       // smoothing length coefh dp
    double support = 0; // kernel support 2h
    double c0 = 0;      // reference speed of sound (phase 0, the walls)
    double B = 0;       // Tait constant c0^2 rho0 / gamma of phase 0
    std::vector<PhaseNumbers> phases;
    // Time step at rest: CFL min(sqrt(h/|g|), h/max_k c0_k) (Monaghan & Kos 1999; the engine's
    // timeStepFromCriteria with zero velocity), h^2/(8 nu) for the laminar models, and for a
    // sediment phase the viscous limit of its capped apparent viscosity, 0.125 h^2 rho0 / muMax
    // (integration/TimeStepCriteria.H: unyielded sediment reaches the cap).
    double dtEstimate = 0;
    long long cells = 0;              // cells of the neighbour grid
    std::size_t bytesPerParticle = 0; // engine arrays (double-buffered sort included)
};

// p must be finalised (sphCase::completeParameters or sph::finaliseParameters).  phaseNames
// (optional) names p.phase[k] in the description; default "phase k".
DerivedNumbers derivedNumbers(const sph::Parameters<double>& p, bool doublePrecision,
                              const std::vector<std::string>& phaseNames = {});

// A few lines "    h = ... m" for the log.
std::string describe(const DerivedNumbers& d, std::size_t particles);

} // namespace scour::sphCase
