// CellLocator: point-to-cell location against exact answers (structured boxes, an L-shaped
// non-convex cell) and against a brute-force search with the same containment test.
#include "mesh/CellLocator.H"

#include "MeshTestTools.H"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace scour;
using namespace scour::test;
using Point = PolyMesh::Point;

namespace
{

std::vector<Point> randomPoints(std::size_t n, const Point& lo, const Point& hi, unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Point> points(n);
    for (Point& p : points)
    {
        p = lo + Point(u(gen), u(gen), u(gen)).cwiseProduct(hi - lo);
    }
    return points;
}

// The L-shaped prism [0,2]x[0,1] + [0,1]x[0,2] (notch [1,2]x[1,2]) times [0,1], as one cell of
// 8 faces: non-convex (the faces at the notch have cell points outside their planes) but
// star-shaped about its centroid (5/6, 5/6, 1/2).
PolyMesh lShapedCell()
{
    const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    std::vector<Point> points;
    for (int z = 0; z < 2; ++z)
    {
        for (const auto& q : xy)
        {
            points.emplace_back(q[0], q[1], z);
        }
    }
    CompactFaceList faces;
    const auto add = [&](std::vector<FoamLabel> f)
    {
        faces.labels.insert(faces.labels.end(), f.begin(), f.end());
        faces.offsets.push_back(static_cast<FoamLabel>(faces.labels.size()));
    };
    add({0, 5, 4, 3, 2, 1});   // bottom, normal -z
    add({6, 7, 8, 9, 10, 11}); // top, normal +z
    for (FoamLabel i = 0; i < 6; ++i)
    {
        const FoamLabel j = (i + 1) % 6;
        add({i, j, j + 6, i + 6}); // sides, outward for the counter-clockwise outline
    }
    PolyPatch walls;
    walls.name = "walls";
    walls.type = "wall";
    walls.nFaces = 8;
    walls.startFace = 0;
    return PolyMesh(points, faces, std::vector<FoamLabel>(8, 0), {}, {walls}, "L");
}

} // namespace

