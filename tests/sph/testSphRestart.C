// Exact restart of the engine: N steps, the particles downloaded (with the optional state of
// ParticleSet: Verlet's u^{n-1} and rho^{n-1}, the lagged SPS or multiphase stress, the pore
// pressure), a new Solver built from them with the same clock (Solver::setClock), M more steps,
// against one uninterrupted run of N + M steps.  For Symplectic, Verlet (with Euler steps every
// 7 steps, so the step counter decides the restarted steps), laminarSPS and the liquid-sediment
// model.
//
// CPU (label unit): bitwise.  The restarted solver uploads the set in the order it was
// downloaded, which is the sorted order of the last sort, and the CPU's counting sort is stable:
// every later sort, neighbour walk and sum runs in the same order as in the uninterrupted run;
// the Real -> double -> Real conversions of the download and upload are exact; and the time step
// depends only on the current state.  So any difference is state the restart lost.  Each piece
// of optional state is also dropped once, to check that the comparison sees what it carries
// (measured on the CPU in float: Verlet's previous step 2e-3, the SPS stress under Verlet 1.5e-5,
// the multiphase stress 5e-4 and pore pressure 0.27 of the fields' largest values after 25
// steps).  Under Symplectic the lagged SPS stress enters only the predictor's forces, whose effect
// on the corrected step is below float round-off in this case, so only its exact restart is
// checked there.
//
// CUDA (the same source compiled with SCOUR_TEST_BACKEND="cuda", label cuda): within 1e-6
// relative to each field's largest magnitude.  The argument for bitwise holds on the GPU too (CUB
// radix sort is stable, one thread per particle gathers its neighbours in cell order with no
// atomics, the time-step maxima do not depend on the order), and the download/upload conversions
// are exact; 1e-6 (8 float ulps) is the bound and leaves room only for launch-dependent
// round-off, none of which is known; a lost piece of state changes the results by more (above).
#include "SedimentTestCase.H"
#include "SphTestCases.H"

#include "solver/Solver.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

using namespace scour::sph;
using namespace scour::sph::test;

namespace
{

constexpr int stepsBefore = 23; // (23 + 1) % 7 != 0: the first restarted Verlet step is not Euler
constexpr int stepsAfter = 25;

// 0 on the CPU: bitwise (file header); 1e-6 relative on the GPU.
double tolerance()
{
    return testBackend() == "cpu" ? 0.0 : 1e-6;
}

std::unique_ptr<Solver> run(const Parameters<double>& p, const ParticleSet& ps, int steps,
                            double time = 0, std::uint64_t stepCount = 0)
{
    auto s = makeSolver({testBackend(), false}, p, ps);
    s->setClock(time, stepCount);
    for (int k = 0; k < steps; ++k)
    {
        s->step();
    }
    return s;
}

// The values of one field of a particle set, flattened per particle, looked up by id.
struct Field
{
    std::string name;
    std::map<std::uint32_t, std::vector<double>> byId;
    double scale = 0; // largest magnitude
};

std::vector<Field> fields(const ParticleSet& ps)
{
    std::vector<Field> f;
    const auto add = [&](const std::string& name, std::size_t size, auto value)
    {
        if (size == 0)
        {
            return;
        }
        Field field{name, {}, 0};
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            const std::vector<double> v = value(i);
            for (double x : v)
            {
                field.scale = std::max(field.scale, std::fabs(x));
            }
            field.byId[ps.id[i]] = v;
        }
        f.push_back(field);
    };
    const auto vec = [](const Vec3<double>& v) { return std::vector<double>{v.x, v.y, v.z}; };
    add("position", ps.position.size(), [&](std::size_t i) { return vec(ps.position[i]); });
    add("velocity", ps.velocity.size(), [&](std::size_t i) { return vec(ps.velocity[i]); });
    add("density", ps.density.size(), [&](std::size_t i) { return std::vector{ps.density[i]}; });
    add("previousVelocity", ps.previousVelocity.size(),
        [&](std::size_t i) { return vec(ps.previousVelocity[i]); });
    add("previousDensity", ps.previousDensity.size(),
        [&](std::size_t i) { return std::vector{ps.previousDensity[i]}; });
    add("stress", ps.stress.size(),
        [&](std::size_t i)
        {
            const SymTensor<double>& t = ps.stress[i];
            return std::vector{t.xx, t.xy, t.xz, t.yy, t.yz, t.zz};
        });
    add("porePressure", ps.porePressure.size(),
        [&](std::size_t i) { return std::vector{ps.porePressure[i]}; });
    add("skeletonPressure", ps.skeletonPressure.size(),
        [&](std::size_t i) { return std::vector{ps.skeletonPressure[i]}; });
    add("apparentViscosity", ps.apparentViscosity.size(),
        [&](std::size_t i) { return std::vector{ps.apparentViscosity[i]}; });
    return f;
}

