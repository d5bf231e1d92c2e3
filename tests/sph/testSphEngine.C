// Engine unit tests, written once and run on the backend SCOUR_TEST_BACKEND ("cpu" here; "cuda"
// in testSphEngineCuda): precision far from the origin, conservation, integrators, periodicity,
// prescribed motion, exclusion reports, mDBC consistency, free-surface detection (label unit).
#include "SphTestCases.H"

#include "backends/BackendFactory.H"
#include "core/FinaliseParameters.H"
#include "physics/ParticleShifting.H"
#include "solver/Simulation.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>

using namespace scour::sph;
using namespace scour::sph::test;

namespace
{

// Deterministic pseudo-random numbers in [-1, 1) (a 64-bit LCG), identical on every platform.
struct Lcg
{
    std::uint64_t s = 12345;
    double next()
    {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return double(s >> 11) / double(1ull << 52) - 1.0;
    }
};

// A periodic box of fluid (all axes periodic, no walls, no gravity) with random velocities and
// slightly perturbed densities.
Case periodicBox(int dimension, int n, double dp, ViscosityModel viscosity)
{
    Case c;
    Parameters<double>& p = c.params;
    p.dimension = dimension;
    p.dp = dp;
    p.coefh = 1.5;
    p.c0 = 10;
    p.gravity = {0, 0, 0};
    p.viscosity = viscosity;
    p.alpha = 0.1;
    p.nu = 1e-3;
    p.diffusion = DensityDiffusionModel::MolteniColagrossi;
    const double L = n * dp;
    p.periodic[0] = p.periodic[1] = p.periodic[2] = 1;
    p.domainMin = {0, 0, 0};
    p.domainMax = {L, dimension == 3 ? L : 0.0, L};
    fillBox(c.particles, {0, 0, 0}, {L, L, L}, dp, dimension, p.rho0, kindFluid);
    Lcg rng;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        c.particles.velocity[i] = {0.1 * rng.next(), dimension == 3 ? 0.1 * rng.next() : 0.0,
                                   0.1 * rng.next()};
        c.particles.density[i] = p.rho0 * (1 + 0.002 * rng.next());
    }
    return c;
}

Vec3<double> totalMomentum(const ParticleSet& ps, double& scale)
{
    Vec3<double> P{0, 0, 0};
    scale = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        P += ps.velocity[i] * ps.mass[i];
        scale += ps.mass[i] * norm(ps.velocity[i]);
    }
    return P;
}

void checkMomentumConservation(int dimension, int n, ViscosityModel viscosity, int steps)
{
    Case c = periodicBox(dimension, n, 0.01, viscosity);
    c.params.shifting = ShiftingModel::Lind; // moves particles, never changes momentum
    auto solver = makeSolver({testBackend(), true}, c.params, c.particles);
    double scale0 = 0;
    const Vec3<double> P0 = totalMomentum(solver->particles(), scale0);
    for (int s = 0; s < steps; ++s)
    {
        solver->step();
    }
    double scale = 0;
    const Vec3<double> P = totalMomentum(solver->particles(), scale);
    // The pair forces are exactly antisymmetric (r_ij is bitwise -r_ji, every pair term
    // symmetric), so only the round-off of summing them and of the updates remains: ~1e-16 per
    // particle and step, far below 1e-12 of sum m|u| after a few hundred steps.  A missing or
    // one-sided pair term would change P by ~1e-3 of it.
    EXPECT_LT(norm(P - P0), 1e-12 * scale0) << dimension << "-D";
    EXPECT_GT(scale, 0.1 * scale0); // the flow is still moving
    EXPECT_TRUE(solver->excluded().empty());
}

} // namespace

TEST(SphEngine, BackendFactory)
{
    EXPECT_EQ(makeBackend<float>(testBackend())->name(), testBackend());
    EXPECT_EQ(makeBackend<double>(testBackend())->name(), testBackend());
    EXPECT_THROW(makeBackend<float>("abacus"), std::invalid_argument);
    bool listed = false;
    for (const std::string& n : availableBackends())
    {
        listed = listed || n == testBackend();
    }
    EXPECT_TRUE(listed);
}

