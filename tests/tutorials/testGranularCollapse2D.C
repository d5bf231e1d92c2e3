// The granularCollapse2D tutorial (the planar collapse of a dry sand column against a wall, Lube,
// Huppert, Sparks & Freundt 2005) run by its own Allrun in a temporary copy: a = H0/L0 = 0.5,
// L0 = 50 mm at its default 20 particles across L0 (dp = 2.5 mm), to 5 sqrt(H0/g), with the
// model of its dictionaries (constant/sphProperties: mu(I) sand on the static Coulomb base with
// the base's impact damping, the model of tests/sph/testGranularCollapse.C since session 9).
// The numbers are those of the tutorial's validation.py (and of tests/sph/GranularCollapseCase.H,
// measure), computed here from the time directories (no VTK needed): the run-out at the front of
// the connected deposit, the furthest particle's run-out, the highest particle's top.
//
// Why this case and not a = 2 and 6: the engine test asserts the same model on the same set-up
// at a = 0.5; this one checks that the tutorial's dictionaries give that model through the
// applications (the keywords read by src/sphCase), in about 70 s on two threads (a = 2 and 6 at
// their 16 across take 4 and 18 min: tutorials/granularCollapse2D/README.md).

#include "TutorialCase.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using namespace scour;
using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

constexpr double L0 = 0.05, a = 0.5, H0 = a * L0, dp = L0 / 20, g = 9.81;
// Lube et al. (2005), planar, a < 2.3 and a < 1.15: (L_inf - L0)/L0 = 1.2 a, H_inf/L0 = a.
constexpr double lawRunOut = 1.2 * a, lawHeight = a;

struct Deposit
{
    double runOut = 0;        // (L - L0)/L0, L the edge of the connected deposit's last particle
    double furthest = 0;      // (L - L0)/L0, L the edge of the furthest particle
    std::size_t detached = 0; // particles beyond the connected deposit
    double height = 0;        // H/L0, H the highest particle's top
    double kinetic = 0;       // mean |u|^2/2 of the sand [m^2/s^2]
    double mass = 0;          // sand mass [kg]
    std::size_t count = 0;    // sand particles
};

// The connected deposit as tests/sph/GranularCollapseCase.H measures it: the sand particles'
// positions along the floor sorted, the first gap of more than 2 dp ends it (Lube et al. measure
// L_inf at the front of the continuous deposit).  2-D in the case plane xy: x along the floor,
// y up.
Deposit deposit(const sphCase::SphCloudData& c)
{
    Deposit d;
    std::vector<double> xs;
    double top = 0;
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        if ((c.type[i] & 0xFF) != 0) // fluid (sand) only: sph::ParticleType
        {
            continue;
        }
        xs.push_back(c.position[i][0]);
        top = std::max(top, c.position[i][1] + 0.5 * dp);
        const auto& u = c.velocity[i];
        d.kinetic += 0.5 * (u[0] * u[0] + u[1] * u[1]);
        d.mass += c.mass[i];
        ++d.count;
    }
    std::sort(xs.begin(), xs.end());
    std::size_t k = 0;
    while (k + 1 < xs.size() && xs[k + 1] - xs[k] <= 2 * dp)
    {
        ++k;
    }
    if (!xs.empty())
    {
        d.runOut = (xs[k] + 0.5 * dp - L0) / L0;
        d.furthest = (xs.back() + 0.5 * dp - L0) / L0;
        d.detached = xs.size() - 1 - k;
    }
    d.height = top / L0;
    d.kinetic /= double(std::max<std::size_t>(d.count, 1));
    return d;
}

} // namespace

// Measured 2026-12-14 (this machine, 2 cores shared): see tutorials/granularCollapse2D/README.md.
TEST(GranularCollapse2D, AspectRatio0p5DepositAtRestAndWithinFifteenPercentOfLube2005)
{
    const fs::path dir = copyTutorial("granularCollapse2D");
    ASSERT_EQ(runAllrun(dir, "-a 0.5 -noValidation"), 0);
    const fs::path cse = dir / "a0.5";
    const auto times = readWrittenTimes(cse);
    // 0, then every 0.5 sqrt(H0/g) to 5 sqrt(H0/g).
    ASSERT_EQ(times.size(), 11u);
    const double T = std::sqrt(H0 / g);
    EXPECT_NEAR(times.back().first, 5 * T, 1e-4 * T);

    const Deposit start = deposit(times.front().second);
    const Deposit before = deposit(times[times.size() - 3].second); // 4 T
    const Deposit end = deposit(times.back().second);
    std::cout << "granularCollapse2D a = 0.5, 20 across: the connected deposit's run-out "
              << end.runOut << " (Lube 2005 " << lawRunOut << ", ratio " << end.runOut / lawRunOut
              << "), the furthest particle's " << end.furthest << " (" << end.detached
              << " particles beyond the deposit), height " << end.height << " (ratio "
              << end.height / lawHeight << "), kinetic energy " << end.kinetic << " m^2/s^2\n";

    // Mass: no sand particle excluded, each of constant mass (single-precision engine masses:
    // 2^-24 relative each, 1e-7 on the sum, as testGranularCollapse3D).
    EXPECT_EQ(excludedParticles(cse), 0);
    EXPECT_EQ(end.count, start.count);
    EXPECT_NEAR(end.mass, start.mass, 1e-7 * start.mass);
    // At rest (the criterion of tests/sph/GranularCollapseCase.H, atRest): the front moved by
    // less than 1 dp from 4 T to 5 T and the kinetic energy per unit mass is below 1e-3 g H0.
    EXPECT_LT(std::fabs(end.furthest - before.furthest) * L0, dp);
    EXPECT_LT(end.kinetic, 1e-3 * g * H0);
    // The 15% on the connected deposit's run-out and on the final height; the furthest
    // particle within 30% (a sparse tail or lone particles beyond the connected deposit of more
    // than about 15% of the law would fail it: tests/sph/testGranularCollapse.C says why both).
    // Not tighter: the laws are empirical fits whose prefactor depends on the material, the
    // model's sand is not Lube et al.'s, and at 16-20 particles across the run-out still moves by
    // 5-15% with the resolution (README.md: 0.80 of the law at 16 across, 0.93 at 20).
    EXPECT_NEAR(end.runOut / lawRunOut, 1.0, 0.15);
    EXPECT_NEAR(end.furthest / lawRunOut, 1.0, 0.3);
    EXPECT_NEAR(end.height / lawHeight, 1.0, 0.15);

    removeTutorialCopy(dir);
}
