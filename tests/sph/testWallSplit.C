// The wall/fluid split of the cell ranges in the CPU backend (CpuBackend::setWallSplit,
// neighbours/CellGrid.H: wallSplitSortKey, markFluidEnd; docs/performance.md, session 7): the
// sort orders by (cell, wall), fluid first in each cell, and a DBC wall particle walks the fluid
// ranges only.  On the SPHERIC #2 dam break at dp = 0.05 m (bench/SphericDamBreak.H), its grid
// moved and its particles uploaded walls first (MixedCellDamBreak.H), so that the two orders differ
// wherever a cell holds both kinds:
//  - the order: within every cell no wall precedes a fluid particle with the split, and the fluid
//    particles (the walls) keep the relative order the cell-only sort gives them (both sorts are
//    stable over the same keys);
//  - the walls' drho/dt (their only output) bit-identical: the same fluid neighbours in the same
//    order, the wall candidates skipped are wall-wall pairs, which add nothing;
//  - the fluid's derivatives equal to round-off: the same terms summed in another order where a
//    cell holds both kinds (fluid first, then walls);
//  - the pairs computeInteraction evaluates, counted, the same.

#include "MixedCellDamBreak.H"
#include "SphericDamBreak.H"
#include "backends/cpu/CpuBackend.H"
#include "core/FinaliseParameters.H"
#include "interaction/ComputeInteraction.H"
#include "neighbours/CellGrid.H"
#include "neighbours/NeighbourIteration.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

namespace
{

using namespace scour::sph;

struct SplitRun
{
    CpuBackend<float> backend;
    ParticleSet particles;                         // downloaded after the sort, in the sorted order
    std::map<std::uint32_t, Real4<float>> accDrho; // by id
};

void evaluate(SplitRun& run, bool split, const Parameters<float>& p, const CellGridView<float>& g,
              const ParticleSet& ps)
{
    run.backend.setWallSplit(split);
    run.backend.setParameters(p, g);
    run.backend.uploadParticles(ps);
    run.backend.sortParticles();
    run.backend.downloadParticles(run.particles);
    run.backend.computeInteraction();
    std::vector<Real4<float>> acc, shift;
    run.backend.downloadDerivatives(acc, shift);
    ASSERT_EQ(acc.size(), run.particles.size());
    for (std::size_t i = 0; i < acc.size(); ++i)
    {
        run.accDrho[run.particles.id[i]] = acc[i];
    }
}

// The ids of one kind, in the sorted order.
std::vector<std::uint32_t> idsOfKind(const ParticleSet& ps, bool fluid)
{
    std::vector<std::uint32_t> ids;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (isFluid(ps.type[i]) == fluid)
        {
            ids.push_back(ps.id[i]);
        }
    }
    return ids;
}

// Cells in which a wall comes before a fluid particle of the same cell (keys of the downloaded
// positions, the split's canonical cells).
std::size_t wallBeforeFluid(const ParticleSet& ps, const CellGridView<float>& g)
{
    std::size_t count = 0;
    bool wallSeen = false;
    std::uint32_t cell = ~0u;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        const std::uint32_t k = cellKeyOfPosition(ps.position[i], g);
        EXPECT_TRUE(cell == ~0u || k >= cell) << "not sorted by cell at " << i;
        if (k != cell)
        {
            cell = k;
            wallSeen = false;
        }
        if (!isFluid(ps.type[i]))
        {
            wallSeen = true;
        }
        else if (wallSeen)
        {
            ++count;
            wallSeen = false; // count each such cell once
        }
    }
    return count;
}

