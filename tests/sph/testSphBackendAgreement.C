// The backend under test (SCOUR_TEST_BACKEND, "cuda" in the CUDA build) against the CPU backend:
// the same physics from the same SPH_HD functions, so after 1000 steps the hydrostatic pressures
// and the dam-break front must agree within 1e-4 relative (label cuda; run on a GPU machine).
// Both backends sort stably by cell and gather in the same order; what remains is round-off (FMA
// contraction on the GPU, the last ulp of pow/sqrt), which 1000 steps of acoustic oscillation
// amplify.  The 1e-4 check of the issue is made in the engine's verification mode (double
// arithmetic throughout), where that round-off starts at 1e-16.  In float (the production mode)
// the same comparison is made at 1e-3: the round-off starts at 6e-8 and was measured at 1.5e-4 of
// rho g H after 1000 steps on an H100 (2026-12-13), so 1e-3 still catches any real difference
// (a wrong term changes the pressure by far more than 0.1%).  The multiphase engine is compared
// particle by particle on an erodible dam break (water over a sand bed) after 0.1 s, below.
#include "SphTestCases.H"

#include "solver/Solver.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

using namespace scour::sph;
using namespace scour::sph::test;

namespace
{

struct Precision
{
    bool doublePrecision;
    double tolerance; // relative, see the file header
};
const Precision verification{true, 1e-4};
const Precision production{false, 1e-3};

std::unique_ptr<Solver> runSteps(const std::string& backend, const Case& c, int steps,
                                 const Precision& precision)
{
    auto solver = makeSolver({backend, precision.doublePrecision}, c.params, c.particles);
    for (int s = 0; s < steps; ++s)
    {
        solver->step();
    }
    return solver;
}

double pressure(double rho, const Parameters<double>& p)
{
    return p.c0 * p.c0 * p.rho0 / p.gamma * (std::pow(rho / p.rho0, p.gamma) - 1);
}

} // namespace

// Hydrostatic tank (as in testSphPhysics), 1000 steps: every particle's pressure within the
// tolerance of the largest pressure (rho g H), particles matched by id.
static void checkHydrostaticPressure(const Precision& precision)
{
    const Case c = hydrostaticTank(0.3, 0.3, 0.015, BoundaryModel::Dbc);
    const auto ref = runSteps("cpu", c, 1000, precision);
    const auto test = runSteps(testBackend(), c, 1000, precision);
    EXPECT_NEAR(test->time(), ref->time(), precision.tolerance * ref->time());
    const ParticleSet a = ref->particles(), b = test->particles();
    ASSERT_EQ(a.size(), b.size());
    std::map<std::uint32_t, double> pRef;
    double pMax = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        pRef[a.id[i]] = pressure(a.density[i], c.params);
        pMax = std::max(pMax, pRef[a.id[i]]);
    }
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        EXPECT_NEAR(pressure(b.density[i], c.params), pRef.at(b.id[i]), precision.tolerance * pMax)
            << b.id[i];
    }
}

TEST(SphBackendAgreement, HydrostaticPressureAfter1000StepsDouble)
{
    checkHydrostaticPressure(verification);
}

TEST(SphBackendAgreement, HydrostaticPressureAfter1000StepsFloat)
{
    checkHydrostaticPressure(production);
}

// Martin & Moyce dam break (as in testSphPhysics), 1000 steps: the surge front within the
// tolerance.
static void checkDamBreakFront(const Precision& precision)
{
    const double a = 0.05715, dp = a / 20;
    const Case c = damBreak(a, dp, 6 * a, BoundaryModel::Dbc);
    auto front = [](const ParticleSet& ps)
    {
        double x = 0;
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            if (isFluid(ps.type[i]))
            {
                x = std::max(x, ps.position[i].x);
            }
        }
        return x;
    };
    const auto ref = runSteps("cpu", c, 1000, precision);
    const auto test = runSteps(testBackend(), c, 1000, precision);
    const double xRef = front(ref->particles());
    EXPECT_GT(xRef, 1.2 * a); // the front has moved
    EXPECT_NEAR(front(test->particles()), xRef, precision.tolerance * xRef);
    EXPECT_NEAR(test->time(), ref->time(), precision.tolerance * ref->time());
}

TEST(SphBackendAgreement, DamBreakFrontAfter1000StepsDouble)
{
    checkDamBreakFront(verification);
}

TEST(SphBackendAgreement, DamBreakFrontAfter1000StepsFloat)
{
    checkDamBreakFront(production);
}

// --- 2-D erodible dam break (the multiphase engine) ------------------------------------------

