#pragma once
// The 3-D dam break of SPHERIC benchmark #2 (Kleefsman et al. 2005, J. Comput. Phys. 206:363) as
// DualSPHysics runs it for its GPU figures (anchors.md): closed tank 3.22 x 1 x 1 m, water column
// 1.228 x 1 x 0.55 m against the x = 3.22 wall, a box obstacle 0.16 x 0.40 x 0.16 m on the floor
// at x = 0.66, y = 0.30; three layers of fixed boundary particles (DBC), h = 2 dp, Wendland C2,
// Symplectic, Fourtakas density diffusion delta = 0.1, c0 = 20 sqrt(g H), and the artificial
// viscosity of issue 7: alpha = 0.05 with 0.1 against the walls at dp = 0.01 and coarser, 0.1 with
// 0.2 against the walls at the finer resolutions (dp = 0.006); the wall value as the sphDict
// viscosity boundaryFactor 2 (DualSPHysics' ViscoBoundFactor), which costs the kernels nothing.
// Built with the engine's set-up helpers (setup/LatticeFill.H), sized once from the lattice
// count and filled on the OpenMP threads (the same particles in the same order at any thread
// count).  At dp = 0.01 m: 1 152 148 particles (DualSPHysics: 1 116 258); the water grows as
// dp^-3, the walls as dp^-2 (dp = 0.0011 m: about 0.55 G).

#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "core/ParticleType.H"
#include "setup/LatticeFill.H"

#include <vector>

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

// The number of particles makeSphericDamBreak(dp) builds (makeSphericSedimentDamBreak's when
// sediment), counted on the same lattices without building them: the makers size their arrays
// with it, damBreakBench -largest picks the finest dp that fits the card with it.
inline std::size_t sphericDamBreakParticleCount(double dp, bool sediment = false)
{
    const double L = 3.22, W = 1.0, Ht = 1.0, a = 1.228, H = 0.55, bed = 0.1;
    const double x0 = L - std::round(a / dp) * dp;
    TankWalls closed;
    closed.zMax = true;
    std::size_t n = tankWallCount({0, 0, 0}, {L, W, Ht}, dp, 3, 3, closed) +
                    boxLatticeCount({0.66, 0.30, 0.0}, {0.66 + 0.16, 0.30 + 0.40, 0.16}, dp, 3);
    if (!sediment)
    {
        return n + boxLatticeCount({x0, 0, 0}, {L, W, H}, dp, 3);
    }
    n += boxLatticeCount({x0, 0, bed}, {L, W, bed + H}, dp, 3);
    n += boxLatticeCount({0, 0, 0}, {0.66, W, bed}, dp, 3);
    n += boxLatticeCount({0.82, 0, 0}, {L, W, bed}, dp, 3);
    n += boxLatticeCount({0.66, 0, 0}, {0.82, 0.30, bed}, dp, 3);
    n += boxLatticeCount({0.66, 0.70, 0}, {0.82, W, bed}, dp, 3);
    return n;
}

// The parameters of makeSphericDamBreak(dp) (its particles aside).
inline Parameters<double> sphericDamBreakParameters(double dp,
                                                    CellSizeMode cellMode = CellSizeMode::H)
{
    Parameters<double> p;
    const double L = 3.22, W = 1.0, Ht = 1.0; // tank
    const double H = 0.55;                    // water column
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
    p.alpha = dp > 0.008 ? 0.05 : 0.1;
    p.viscosityBoundaryFactor = 2.0;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.delta = 0.1;
    p.boundary = BoundaryModel::Dbc;
    p.integrator = TimeIntegrator::Symplectic;
    p.cfl = 0.2;
    const double margin = (layers + 1) * dp;
    p.domainMin = {-margin, -margin, -margin};
    p.domainMax = {L + margin, W + margin, Ht + margin};
    return p;
}

