// The row walk by kind (forEachNeighbourByKindRows, NeighbourIteration.H; computeInteraction's
// RowWalk, the CUDA backend's SCOUR_CUDA_ROW_WALK=1; issue 7, session 15): each row of the search
// block along x walked as one loop a kind instead of one loop a cell and kind.  Compiled for the
// host with the arithmetic of the device, on the SPHERIC #2 tank over its 0.1 m saturated bed
// (bench/SphericDamBreak.H) with a swirl (MixedCellDamBreak.H), sorted by (cell, wall) as the
// CPU backend sorts it (SortedHostTank.H), at h = 1.5 dp (the tutorials) and 2 dp (the issue's
// benchmarks), cells of h and of 2h, the x axis closed and periodic:
//  - the walk hands over exactly the pairs of the walk by kind (forEachNeighbourByKind): the
//    same (j, r_ij, |r_ij|^2, kind), bit for bit, each once; per row the fluid of its cells
//    first, then their walls;
//  - computeInteraction with it (the CUDA default's body: lean multiphase, reciprocals, Taylor
//    branch, per-particle EOS) is within round-off of the walk by kind's: the same terms summed in
//    another order;
//  - the liquid split's variant on it is the full body bit for bit on every flagged particle
//    (the split's kernels with the row walk).

#include "MixedCellDamBreak.H"
#include "SortedHostTank.H"
#include "SphericDamBreak.H"
#include "core/FinaliseParameters.H"
#include "interaction/ComputeInteraction.H"
#include "interaction/LiquidOnlySearch.H"
#include "interaction/ParticleEquationOfState.H"
#include "neighbours/CellGrid.H"
#include "neighbours/NeighbourIteration.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <tuple>
#include <vector>

namespace
{

using namespace scour::sph;

struct Hit
{
    unsigned j;
    int kind;
    float x, y, z, rr;
};

bool operator<(const Hit& a, const Hit& b)
{
    return std::tie(a.kind, a.j) < std::tie(b.kind, b.j);
}

// The swirled tank over its bed at dp, h = coefh dp, cells of h or 2h, sorted.
struct Tank : SortedHostTank
{
    Parameters<float> p;

