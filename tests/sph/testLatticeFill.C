// The lattice set-up of setup/LatticeFill.H on the OpenMP threads (session 12, issue 7's largest
// case): a large fill is sized once from its count and written by several threads, so it must
// give exactly the particles, in exactly the order, of the one-thread loops it replaced (written
// out here as the reference), at every thread count; the counts (boxLatticeCount,
// tankWallCount, sphericDamBreakParticleCount) must equal what is built, since the makers
// reserve with them and damBreakBench -largest picks its resolution from them.  Also the other
// set-up loops that went parallel: the engine's check of the initial state and the 2-D plane
// check of splitPositions still name the first offending particle.
#include "LargestCase.H"
#include "SphericDamBreak.H"
#include "backends/PositionTransfer.H"
#include "core/FinaliseParameters.H"
#include "setup/LatticeFill.H"
#include "solver/Simulation.H"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace scour::sph;

namespace
{

// The one-thread loops of fillBox and addTankWalls as they were before the parallel fill.
int referenceCells(double lo, double hi, double dp)
{
    return int(std::floor((hi - lo) / dp + 0.5));
}

void referenceFillBox(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi, double dp,
                      int dimension, double rho0, std::uint32_t typeCode,
                      const std::function<double(const Vec3<double>&)>& density,
                      const Vec3<double>& velocity)
{
    const int nx = referenceCells(lo.x, hi.x, dp);
    const int ny = dimension == 3 ? referenceCells(lo.y, hi.y, dp) : 1;
    const int nz = referenceCells(lo.z, hi.z, dp);
    const double mass = rho0 * std::pow(dp, dimension);
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                const Vec3<double> x{lo.x + (i + 0.5) * dp,
                                     dimension == 3 ? lo.y + (j + 0.5) * dp : 0.0,
                                     lo.z + (k + 0.5) * dp};
                set.add(x, velocity, density ? density(x) : rho0, mass, typeCode);
            }
        }
    }
}

void referenceTankWalls(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi, double dp,
                        int layers, int dimension, double rho0, std::uint32_t typeCode,
                        const TankWalls& walls)
{
    const double mass = rho0 * std::pow(dp, dimension);
    const bool minSide[3] = {walls.xMin, dimension == 3 && walls.yMin, walls.zMin};
    const bool maxSide[3] = {walls.xMax, dimension == 3 && walls.yMax, walls.zMax};
    const double l[3] = {lo.x, lo.y, lo.z};
    const double u[3] = {hi.x, hi.y, hi.z};
    int first[3], last[3];
    for (int a = 0; a < 3; ++a)
    {
        const int n = referenceCells(l[a], u[a], dp);
        first[a] = minSide[a] ? -layers : 0;
        last[a] = maxSide[a] ? n + layers : n;
    }
    if (dimension == 2)
    {
        first[1] = 0;
        last[1] = 1;
    }
    for (int k = first[2]; k < last[2]; ++k)
    {
        for (int j = first[1]; j < last[1]; ++j)
        {
            for (int i = first[0]; i < last[0]; ++i)
            {
                const int idx[3] = {i, j, k};
                double x[3];
                double ghost[3] = {0, 0, 0};
                bool outside = false;
                for (int a = 0; a < 3; ++a)
                {
                    x[a] = (dimension == 2 && a == 1) ? 0.0 : l[a] + (idx[a] + 0.5) * dp;
                    if (dimension == 2 && a == 1)
                    {
                        continue;
                    }
                    const int n = referenceCells(l[a], u[a], dp);
                    if (idx[a] < 0)
                    {
                        ghost[a] = 2.0 * (l[a] - x[a]);
                        outside = true;
                    }
                    else if (idx[a] >= n)
                    {
                        ghost[a] = 2.0 * (u[a] - x[a]);
                        outside = true;
                    }
                }
                if (outside)
                {
                    set.add({x[0], x[1], x[2]}, {0, 0, 0}, rho0, mass, typeCode,
                            {ghost[0], ghost[1], ghost[2]});
                }
            }
        }
    }
}

template <class T> bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Bit for bit the same basic arrays (position to ghostOffset), in the same order.
void expectSameSet(const ParticleSet& a, const ParticleSet& b, const std::string& what)
{
    ASSERT_EQ(a.size(), b.size()) << what;
    EXPECT_TRUE(sameBits(a.position, b.position)) << what;
    EXPECT_TRUE(sameBits(a.velocity, b.velocity)) << what;
    EXPECT_TRUE(sameBits(a.density, b.density)) << what;
    EXPECT_TRUE(sameBits(a.mass, b.mass)) << what;
    EXPECT_TRUE(sameBits(a.type, b.type)) << what;
    EXPECT_TRUE(sameBits(a.id, b.id)) << what;
    EXPECT_TRUE(sameBits(a.ghostOffset, b.ghostOffset)) << what;
}

// Runs f with n OpenMP threads (then restores the count, also when f throws).
template <class F> void withThreads(int n, const F& f)
{
    struct Restore
    {
        int threads;
        ~Restore() { omp_set_num_threads(threads); }
    } restore{omp_get_max_threads()};
    omp_set_num_threads(n);
    f();
}

} // namespace