inline SphericDamBreak makeSphericDamBreak(double dp, CellSizeMode cellMode = CellSizeMode::H)
{
    SphericDamBreak c;
    c.params = sphericDamBreakParameters(dp, cellMode);
    c.particles.reserve(sphericDamBreakParticleCount(dp));
    const Parameters<double>& p = c.params;
    const double L = 3.22, W = 1.0, Ht = 1.0; // tank
    const double a = 1.228, H = 0.55;         // water column
    const int layers = 3;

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

// The same tank with a saturated sediment bed 0.1 m thick over the whole floor (issue 7's
// sediment benchmark) and the water column 1.228 x 1 x 0.55 m on it at the x = 3.22 end: phase 0
// water, phase 1 sand (porosity 0.42, grains 2650 kg/m3, 30 degrees friction, HBP rheology, Darcy
// seepage, Vand suspension, hydrostatic pore pressure), the multiphase interaction.  The obstacle
// stands on the tank floor and sticks 0.06 m out of the bed.  Both phases start hydrostatic
// (water: its Tait EOS; bed: the water above and the saturated bed), masses from the densities
// (setMassesFromDensity), as the erodible dam break of tests/sph/testSphBackendAgreement.C.
inline SphericDamBreak makeSphericSedimentDamBreak(double dp,
                                                   CellSizeMode cellMode = CellSizeMode::H)
{
    SphericDamBreak c;
    c.params = sphericDamBreakParameters(dp, cellMode);
    Parameters<double>& p = c.params;
    const double L = 3.22, W = 1.0;
    const double a = 1.228, H = 0.55, bed = 0.1, g = 9.81;
    p.numPhases = 2;
    p.phase[0].kind = PhaseKind::Liquid;
    p.phase[0].rho0 = 1000;
    p.phase[0].c0 = 20.0 * std::sqrt(g * (H + bed));
    p.phase[0].nu = 1e-6;
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.porosity = 0.42;
    s.grainDensity = 2650;
    s.c0 = p.phase[0].c0;
    s.frictionAngle = 30 * 3.14159265358979323846 / 180;
    s.cohesion = 0;
    s.rheology = RheologyModel::HerschelBulkleyPapanastasiou;
    s.consistency = 0.1;
    s.powerIndex = 1;
    s.papanastasiouM = 100;
    s.muMax = 50;
    s.permeability = 0.01;
    s.suspension = SuspensionModel::Vand;
    s.cvMax = 0.3;
    p.c0 = p.phase[0].c0;
    const double c0 = p.c0;
    const double rhoSat = 0.42 * 1000 + 0.58 * 2650;
    const double Bw = c0 * c0 * 1000 / 7, Bs = c0 * c0 * rhoSat / 7;

    // The particles: water on the bed, the bed around the obstacle, walls, obstacle.
    c.particles.reserve(sphericDamBreakParticleCount(dp, true));
    const double x0 = L - std::round(a / dp) * dp;
    const auto waterDensity = [&](const Vec3<double>& x)
    { return 1000 * std::pow(1 + 1000 * g * (bed + H - x.z) / Bw, 1.0 / 7); };
    const auto bedDensity = [&](const Vec3<double>& x)
    {
        const double P = (x.x >= x0 ? 1000 * g * H : 0.0) + rhoSat * g * (bed - x.z);
        return rhoSat * std::pow(1 + P / Bs, 1.0 / 7);
    };
    c.fluid = fillBox(c.particles, {x0, 0, bed}, {L, W, bed + H}, dp, 3, 1000, fluidCode(0),
                      waterDensity);
    // The bed in four boxes around the obstacle's footprint [0.66, 0.82] x [0.30, 0.70].
    const std::vector<std::pair<Vec3<double>, Vec3<double>>> bedBoxes = {
        {{0, 0, 0}, {0.66, W, bed}},
        {{0.82, 0, 0}, {L, W, bed}},
        {{0.66, 0, 0}, {0.82, 0.30, bed}},
        {{0.66, 0.70, 0}, {0.82, W, bed}}};
    for (const auto& box : bedBoxes)
    {
        c.fluid +=
            fillBox(c.particles, box.first, box.second, dp, 3, rhoSat, fluidCode(1), bedDensity);
    }
    setMassesFromDensity(c.particles, 0, c.particles.size(), dp, 3);
    TankWalls closed;
    closed.zMax = true;
    c.walls = addTankWalls(c.particles, {0, 0, 0}, {L, W, 1.0}, dp, 3, 3, 1000, kindFixedBoundary,
                           closed);
    c.walls += fillBox(c.particles, {0.66, 0.30, 0.0}, {0.66 + 0.16, 0.30 + 0.40, 0.16}, dp, 3,
                       1000, kindFixedBoundary);
    return c;
}

} // namespace scour::sph::bench
