// The interaction's reciprocal path (computeInteraction with Reciprocal = true: the CUDA
// backend's SCOUR_CUDA_RECIPROCAL=1; kernels/ApproximateArithmetic.H) compiled for the host, where
// its reciprocals are IEEE divisions: against the default path on the SPHERIC #2 dam break over
// the saturated bed at dp = 0.05 m (bench/SphericDamBreak.H) with a swirling velocity
// (MixedCellDamBreak.H) and arbitrary apparent viscosities and pore pressures, so that every term
// of every pairing acts (water-water, water-sediment with the seepage force, sediment-sediment
// and sediment-wall with the apparent-viscosity term, the pore-pressure sweep).  The two paths
// differ in the rounding of the reformulated divisions only (a / (b c) against a (1/b)(1/c), the
// Wendland constant -5 alpha / h^2 formed once): ~1 ulp a term, summed over ~270 terms whose
// magnitudes reach ~100 times the sum, so ~1e-5 of a component's largest magnitude at most
// (measured in session 8 for the other terms: 1.1e-6).  Asserted: every output within 1e-5 of its
// component's largest magnitude, and, so that the tolerance is known to see the sediment terms,
// the same comparison fails where the sediment's viscosities are halved in one of the two runs.
// Also the path's conditions (reciprocalPathApplies) and Parameters::support2.
// Session 10: the density diffusion's Taylor branch only (computeInteraction's TaylorDiffusion,
// the CUDA backend's SCOUR_CUDA_TAYLOR_DIFFUSION=1) gives the reciprocal path's outputs bit for
// bit where taylorDiffusionApplies, and its condition holds on the benchmark and fails where
// |e| can reach 0.01 (there the two branches do differ).

#include "MixedCellDamBreak.H"
#include "SortedHostTank.H"
#include "SphericDamBreak.H"
#include "core/FinaliseParameters.H"
#include "interaction/ComputeInteraction.H"
#include "neighbours/CellGrid.H"
#include "physics/DensityDiffusion.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{

using namespace scour::sph;

// The outputs of one computeInteraction over every particle, flattened: accDrho (4), viscDt,
// and multiphase the strain rate (6) and the sediment sums (4) of each particle.
struct Outputs
{
    std::vector<std::array<double, 15>> rows;
    std::vector<std::uint32_t> type;
};

// The dam break sorted by the CPU backend, then computeInteraction<Multiphase, lean,
// cell-only walk, Reciprocal> for every particle on the host; muScale multiplies the sediment
// particles' viscosities (the sensitivity check).
template <bool Multiphase, bool Reciprocal, bool Taylor = false>
Outputs evaluate(const bench::SphericDamBreak& c, const Parameters<float>& p,
                 const CellGridView<float>& grid, float muScale = 1)
{
    SortedHostTank t(c, p, grid, muScale);
    const unsigned n = t.v.n;
    for (unsigned i = 0; i < n; ++i)
    {
        computeInteraction<Multiphase, true, false, Reciprocal, Taylor>(i, t.v, t.g, p);
    }
    Outputs out;
    out.type = t.type;
    out.rows.resize(n);
    for (unsigned i = 0; i < n; ++i)
    {
        const std::array<float, 15> r = t.row(i);
        std::copy(r.begin(), r.end(), out.rows[i].begin());
    }
    return out;
}

// The rows (of the particles `of` selects) where some output differs from the other run's by
// more than `relative` of that output's largest magnitude over those particles.
template <class Select>
std::size_t rowsBeyond(const Outputs& a, const Outputs& b, double relative, Select of)
{
    std::array<double, 15> scale{};
    for (std::size_t i = 0; i < b.rows.size(); ++i)
    {
        for (std::size_t k = 0; of(b.type[i]) && k < scale.size(); ++k)
        {
            scale[k] = std::max(scale[k], std::abs(b.rows[i][k]));
        }
    }
    std::size_t beyond = 0;
    for (std::size_t i = 0; i < a.rows.size(); ++i)
    {
        bool close = true;
        for (std::size_t k = 0; of(a.type[i]) && k < scale.size(); ++k)
        {
            close = close && std::abs(a.rows[i][k] - b.rows[i][k]) <= relative * scale[k];
        }
        beyond += close ? 0 : 1;
    }
    return beyond;
}