// The largest difference of b from a over all fields, relative to each field's scale; -1 when
// the two sets differ in their particles or fields.  Bitwise equality gives exactly 0.
double largestDifference(const ParticleSet& a, const ParticleSet& b, std::string& where)
{
    const std::vector<Field> fa = fields(a), fb = fields(b);
    if (fa.size() != fb.size() || a.size() != b.size())
    {
        where = "fields or particle counts";
        return -1;
    }
    double worst = 0;
    for (std::size_t k = 0; k < fa.size(); ++k)
    {
        for (const auto& [id, va] : fa[k].byId)
        {
            const auto it = fb[k].byId.find(id);
            if (it == fb[k].byId.end())
            {
                where = "particle " + std::to_string(id);
                return -1;
            }
            for (std::size_t c = 0; c < va.size(); ++c)
            {
                const double d = std::fabs(va[c] - it->second[c]);
                const double rel = d == 0 ? 0 : d / std::max(fa[k].scale, 1e-300);
                if (rel > worst)
                {
                    worst = rel;
                    where = fa[k].name + " of particle " + std::to_string(id);
                }
            }
        }
    }
    return worst;
}

// "lost": the optional state a restart without it loses (checked to change the result).
void checkRestart(const Parameters<double>& p, const ParticleSet& initial,
                  const std::vector<std::string>& expectedState,
                  const std::vector<std::string>& lost = {})
{
    const auto full = run(p, initial, stepsBefore + stepsAfter);
    const auto first = run(p, initial, stepsBefore);
    const ParticleSet mid = first->particles();
    // The optional state in use is downloaded (and only that).
    std::vector<std::string> present;
    for (const Field& f : fields(mid))
    {
        present.push_back(f.name);
    }
    for (const std::string& name : expectedState)
    {
        EXPECT_NE(std::find(present.begin(), present.end(), name), present.end()) << name;
    }
    const auto restarted = run(p, mid, stepsAfter, first->time(), first->stepCount());
    EXPECT_EQ(restarted->stepCount(), full->stepCount());
    if (tolerance() == 0)
    {
        EXPECT_EQ(restarted->time(), full->time());
        EXPECT_EQ(restarted->lastTimeStep(), full->lastTimeStep());
    }
    else
    {
        EXPECT_NEAR(restarted->time(), full->time(), tolerance() * full->time());
    }
    const ParticleSet a = full->particles(), b = restarted->particles();
    std::string where;
    const double d = largestDifference(a, b, where);
    EXPECT_GE(d, 0) << where;
    EXPECT_LE(d, tolerance()) << "largest difference " << d << " in " << where;
    if (tolerance() == 0)
    {
        // Bitwise, and in the same (sorted) order.
        ASSERT_EQ(a.size(), b.size());
        EXPECT_TRUE(a.id == b.id);
        EXPECT_EQ(
            std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3<double>)), 0);
    }

    // Without the state in "lost" the continuation is another one (the Verlet restart then also
    // starts with an Euler step): the comparison above does see what that state carries.
    if (lost.empty())
    {
        return;
    }
    ParticleSet bare = mid;
    for (const std::string& name : lost)
    {
        if (name == "previous")
        {
            bare.previousVelocity.clear();
            bare.previousDensity.clear();
        }
        else if (name == "stress")
        {
            bare.stress.clear();
        }
        else if (name == "porePressure")
        {
            bare.porePressure.clear();
        }
        else if (name == "apparentViscosity")
        {
            bare.apparentViscosity.clear();
        }
    }
    const auto lossy = run(p, bare, stepsAfter, first->time(), first->stepCount());
    const double dLossy = largestDifference(a, lossy->particles(), where);
    EXPECT_GT(dLossy, tolerance()) << "a restart without the optional state gives the same result";
}