// Tanks of each kind (3-D closed, 3-D open top, walls on two sides only, 2-D), each appended to a
// set that already holds particles (the ids continue), large enough for the parallel fill
// (16384 particles and more) and with 3 threads: the reference loops' particles, bit for bit.
TEST(LatticeFill, ParallelFillsGiveTheOneThreadLoopsParticlesInTheirOrder)
{
    const auto density = [](const Vec3<double>& x) { return 1000 * (1.0 + 1e-3 * x.z * x.z); };
    struct Tank
    {
        Vec3<double> lo, hi;
        double dp;
        int dimension;
        TankWalls walls;
    };
    TankWalls closed;
    closed.zMax = true;
    TankWalls twoSides;
    twoSides.xMax = twoSides.yMin = twoSides.yMax = false;
    const std::vector<Tank> tanks = {{{0, 0, 0}, {3.22, 1, 1}, 0.02, 3, closed},
                                     {{-0.5, 0.1, -0.2}, {1.3, 0.9, 0.7}, 0.013, 3, {}},
                                     {{0, 0, 0}, {2, 1, 1}, 0.017, 3, twoSides},
                                     {{0, 0, 0}, {4, 0, 2}, 0.005, 2, {}}};
    for (const Tank& t : tanks)
    {
        const std::string what = "tank " + std::to_string(t.dimension) + "-D, dp " +
                                 std::to_string(t.dp) + ", hi.x " + std::to_string(t.hi.x);
        ParticleSet expected, built;
        for (ParticleSet* s : {&expected, &built})
        {
            s->add({9, 9, 9}, {1, 2, 3}, 999, 1, kindFixedBoundary); // a particle before
        }
        const Vec3<double> lo = t.lo + Vec3<double>{0.1, 0.0, 0.05};
        const Vec3<double> hi = t.hi - Vec3<double>{0.2, 0.0, 0.3};
        referenceFillBox(expected, lo, hi, t.dp, t.dimension, 1000, kindFluid, density,
                         {0.5, 0, -0.25});
        referenceTankWalls(expected, t.lo, t.hi, t.dp, 3, t.dimension, 1000, kindFixedBoundary,
                           t.walls);
        std::size_t fluid = 0, walls = 0;
        withThreads(3,
                    [&]
                    {
                        fluid = fillBox(built, lo, hi, t.dp, t.dimension, 1000, kindFluid, density,
                                        {0.5, 0, -0.25});
                        walls = addTankWalls(built, t.lo, t.hi, t.dp, 3, t.dimension, 1000,
                                             kindFixedBoundary, t.walls);
                    });
        expectSameSet(expected, built, what);
        EXPECT_GE(fluid, 16384u) << what; // the parallel path
        EXPECT_EQ(fluid + walls + 1, built.size()) << what;
        EXPECT_EQ(boxLatticeCount(lo, hi, t.dp, t.dimension), fluid) << what;
        EXPECT_EQ(tankWallCount(t.lo, t.hi, t.dp, 3, t.dimension, t.walls), walls) << what;
    }
}

// The SPHERIC #2 case, both kinds, at coarse resolutions: the same set at 1 and 4 threads, and
// the count the makers reserve with (and -largest picks with) is what they build.
TEST(LatticeFill, SphericDamBreakIsTheSameAtAnyThreadCountAndItsCountIsExact)
{
    for (const bool sediment : {false, true})
    {
        for (const double dp : {0.05, 0.02, 0.0137})
        {
            const std::string what =
                std::string(sediment ? "sediment" : "water") + " dp " + std::to_string(dp);
            bench::SphericDamBreak one, four;
            withThreads(1,
                        [&] {
                            one = sediment ? bench::makeSphericSedimentDamBreak(dp)
                                           : bench::makeSphericDamBreak(dp);
                        });
            withThreads(4,
                        [&] {
                            four = sediment ? bench::makeSphericSedimentDamBreak(dp)
                                            : bench::makeSphericDamBreak(dp);
                        });
            expectSameSet(one.particles, four.particles, what);
            EXPECT_EQ(bench::sphericDamBreakParticleCount(dp, sediment), one.particles.size())
                << what;
            EXPECT_EQ(one.fluid + one.walls, one.particles.size()) << what;
        }
    }
}

