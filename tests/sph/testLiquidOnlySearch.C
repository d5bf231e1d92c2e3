// The liquid split of the lean multiphase interaction (issue 7, session 14;
// interaction/LiquidOnlySearch.H): a particle whose search block holds no fluid of another phase
// than the liquid takes computeInteraction's LiquidOnly variant, which leaves the sediment's
// terms out at compile time.  Asserted on the SPHERIC #2 tank over its 0.1 m saturated bed
// (bench/SphericDamBreak.H, makeSphericSedimentDamBreak) at dp = 0.04 m with a swirl
// (MixedCellDamBreak.H), the sediment's viscosities and pore pressures set apart so that its terms
// act:
//  - the flags are right: a flagged particle has no sediment particle within its support (brute
//    force over the sediment), a particle with no sediment in its block's cells (by the cells'
//    coordinates) is flagged, and the flags cover the water above the bed and not the bed;
//  - the variant is the full body bit for bit on every flagged particle, on the CPU backend's
//    path (IEEE, one loop a cell) and the CUDA backend's (reciprocals, the walk by kind, the Taylor
//    branch; on the host), and differs on most unflagged fluid particles (so a wrong flag is seen);
//  - the CPU backend with the split (its default) gives every derivative of the run without it
//    bit for bit, the sediment's state included.

#include "MixedCellDamBreak.H"
#include "SortedHostTank.H"
#include "SphericDamBreak.H"
#include "backends/cpu/CpuBackend.H"
#include "core/FinaliseParameters.H"
#include "interaction/ComputeInteraction.H"
#include "interaction/LiquidOnlySearch.H"
#include "interaction/ParticleEquationOfState.H"
#include "neighbours/CellGrid.H"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <set>
#include <tuple>
#include <vector>

namespace
{

using namespace scour::sph;

using Row = std::array<float, 15>;

// The tank over its bed at dp with the swirl, sorted (SortedHostTank), with the cells' liquid
// flags and every particle's pressure and sound speed for the per-particle EOS.
struct SortedTank : SortedHostTank
{
    Parameters<float> p;
    std::vector<std::uint8_t> nonLiquidCell;

    SortedTank(const bench::SphericDamBreak& c, const Parameters<float>& q)
        : SortedHostTank(c, q, makeCellGrid(q)), p(q), nonLiquidCell(g.numCells, 0)
    {
        for (unsigned i = 0; i < v.n; ++i)
        {
            if (nonLiquidFluid(type[i], p.liquidPhase))
            {
                nonLiquidCell[key[i]] = 1;
            }
        }
        fillParticleEos(p);
    }

    bool flagged(unsigned i) const
    {
        return searchBlockHoldsOnlyLiquid(key[i], g, nonLiquidCell.data());
    }

