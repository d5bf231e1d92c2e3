#pragma once
// Initial hydrostatic state of the fluid particles.  The fluid is split into connected regions
// (lattice neighbours: 4 in 2-D, 6 in 3-D, across phases); each region's free surface is half a
// spacing above its highest particle centre, H = max(e) + dp/2 with the elevation
// e = -g.x/|g|; then (rest, Batchelor 1967)
//   p = rho0 |g| (H - e),   rho = rho0 (1 + p/B)^(1/gamma),   B = c0^2 rho0 / gamma,
// the inverse of the Tait equation of state the engine uses (physics/TaitEquationOfState.H).
// rho0 and gamma are those of each particle's phase.

#include "ParticleGenerator.H"

#include "lattice/Lattice.H"

#include <vector>

namespace scour::particles
{

struct PhaseEos
{
    double rho0 = 1000;
    double gamma = 7;
};

struct HydrostaticState
{
    std::vector<double> pressure; // per particle (0 for walls)
    std::vector<double> density;  // per particle (walls: rho0 of phase 0)
    std::vector<int> region;      // connected region of each fluid particle, -1 for walls
    std::vector<double> surface;  // free-surface elevation H of each region
};

HydrostaticState hydrostaticState(const GeneratedParticles& particles,
                                  const geometry::Lattice& lattice, const Eigen::Vector3d& gravity,
                                  const std::vector<PhaseEos>& phases, double c0);

} // namespace scour::particles