TEST(CellLocator, GradedBoxMatchesStructuredIndex)
{
    BoxMeshSpec spec;
    spec.nx = 13;
    spec.ny = 7;
    spec.nz = 5;
    spec.lo = {-1, 2, 0};
    spec.hi = {3, 3, 0.5};
    spec.gradingX = 8;
    const MeshArrays m = boxMeshArrays(spec);
    const PolyMesh mesh = boxMesh(spec);
    const CellLocator locator(mesh);
    for (FoamLabel c = 0; c < mesh.nCells(); ++c)
    {
        EXPECT_TRUE(locator.convex(c)); // boxes: the face-plane test
    }
    std::vector<double> xs(spec.nx + 1);
    for (int i = 0; i <= spec.nx; ++i)
    {
        xs[i] = m.points[i].x();
    }
    const std::vector<Point> points = randomPoints(20000, spec.lo, spec.hi, 3);
    const std::vector<FoamLabel> cells = locator.findCells(points);
    for (std::size_t n = 0; n < points.size(); ++n)
    {
        const Point& p = points[n];
        const int i =
            static_cast<int>(std::upper_bound(xs.begin(), xs.end(), p.x()) - xs.begin()) - 1;
        const int j =
            static_cast<int>((p.y() - spec.lo.y()) / (spec.hi.y() - spec.lo.y()) * spec.ny);
        const int k =
            static_cast<int>((p.z() - spec.lo.z()) / (spec.hi.z() - spec.lo.z()) * spec.nz);
        ASSERT_EQ(cells[n], i + spec.nx * (j + spec.ny * k)) << p.transpose();
    }
    // On the boundary (a face, an edge, a corner): inside, within the tolerance.
    EXPECT_EQ(locator.findCell(Point(-1, 2.5, 0.25)), spec.nx * (3 + spec.ny * 2));
    EXPECT_EQ(locator.findCell(Point(3, 3, 0.5)), mesh.nCells() - 1);
    EXPECT_EQ(locator.findCell(Point(-1, 2, 0)), 0);
    EXPECT_EQ(locator.findCell(Point(-1 - 1e-3, 2.5, 0.25)), -1);
    EXPECT_EQ(locator.findCell(Point(0, 2.5, 0.5 + 1e-6)), -1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(locator.findCell(Point(nan, 2.5, 0.25)), -1);
}

TEST(CellLocator, PerturbedMeshAgreesWithBruteForce)
{
    // Warped faces make the cells non-convex in the plane test's sense, so the tetrahedra
    // (cell centre, face centre, edge) decide; they tile the box, so every point inside lies in
    // exactly one cell (away from faces, to the 1e-9 tolerance).
    BoxMeshSpec spec;
    spec.nx = 9;
    spec.ny = 8;
    spec.nz = 7;
    spec.perturb = 0.3;
    spec.seed = 11;
    const PolyMesh mesh = boxMesh(spec);
    const CellLocator locator(mesh);
    int nonConvex = 0;
    for (FoamLabel c = 0; c < mesh.nCells(); ++c)
    {
        nonConvex += locator.convex(c) ? 0 : 1;
        ASSERT_EQ(locator.findCell(mesh.cellCentres()[c]), c);
    }
    EXPECT_GT(nonConvex, mesh.nCells() / 2);
    const std::vector<Point> points =
        randomPoints(4000, Point(-0.1, -0.1, -0.1), Point(1.1, 1.1, 1.1), 5);
    const std::vector<FoamLabel> cells = locator.findCells(points);
    int inside = 0;
    for (std::size_t n = 0; n < points.size(); ++n)
    {
        const Point& p = points[n];
        ASSERT_EQ(cells[n], locator.findCellBruteForce(p)) << p.transpose();
        const bool inBox = (p.array() >= 0).all() && (p.array() <= 1).all();
        int containing = 0;
        for (FoamLabel c = 0; c < mesh.nCells(); ++c)
        {
            containing += locator.cellContains(c, p) ? 1 : 0;
        }
        ASSERT_EQ(containing, inBox ? 1 : 0) << p.transpose();
        inside += inBox ? 1 : 0;
    }
    const CellLocator::OutsideReport report = locator.outside(points, cells, 3);
    EXPECT_EQ(report.count, points.size() - inside);
    ASSERT_EQ(report.first.size(), 3u);
    EXPECT_EQ(cells[report.first[0]], -1);
    EXPECT_NE(report.message.find(std::to_string(report.count) + " of 4000 points are outside"),
              std::string::npos)
        << report.message;
}

TEST(CellLocator, NonConvexLShapedCell)
{
    const PolyMesh mesh = lShapedCell();
    EXPECT_NEAR(mesh.cellVolumes()[0], 3.0, 1e-14);
    EXPECT_LT((mesh.cellCentres()[0] - Point(5.0 / 6, 5.0 / 6, 0.5)).norm(), 1e-14);
    const CellLocator locator(mesh);
    EXPECT_FALSE(locator.convex(0));
    EXPECT_EQ(locator.findCell(Point(0.5, 0.5, 0.5)), 0);
    EXPECT_EQ(locator.findCell(Point(1.9, 0.1, 0.9)), 0);
    EXPECT_EQ(locator.findCell(Point(0.1, 1.9, 0.1)), 0);
    EXPECT_EQ(locator.findCell(Point(1.5, 1.5, 0.5)), -1); // in the notch, inside the bounding box
    EXPECT_EQ(locator.findCell(Point(1.0, 1.0, 0.5)), 0);  // on the re-entrant edge
    // Random points against the exact L membership (points within 1e-6 of the notch's faces,
    // where the 1e-9 tolerance could decide, are skipped; none are expected in 20000).
    const std::vector<Point> points = randomPoints(20000, Point(0, 0, 0), Point(2, 2, 1), 9);
    int inNotch = 0;
    for (const Point& p : points)
    {
        const bool notch = p.x() > 1 && p.y() > 1;
        if (std::abs(p.x() - 1) < 1e-6 || std::abs(p.y() - 1) < 1e-6)
        {
            continue;
        }
        inNotch += notch ? 1 : 0;
        ASSERT_EQ(locator.findCell(p), notch ? -1 : 0) << p.transpose();
    }
    EXPECT_GT(inNotch, 4000); // a quarter of the points
}

TEST(CellLocator, HintsGiveTheSameCells)
{
    BoxMeshSpec spec;
    spec.nx = 10;
    spec.ny = 10;
    spec.nz = 4;
    spec.perturb = 0.2;
    const PolyMesh mesh = boxMesh(spec);
    const CellLocator locator(mesh);
    // A path of small steps: the previous cell is the hint of the next point.
    std::vector<Point> path;
    for (int s = 0; s < 3000; ++s)
    {
        const double t = s / 3000.0;
        path.emplace_back(0.5 + 0.45 * std::cos(12 * t), 0.5 + 0.45 * std::sin(12 * t),
                          0.05 + 0.9 * t);
    }
    const std::vector<FoamLabel> plain = locator.findCells(path);
    FoamLabel hint = -1;
    std::vector<FoamLabel> previous(path.size(), -1);
    for (std::size_t s = 0; s < path.size(); ++s)
    {
        previous[s] = hint;
        hint = locator.findCell(path[s], hint);
        ASSERT_EQ(hint, plain[s]) << s;
    }
    EXPECT_EQ(locator.findCells(path, previous), plain);
    // A wrong hint (a far cell) and an invalid one still give the right cell.
    EXPECT_EQ(locator.findCell(path[100], 0), plain[100]);
    EXPECT_EQ(locator.findCell(path[100], 123456), plain[100]);
}
