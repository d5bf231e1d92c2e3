// The backend under test (SCOUR_TEST_BACKEND, "cuda" in the CUDA build) against the CPU backend:
// the same physics from the same SPH_HD functions, so after 1000 steps the hydrostatic pressures
// and the dam-break front must agree within 1e-4 relative (label cuda; run on a GPU machine).
// Both backends sort stably by cell and gather in the same order; what remains is round-off (FMA
// contraction on the GPU, the last ulp of pow/sqrt), which 1000 steps of acoustic oscillation
// amplify.  The 1e-4 check of the issue is made in the engine's verification mode (double
// arithmetic throughout), where that round-off starts at 1e-16.  In float (the production mode)
// the same comparison is made at 1e-3: the round-off starts at 6e-8 and was measured at 1.5e-4 of
// rho g H after 1000 steps on an H100 (2026-12-13), so 1e-3 still catches any real difference
// (a wrong term changes the pressure by far more than 0.1%).
#include "SphTestCases.H"

#include "solver/Solver.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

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
