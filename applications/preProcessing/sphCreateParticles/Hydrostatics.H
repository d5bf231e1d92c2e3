#pragma once
// Initial hydrostatic state of the fluid particles, layered over the phases: the total vertical
// stress at a particle is the weight of everything above it, and each phase turns it into a
// density with its own Tait equation of state (physics/TaitEquationOfState.H inverted),
//   rho = rho0_k (1 + p / B_k)^(1/gamma_k),   B_k = c0_k^2 rho0_k / gamma_k.
// For water of depth h_w over saturated sediment (density rho_sat) this gives at depth d below
// the bed p = rho_w g h_w + rho_sat g d (analytic_formulas.md section 1; the total stress of
// Terzaghi, which physics/PorePressure.H splits into pore and skeleton pressure).
//
// How: the fluid is split into connected regions (lattice neighbours: 4 in 2-D, 6 in 3-D,
// across phases); each region's free surface is half a spacing above its highest particle
// centre, H = max(e) + dp/2 with the elevation e = -g.x/|g|.  When gravity lies along a lattice
// axis, each lattice column is integrated downwards from its top: every fluid point contributes
// the weight of its own cell, rho0_k |g| dp (half of it at its own centre), so
//   p_i = p_cap + |g| dp (sum over the fluid cells above i of rho0_k + rho0_i / 2).
// A column that ends at air (nothing or the lattice's edge above) has p_cap = 0; one capped by a
// wall (fluid under an obstacle or a lid) has p_cap = rho0 |g| (H - e_top), the pressure of the
// connected liquid at the cap (rho0 of the particle under the cap), as before.  The layers are
// exact where the phase interfaces lie on lattice cell faces (boxes whose bounds are lattice
// planes); an interface inside a cell row is off by at most (rho_a - rho_b) |g| dp / 2.
// With gravity not along a lattice axis, p = rho0_k |g| (H - e) with the particle's own phase
// (one phase exactly; layers not resolved).
// The weights use the reference densities rho0_k (the analytic total stress); the compressed
// densities are heavier by p/(gamma B), under 0.2 % for c0 = 10 sqrt(g H).

#include "ParticleGenerator.H"

#include "lattice/Lattice.H"

#include <vector>

namespace scour::particles
{

struct PhaseEos
{
    double rho0 = 1000;
    double gamma = 7;
    double B = 0; // Tait constant c0^2 rho0 / gamma
};

struct HydrostaticState
{
    std::vector<double> pressure; // per particle (0 for walls)
    std::vector<double> density;  // per particle (walls: rho0 of phase 0)
    std::vector<int> region;      // connected region of each fluid particle, -1 for walls
    std::vector<double> surface;  // free-surface elevation H of each region
    bool columns = false;         // integrated along lattice columns (gravity along an axis)
};

HydrostaticState hydrostaticState(const GeneratedParticles& particles,
                                  const geometry::Lattice& lattice, const Eigen::Vector3d& gravity,
                                  const std::vector<PhaseEos>& phases);

} // namespace scour::particles