    Tank(const bench::SphericDamBreak& c, const Parameters<float>& q)
        : SortedHostTank(c, q, makeCellGrid(q)), p(q)
    {
        fillParticleEos(p);
    }
};

struct WalkCounts
{
    long long searches = 0, hits = 0, mismatches = 0, misordered = 0;
};

WalkCounts compareWalks(const Tank& t, bool periodicX)
{
    CellGridView<float> g = t.g;
    g.periodicX = periodicX ? 1 : 0;
    const float support2 = t.p.support * t.p.support;
    WalkCounts counts;
    for (unsigned i = 0; i < t.v.n; ++i)
    {
        const bool withWalls = isFluid(t.type[i]);
        std::vector<Hit> byCell, byRow;
        const auto record = [](std::vector<Hit>& out)
        {
            return [&out](unsigned j, const Vec3<float>& r, float rr, auto kind) {
                out.push_back({j, decltype(kind)::value, r.x, r.y, r.z, rr});
            };
        };
        forEachNeighbourByKind(i, t.v, g, t.fluidEnd.data(), withWalls, support2, record(byCell));
        forEachNeighbourByKindRows(i, t.v, g, t.fluidEnd.data(), withWalls, support2,
                                   record(byRow));
        // Within a row the fluid comes first: a wall followed by a fluid particle of the same
        // row (the same cell (y, z)) is out of order.
        for (std::size_t k = 1; k < byRow.size(); ++k)
        {
            int ax, ay, az, bx, by, bz;
            cellCoordinates(t.key[byRow[k - 1].j], g, ax, ay, az);
            cellCoordinates(t.key[byRow[k].j], g, bx, by, bz);
            counts.misordered +=
                byRow[k - 1].kind == 2 && byRow[k].kind == 1 && ay == by && az == bz ? 1 : 0;
        }
        std::sort(byCell.begin(), byCell.end());
        std::sort(byRow.begin(), byRow.end());
        ++counts.searches;
        counts.hits += static_cast<long long>(byRow.size());
        counts.mismatches +=
            byCell.size() == byRow.size() &&
                    (byCell.empty() ||
                     std::memcmp(byCell.data(), byRow.data(), byCell.size() * sizeof(Hit)) == 0)
                ? 0
                : 1;
    }
    return counts;
}

TEST(RowWalk, HandsOverThePairsOfTheWalkByKindBitForBit)
{
    struct Case
    {
        double dp, coefh;
        CellSizeMode cell;
    };
    // h = 1.5 dp with cells of h (1.5 dp, 5 a row) and 2h (3 a row); h = 2 dp with cells of h.
    for (const Case& k : {Case{0.04, 1.5, CellSizeMode::H}, Case{0.04, 1.5, CellSizeMode::TwoH},
                          Case{0.05, 2.0, CellSizeMode::H}})
    {
        const bench::SphericDamBreak c = SortedHostTank::swirledSedimentTank(k.dp, k.cell);
        const Tank t(c, SortedHostTank::finalisedParameters(c, k.coefh));
        for (const bool periodicX : {false, true})
        {
            SCOPED_TRACE(::testing::Message() << "coefh " << k.coefh << ", cell "
                                              << (k.cell == CellSizeMode::H ? "h" : "2h")
                                              << (periodicX ? ", periodic x" : ""));
            const WalkCounts w = compareWalks(t, periodicX);
            // Tens of thousands of particles, each with tens of pairs (about 113 within the
            // support at h = 1.5 dp inside the water): the comparison is not empty.
            EXPECT_GT(w.searches, 10000);
            EXPECT_GT(w.hits, 20 * w.searches);
            EXPECT_EQ(w.mismatches, 0);
            EXPECT_EQ(w.misordered, 0);
        }
    }
}

using Row = std::array<float, 15>;

template <bool RowWalk, bool LiquidOnly = false> Row evaluate(Tank& t, unsigned i)
{
    computeInteraction<true, true, true, true, true, true, LiquidOnly, RowWalk>(i, t.v, t.g, t.p,
                                                                                t.fluidEnd.data());
    return t.row(i);
}

TEST(RowWalk, InteractionIsTheWalkByKindsWithinRoundOff)
{
    const bench::SphericDamBreak c = SortedHostTank::swirledSedimentTank(0.04, CellSizeMode::H);
    Tank t(c, SortedHostTank::finalisedParameters(c, 1.5));
    ASSERT_TRUE(reciprocalPathApplies(t.p) && taylorDiffusionApplies(t.p));
    const unsigned n = t.v.n;
    std::vector<Row> byCell(n), byRow(n);
    for (unsigned i = 0; i < n; ++i)
    {
        byCell[i] = evaluate<false>(t, i);
        byRow[i] = evaluate<true>(t, i);
    }
    // Each output against the largest magnitude it takes over the tank: a float sum of ~100
    // terms reordered moves by a few ulps of its largest terms, which are at most of the order
    // of that magnitude (the pressure terms nearly cancel at rest: 1e-5 of the column's largest
    // leaves a factor ~10 over what a sum of 100 terms of that size can move by, 100 x 6e-8).
    Row scale{};
    for (unsigned i = 0; i < n; ++i)
    {
        for (std::size_t k = 0; k < scale.size(); ++k)
        {
            scale[k] = std::max(scale[k], std::fabs(byCell[i][k]));
        }
    }
    std::size_t differing = 0, beyond = 0;
    double worst = 0;
    for (unsigned i = 0; i < n; ++i)
    {
        differing += std::memcmp(byCell[i].data(), byRow[i].data(), sizeof(Row)) == 0 ? 0 : 1;
        for (std::size_t k = 0; k < scale.size(); ++k)
        {
            const double d = std::fabs(double(byCell[i][k]) - double(byRow[i][k]));
            const double relative = scale[k] > 0 ? d / double(scale[k]) : d;
            worst = std::max(worst, relative);
            beyond += relative > 1e-5 ? 1 : 0;
        }
    }
    std::printf("RowWalk: worst difference %.3g of the column's largest magnitude\n", worst);
    EXPECT_EQ(beyond, 0u) << "worst " << worst << " of the column's largest magnitude";
    // The order differs in every row of cells with walls: some sums must differ by round-off
    // (else the row walk was not run).
    EXPECT_GT(differing, 0u);
}

TEST(RowWalk, LiquidOnlyVariantIsTheFullBodyBitForBit)
{
    const bench::SphericDamBreak c = SortedHostTank::swirledSedimentTank(0.04, CellSizeMode::H);
    Tank t(c, SortedHostTank::finalisedParameters(c, 1.5));
    std::vector<std::uint8_t> nonLiquidCell(t.g.numCells, 0);
    for (unsigned i = 0; i < t.v.n; ++i)
    {
        if (nonLiquidFluid(t.type[i], t.p.liquidPhase))
        {
            nonLiquidCell[t.key[i]] = 1;
        }
    }
    std::size_t flagged = 0, differing = 0;
    for (unsigned i = 0; i < t.v.n; ++i)
    {
        if (!isFluid(t.type[i]) || !searchBlockHoldsOnlyLiquid(t.key[i], t.g, nonLiquidCell.data()))
        {
            continue;
        }
        ++flagged;
        const Row full = evaluate<true>(t, i);
        const Row liquid = evaluate<true, true>(t, i);
        differing += std::memcmp(full.data(), liquid.data(), sizeof(Row)) == 0 ? 0 : 1;
    }
    EXPECT_GT(flagged, 1000u);
    EXPECT_EQ(differing, 0u);
}

} // namespace