// Linear momentum in a closed (all-periodic) box, artificial viscosity, 2-D, 300 steps.
TEST(SphEngine, MomentumConservedPeriodicBox2D)
{
    checkMomentumConservation(2, 20, ViscosityModel::Artificial, 300);
}

// Laminar + SPS viscosity, 2-D.
TEST(SphEngine, MomentumConservedPeriodicBoxSps2D)
{
    checkMomentumConservation(2, 20, ViscosityModel::LaminarSps, 200);
}

// 3-D, artificial viscosity, 10^3 particles, 30 steps.
TEST(SphEngine, MomentumConservedPeriodicBox3D)
{
    checkMomentumConservation(3, 10, ViscosityModel::Artificial, 30);
}

namespace
{

// A 2-D patch of 16 x 16 fluid particles at dp = 1 mm with smooth density and velocity fields,
// placed with its lower corner at `origin` (the domain box moves with it).
Case patchAt(const Vec3<double>& origin)
{
    Case c;
    Parameters<double>& p = c.params;
    p.dp = 0.001;
    p.c0 = 20;
    p.viscosity = ViscosityModel::Laminar;
    p.nu = 1e-6;
    p.shifting = ShiftingModel::Lind;
    const double L = 16 * p.dp;
    p.domainMin = origin - Vec3<double>{L, 0, L};
    p.domainMax = origin + Vec3<double>{2 * L, 0, 2 * L};
    fillBox(c.particles, origin, origin + Vec3<double>{L, 0, L}, p.dp, 2, p.rho0, kindFluid);
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        const Vec3<double> x = c.particles.position[i] - origin;
        c.particles.density[i] = p.rho0 * (1 + 0.01 * std::sin(300 * x.x) * std::cos(200 * x.z));
        c.particles.velocity[i] = {0.1 * std::cos(250 * x.z), 0, 0.05 * std::sin(150 * x.x)};
    }
    return c;
}

std::map<std::uint32_t, Real4<float>> forcesById(const Case& c)
{
    Simulation<float> sim(testBackend(), convertParameters<float>(c.params), c.particles);
    sim.evaluateForces();
    std::vector<Real4<float>> acc, shift;
    sim.backend().downloadDerivatives(acc, shift);
    const ParticleSet ps = sim.particles();
    std::map<std::uint32_t, Real4<float>> out;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        out[ps.id[i]] = acc[i];
    }
    return out;
}

} // namespace

// Pair distances come from positions relative to the particle's cell, so float forces do not
// depend on where the patch is: the same patch at the origin and at (30 m, 0, 30 m) (a 30 m
// domain at dp = 1 mm; a float global position there has an ulp of 2 um = dp/500, which would
// make the pressure-gradient sums wrong by tens of percent) gives the same accelerations and
// drho/dt.  Tolerance 1e-5 of the largest value: the relative positions agree to float
// round-off (the double positions differ in the last bits), ~1e-7 relative per pair.
TEST(SphEngine, ForcesIndependentOfDistanceFromOrigin)
{
    const auto near = forcesById(patchAt({0, 0, 0}));
    const auto far = forcesById(patchAt({30, 0, 30}));
    ASSERT_EQ(near.size(), far.size());
    double maxA = 0, maxD = 0;
    for (const auto& [id, a] : near)
    {
        maxA = std::max(maxA, double(std::sqrt(a.x * a.x + a.z * a.z)));
        maxD = std::max(maxD, double(std::fabs(a.w)));
    }
    ASSERT_GT(maxA, 0);
    ASSERT_GT(maxD, 0);
    for (const auto& [id, a] : near)
    {
        const Real4<float>& b = far.at(id);
        EXPECT_NEAR(a.x, b.x, 1e-5 * maxA) << id;
        EXPECT_NEAR(a.z, b.z, 1e-5 * maxA) << id;
        EXPECT_NEAR(a.w, b.w, 1e-5 * maxD) << id;
    }
}