Parameters<double> withSchemes(Parameters<double> p, TimeIntegrator integrator,
                               ViscosityModel viscosity)
{
    p.integrator = integrator;
    p.verletEulerEvery = 7;
    p.viscosity = viscosity;
    p.nu = 1e-6;
    return p;
}

// The 2-D dam break of SphTestCases (column 0.05 x 0.1 m, dp 5 mm, ~200 fluid particles): the
// collapse moves every particle within the first steps.
Case smallDamBreak()
{
    return damBreak(0.05, 0.005, 0.25, BoundaryModel::Dbc);
}

} // namespace

TEST(SphRestart, SymplecticContinuesExactly)
{
    const Case c = smallDamBreak();
    checkRestart(withSchemes(c.params, TimeIntegrator::Symplectic, ViscosityModel::Artificial),
                 c.particles, {"position", "velocity", "density"});
}

TEST(SphRestart, VerletContinuesExactlyWithItsPreviousStepAndStepCounter)
{
    const Case c = smallDamBreak();
    checkRestart(withSchemes(c.params, TimeIntegrator::Verlet, ViscosityModel::Artificial),
                 c.particles, {"previousVelocity", "previousDensity"}, {"previous"});
}

TEST(SphRestart, VerletStepCounterDecidesTheEulerSteps)
{
    // Restarted with the state but the counter reset to 0: the first step is then an Euler
    // step and the Euler steps fall on other steps, which changes the result.
    const Case c = smallDamBreak();
    const Parameters<double> p =
        withSchemes(c.params, TimeIntegrator::Verlet, ViscosityModel::Artificial);
    const auto full = run(p, c.particles, stepsBefore + stepsAfter);
    const auto first = run(p, c.particles, stepsBefore);
    const auto wrongCount = run(p, first->particles(), stepsAfter, first->time(), 0);
    std::string where;
    EXPECT_GT(largestDifference(full->particles(), wrongCount->particles(), where), 1e-5);
}

TEST(SphRestart, LaminarSpsContinuesExactlyWithItsStress)
{
    const Case c = smallDamBreak();
    checkRestart(withSchemes(c.params, TimeIntegrator::Symplectic, ViscosityModel::LaminarSps),
                 c.particles, {"stress"});
    checkRestart(withSchemes(c.params, TimeIntegrator::Verlet, ViscosityModel::LaminarSps),
                 c.particles, {"stress", "previousVelocity"}, {"stress"});
}

// The lagged state of the sediment model: the apparent viscosity of the previous force evaluation
// (ApparentViscosityTerm.H reads the neighbours' value) and the pore pressure of the sweep.
TEST(SphRestart, LiquidSedimentContinuesExactlyWithViscosityAndPorePressure)
{
    const Case c = waterOverBed();
    checkRestart(c.params, c.particles,
                 {"stress", "porePressure", "skeletonPressure", "apparentViscosity"},
                 {"apparentViscosity"});
    checkRestart(c.params, c.particles, {"porePressure"}, {"porePressure"});
}
