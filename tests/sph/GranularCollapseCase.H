#pragma once
// The planar granular column collapse of tests/sph/testGranularCollapse.C, shared with
// bench/granularCollapseSweep.C (the GPU sweep of its levers, docs/sedimentModel.md, "Granular
// collapse (session 8)"): the laws of Lube et al. (2005), the set-up, the measure of the deposit
// and a run to 4 T and 5 T.  No test framework here: the test asserts, the sweep prints.

#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "core/ParticleType.H"
#include "setup/LatticeFill.H"
#include "setup/LayeredHydrostatic.H"
#include "solver/Solver.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace scour::sph::collapse
{

constexpr double g = 9.81;
constexpr double pi = 3.14159265358979323846;

// Lube, Huppert, Sparks & Freundt (2005, Phys. Rev. E 72:041301), planar, sands and rough grains
// (granular_column_collapse_scaling_laws.csv): (L_inf - L0)/L0 = 1.2 a (a < 2.3), 1.9 a^(2/3)
// (a > 2.3); H_inf/L0 = a (a < 1.15), a^0.4 (a > 1.15).
inline double lawRunOut(double a)
{
    return a < 2.3 ? 1.2 * a : 1.9 * std::pow(a, 2.0 / 3.0);
}

inline double lawHeight(double a)
{
    return a < 1.15 ? a : std::pow(a, 0.4);
}

struct Deposit
{
    double runOut = 0;        // (L - L0)/L0, L the furthest particle edge along the floor
    double height = 0;        // H/L0, H the highest particle top
    double kineticEnergy = 0; // per unit mass, mean over the sand [m^2/s^2]
    // (L - L0)/L0 with L the edge of the furthest particle of the connected deposit: along the
    // floor, the first gap of more than 2 dp between the particles' positions ends it (a grain
    // thrown ahead of the front counts in runOut, not here).
    double bodyRunOut = 0;
    std::size_t detached = 0; // particles beyond the connected deposit
};

inline Deposit measure(const ParticleSet& ps, double dp, double L0)
{
    double front = 0, top = 0, ke = 0;
    int n = 0;
    std::vector<double> xs;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (!isFluid(ps.type[i]))
        {
            continue;
        }
        front = std::max(front, ps.position[i].x + 0.5 * dp);
        top = std::max(top, ps.position[i].z + 0.5 * dp);
        xs.push_back(ps.position[i].x);
        const Vec3<double>& u = ps.velocity[i];
        ke += 0.5 * (u.x * u.x + u.z * u.z);
        ++n;
    }
    std::sort(xs.begin(), xs.end());
    std::size_t k = 0;
    while (k + 1 < xs.size() && xs[k + 1] - xs[k] <= 2 * dp)
    {
        ++k;
    }
    const double body = xs.empty() ? 0 : xs[k] + 0.5 * dp;
    return {(front - L0) / L0, top / L0, ke / n, (body - L0) / L0,
            xs.empty() ? 0 : xs.size() - 1 - k};
}

// The set-up: L0 = 50 mm, `across` particles over L0 (dp = L0/across), the dry sand of
// testSedimentBed (bulk density 0.6 x 2650 kg/m^3 set directly, phi = 32 degrees, no cohesion,
// HBP m = 100 s, n = 1, K = 1 Pa s, muMax = 1000 Pa s: the engine's default, with which deposits
// stop; 100 Pa s lets them creep on, see the doc), artificial viscosity alpha = 0.1, Fourtakas
// diffusion, c0 = c0Factor sqrt(g H0) (10 in the tests), lithostatic start, mDBC walls of 3
// layers (on DBC walls the thin front floats about 1.8 dp above the floor and runs out twice as
// far: the doc), the back wall at x = 0 and a floor long enough for 1.6 times the law's run-out.
struct Collapse
{
    ParticleSet initial;
    Parameters<double> params;
    double L0 = 0.05, dp = 0, T = 0;
};

inline Collapse column(double a, int across, double lawForTheFloor, double c0Factor = 10)
{
    Collapse c;
    const double L0 = c.L0, dp = L0 / across, H0 = a * L0;
    c.dp = dp;
    c.T = std::sqrt(H0 / g);
    const double Lf = L0 * (1 + 1.6 * lawForTheFloor) + 4 * dp;
    Parameters<double>& p = c.params;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = 1.5;
    p.numPhases = 2;
    const double c0 = c0Factor * std::sqrt(g * H0);
    p.phase[0].kind = PhaseKind::Liquid; // the pore fluid the engine requires (no particles)
    p.phase[0].rho0 = 1000;
    p.phase[0].c0 = c0;
    p.phase[0].nu = 1e-6;
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.porosity = 0.4;
    s.grainDensity = 0;
    s.rho0 = 0.6 * 2650;
    s.c0 = c0;
    s.frictionAngle = 32 * pi / 180;
    s.cohesion = 0;
    s.rheology = RheologyModel::HerschelBulkleyPapanastasiou;
    s.papanastasiouM = 100;
    s.powerIndex = 1;
    s.consistency = 1;
    s.muMax = 1000;
    p.viscosity = ViscosityModel::Artificial;
    p.alpha = 0.1;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.boundary = BoundaryModel::Mdbc;
    const int layers = 3;
    p.domainMin = {-(layers + 1) * dp, 0, -(layers + 1) * dp};
    p.domainMax = {Lf + (layers + 1) * dp, 0, 1.3 * H0};
    HydrostaticLayers dry;
    dry.dry = true;
    dry.bedTop = H0;
    fillBox(c.initial, {0, 0, 0}, {L0, 0, H0}, dp, 2, 1000, fluidCode(1),
            [&](const Vec3<double>& x) { return layeredDensity(x.z, 1, dry, p); });
    const std::size_t nSand = c.initial.size();
    TankWalls floor;
    floor.xMax = false;
    addTankWalls(c.initial, {0, 0, 0}, {Lf, 0, H0}, dp, layers, 2, 1000, kindFixedBoundary, floor);
    for (std::size_t i = nSand; i < c.initial.size(); ++i)
    {
        c.initial.density[i] = layeredDensity(c.initial.position[i].z, 0, dry, p);
    }
    setMassesFromDensity(c.initial, 0, c.initial.size(), dp, 2);
    return c;
}