// Cell size h (5x5 cells searched) finds the same neighbours as cell size 2h (3x3): the forces
// agree to the round-off of a different summation order (double: 1e-12 relative).
TEST(SphEngine, CellSizeHMatchesTwoH)
{
    Case c = patchAt({0.3, 0, 0.2});
    Simulation<double> a(testBackend(), c.params, c.particles);
    c.params.cellSizeMode = CellSizeMode::H;
    Simulation<double> b(testBackend(), c.params, c.particles);
    a.evaluateForces();
    b.evaluateForces();
    std::vector<Real4<double>> accA, accB, s;
    a.backend().downloadDerivatives(accA, s);
    b.backend().downloadDerivatives(accB, s);
    const ParticleSet pa = a.particles(), pb = b.particles();
    std::map<std::uint32_t, Real4<double>> byId;
    double scale = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        byId[pa.id[i]] = accA[i];
        scale = std::max(scale, std::fabs(accA[i].x) + std::fabs(accA[i].z));
    }
    for (std::size_t i = 0; i < pb.size(); ++i)
    {
        const Real4<double>& r = byId.at(pb.id[i]);
        EXPECT_NEAR(accB[i].x, r.x, 1e-12 * scale);
        EXPECT_NEAR(accB[i].z, r.z, 1e-12 * scale);
    }
}

namespace
{

// One fluid particle alone (no neighbours) in free fall or in uniform motion.
Case loneParticle(const Vec3<double>& x, const Vec3<double>& u, const Vec3<double>& g)
{
    Case c;
    c.params.dp = 0.01;
    c.params.gravity = g;
    c.params.domainMin = {0, 0, 0};
    c.params.domainMax = {1, 0, 10};
    c.particles.add(x, u, 1000, 0.1, kindFluid);
    return c;
}

} // namespace

// Both integrators are exact for a constant acceleration (Symplectic: x += dt (u^n + u^{n+1})/2;
// Verlet: x += dt u + dt^2 a/2 and the leap-frog velocity, exact at a fixed dt), so a lone particle
// falls as z0 - g t^2/2 to round-off (1e-9 m over 500 steps in double).
TEST(SphEngine, FreeFallExactWithBothIntegrators)
{
    for (TimeIntegrator scheme : {TimeIntegrator::Symplectic, TimeIntegrator::Verlet})
    {
        Case c = loneParticle({0.5, 0, 9}, {0.1, 0, 0}, {0, 0, -9.81});
        c.params.integrator = scheme;
        c.params.dtFixed = 1e-3;
        auto solver = makeSolver({testBackend(), true}, c.params, c.particles);
        solver->advanceTo(0.5);
        const ParticleSet ps = solver->particles();
        ASSERT_EQ(ps.size(), 1u);
        EXPECT_NEAR(ps.position[0].z, 9 - 0.5 * 9.81 * 0.25, 1e-9);
        EXPECT_NEAR(ps.position[0].x, 0.5 + 0.1 * 0.5, 1e-12);
        EXPECT_NEAR(ps.velocity[0].z, -9.81 * 0.5, 1e-9);
        EXPECT_GT(solver->stepCount(), 10u);
    }
}

// Periodic x: a particle moving at 1 m/s from x = 0.9 in a domain [0, 1) is at x = 0.4 after
// 0.5 s (wrapped once), not excluded.
TEST(SphEngine, PeriodicWrapAnyAxis)
{
    for (int axis : {0, 2})
    {
        Case c = loneParticle({0.9, 0, 0.9}, {axis == 0 ? 1.0 : 0.0, 0, axis == 2 ? 1.0 : 0.0},
                              {0, 0, 0});
        c.params.domainMax = {1, 0, 1};
        c.params.periodic[axis] = 1;
        c.params.dtFixed = 1e-3;
        auto solver = makeSolver({testBackend(), true}, c.params, c.particles);
        solver->advanceTo(0.5);
        const ParticleSet ps = solver->particles();
        ASSERT_EQ(ps.size(), 1u) << "axis " << axis;
        EXPECT_NEAR(axis == 0 ? ps.position[0].x : ps.position[0].z, 0.4, 1e-9);
        EXPECT_NEAR(axis == 0 ? ps.position[0].z : ps.position[0].x, 0.9, 1e-12);
    }
}