namespace
{

// Spinewine & Zech (2007) flat-bed dam break (spinewine_zech_2007_setup_parameters.csv: sand of
// grain density 2683 kg/m3, porosity 0.47, friction angle 30 deg), scaled down to a tank 0.4 m
// long at dp = 5 mm: a saturated sand bed 40 mm thick over the whole tank and a water column
// 0.1 m wide and 0.1 m high on it at the left wall, released at t = 0.  Sediment with the HBP
// rheology, Darcy seepage and the Vand suspension on, DBC walls, artificial viscosity 0.1: every
// multiphase term is exercised.  Both phases start hydrostatic (water: its Tait EOS; bed: the
// total pressure of the water above and the saturated bed, in the sediment's EOS).
Case erodibleDamBreak()
{
    Case c;
    Parameters<double>& p = c.params;
    const double L = 0.4, bed = 0.04, a = 0.1, H = 0.1, dp = 0.005, g = 9.81;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = 1.5;
    p.numPhases = 2;
    const double c0 = 10 * std::sqrt(g * (bed + H));
    p.phase[0].rho0 = 1000;
    p.phase[0].c0 = c0;
    p.phase[0].nu = 1e-6;
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.porosity = 0.47;
    s.grainDensity = 2683;
    s.c0 = c0;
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
    p.viscosity = ViscosityModel::Artificial;
    p.alpha = 0.1;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.boundary = BoundaryModel::Dbc;
    const int layers = 3;
    p.domainMin = {-(layers + 1) * dp, 0, -(layers + 1) * dp};
    p.domainMax = {L + (layers + 1) * dp, 0, 3 * (bed + H)};
    const double rhoSat = 0.47 * 1000 + 0.53 * 2683;
    const double Bw = c0 * c0 * 1000 / 7, Bs = c0 * c0 * rhoSat / 7;
    // Water: hydrostatic below its surface z = bed + H.
    fillBox(c.particles, {0, 0, bed}, {a, 0, bed + H}, dp, 2, 1000, fluidCode(0),
            [&](const Vec3<double>& x)
            { return 1000 * std::pow(1 + 1000 * g * (bed + H - x.z) / Bw, 1.0 / 7); });
    // Bed: total pressure rho_w g H (under the column only) + rho_sat g (bed - z).
    fillBox(c.particles, {0, 0, 0}, {L, 0, bed}, dp, 2, rhoSat, fluidCode(1),
            [&](const Vec3<double>& x)
            {
                const double P = (x.x < a ? 1000 * g * H : 0.0) + rhoSat * g * (bed - x.z);
                return rhoSat * std::pow(1 + P / Bs, 1.0 / 7);
            });
    setMassesFromDensity(c.particles, 0, c.particles.size(), dp, 2);
    addTankWalls(c.particles, {0, 0, 0}, {L, 0, 2 * (bed + H)}, dp, layers, 2, 1000,
                 kindFixedBoundary);
    return c;
}

struct Deviation
{
    double position = 0, velocity = 0, density = 0; // largest per-particle differences
    std::size_t worst = 0;                          // index in b of the largest |dx|
};

// Largest differences between two runs, particles matched by id: |dx| [m], |du| [m/s],
// |drho| / rho.
Deviation deviation(const ParticleSet& a, const ParticleSet& b)
{
    std::map<std::uint32_t, std::size_t> index;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        index[a.id[i]] = i;
    }
    Deviation d;
    for (std::size_t k = 0; k < b.size(); ++k)
    {
        const std::size_t i = index.at(b.id[k]);
        const Vec3<double> dx = b.position[k] - a.position[i];
        const Vec3<double> du = b.velocity[k] - a.velocity[i];
        if (std::sqrt(dot(dx, dx)) > d.position)
        {
            d.position = std::sqrt(dot(dx, dx));
            d.worst = k;
        }
        d.velocity = std::max(d.velocity, std::sqrt(dot(du, du)));
        d.density = std::max(d.density, std::fabs(b.density[k] - a.density[i]) / a.density[i]);
    }
    return d;
}

} // namespace