const auto everyParticle = [](std::uint32_t) { return true; };
const auto sedimentParticles = [](std::uint32_t t) { return isFluid(t) && phaseIndex(t) == 1; };

TEST(ReciprocalPath, AgreesWithTheDefaultPathOnTheHostSinglePhase)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(reciprocalPathApplies(p));
    const CellGridView<float> grid = makeCellGrid(p);
    const Outputs a = evaluate<false, true>(c, p, grid);
    const Outputs b = evaluate<false, false>(c, p, grid);
    ASSERT_GT(a.rows.size(), 20000u);
    EXPECT_EQ(rowsBeyond(a, b, 1e-5, everyParticle), 0u);
    EXPECT_GT(rowsBeyond(a, b, 0.0, everyParticle), 0u); // the reformulation does round apart
}

TEST(ReciprocalPath, AgreesWithTheDefaultPathOnTheHostMultiphase)
{
    bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(reciprocalPathApplies(p));
    ASSERT_EQ(p.sedimentPairs, SedimentViscousPairs::Harmonic);
    ASSERT_GT(p.phase[1].seepageCoefficient, 0.0f); // the seepage force acts
    const CellGridView<float> grid = makeCellGrid(p);
    const Outputs a = evaluate<true, true>(c, p, grid);
    const Outputs b = evaluate<true, false>(c, p, grid);
    EXPECT_EQ(rowsBeyond(a, b, 1e-5, everyParticle), 0u);
    EXPECT_EQ(rowsBeyond(a, b, 1e-5, sedimentParticles), 0u);
    EXPECT_GT(rowsBeyond(a, b, 0.0, sedimentParticles), 0u);
    // The sediment's viscous term is seen at that tolerance: halving the viscosities moves most
    // sediment particles' derivatives beyond it.
    const Outputs halved = evaluate<true, false>(c, p, grid, 0.5f);
    EXPECT_GT(rowsBeyond(halved, b, 1e-5, sedimentParticles), 1000u);

    // The Series form (its own floor max(r^2, eta^2) as a reciprocal, its IEEE series mean).
    Parameters<float> series = p;
    series.sedimentPairs = SedimentViscousPairs::Series;
    const Outputs sa = evaluate<true, true>(c, series, grid);
    const Outputs sb = evaluate<true, false>(c, series, grid);
    EXPECT_EQ(rowsBeyond(sa, sb, 1e-5, everyParticle), 0u);
    EXPECT_GT(rowsBeyond(sa, b, 1e-5, sedimentParticles), 1000u); // Series differs from Harmonic
}

TEST(ReciprocalPath, AppliesToTheLeanPathsWithoutACoulombWallFriction)
{
    Parameters<float> p = convertParameters<float>(bench::makeSphericSedimentDamBreak(0.05).params);
    finaliseParameters(p);
    EXPECT_TRUE(reciprocalPathApplies(p));
    // The path leaves out the Coulomb wall friction's separate wall sums.
    for (const WallFrictionModel m : {WallFrictionModel::Coulomb, WallFrictionModel::StaticCoulomb})
    {
        Parameters<float> friction = p;
        friction.phase[1].wallFriction = m;
        EXPECT_FALSE(reciprocalPathApplies(friction));
    }
    Parameters<float> general = p;
    general.phase[1].gamma = 6; // not the lean multiphase path
    EXPECT_FALSE(reciprocalPathApplies(general));
    // support2 is the float product support * support that the other paths form, after
    // finaliseParameters and after the conversion from double alike.
    EXPECT_EQ(p.support2, p.support * p.support);
    Parameters<double> d = bench::makeSphericSedimentDamBreak(0.05).params;
    finaliseParameters(d);
    const Parameters<float> f = convertParameters<float>(d);
    EXPECT_EQ(f.support2, f.support * f.support);
    EXPECT_EQ(d.support2, d.support * d.support);
}