// Without periodicity the same particle leaves the domain: it is excluded, counted and reported
// with its id, the time, its position and the reason, through the callback too.
TEST(SphEngine, ParticleLeavingDomainIsReported)
{
    Case c = loneParticle({0.9, 0, 0.9}, {1.0, 0, 0}, {0, 0, 0});
    c.particles.add({0.5, 0, 0.5}, {0, 0, 0}, 1000, 0.1, kindFluid); // stays
    c.params.domainMax = {1, 0, 1};
    c.params.dtFixed = 1e-3;
    auto solver = makeSolver({testBackend(), true}, c.params, c.particles);
    std::vector<ExcludedParticle> reported;
    solver->onExclusion([&](const ExcludedParticle& e) { reported.push_back(e); });
    solver->advanceTo(0.5);
    ASSERT_EQ(solver->excluded().size(), 1u);
    ASSERT_EQ(reported.size(), 1u);
    const ExcludedParticle& e = solver->excluded()[0];
    EXPECT_EQ(e.id, 0u);
    EXPECT_EQ(e.reason, exclusionOutOfDomain);
    EXPECT_GT(e.position.x, 1.0);
    EXPECT_NEAR(e.time, 0.1, 2e-3); // leaves at t = 0.1 s
    EXPECT_NE(describe(e).find("left the domain"), std::string::npos);
    const ParticleSet ps = solver->particles();
    ASSERT_EQ(ps.size(), 1u);
    EXPECT_EQ(ps.id[0], 1u);
}

// Density and speed limits: a particle falling past speedMax, a pair closing in (its density
// rises past rhoMaxFactor rho0) and a pair moving apart (density falls below rhoMinFactor rho0)
// are excluded with those reasons.
TEST(SphEngine, DensityAndSpeedLimitsExclude)
{
    {
        Case c = loneParticle({0.5, 0, 9}, {0, 0, -1.9}, {0, 0, -9.81});
        c.params.speedMax = 2;
        auto solver = makeSolver({testBackend(), true}, c.params, c.particles);
        solver->onExclusion([](const ExcludedParticle&) {});
        solver->advanceTo(0.05);
        ASSERT_EQ(solver->excluded().size(), 1u);
        EXPECT_EQ(solver->excluded()[0].reason, exclusionSpeedTooHigh);
        EXPECT_NEAR(solver->excluded()[0].time, 0.1 / 9.81, 0.01); // |u| = 2 at t = 0.0102 s
    }
    Case c = loneParticle({0.2, 0, 0.2}, {0.5, 0, 0}, {0, 0, 0});
    c.particles.add({0.21, 0, 0.2}, {-0.5, 0, 0}, 1000, 0.1, kindFluid); // closing in
    c.particles.add({0.6, 0, 0.6}, {-0.5, 0, 0}, 1000, 0.1, kindFluid);  // moving apart
    c.particles.add({0.61, 0, 0.6}, {0.5, 0, 0}, 1000, 0.1, kindFluid);
    c.params.domainMax = {1, 0, 1};
    c.params.rhoMaxFactor = 1.01;
    c.params.rhoMinFactor = 0.99;
    auto solver = makeSolver({testBackend(), true}, c.params, c.particles);
    solver->onExclusion([](const ExcludedParticle&) {});
    solver->advanceTo(0.01);
    std::map<std::uint32_t, int> reasons;
    for (const ExcludedParticle& e : solver->excluded())
    {
        reasons[e.id] = e.reason;
    }
    ASSERT_EQ(reasons.size(), 4u);
    EXPECT_EQ(reasons[0], exclusionDensityTooHigh);
    EXPECT_EQ(reasons[1], exclusionDensityTooHigh);
    EXPECT_EQ(reasons[2], exclusionDensityTooLow);
    EXPECT_EQ(reasons[3], exclusionDensityTooLow);
    EXPECT_EQ(solver->particles().size(), 0u);
}

