#pragma once
// The 3-D dam break of SPHERIC benchmark #2 (Kleefsman et al. 2005, J. Comput. Phys. 206:363) as
// DualSPHysics runs it for its GPU figures (anchors.md): closed tank 3.22 x 1 x 1 m, water column
// 1.228 x 1 x 0.55 m against the x = 3.22 wall, a box obstacle 0.16 x 0.40 x 0.16 m on the floor
// at x = 0.66, y = 0.30; three layers of fixed boundary particles (DBC), h = 2 dp, Wendland C2,
// Symplectic, Fourtakas density diffusion delta = 0.1, artificial viscosity alpha = 0.05,
// c0 = 20 sqrt(g H).  Built with the engine's set-up helpers (setup/LatticeFill.H).
// At dp = 0.01 m: about 1.13 M particles (DualSPHysics: 1 116 258).

#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "core/ParticleType.H"
#include "setup/LatticeFill.H"

#include <cmath>
#include <cstddef>

namespace scour::sph::bench
{

struct SphericDamBreak
{
    Parameters<double> params;
    ParticleSet particles;
    std::size_t fluid = 0;
    std::size_t walls = 0; // tank walls and obstacle
};

inline SphericDamBreak makeSphericDamBreak(double dp, CellSizeMode cellMode = CellSizeMode::H)
{
    SphericDamBreak c;
    Parameters<double>& p = c.params;
    const double L = 3.22, W = 1.0, Ht = 1.0; // tank
    const double a = 1.228, H = 0.55;         // water column
    const int layers = 3;
    p.dimension = 3;
    p.dp = dp;
    p.coefh = 2.0;
    p.kernel = KernelType::WendlandC2;
    p.cellSizeMode = cellMode;
    p.rho0 = 1000;
    p.gamma = 7;
    p.c0 = 20.0 * std::sqrt(9.81 * H);
    p.viscosity = ViscosityModel::Artificial;
    p.alpha = 0.05;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.delta = 0.1;
    p.boundary = BoundaryModel::Dbc;
    p.integrator = TimeIntegrator::Symplectic;
    p.cfl = 0.2;
    const double margin = (layers + 1) * dp;
    p.domainMin = {-margin, -margin, -margin};
    p.domainMax = {L + margin, W + margin, Ht + margin};

    // Water: on the tank's lattice (x = (k + 1/2) dp), ending at the x = L wall.
    const double x0 = L - std::round(a / dp) * dp;
    c.fluid = fillBox(c.particles, {x0, 0, 0}, {L, W, H}, dp, 3, p.rho0, kindFluid,
                      [&](const Vec3<double>& x) { return hydrostaticDensity(x.z, H, p); });
    TankWalls closed;
    closed.zMax = true;
    c.walls = addTankWalls(c.particles, {0, 0, 0}, {L, W, Ht}, dp, layers, 3, p.rho0,
                           kindFixedBoundary, closed);
    // The obstacle: a solid block of wall particles (DBC needs no inside/outside distinction).
    c.walls += fillBox(c.particles, {0.66, 0.30, 0.0}, {0.66 + 0.16, 0.30 + 0.40, 0.16}, dp, 3,
                       p.rho0, kindFixedBoundary);
    return c;
}

} // namespace scour::sph::bench