TEST(WallSplit, CpuWallsBitIdenticalFluidWithinRoundOff)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> g = makeCellGrid(p);
    const ParticleSet ps = wallsFirst(c.particles);
    SplitRun split, cellOnly;
    evaluate(split, true, p, g, ps);
    evaluate(cellOnly, false, p, g, ps);
    EXPECT_TRUE(split.backend.wallSplit());
    EXPECT_FALSE(cellOnly.backend.wallSplit());

    // The orders: walls first in the mixed cells without the split (uploaded first, stable
    // sort), never with it; each kind in the same relative order.
    EXPECT_GT(wallBeforeFluid(cellOnly.particles, g), 100u);
    EXPECT_EQ(wallBeforeFluid(split.particles, g), 0u);
    EXPECT_EQ(idsOfKind(split.particles, true), idsOfKind(cellOnly.particles, true));
    EXPECT_EQ(idsOfKind(split.particles, false), idsOfKind(cellOnly.particles, false));

    // Walls: drho/dt bit for bit (and a non-trivial one: the walls under the column get fluid
    // neighbours with a density gradient).  Fluid: each component within 1e-5 of its largest
    // magnitude over the particles: a reordered float sum of ~270 terms errs by a few ulps of
    // its largest terms (the pressure terms, ~30 g here, against a net g), ~1e-6 of max |a|;
    // a dropped or doubled neighbour gives ~1e-2.
    double scale[4] = {0, 0, 0, 0};
    for (const auto& [id, d] : cellOnly.accDrho)
    {
        scale[0] = std::max(scale[0], double(std::abs(d.x)));
        scale[1] = std::max(scale[1], double(std::abs(d.y)));
        scale[2] = std::max(scale[2], double(std::abs(d.z)));
        scale[3] = std::max(scale[3], double(std::abs(d.w)));
    }
    ASSERT_GT(scale[2], 9.0); // gravity at least: not a comparison of zeros
    std::size_t wallsDiffering = 0, wallsNonZero = 0, fluidBeyond = 0, fluidDiffering = 0;
    double worst = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        const std::uint32_t id = ps.id[i];
        const Real4<float> a = split.accDrho.at(id), b = cellOnly.accDrho.at(id);
        const bool same = a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
        if (!isFluid(ps.type[i]))
        {
            wallsDiffering += same ? 0 : 1;
            wallsNonZero += b.w != 0.0f ? 1 : 0;
            continue;
        }
        fluidDiffering += same ? 0 : 1;
        const double d[4] = {double(a.x) - double(b.x), double(a.y) - double(b.y),
                             double(a.z) - double(b.z), double(a.w) - double(b.w)};
        bool within = true;
        for (int k = 0; k < 4; ++k)
        {
            worst = std::max(worst, std::abs(d[k]) / scale[k]);
            within = within && std::abs(d[k]) <= 1e-5 * scale[k];
        }
        fluidBeyond += within ? 0 : 1;
    }
    EXPECT_EQ(wallsDiffering, 0u);
    EXPECT_GT(wallsNonZero, 1000u);
    EXPECT_EQ(fluidBeyond, 0u) << "worst relative difference " << worst;
    // The reordering reaches the fluid next to the walls: some sums differ in the last bits
    // (the test compares two different summation orders, not one order twice).
    EXPECT_GT(fluidDiffering, 0u);
    EXPECT_EQ(split.backend.countPairs(), cellOnly.backend.countPairs());
}

TEST(WallSplit, CpuSplitWithoutWallPruningIsBitIdenticalToPruning)
{
    // With the split, a wall's walk is the fluid ranges of its search block: with the pruning
    // off it visits every cell (their fluid ranges are empty where there is no fluid), with it
    // on only its own cell where no fluid is near.  The same candidates that matter: every
    // output bit-identical.
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> g = makeCellGrid(p);
    const ParticleSet ps = wallsFirst(c.particles);
    SplitRun pruned, full;
    full.backend.setWallPruning(false);
    evaluate(pruned, true, p, g, ps);
    evaluate(full, true, p, g, ps);
    std::size_t differing = 0;
    for (const auto& [id, a] : pruned.accDrho)
    {
        const Real4<float> b = full.accDrho.at(id);
        differing += a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w ? 0 : 1;
    }
    EXPECT_EQ(pruned.accDrho.size(), ps.size());
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(pruned.backend.countPairs(), full.backend.countPairs());
}

