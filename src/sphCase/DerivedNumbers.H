#pragma once
// The numbers a run summary prints before the first step: smoothing length, speed of sound,
// Tait constant, the time step the criteria give at rest, the cell grid and the memory the
// engine needs per particle.

#include "core/Parameters.H"

#include <cstddef>
#include <string>

namespace scour::sphCase
{

struct DerivedNumbers
{
    double h = 0;       // smoothing length coefh dp
    double support = 0; // kernel support 2h
    double c0 = 0;      // reference speed of sound
    double B = 0;       // Tait constant c0^2 rho0 / gamma
    // Time step at rest: CFL min(sqrt(h/|g|), h/c0) (Monaghan & Kos 1999; the engine's
    // timeStepFromCriteria with zero velocity), and h^2/(8 nu) for the laminar models.
    double dtEstimate = 0;
    long long cells = 0;              // cells of the neighbour grid
    std::size_t bytesPerParticle = 0; // engine arrays (double-buffered sort included)
};

// p must be finalised (sphCase::completeParameters or sph::finaliseParameters).
DerivedNumbers derivedNumbers(const sph::Parameters<double>& p, bool doublePrecision);

// A few lines "    h = ... m" for the log.
std::string describe(const DerivedNumbers& d, std::size_t particles);

} // namespace scour::sphCase