TEST(TaylorDiffusion, IsBitwiseTheReciprocalPathWhereItApplies)
{
    for (const bool multiphase : {false, true})
    {
        bench::SphericDamBreak c = multiphase ? bench::makeSphericSedimentDamBreak(0.05)
                                              : bench::makeSphericDamBreak(0.05);
        mixCellsOfDamBreak(c);
        Parameters<float> p = convertParameters<float>(c.params);
        finaliseParameters(p);
        ASSERT_EQ(p.diffusion, DensityDiffusionModel::Fourtakas); // the branch is exercised
        ASSERT_TRUE(taylorDiffusionApplies(p));
        const CellGridView<float> grid = makeCellGrid(p);
        const Outputs a = multiphase ? evaluate<true, true, true>(c, p, grid)
                                     : evaluate<false, true, true>(c, p, grid);
        const Outputs b =
            multiphase ? evaluate<true, true>(c, p, grid) : evaluate<false, true>(c, p, grid);
        ASSERT_EQ(a.rows.size(), b.rows.size());
        EXPECT_EQ(rowsBeyond(a, b, 0.0, everyParticle), 0u) << "multiphase " << multiphase;
        // The diffusion acts: without it the density derivatives move.
        Parameters<float> none = p;
        none.diffusion = DensityDiffusionModel::None;
        const Outputs d =
            multiphase ? evaluate<true, true>(c, none, grid) : evaluate<false, true>(c, none, grid);
        EXPECT_GT(rowsBeyond(d, b, 1e-5, everyParticle), 100u) << "multiphase " << multiphase;
    }
}

TEST(TaylorDiffusion, AppliesWhereTheHydrostaticTermStaysSmall)
{
    // The benchmark, single phase and with the bed: |e| <= (rho0 / B) |g| support, 5-7e-3
    // (printed).
    for (const double dp : {0.05, 0.02})
    {
        for (const bool multiphase : {false, true})
        {
            const bench::SphericDamBreak c = multiphase ? bench::makeSphericSedimentDamBreak(dp)
                                                        : bench::makeSphericDamBreak(dp);
            Parameters<float> p = convertParameters<float>(c.params);
            finaliseParameters(p);
            EXPECT_TRUE(taylorDiffusionApplies(p)) << dp << " " << multiphase;
            std::printf("dp %g multiphase %d: (rho0 / B) |g| support = %.3g\n", dp, int(multiphase),
                        double(p.rho0 / p.B * 9.81f * p.support));
        }
    }
    // A sound speed ten times lower: rho0 / B a hundred times larger, |e| up to ~0.1, beyond the
    // series' range; then the two branches differ on some pairs, so the condition is needed.
    Parameters<float> p = convertParameters<float>(bench::makeSphericDamBreak(0.05).params);
    finaliseParameters(p);
    Parameters<float> slow = p;
    slow.c0 = p.c0 / 10;
    slow.B = p.B / 100;
    EXPECT_FALSE(taylorDiffusionApplies(slow));
    Parameters<float> linear = slow;
    linear.diffusion = DensityDiffusionModel::MolteniColagrossi;
    EXPECT_TRUE(taylorDiffusionApplies(linear)); // no hydrostatic term: nothing to approximate
    const DensityDiffusion<float> fast(p), lowC(slow);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    std::size_t differ = 0, tried = 0;
    for (int n = 0; n < 20000; ++n)
    {
        Vec3<float> r{u(rng), u(rng), u(rng)};
        const float len = std::sqrt(dot(r, r));
        if (len > 1 || len == 0)
        {
            continue;
        }
        r = r * (p.support * 0.999f);
        ++tried;
        // Within the support the Taylor branch is the one taken: the same bits.
        EXPECT_EQ(fast.term<true>(1000.5f, 1001.25f, 1e-6f, -3.5e4f, r),
                  fast.term<false>(1000.5f, 1001.25f, 1e-6f, -3.5e4f, r));
        differ += lowC.term<true>(1000.5f, 1001.25f, 1e-6f, -3.5e4f, r) !=
                          lowC.term<false>(1000.5f, 1001.25f, 1e-6f, -3.5e4f, r)
                      ? 1
                      : 0;
    }
    EXPECT_GT(tried, 5000u);
    EXPECT_GT(differ, 0u);
}

} // namespace