// The erodible dam break after 0.1 s (816 steps; the surge front has run from x = 0.1 to 0.17 m
// over the bed, the largest speed is 1.16 m/s, 384 of the 640 bed particles have yielded): every
// particle's position, velocity and density on the backend under test, in float, against the
// same flow run on the CPU in double, particles matched by id.  Agreement means the same physics,
// differing only by round-off, so the backend in float must be as close to the double run as the
// CPU's own float run is: the largest per-particle differences (position, velocity, relative
// density) at most 1.5 times the CPU float's.  Measured on an H100 (2026-12-13): 8.04e-5 m for
// both (ratio 1.0001; the worst particle is a bed particle creeping near yield, where round-off
// grows fastest), 1.89e-3 against 1.91e-3 m/s; the two float runs differ from each other by
// 2.6e-5 m and 1.2e-4 m/s, less than either does from double.  The margin 1.5 covers the
// statistics of a maximum over particles in a flow that amplifies round-off (different rounding,
// e.g. FMA contraction on the GPU, is no less accurate on average).  No fixed tolerance: the
// growth depends on how sensitive the flow is (it was 40 times smaller before the bed crept).  A
// term that differs between the backends moves the result by far more than round-off: the Darcy
// force alone, n rho_w g / k = 4.6e5 kg m^-3 s^-1 on a relative velocity of 0.1 m/s, accelerates
// the bed by 24 m/s^2, 3e-3 m/s in one step of 1.2e-4 s, over 816 steps.
TEST(SphBackendAgreement, ErodibleDamBreakAfter0p1sFloat)
{
    const Case c = erodibleDamBreak();
    auto ref = makeSolver({"cpu", false}, c.params, c.particles);
    auto test = makeSolver({testBackend(), false}, c.params, c.particles);
    ref->advanceTo(0.1);
    test->advanceTo(0.1);
    EXPECT_TRUE(ref->excluded().empty());
    EXPECT_EQ(test->excluded().size(), ref->excluded().size());
    const ParticleSet a = ref->particles(), b = test->particles();
    ASSERT_EQ(a.size(), b.size());
    // Not a flow at rest: the surge front (foremost water particle, from x = 0.1 m) is past
    // 0.15 m and sediment is moving (measured 0.168 m and 0.67 m/s).
    double front = 0, sedimentSpeed = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        if (isFluid(a.type[i]) && phaseIndex(a.type[i]) == 0)
        {
            front = std::max(front, a.position[i].x);
        }
        if (isFluid(a.type[i]) && phaseIndex(a.type[i]) == 1)
        {
            sedimentSpeed = std::max(sedimentSpeed, std::sqrt(dot(a.velocity[i], a.velocity[i])));
        }
    }
    EXPECT_GT(front, 0.15);
    EXPECT_GT(sedimentSpeed, 0.3);
    const Deviation d = deviation(a, b);
    auto exact = makeSolver({"cpu", true}, c.params, c.particles);
    exact->advanceTo(0.1);
    const ParticleSet e = exact->particles();
    const Deviation cpuRoundOff = deviation(e, a), testRoundOff = deviation(e, b);
    // The measured deviations, for the test report (--gtest_output=xml|json).
    auto record = [](const char* key, double value)
    {
        std::ostringstream os;
        os << std::scientific << value;
        ::testing::Test::RecordProperty(key, os.str());
    };
    record("cpuFloatFromDoublePosition", cpuRoundOff.position);
    record("cpuFloatFromDoubleVelocity", cpuRoundOff.velocity);
    record("cpuFloatFromDoubleDensity", cpuRoundOff.density);
    record("testFloatFromDoublePosition", testRoundOff.position);
    record("testFloatFromDoubleVelocity", testRoundOff.velocity);
    record("testFloatFromDoubleDensity", testRoundOff.density);
    record("testFromCpuFloatPosition", d.position);
    const std::size_t w = testRoundOff.worst;
    std::ostringstream worst;
    worst << "largest position deviation from double: particle id " << b.id[w] << " phase "
          << phaseIndex(b.type[w]) << (isFluid(b.type[w]) ? " fluid" : " wall") << " at ("
          << b.position[w].x << ", " << b.position[w].z << "), speed "
          << std::sqrt(dot(b.velocity[w], b.velocity[w]))
          << " m/s; CPU float from CPU double: " << cpuRoundOff.position << " m, "
          << cpuRoundOff.velocity << " m/s, " << cpuRoundOff.density
          << "; backend float from CPU double: " << testRoundOff.position << " m, "
          << testRoundOff.velocity << " m/s, " << testRoundOff.density
          << "; backend from CPU float: " << d.position << " m, " << d.velocity << " m/s, "
          << d.density;
    SCOPED_TRACE(worst.str());
    std::printf("%s\n", worst.str().c_str());
    // Round-off has grown to something measurable (else the ratios below say nothing).
    EXPECT_GT(cpuRoundOff.position, 1e-9);
    EXPECT_GT(cpuRoundOff.velocity, 1e-7);
    EXPECT_LT(testRoundOff.position, 1.5 * cpuRoundOff.position);
    EXPECT_LT(testRoundOff.velocity, 1.5 * cpuRoundOff.velocity);
    EXPECT_LT(testRoundOff.density, 1.5 * cpuRoundOff.density);
    EXPECT_NEAR(test->time(), ref->time(), 1e-9);
}