    // computeInteraction<lean multiphase, KnownKinds, Reciprocal, Taylor, particle EOS,
    // LiquidOnly> of particle i.
    template <bool KnownKinds, bool Reciprocal, bool Taylor, bool LiquidOnly>
    Row evaluate(unsigned i)
    {
        computeInteraction<true, true, KnownKinds, Reciprocal, Taylor, true, LiquidOnly>(
            i, v, g, p, fluidEnd.data());
        return row(i);
    }
};

bool bitwiseEqual(const Row& a, const Row& b)
{
    return std::memcmp(a.data(), b.data(), sizeof(Row)) == 0;
}

TEST(LiquidOnlySearch, FlagsTheBlocksWithoutSedimentAndOnlyThose)
{
    const bench::SphericDamBreak c = SortedHostTank::swirledSedimentTank(0.04);
    const SortedTank t(c, SortedHostTank::finalisedParameters(c));
    ASSERT_EQ(t.g.dimension, 3);
    ASSERT_FALSE(t.g.periodicX || t.g.periodicY || t.g.periodicZ);
    const float support2 = t.p.support * t.p.support;
    std::vector<unsigned> sediment;
    std::set<std::tuple<int, int, int>> sedimentCells;
    for (unsigned i = 0; i < t.v.n; ++i)
    {
        if (t.sedimentParticle(i))
        {
            sediment.push_back(i);
            int cx, cy, cz;
            cellCoordinates(t.key[i], t.g, cx, cy, cz);
            sedimentCells.insert({cx, cy, cz});
        }
    }
    ASSERT_GT(sediment.size(), 3000u);
    const int R = t.g.range;
    std::size_t fluid = 0, flaggedFluid = 0, flaggedSediment = 0;
    for (unsigned i = 0; i < t.v.n; ++i)
    {
        const bool flagged = t.flagged(i);
        // Complete: no sediment in any cell of the block (by the cells' coordinates) -> flagged.
        int cx, cy, cz;
        cellCoordinates(t.key[i], t.g, cx, cy, cz);
        bool sedimentInBlock = false;
        for (const auto& [sx, sy, sz] : sedimentCells)
        {
            sedimentInBlock = sedimentInBlock || (std::abs(sx - cx) <= R &&
                                                  std::abs(sy - cy) <= R && std::abs(sz - cz) <= R);
        }
        EXPECT_EQ(flagged, !sedimentInBlock) << "particle " << i;
        // Sound: a flagged particle has no sediment particle within its support.
        if (flagged)
        {
            for (const unsigned s : sediment)
            {
                const Vec3<double> d{t.position[i].x - t.position[s].x,
                                     t.position[i].y - t.position[s].y,
                                     t.position[i].z - t.position[s].z};
                ASSERT_GE(float(d.x * d.x + d.y * d.y + d.z * d.z), support2)
                    << "flagged particle " << i << " has sediment " << s << " in its support";
            }
        }
        if (isFluid(t.type[i]))
        {
            ++fluid;
            flaggedFluid += flagged ? 1 : 0;
            flaggedSediment += flagged && t.sedimentParticle(i) ? 1 : 0;
        }
    }
    EXPECT_EQ(flaggedSediment, 0u);
    // The water column (0.55 m over the 0.1 m bed) lies mostly above a support (0.16 m) of the
    // bed: about half of the fluid (water and bed) is flagged; the bed never.
    EXPECT_GT(double(flaggedFluid), 0.3 * double(fluid));
    EXPECT_LT(double(flaggedFluid), 0.9 * double(fluid));
}

TEST(LiquidOnlySearch, LiquidOnlyVariantIsTheFullBodyBitwiseWhereFlagged)
{
    const bench::SphericDamBreak c = SortedHostTank::swirledSedimentTank(0.04);
    SortedTank t(c, SortedHostTank::finalisedParameters(c));
    ASSERT_TRUE(leanMultiphaseApplies(t.p));
    ASSERT_TRUE(reciprocalPathApplies(t.p));
    ASSERT_TRUE(taylorDiffusionApplies(t.p));
    std::size_t flagged = 0, cpuDiffer = 0, cudaDiffer = 0, unflaggedFluid = 0, unflaggedChange = 0;
    for (unsigned i = 0; i < t.v.n; ++i)
    {
        const Row cpuFull = t.evaluate<false, false, false, false>(i);
        const Row cpuLiquid = t.evaluate<false, false, false, true>(i);
        const Row cudaFull = t.evaluate<true, true, true, false>(i);
        const Row cudaLiquid = t.evaluate<true, true, true, true>(i);
        if (t.flagged(i))
        {
            ++flagged;
            cpuDiffer += bitwiseEqual(cpuFull, cpuLiquid) ? 0 : 1;
            cudaDiffer += bitwiseEqual(cudaFull, cudaLiquid) ? 0 : 1;
        }
        else if (isFluid(t.type[i]))
        {
            // Sediment within the block: the variant leaves its terms out, which shows.
            ++unflaggedFluid;
            unflaggedChange += bitwiseEqual(cpuFull, cpuLiquid) ? 0 : 1;
        }
    }
    ASSERT_GT(flagged, 10000u);
    EXPECT_EQ(cpuDiffer, 0u);
    EXPECT_EQ(cudaDiffer, 0u);
    ASSERT_GT(unflaggedFluid, 5000u);
    EXPECT_GT(double(unflaggedChange), 0.5 * double(unflaggedFluid));
}

TEST(LiquidOnlySearch, CpuBackendSplitChangesNoBit)
{
    bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> grid = makeCellGrid(p);
    // Two evaluations with the sediment state between them (its viscosities from the first's
    // strain rates), then a third after a Symplectic step.
    std::vector<Real4<float>> acc[2], unused;
    ParticleSet state[2];
    for (const bool split : {false, true})
    {
        CpuBackend<float> b;
        b.setLiquidSplit(split);
        b.setParameters(p, grid);
        b.uploadParticles(c.particles);
        EXPECT_EQ(b.liquidSplit(), split);
        for (int k = 0; k < 2; ++k)
        {
            b.sortParticles();
            b.computeInteraction();
            b.updateSedimentState();
        }
        b.integrate(IntegrationStage::SymplecticPredictor, 1e-4f, 0.0);
        b.sortParticles();
        b.computeInteraction();
        b.downloadDerivatives(acc[split], unused);
        b.updateSedimentState();
        b.downloadParticles(state[split]);
    }
    ASSERT_EQ(acc[0].size(), acc[1].size());
    ASSERT_GT(acc[0].size(), 10000u);
    EXPECT_EQ(std::memcmp(acc[0].data(), acc[1].data(), acc[0].size() * sizeof(Real4<float>)), 0);
    ASSERT_EQ(state[0].size(), state[1].size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < state[0].size(); ++i)
    {
        differ += state[0].apparentViscosity[i] != state[1].apparentViscosity[i] ||
                          state[0].porePressure[i] != state[1].porePressure[i] ||
                          state[0].volumeFraction[i] != state[1].volumeFraction[i] ||
                          state[0].density[i] != state[1].density[i]
                      ? 1
                      : 0;
    }
    EXPECT_EQ(differ, 0u);
}

} // namespace
