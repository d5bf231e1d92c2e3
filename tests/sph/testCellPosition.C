// Positions as cell + offset (neighbours/CellGrid.H): the split of a global position into a cell
// key and a Real offset, its reconstruction in double, and the re-binning of the sort.
// The exact restart (tests/sph/testSphRestart.C) needs split(reconstruct(state)) == state bit for
// bit; the cases that one split alone gets wrong are at the cell boundaries (a quotient that
// floors into the neighbour cell, an offset that rounds up to the cell size, an offset below 2^-29
// of the coordinate), so they are checked explicitly, with lattices aligned to the cells and a
// negative origin.  The re-binning must move a particle to the cell it is in, wrap periodic axes
// and keep the step's displacement offset - pos0 (the Symplectic corrector adds to pos0).
#include "SphericDamBreak.H"
#include "backends/BackendFactory.H"
#include "core/CellGridView.H"
#include "core/FinaliseParameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "neighbours/CellGrid.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace scour::sph;

namespace
{

template <class Real> CellGridView<Real> makeGrid(double origin, double size, int n, int periodic)
{
    CellGridView<Real> g;
    g.origin = {origin, origin, origin};
    g.cellSize = {size, size, size};
    g.cellSizeReal = {Real(size), Real(size), Real(size)};
    g.nx = g.ny = g.nz = n;
    g.periodicX = periodic;
    g.dimension = 3;
    g.numCells = std::uint32_t(n) * std::uint32_t(n) * std::uint32_t(n);
    return g;
}

// Coordinates on and around every cell boundary (exact lattice points of the cell size, the
// neighbouring doubles, points a few float ulps away), plus random ones.
std::vector<double> probeCoordinates(double origin, double size, int n)
{
    std::vector<double> x;
    for (int c = 0; c <= n; ++c)
    {
        const double b = origin + double(c) * size;
        x.push_back(b);
        x.push_back(std::nextafter(b, -1e300));
        x.push_back(std::nextafter(b, 1e300));
        for (double d : {1e-12, 1e-9, 1e-7, 3e-7})
        {
            x.push_back(b + d * size);
            x.push_back(b - d * size);
        }
        // Lattice of dp = size / 4 (walls on cell boundaries) and size / 3.
        for (int k = 1; k < 4; ++k)
        {
            x.push_back(b + size * k / 4.0);
            x.push_back(b + size * k / 3.0);
        }
    }
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(origin, origin + double(n) * size);
    for (int k = 0; k < 2000; ++k)
    {
        x.push_back(u(rng));
    }
    return x;
}

template <class Real> void checkFixedPoint(double origin, double size, int n, int periodic)
{
    const CellGridView<Real> g = makeGrid<Real>(origin, size, n, periodic);
    int checked = 0;
    for (double x : probeCoordinates(origin, size, n))
    {
        int c = 0;
        Real o = 0;
        if (!splitAlong(x, origin, size, n, periodic, c, o))
        {
            continue;
        }
        ++checked;
        // The reconstruction is within the float rounding of the offset of x.
        const double back = cellOriginAlong(c, origin, size) + double(o);
        const double period = periodic ? double(n) * size : 0.0;
        const double err = std::min(std::fabs(back - x), std::fabs(std::fabs(back - x) - period));
        // Bound: the rounding of the offset to Real (half a Real ulp of at most one cell) plus
        // the double roundings of the reconstruction and of this comparison (a few ulps of the
        // coordinate and of the period).
        const double bound = double(std::numeric_limits<Real>::epsilon()) * size +
                             4.0 * std::numeric_limits<double>::epsilon() *
                                 (std::fabs(x) + std::fabs(origin) + period + size);
        EXPECT_LE(err, bound) << x;
        // Split again: the same cell and offset, bit for bit.
        int c2 = -1;
        Real o2 = -1;
        ASSERT_TRUE(splitAlong(back, origin, size, n, periodic, c2, o2)) << x;
        EXPECT_EQ(c2, c) << x;
        EXPECT_EQ(o2, o) << x;
        EXPECT_GE(c, 0);
        EXPECT_LT(c, n);
    }
    EXPECT_GT(checked, 2000);
    (void)g;
}

TEST(CellPosition, SplitIsAFixedPointOfItsReconstructionFloat)
{
    checkFixedPoint<float>(0.0, 0.04, 25, 0);
    checkFixedPoint<float>(-0.1, 0.0283, 40, 0);
    checkFixedPoint<float>(-0.1, 0.0283, 40, 1);
    checkFixedPoint<float>(12.3, 0.01, 30, 0); // far from 0: offsets below 2^-29 of x
}

TEST(CellPosition, SplitIsAFixedPointOfItsReconstructionDouble)
{
    checkFixedPoint<double>(0.0, 0.04, 25, 0);
    checkFixedPoint<double>(-0.1, 0.0283, 40, 1);
}

// Outside a non-periodic axis: no cell; on the far end (up to 2^-20 of a cell, the rounding of a
// one-cell offset to float): the last cell.
TEST(CellPosition, EndsOfANonPeriodicAxis)
{
    int c = 0;
    float o = 0;
    EXPECT_FALSE(splitAlong(-1e-9, 0.0, 0.1, 10, 0, c, o));
    EXPECT_FALSE(splitAlong(1.0 + 1e-6, 0.0, 0.1, 10, 0, c, o));
    EXPECT_TRUE(splitAlong(1.0 + 1e-9, 0.0, 0.1, 10, 0, c, o));
    ASSERT_TRUE(splitAlong(cellOriginAlong(10, 0.0, 0.1), 0.0, 0.1, 10, 0, c, o));
    EXPECT_EQ(c, 9);
    EXPECT_NEAR(double(o), 0.1, 1e-7);
}

// The sort's re-binning: a particle that moved 1.3 cells along +x and -0.4 cells along z goes to
// the cell it is in; along the periodic x it wraps from the last cell to cell 0; the offsets are
// those of the global position, and pos0 moves with the frame (offset - pos0 unchanged).
TEST(CellPosition, RebinMovesWrapsAndKeepsTheDisplacement)
{
    const double size = 0.05;
    const int n = 8;
    CellGridView<float> g = makeGrid<float>(-0.2, size, n, 1);
    const std::uint32_t nx = 8, ny = 8;
    std::vector<std::uint32_t> key = {6 + nx * (2 + ny * 3), 3 + nx * (0 + ny * 0)};
    std::vector<Real4<float>> rel = {{float(1.3 * size), 0.01f, float(-0.4 * size), 1},
                                     {0.02f, 0.03f, 0.04f, 1}};
    std::vector<Vec3<float>> pos0 = {{0.01f, 0.01f, 0.02f}, {0.01f, 0.02f, 0.03f}};
    std::vector<int> exclusion = {0, 0};
    const Vec3<double> before = cellPosition(key[0], rel[0].xyz(), g);
    ParticleView<float> v;
    v.n = 2;
    v.cellKey = key.data();
    v.relPosMass = rel.data();
    v.pos0 = pos0.data();
    v.exclusion = exclusion.data();
    const Vec3<float> d0 = rel[0].xyz() - pos0[0];
    const Real4<float> unmoved = rel[1];
    const Vec3<float> unmoved0 = pos0[1];
    computeCellKey(0, v, g);
    computeCellKey(1, v, g);
    // x: cell 6 + 1.3 = 7.3 (cell 7); z: 3 - 0.4 = 2.6 (cell 2); y unchanged.
    EXPECT_EQ(key[0], 7 + nx * (2 + ny * 2));
    const Vec3<double> after = cellPosition(key[0], rel[0].xyz(), g);
    EXPECT_NEAR(after.x, before.x, 1e-8); // 1e-8: float ulps of the offset (size 0.05)
    EXPECT_NEAR(after.y, before.y, 1e-8);
    EXPECT_NEAR(after.z, before.z, 1e-8);
    const Vec3<float> d1 = rel[0].xyz() - pos0[0];
    EXPECT_NEAR(d1.x, d0.x, 1e-8);
    EXPECT_NEAR(d1.z, d0.z, 1e-8);
    // An unmoved particle keeps its bits.
    EXPECT_EQ(key[1], 3u);
    EXPECT_EQ(rel[1].x, unmoved.x);
    EXPECT_EQ(rel[1].z, unmoved.z);
    EXPECT_EQ(pos0[1].x, unmoved0.x);

    // Periodic wrap: 0.7 cell beyond the last cell along x goes to cell 0 at offset 0.7 cell.
    key[0] = 7;
    rel[0] = {float(1.7 * size), 0.01f, 0.01f, 1};
    computeCellKey(0, v, g);
    EXPECT_EQ(key[0], 0u);
    EXPECT_NEAR(double(rel[0].x), 0.7 * size, 1e-8);
    // Non-periodic z: below the grid, no cell (numCells: dropped by the sort).
    key[0] = 0;
    rel[0] = {0.01f, 0.01f, float(-0.1 * size), 1};
    computeCellKey(0, v, g);
    EXPECT_EQ(key[0], g.numCells);
}

// Through a backend (the CPU one; the CUDA backend shares PositionTransfer.H): the SPHERIC dam
// break at dp 0.05 (27 292 particles, walls on lattices) uploaded and downloaded.  Fixed walls
// come back bitwise as uploaded (they never move; the rebuilt offset would be off by up to half
// a float ulp of a cell); fluid within that rounding, 2^-24 of the cell size per axis; and a
// second upload of the downloaded set downloads bitwise the same (the split's fixed point).
TEST(CellPosition, BackendDownloadGivesFixedWallsBackExactlyAndRoundTrips)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> g = makeCellGrid(p);
    auto backend = makeBackend<float>("cpu");
    backend->setParameters(p, g);
    backend->uploadParticles(c.particles);
    ParticleSet once, twice;
    backend->downloadParticles(once);
    backend->uploadParticles(once);
    backend->downloadParticles(twice);
    ASSERT_EQ(once.size(), c.particles.size());
    const double bound = std::ldexp(g.cellSize.x, -24);
    std::size_t walls = 0, fluid = 0, moved = 0;
    for (std::size_t i = 0; i < once.size(); ++i)
    {
        const Vec3<double>& a = c.particles.position[i];
        const Vec3<double>& b = once.position[i];
        if (particleKind(once.type[i]) == kindFixedBoundary)
        {
            ++walls;
            EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "wall " << once.id[i];
        }
        else
        {
            ++fluid;
            moved += a.x != b.x || a.y != b.y || a.z != b.z ? 1 : 0;
            EXPECT_LE(std::fabs(a.x - b.x), bound);
            EXPECT_LE(std::fabs(a.y - b.y), bound);
            EXPECT_LE(std::fabs(a.z - b.z), bound);
        }
    }
    EXPECT_GT(walls, 1000u);
    EXPECT_GT(fluid, 1000u);
    EXPECT_GT(moved, 0u); // the fluid does see the rounding (the wall check is not vacuous)
    EXPECT_EQ(std::memcmp(once.position.data(), twice.position.data(),
                          once.size() * sizeof(Vec3<double>)),
              0);
}

} // namespace