// -largest's pick: the prediction of the dp it picks fits the budget and that of the next finer
// dp does not; the grid's cells are makeCellGrid's; a budget that nothing fits picks nothing.
TEST(LatticeFill, LargestCasePicksTheFinestResolutionThatFits)
{
    bench::LargestCaseBudget b;
    b.bytesPerParticle = 104;
    b.bytesPerCell = 13;
    b.deviceBytes = 1073741824.0; // 1 GiB: about 9 M particles
    b.hostBytesPerParticle = 150;
    b.hostBytes = 1e300;
    const bench::LargestCaseChoice c = bench::largestSphericDamBreak(b, false);
    ASSERT_GT(c.dp, 0.0);
    EXPECT_LT(c.dp, 0.006);
    EXPECT_EQ(c.particles, bench::sphericDamBreakParticleCount(c.dp));
    Parameters<float> p = convertParameters<float>(bench::sphericDamBreakParameters(c.dp));
    finaliseParameters(p);
    EXPECT_EQ(c.cells, makeCellGrid(p).numCells);
    const auto predicted = [&](double dp)
    {
        return b.bytesPerParticle * double(bench::sphericDamBreakParticleCount(dp)) +
               b.bytesPerCell * double(bench::sphericDamBreakCells(dp));
    };
    EXPECT_DOUBLE_EQ(c.deviceBytes, predicted(c.dp));
    EXPECT_LE(c.deviceBytes, b.deviceBytes);
    EXPECT_GT(predicted(c.dp - 1e-5), b.deviceBytes);
    // The host's budget binds when it is the smaller.
    bench::LargestCaseBudget host = b;
    host.hostBytes = 150.0 * 6e6; // 6 M particles on the host
    const bench::LargestCaseChoice h = bench::largestSphericDamBreak(host, false);
    ASSERT_GT(h.dp, c.dp);
    EXPECT_LE(h.particles, 6000000u);
    EXPECT_GT(bench::sphericDamBreakParticleCount(h.dp - 1e-5), 6000000u);
    b.deviceBytes = 1e6; // not even the coarsest dp
    EXPECT_EQ(bench::largestSphericDamBreak(b, false).dp, 0.0);
}

// The engine's check of the initial state runs on the threads: with two particles outside the
// domain, the error names the first, as the loop on one thread did.
TEST(LatticeFill, InitialStateCheckNamesTheFirstInvalidParticle)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.02);
    ASSERT_GT(c.particles.size(), 100000u);
    c.particles.position[90000] = {50, 0.5, 0.5};
    c.particles.position[70001] = {-50, 0.5, 0.5};
    try
    {
        withThreads(
            3,
            [&] { Simulation<float> sim("cpu", convertParameters<float>(c.params), c.particles); });
        FAIL() << "no error for particles outside the domain";
    }
    catch (const std::invalid_argument& e)
    {
        const std::string text = e.what();
        EXPECT_NE(text.find("70001"), std::string::npos) << text;
        EXPECT_EQ(text.find("90000"), std::string::npos) << text;
    }
}

// splitPositions' plane check of a 2-D run (now on the threads) names the first particle off the
// plane, and a set on the plane splits as before: the keys of makeCellGrid's cells.
TEST(LatticeFill, SplitPositionsNamesTheFirstParticleOffThePlane)
{
    ParticleSet ps;
    fillBox(ps, {0, 0, 0}, {4, 0, 2}, 0.005, 2, 1000, kindFluid);
    ASSERT_GT(ps.size(), 200000u);
    Parameters<float> p;
    p.dimension = 2;
    p.dp = 0.005f;
    p.domainMin = {-0.1, 0, -0.1};
    p.domainMax = {4.1, 0, 2.1};
    finaliseParameters(p);
    const CellGridView<float> grid = makeCellGrid(p);
    std::vector<Real4<float>> relPosMass;
    double planeY = 0;
    std::vector<std::uint32_t> keys;
    withThreads(3, [&] { keys = splitPositions(ps, grid, relPosMass, planeY); });
    for (std::size_t i = 0; i < ps.size(); i += 997)
    {
        Vec3<float> offset;
        EXPECT_EQ(keys[i], splitPosition(ps.position[i], grid, offset)) << i;
        EXPECT_EQ(relPosMass[i].x, offset.x) << i;
        EXPECT_EQ(relPosMass[i].z, offset.z) << i;
    }
    ps.position[150000].y = 0.25;
    ps.position[120007].y = -0.5;
    try
    {
        withThreads(3, [&] { keys = splitPositions(ps, grid, relPosMass, planeY); });
        FAIL() << "no error for particles off the plane";
    }
    catch (const std::invalid_argument& e)
    {
        const std::string text = e.what();
        EXPECT_NE(text.find("particle 120007 "), std::string::npos) << text;
    }
}

// The in-order compaction of the backends' tables by id (fixed walls' positions, the CUDA
// backend's non-zero ghost offsets) on 3 threads: the one-thread filter's elements in its order,
// also for a range that one thread finds empty and for none kept.
TEST(LatticeFill, CompactInOrderKeepsTheOneThreadFiltersOrder)
{
    const std::size_t n = 300007;
    const auto keep = [](std::size_t i) { return (i * 2654435761u) % 7 == 3 || i >= 250000; };
    const auto make = [](std::size_t i)
    { return std::make_pair(std::uint32_t(i), double(i) * 0.5); };
    std::vector<std::pair<std::uint32_t, double>> expected, kept;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (keep(i) && !(i >= 100000 && i < 200000))
        {
            expected.push_back(make(i));
        }
    }
    withThreads(3,
                [&]
                {
                    compactInOrder(
                        n, kept,
                        [&](std::size_t i) { return keep(i) && !(i >= 100000 && i < 200000); },
                        make);
                });
    EXPECT_EQ(kept, expected);
    withThreads(3,
                [&]
                {
                    compactInOrder(
                        n, kept, [](std::size_t) { return false; }, make);
                });
    EXPECT_TRUE(kept.empty());
}