// An initial state the engine would have to drop (outside the domain, or beyond the limits) is
// refused with the particle named, not excluded silently at the first sort.
TEST(SphEngine, InvalidInitialStateIsRefused)
{
    Case c = loneParticle({1.5, 0, 0.5}, {0, 0, 0}, {0, 0, 0});
    c.params.domainMax = {1, 0, 1};
    try
    {
        makeSolver({testBackend(), false}, c.params, c.particles);
        ADD_FAILURE() << "no exception";
    }
    catch (const std::invalid_argument& e)
    {
        EXPECT_NE(std::string(e.what()).find("particle 0"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos) << e.what();
    }
    c.particles.position[0] = {0.5, 0, 0.5};
    c.particles.density[0] = 2000;
    EXPECT_THROW(makeSolver({testBackend(), false}, c.params, c.particles), std::invalid_argument);
}

// A gate lifted at 0.5 m/s from t = 0.1 s: its particles (prescribed motion) are at
// z0 + 0.5 (t - 0.1) whatever the time steps, and move with that velocity.
TEST(SphEngine, PrescribedMotionGateLift)
{
    Case c;
    Parameters<double>& p = c.params;
    p.dp = 0.01;
    p.domainMin = {0, 0, 0};
    p.domainMax = {1, 0, 1};
    p.numMotions = 1;
    p.motion[0].velocity = {0, 0, 0.5};
    p.motion[0].tStart = 0.1;
    fillBox(c.particles, {0.5, 0, 0.1}, {0.52, 0, 0.3}, p.dp, 2, p.rho0, movingBoundaryCode(0));
    fillBox(c.particles, {0.2, 0, 0.0}, {0.3, 0, 0.1}, p.dp, 2, p.rho0, kindFluid);
    const ParticleSet initial = c.particles;
    auto solver = makeSolver({testBackend(), true}, p, c.particles);
    solver->advanceTo(0.3);
    const ParticleSet ps = solver->particles();
    std::size_t gates = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (particleKind(ps.type[i]) != kindMovingBoundary)
        {
            continue;
        }
        const Vec3<double>& x0 = initial.position[ps.id[i]];
        EXPECT_NEAR(ps.position[i].z, x0.z + 0.5 * (0.3 - 0.1), 1e-12);
        EXPECT_NEAR(ps.position[i].x, x0.x, 1e-15);
        EXPECT_NEAR(ps.velocity[i].z, 0.5, 1e-12);
        ++gates;
    }
    EXPECT_EQ(gates, 40u);
}

// mDBC is first-order consistent: above a flat wall (periodic along x, so every ghost node has a
// full support) with a fluid density linear in z, the wall densities are the linear field
// extrapolated to the wall particles, to round-off (1e-9 relative in double).  The field grows
// downwards, so no wall value is clamped at rho0.
TEST(SphEngine, MdbcExtrapolatesLinearDensityExactly)
{
    Case c;
    Parameters<double>& p = c.params;
    p.dp = 0.01;
    p.boundary = BoundaryModel::Mdbc;
    p.periodic[0] = 1;
    p.domainMin = {0, 0, -0.05};
    p.domainMax = {0.2, 0, 0.2};
    auto field = [](double z) { return 1000 * (1.01 - 0.05 * z); };
    fillBox(c.particles, {0, 0, 0}, {0.2, 0, 0.15}, p.dp, 2, p.rho0, kindFluid,
            [&](const Vec3<double>& x) { return field(x.z); });
    TankWalls floor;
    floor.xMin = floor.xMax = false;
    addTankWalls(c.particles, {0, 0, 0}, {0.2, 0, 0.15}, p.dp, 3, 2, p.rho0, kindFixedBoundary,
                 floor);
    Simulation<double> sim(testBackend(), p, c.particles);
    sim.evaluateForces();
    const ParticleSet ps = sim.particles();
    std::size_t walls = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (isFluid(ps.type[i]))
        {
            continue;
        }
        EXPECT_NEAR(ps.density[i], field(ps.position[i].z), 1e-9 * 1000) << ps.position[i].z;
        ++walls;
    }
    EXPECT_EQ(walls, 60u);
}