// The walk by kind (computeInteraction<..., KnownKinds = true>, the CUDA backend's
// SCOUR_CUDA_WALL_SPLIT=2; forEachNeighbourByKind: two loops a cell, the neighbour's kind known
// at compile time) against the one loop of the split order, compiled for the host: the same
// (j, r_ij) sequence, so every derivative must be bit-identical (the host compiles no FMA; on the
// GPU the two kernels may contract differently: testCudaBackend holds them to round-off).  The
// particles as the CPU backend sorts them with the split, the state of the dam break (moved
// grid, swirl: mixCellsOfDamBreak) and, multiphase, arbitrary viscosities and pore pressures.
template <bool Multiphase> void knownKindsOnTheHost(bench::SphericDamBreak c)
{
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(leanPathApplies(p));
    const CellGridView<float> grid = makeCellGrid(p);
    CpuBackend<float> backend;
    backend.setWallSplit(true);
    backend.setParameters(p, grid);
    backend.uploadParticles(wallsFirst(c.particles));
    backend.sortParticles();
    ParticleSet ps;
    backend.downloadParticles(ps);
    const auto n = unsigned(ps.size());
    std::vector<std::uint32_t> key(n), type(ps.type), begin(grid.numCells, 0),
        end(grid.numCells, 0), fluidEnd(grid.numCells, 0);
    std::vector<Real4<float>> relPosMass(n), velRho(n), accA(n), accB(n);
    std::vector<float> viscDtA(n), viscDtB(n), viscosity(n), porePressure(n);
    std::vector<SymTensor<float>> strainA(n), strainB(n);
    std::vector<Real4<float>> sedimentA(n), sedimentB(n);
    for (unsigned i = 0; i < n; ++i)
    {
        Vec3<float> offset;
        key[i] = splitPosition(ps.position[i], grid, offset);
        relPosMass[i] = {offset.x, offset.y, offset.z, float(ps.mass[i])};
        velRho[i] = {float(ps.velocity[i].x), float(ps.velocity[i].y), float(ps.velocity[i].z),
                     float(ps.density[i])};
        viscosity[i] = 1e-3f + 0.5f * float(i % 7);
        porePressure[i] = 9810.0f * float(0.65 - ps.position[i].z);
    }
    for (unsigned i = 0; i < n; ++i)
    {
        ASSERT_TRUE(i == 0 || key[i] >= key[i - 1]) << "not sorted by cell";
        markCellRange(i, key.data(), n, grid.numCells, begin.data(), end.data());
        markFluidEnd(i, key.data(), type.data(), n, grid.numCells, fluidEnd.data());
    }
    CellGridView<float> g = grid;
    g.cellBegin = begin.data();
    g.cellEnd = end.data();
    ParticleView<float> v;
    v.n = n;
    v.relPosMass = relPosMass.data();
    v.velRho = velRho.data();
    v.type = type.data();
    v.cellKey = key.data();
    v.viscosity = Multiphase ? viscosity.data() : nullptr;
    v.porePressure = Multiphase ? porePressure.data() : nullptr;
    for (int walk = 0; walk < 2; ++walk)
    {
        v.accDrho = walk == 0 ? accA.data() : accB.data();
        v.viscDt = walk == 0 ? viscDtA.data() : viscDtB.data();
        v.strain = Multiphase ? (walk == 0 ? strainA.data() : strainB.data()) : nullptr;
        v.sediment = Multiphase ? (walk == 0 ? sedimentA.data() : sedimentB.data()) : nullptr;
        for (unsigned i = 0; i < n; ++i)
        {
            if (walk == 0)
            {
                computeInteraction<Multiphase, true>(i, v, g, p);
            }
            else
            {
                computeInteraction<Multiphase, true, true>(i, v, g, p, fluidEnd.data());
            }
        }
    }
    const auto sameBits = [](const auto& a, const auto& b)
    { return std::memcmp(&a, &b, sizeof a) == 0; };
    std::size_t differing = 0, nonZeroWalls = 0;
    for (unsigned i = 0; i < n; ++i)
    {
        bool same = sameBits(accA[i], accB[i]) && sameBits(viscDtA[i], viscDtB[i]);
        if constexpr (Multiphase)
        {
            same = same && sameBits(strainA[i], strainB[i]) && sameBits(sedimentA[i], sedimentB[i]);
        }
        differing += same ? 0 : 1;
        nonZeroWalls += !isFluid(type[i]) && accA[i].w != 0.0f ? 1 : 0;
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(nonZeroWalls, 1000u); // the walls' sums are not empty
}

TEST(WallSplit, KnownKindWalkIsBitIdenticalOnTheHost)
{
    knownKindsOnTheHost<false>(bench::makeSphericDamBreak(0.05));
}

TEST(WallSplit, KnownKindWalkIsBitIdenticalOnTheHostMultiphase)
{
    knownKindsOnTheHost<true>(bench::makeSphericSedimentDamBreak(0.05));
}

} // namespace
