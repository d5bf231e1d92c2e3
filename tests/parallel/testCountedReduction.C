// Backend::reduceCounted, the one engine phase the parallel runs add (src/parallel: a rank's time
// step maxima over the particles it owns, not its ghosts), on the backend SCOUR_TEST_BACKEND:
// "cpu" here (label unit), "cuda" in testCountedReductionCuda (label cuda, a GPU machine; no MPI
// needed).  The marks are by particle id, and the sort has moved the particles away from their
// upload order, so a mask read by array index fails the single-particle checks.
#include "../sph/SphTestCases.H"

#include "backends/BackendFactory.H"
#include "core/FinaliseParameters.H"
#include "neighbours/CellGrid.H"
#include "physics/TaitEquationOfState.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

using namespace scour::sph;
using namespace scour::sph::test;

namespace
{

// The dam break of SphTestCases with deterministic random velocities and densities (distinct
// speeds and sound speeds, so that each maximum belongs to one particle), after one force
// evaluation.
struct Evaluated
{
    Parameters<float> p;
    ParticleSet particles;
    std::unique_ptr<Backend<float>> backend;
};

Evaluated evaluated()
{
    Case c = damBreak(0.1, 0.01, 0.5, BoundaryModel::Dbc);
    std::uint64_t s = 2026;
    const auto next = [&]
    {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return double(s >> 11) / double(1ull << 52) - 1.0; // [-1, 1)
    };
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        c.particles.id[i] = std::uint32_t(i);
        if (isFluid(c.particles.type[i]))
        {
            c.particles.velocity[i] = {0.2 * next(), 0.0, 0.2 * next()};
            c.particles.density[i] *= 1 + 0.003 * next();
        }
    }
    Evaluated e;
    e.p = convertParameters<float>(c.params);
    finaliseParameters(e.p);
    e.particles = c.particles;
    e.backend = makeBackend<float>(testBackend());
    e.backend->setParameters(e.p, makeCellGrid(e.p));
    e.backend->uploadParticles(c.particles);
    e.backend->sortParticles();
    e.backend->computeInteraction();
    return e;
}

void expectEqual(const StepReductions<float>& a, const StepReductions<float>& b, const char* what)
{
    EXPECT_EQ(a.maxAcceleration, b.maxAcceleration) << what;
    EXPECT_EQ(a.maxSoundSpeed, b.maxSoundSpeed) << what;
    EXPECT_EQ(a.maxViscousTerm, b.maxViscousTerm) << what;
    EXPECT_EQ(a.maxSpeed, b.maxSpeed) << what;
    EXPECT_EQ(a.maxViscosity, b.maxViscosity) << what;
}

} // namespace

TEST(CountedReduction, AllNoneHalvesAndSingleParticles)
{
    const Evaluated e = evaluated();
    const ParticleSet& ps = e.particles;
    const std::size_t n = ps.size();
    const StepReductions<float> all = e.backend->reduce();
    ASSERT_GT(all.maxSpeed, 0.0f);
    ASSERT_GT(all.maxAcceleration, 0.0f);

    // Every id marked: reduce() itself (the same terms; max does not depend on the order).
    expectEqual(e.backend->reduceCounted(std::vector<std::uint8_t>(n, 1)), all, "all marked");
    // None marked, or no marks at all (ids beyond the marks are not counted): zeros.
    expectEqual(e.backend->reduceCounted(std::vector<std::uint8_t>(n, 0)), StepReductions<float>{},
                "none marked");
    expectEqual(e.backend->reduceCounted({}), StepReductions<float>{}, "no marks");

    // Even and odd ids: the maxima of the two halves combine to the whole, exactly.
    std::vector<std::uint8_t> even(n, 0), odd(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        (i % 2 == 0 ? even : odd)[i] = 1;
    }
    const StepReductions<float> re = e.backend->reduceCounted(even);
    const StepReductions<float> ro = e.backend->reduceCounted(odd);
    expectEqual(combineReductions(re, ro), all, "even + odd");
    // The mask matters: the half without the fastest particle is strictly slower.
    EXPECT_LT(std::fmin(re.maxSpeed, ro.maxSpeed), all.maxSpeed);

    // One fluid particle marked (with the marks ending at its id): its own speed and sound
    // speed, from its uploaded state.  Tolerance 1e-6 relative: the backend's float sum of
    // squares may be fused (FMA) on the GPU, about 1 ulp of float (6e-8) per operation.
    std::vector<std::size_t> fluid;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (isFluid(ps.type[i]))
        {
            fluid.push_back(i);
        }
    }
    ASSERT_GE(fluid.size(), 5u);
    int checked = 0;
    for (std::size_t j = 0; j < 5; ++j)
    {
        const std::size_t k = fluid[j * (fluid.size() - 1) / 4];
        std::vector<std::uint8_t> one(k + 1, 0);
        one[k] = 1;
        const StepReductions<float> r = e.backend->reduceCounted(one);
        const Vec3<double>& u = ps.velocity[k];
        const double speed = std::sqrt(double(float(u.x)) * double(float(u.x)) +
                                       double(float(u.z)) * double(float(u.z)));
        const TaitEquationOfState<float> eos(e.p.phase[phaseIndex(ps.type[k])]);
        const double c = double(eos.soundSpeed(float(ps.density[k])));
        EXPECT_NEAR(double(r.maxSpeed), speed, 1e-6 * speed) << "particle " << k;
        EXPECT_NEAR(double(r.maxSoundSpeed), c, 1e-6 * c) << "particle " << k;
        EXPECT_LE(r.maxAcceleration, all.maxAcceleration);
        ++checked;
    }
    EXPECT_EQ(checked, 5);
}