namespace
{

// The wall particles of a floor under a fluid sheared as u_x = gamma z (z = 0 the wall surface,
// fluid density rho0 + a linear term) after one mDBC pass with the no-slip velocity, on the
// lattice of MdbcExtrapolatesLinearDensityExactly scaled to the spacing dp.  Returns the largest
// error of the wall velocities against the shear continued linearly, gamma z_b (the no-slip
// point on the wall surface, NoSlipWall.H), relative to gamma dp, over the first wall layer
// (z_b = -dp/2) or over all three; and the largest error of the densities relative to rho0.
struct WallFit
{
    double firstLayerVelocity = 0, velocity = 0, density = 0;
};

WallFit noSlipWallFit(double dp, int scaledSystem)
{
    Case c;
    Parameters<double>& p = c.params;
    p.dp = dp;
    p.boundary = BoundaryModel::Mdbc;
    p.mdbcNoSlip = 1;
    p.mdbcScaledSystem = scaledSystem;
    p.periodic[0] = 1;
    p.domainMin = {0, 0, -5 * dp};
    p.domainMax = {20 * dp, 0, 20 * dp};
    const double gamma = 0.1 / dp; // 1 m/s over ten spacings, whatever dp
    // The density of MdbcExtrapolatesLinearDensityExactly, 1000 (1.01 - 0.05 z) at dp = 1 cm,
    // here in units of dp.
    auto field = [&](double z) { return 1000 * (1.01 - 0.0005 * z / dp); };
    fillBox(c.particles, {0, 0, 0}, {20 * dp, 0, 15 * dp}, dp, 2, p.rho0, kindFluid,
            [&](const Vec3<double>& x) { return field(x.z); });
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        c.particles.velocity[i] = {gamma * c.particles.position[i].z, 0, 0};
    }
    TankWalls floor;
    floor.xMin = floor.xMax = false;
    addTankWalls(c.particles, {0, 0, 0}, {20 * dp, 0, 15 * dp}, dp, 3, 2, p.rho0, kindFixedBoundary,
                 floor);
    Simulation<double> sim(testBackend(), p, c.particles);
    sim.evaluateForces();
    const ParticleSet ps = sim.particles();
    WallFit fit;
    std::size_t walls = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (isFluid(ps.type[i]))
        {
            continue;
        }
        const double z = ps.position[i].z;
        const double eu = std::fabs(ps.velocity[i].x - gamma * z) / (gamma * dp);
        fit.velocity = std::max(fit.velocity, eu);
        if (z > -dp)
        {
            fit.firstLayerVelocity = std::max(fit.firstLayerVelocity, eu);
        }
        fit.density = std::max(fit.density, std::fabs(ps.density[i] - field(z)) / 1000);
        ++walls;
    }
    EXPECT_EQ(walls, 60u);
    return fit;
}

} // namespace

