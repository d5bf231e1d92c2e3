// The backend under test (SCOUR_TEST_BACKEND, "cuda" in the CUDA build) against the CPU backend:
// the same physics from the same SPH_HD functions, so after 1000 steps the hydrostatic pressures
// and the dam-break front must agree within 1e-4 relative (label cuda; run on a GPU machine).
// Both backends sort stably by cell and gather in the same order; what remains is float
// round-off (FMA contraction, different reduction order of the time-step maxima).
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

std::unique_ptr<Solver> runSteps(const std::string& backend, const Case& c, int steps)
{
    auto solver = makeSolver({backend, false}, c.params, c.particles);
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

// Hydrostatic tank (as in testSphPhysics), 1000 steps: every particle's pressure within 1e-4 of
// the largest pressure (rho g H), particles matched by id.
TEST(SphBackendAgreement, HydrostaticPressureAfter1000Steps)
{
    const Case c = hydrostaticTank(0.3, 0.3, 0.015, BoundaryModel::Dbc);
    const auto ref = runSteps("cpu", c, 1000);
    const auto test = runSteps(testBackend(), c, 1000);
    EXPECT_NEAR(test->time(), ref->time(), 1e-4 * ref->time());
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
        EXPECT_NEAR(pressure(b.density[i], c.params), pRef.at(b.id[i]), 1e-4 * pMax) << b.id[i];
    }
}

// Martin & Moyce dam break (as in testSphPhysics), 1000 steps: the surge front within 1e-4.
TEST(SphBackendAgreement, DamBreakFrontAfter1000Steps)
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
    const auto ref = runSteps("cpu", c, 1000);
    const auto test = runSteps(testBackend(), c, 1000);
    const double xRef = front(ref->particles());
    EXPECT_GT(xRef, 1.2 * a); // the front has moved
    EXPECT_NEAR(front(test->particles()), xRef, 1e-4 * xRef);
    EXPECT_NEAR(test->time(), ref->time(), 1e-4 * ref->time());
}