// The mu(I) rheology with mu_s = tan(phi) and mu_2 (0: mu_s plus Jop et al.'s increment
// tan(32.76 deg) - tan(20.9 deg)), I0 = 0.279, d = 0.5 mm, rho_s = 2650 kg/m^3, on the Coulomb
// base.
inline void muIOnTheCoulombBase(PhaseParameters<double>& s, double phiDegrees, double mu2)
{
    s.rheology = RheologyModel::MuI;
    s.frictionAngle = phiDegrees * pi / 180;
    s.muS = 0; // tan(frictionAngle)
    s.mu2 = mu2;
    s.muI0 = 0.279;
    s.muIGrainDiameter = 0.5e-3;
    s.muIGrainDensity = 2650;
    s.wallFriction = WallFrictionModel::Coulomb;
}

// The same mu(I) on the static Coulomb base (wallFriction staticCoulomb) with the sand's wall
// pairs' artificial viscosity (alpha = 0.1, as its own pairs) as the base's impact damping
// (baseImpactDamping yes, BaseImpactDamping.H): on the base only its normal part, counted in the
// base's normal force N; on the back wall all of it.  The one model of session 9
// (docs/sedimentModel.md, "Granular collapse (session 9)"), that of the slope tests
// SedimentBed.*OfMuISandOnTheStaticCoulombBase*.  Why: with the whole artificial term on the
// wall pairs (session 7's model) its tangential part is a drag of order alpha c0 h beside the
// Coulomb law, which shortened the a = 6 run-out (0.78 of the law at 16 across); without any
// (session 8's, wallArtificialAlpha = 0) nothing damps a particle's approach to the base, the
// grains at the tip of the thin front sink into the walls' pressure cushion with N below their
// weight, decelerate at 0.45 g instead of tan(phi) g = 0.62 g and slide away from the deposit (a =
// 2 at 16 across: three lone particles 0.45-0.8 L0 ahead, the connected deposit 0.715 of the law).
// Session 8's model: impactDamping = false (wallArtificialAlpha = 0); session 7's: the whole term
// (impactDamping = false, wallArtificialAlpha = -1).
inline void muIOnTheStaticCoulombBase(PhaseParameters<double>& s, double phiDegrees,
                                      bool impactDamping = true)
{
    muIOnTheCoulombBase(s, phiDegrees, 0);
    s.wallFriction = WallFrictionModel::StaticCoulomb;
    s.wallArtificialAlpha = impactDamping ? -1 : 0;
    s.baseImpactDamping = impactDamping ? 1 : 0;
}

// A run to 4 T and 5 T (T = sqrt(H0/g)): the deposits there, the steps, the wall time and the
// number of excluded particles.  historyEvery > 0: `history` is called with the time (in T), the
// deposit and the particles every historyEvery T before 4 T.
struct CollapseRun
{
    Deposit four, five;
    std::uint64_t steps = 0;
    double seconds = 0;
    std::size_t excluded = 0;
    ParticleSet final; // the particles at 5 T
};

inline CollapseRun runCollapse(
    const Collapse& c, const SolverOptions& options, double historyEvery = 0,
    const std::function<void(double, const Deposit&, const ParticleSet&)>& history = nullptr)
{
    const auto t0 = std::chrono::steady_clock::now();
    auto solver = makeSolver(options, c.params, c.initial);
    CollapseRun r;
    if (historyEvery > 0 && history)
    {
        for (int k = 1; k * historyEvery < 4 - 1e-9; ++k)
        {
            solver->advanceTo(k * historyEvery * c.T);
            const ParticleSet& ps = solver->particles();
            history(k * historyEvery, measure(ps, c.dp, c.L0), ps);
        }
    }
    solver->advanceTo(4 * c.T);
    r.four = measure(solver->particles(), c.dp, c.L0);
    solver->advanceTo(5 * c.T);
    r.five = measure(solver->particles(), c.dp, c.L0);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.steps = solver->stepCount();
    r.excluded = solver->excluded().size();
    r.final = solver->particles();
    return r;
}

// At rest (the tests' criterion): the front moves by less than 1 dp between 4 T and 5 T, and the
// kinetic energy per unit mass is below 1e-3 g H0 (the potential energy released is of the order
// of g H0 / 4; measured 6e-6 g H0 and less).
inline bool atRest(const CollapseRun& r, const Collapse& c, double a)
{
    return std::fabs(r.five.runOut - r.four.runOut) * c.L0 < c.dp &&
           r.five.kineticEnergy < 1e-3 * g * a * c.L0;
}

} // namespace scour::sph::collapse
