// The CUDA backend's neighbour walk (forEachNeighbourOfPointDevice, NeighbourIteration.H: the
// (2 range + 1)^3 cells one by one, over the CUDA backend's cell table in which every cell is
// filled) against the host walk of the CPU backend (cells beyond the support skipped, candidates
// filtered in SSE2 batches, over the CPU backend's table), on the SPHERIC #2 dam break
// (bench/SphericDamBreak.H) at dp = 0.05 m.  The device walk is compiled for the host here, with
// the same float arithmetic: both must hand the pair function the same sequence of
// (j, r_ij, |r_ij|^2), bit for bit (the CPU/CUDA agreement and the exact antisymmetry of the pair
// forces rest on it).  Searched: each particle's own neighbourhood, the range-0 search of the
// wall pruning, and points moved by up to 6 cells (partly outside the grid, as mDBC ghost
// nodes are); with the x axis also made periodic.

#include "SphericDamBreak.H"
#include "core/FinaliseParameters.H"
#include "neighbours/CellGrid.H"
#include "neighbours/NeighbourIteration.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <vector>

namespace
{

using namespace scour::sph;

struct Hit
{
    unsigned j;
    float x, y, z, rr;
};

bool same(const std::vector<Hit>& a, const std::vector<Hit>& b)
{
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Hit)) == 0);
}

struct Counts
{
    long long searches = 0, hits = 0, mismatches = 0;
};

Counts compareWalks(bool periodicX)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    CellGridView<float> g = makeCellGrid(p);
    g.periodicX = periodicX ? 1 : 0;
    const auto n = unsigned(c.particles.size());

    // Sorted by cell (stable, as both backends sort), the two kinds of cell table.
    // Cell keys and offsets as the backends' upload splits the positions.
    std::vector<std::uint32_t> key(n);
    std::vector<Vec3<float>> offset(n);
    for (unsigned i = 0; i < n; ++i)
    {
        key[i] = splitPosition(c.particles.position[i], g, offset[i]);
    }
    std::vector<unsigned> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](unsigned a, unsigned b) { return key[a] < key[b]; });
    std::vector<std::uint32_t> sortedKey(n);
    std::vector<Real4<float>> relPosMass(n);
    for (unsigned d = 0; d < n; ++d)
    {
        sortedKey[d] = key[order[d]];
        const Vec3<float>& o = offset[order[d]];
        relPosMass[d] = {o.x, o.y, o.z, 0};
    }
    // markCellRange (CPU backend: empty cells [0, 0)) and the CUDA backend's filled table.
    std::vector<std::uint32_t> begin0(g.numCells, 0), end0(g.numCells, 0);
    std::vector<std::uint32_t> begin1(g.numCells), end1(g.numCells);
    for (unsigned i = 0; i < n; ++i)
    {
        markCellRange(i, sortedKey.data(), n, g.numCells, begin0.data(), end0.data());
    }
    for (std::uint32_t cell = 0; cell < g.numCells; ++cell)
    {
        begin1[cell] = unsigned(std::lower_bound(sortedKey.begin(), sortedKey.end(), cell) -
                                sortedKey.begin());
        end1[cell] = unsigned(std::lower_bound(sortedKey.begin(), sortedKey.end(), cell + 1) -
                              sortedKey.begin());
    }
    ParticleView<float> v;
    v.n = n;
    v.relPosMass = relPosMass.data();
    v.cellKey = sortedKey.data();

    const float support2 = p.support * p.support;
    Counts counts;
    const auto search = [&](const Vec3<float>& rel, int cx, int cy, int cz, int range)
    {
        CellGridView<float> zeroTable = g, filledTable = g;
        zeroTable.range = filledTable.range = range;
        zeroTable.cellBegin = begin0.data();
        zeroTable.cellEnd = end0.data();
        filledTable.cellBegin = begin1.data();
        filledTable.cellEnd = end1.data();
        std::vector<Hit> host, device;
        const auto record = [](std::vector<Hit>& out)
        {
            return [&out](unsigned j, const Vec3<float>& r, float rr) {
                out.push_back({j, r.x, r.y, r.z, rr});
            };
        };
        forEachNeighbourOfPointHost(rel, cx, cy, cz, v, zeroTable, support2, record(host));
        forEachNeighbourOfPointDevice(rel, cx, cy, cz, v, filledTable, support2, record(device));
        ++counts.searches;
        counts.hits += static_cast<long long>(device.size());
        counts.mismatches += same(host, device) ? 0 : 1;
    };
    for (unsigned i = 0; i < n; ++i)
    {
        int cx, cy, cz;
        cellCoordinates(sortedKey[i], g, cx, cy, cz);
        const Vec3<float> rel = relPosMass[i].xyz();
        search(rel, cx, cy, cz, g.range);
        search(rel, cx, cy, cz, 0);
        // Moved by -6..6 cells along x and z, -2..2 along y: some points lie outside the grid.
        const int sx = int(i % 5) - 2, sy = int((i / 5) % 5) - 2, sz = int((i / 25) % 5) - 2;
        int mx = cx + 3 * sx;
        if (periodicX)
        {
            mx = ((mx % g.nx) + g.nx) % g.nx;
        }
        search(rel, mx, cy + sy, cz + 3 * sz, g.range);
    }
    return counts;
}

TEST(NeighbourWalk, DeviceWalkMatchesTheHostWalkBitForBit)
{
    const Counts c = compareWalks(false);
    // 27 292 particles, three searches each; a fluid particle has about 270 neighbours within
    // 2h = 4 dp, so at least tens of hits a search on average: the comparison is not empty.
    EXPECT_GT(c.searches, 80000);
    EXPECT_GT(c.hits, 50 * c.searches);
    EXPECT_EQ(c.mismatches, 0);
}

TEST(NeighbourWalk, DeviceWalkMatchesTheHostWalkWithPeriodicX)
{
    const Counts c = compareWalks(true);
    EXPECT_GT(c.hits, 50 * c.searches);
    EXPECT_EQ(c.mismatches, 0);
}

} // namespace