// The no-slip wall velocity of mDBC (u_b = 2 u_w - u_ghost) with the ghost-node system in units
// of h (Parameters::mdbcScaledSystem = 1) continues a shear layer exactly (round-off: 1e-9 of
// gamma dp in double) at dp = 1 cm and at dp = 0.1 mm, as it continues the density.  The
// dimensional system (the default) is exact at 1 cm but at 0.1 mm rejects the first layer's
// extrapolation (its last pivot, 0.62 dp, is below the tolerance 1e-3: ModifiedDynamicBoundary.H)
// and takes the Shepard value: the first wall layer's velocity is then -0.86 gamma dp instead of
// -0.5 gamma dp (the Shepard average of the fluid around the ghost node, dp/2 above the wall, sits
// at the kernel-weighted mean height 0.863 dp of the rows 0.5, 1.5, 2.5 dp, by a hand sum of the
// Wendland weights; within 0.005), the drag that slowed the first rows of the viscoplastic
// channel (docs/sedimentModel.md, "No-slip walls").
TEST(SphEngine, MdbcNoSlipWallContinuesAShearLayerAtAnySpacing)
{
    for (const double dp : {0.01, 1e-4})
    {
        const WallFit scaled = noSlipWallFit(dp, 1);
        EXPECT_LT(scaled.velocity, 1e-9) << "dp = " << dp;
        EXPECT_LT(scaled.density, 1e-9) << "dp = " << dp;
    }
    EXPECT_LT(noSlipWallFit(0.01, 0).velocity, 1e-9);
    const WallFit fine = noSlipWallFit(1e-4, 0);
    EXPECT_NEAR(fine.firstLayerVelocity, 0.863 - 0.5, 0.005);
}

// Free-surface detection by div(r): on a block of fluid, about 2 inside (2-D; within 2%: the
// lattice moment sum at h = 1.5 dp), below the 1.5 threshold on the top row.
TEST(SphEngine, FreeSurfaceDetection)
{
    Case c;
    Parameters<double>& p = c.params;
    p.dp = 0.01;
    p.shifting = ShiftingModel::Lind;
    p.domainMin = {-0.1, 0, -0.1};
    p.domainMax = {0.3, 0, 0.3};
    fillBox(c.particles, {0, 0, 0}, {0.2, 0, 0.2}, p.dp, 2, p.rho0, kindFluid);
    Simulation<double> sim(testBackend(), p, c.particles);
    sim.evaluateForces();
    std::vector<Real4<double>> acc, shift;
    sim.backend().downloadDerivatives(acc, shift);
    const ParticleSet ps = sim.particles();
    int interior = 0, top = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        const Vec3<double>& x = ps.position[i];
        if (x.x > 0.05 && x.x < 0.15 && x.z > 0.05 && x.z < 0.15)
        {
            EXPECT_NEAR(shift[i].w, 2.0, 0.04);
            ++interior;
        }
        if (x.z > 0.19)
        {
            EXPECT_LT(shift[i].w, p.freeSurfaceThreshold > 0 ? p.freeSurfaceThreshold : 1.5);
            EXPECT_LT(shift[i].z, 0); // grad C points into the fluid (down) at the top
            ++top;
        }
    }
    EXPECT_EQ(interior, 100);
    EXPECT_EQ(top, 20);
}

// At the free surface only the tangential part of the shifting displacement is applied
// (Lind et al. 2012), inside the full one; the cap holds.
TEST(SphEngine, ShiftingTangentialAtFreeSurface)
{
    Parameters<double> p;
    p.dp = 0.01;
    finaliseParameters(p);
    const ParticleShifting<double> s(p);
    const Vec3<double> gradC{3, 0, -40};
    const Vec3<double> inside = s.displacement(gradC, false, 0.5, 1e-4);
    const Vec3<double> surface = s.displacement(gradC, true, 0.5, 1e-4);
    EXPECT_NEAR(dot(surface, gradC), 0, 1e-15);
    EXPECT_GT(norm(surface), 0);
    const double expected = 2 * p.h * 0.5 * 1e-4; // A h |u| dt |grad C| / |grad C|
    EXPECT_NEAR(norm(inside), std::min(expected * norm(gradC), 0.1 * p.dp), 1e-15);
    EXPECT_LT(dot(inside, gradC), 0); // moves down the concentration gradient
}
