// Particle counts of the primitive shapes on the lattice against their analytic volume (area in
// 2-D) over dp^d.
//
// Discretisation bound used throughout: a lattice point stands for the cube (square) of side dp
// centred on it, and the count N differs from V/dp^d only through the cubes that the surface
// cuts (a cube entirely inside counts 1 and covers dp^d of the shape, one entirely outside
// counts 0).  Those cubes lie within delta = sqrt(d) dp/2 (half the cube diagonal) of the
// surface, so
//     |N dp^d - V| <= vol{ x : dist(x, surface) <= delta },
// the volume of the shell of half-width delta around the surface, computed exactly for each
// shape below.  For boxes whose faces lie on cube boundaries no cube is cut and N is exact.

#include "errors/FatalError.H"
#include "lattice/Lattice.H"
#include "shapes/BoxShape.H"
#include "shapes/CylinderShape.H"
#include "shapes/ExtrudedPolygonShape.H"
#include "shapes/HalfSpaceShape.H"
#include "shapes/SphereShape.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace scour;
using namespace scour::geometry;

namespace
{

std::size_t count(const Shape& s, const Lattice& l)
{
    std::size_t n = 0;
    for (char c : s.classify(l))
    {
        n += c ? 1 : 0;
    }
    return n;
}

BoundBox box(const Point& lo, const Point& hi)
{
    return {lo, hi};
}

const double pi = std::acos(-1.0);

} // namespace

TEST(Lattice, CountsAndPoints)
{
    // 0.3/0.01 = 29.999999999999996 in floating point: still 30 points.
    const Lattice l(box({0, 0, 0}, {0.3, 0.2, 0.1}), 0.01, 3);
    EXPECT_EQ(l.counts()[0], 30u);
    EXPECT_EQ(l.counts()[1], 20u);
    EXPECT_EQ(l.counts()[2], 10u);
    EXPECT_NEAR(l.point(0).x(), 0.005, 1e-15);
    const auto ijk = l.ijk(l.index(3, 4, 5));
    EXPECT_EQ(ijk[0], 3u);
    EXPECT_EQ(ijk[1], 4u);
    EXPECT_EQ(ijk[2], 5u);
    const Lattice l2(box({0, 0, 0}, {0.3, 0.2, 0.1}), 0.01, 2, 2, 0.05);
    EXPECT_EQ(l2.size(), 600u);
    EXPECT_DOUBLE_EQ(l2.point(17).z(), 0.05);
    EXPECT_THROW(Lattice(box({0, 0, 0}, {1, 1, 1}), -0.01, 3), FatalError);
    EXPECT_THROW(Lattice(box({0, 0, 0}, {1, 1, 1}), 0.01, 4), FatalError);
    EXPECT_THROW(Lattice(box({0, 0, 0}, {0.001, 1, 1}), 0.01, 3), FatalError);
}

TEST(PrimitiveShapes, AlignedBoxIsExact)
{
    const double dp = 0.01;
    const Lattice l3(box({0, 0, 0}, {1, 0.5, 0.5}), dp, 3);
    EXPECT_EQ(count(BoxShape({0.1, 0.1, 0.1}, {0.4, 0.3, 0.2}), l3), 30u * 20u * 10u);
    const Lattice l2(box({0, 0, 0}, {1, 1, 0.1}), dp, 2, 2, 0.05);
    EXPECT_EQ(count(BoxShape({0.2, 0.1, -1}, {0.5, 0.6, 1}), l2), 30u * 50u);
}

TEST(PrimitiveShapes, Sphere3DAndCircle2D)
{
    const double dp = 0.01, R = 0.2;
    const SphereShape s({0.5013, 0.4987, 0.503}, R);
    const Lattice l3(box({0, 0, 0}, {1, 1, 1}), dp, 3);
    const double d3 = std::sqrt(3.0) * dp / 2;
    const double shell3 = 4 * pi / 3 * (std::pow(R + d3, 3) - std::pow(R - d3, 3));
    const double v3 = 4 * pi / 3 * R * R * R;
    EXPECT_NEAR(double(count(s, l3)) * dp * dp * dp, v3, shell3);
    // 2-D: the disc of the section at the plane through the centre (dp/2: a tighter bound).
    const double dp2 = dp / 2;
    const Lattice l2(box({0, 0, 0}, {1, 1, 1}), dp2, 2, 2, 0.503);
    const double d2 = std::sqrt(2.0) * dp2 / 2;
    const double shell2 = pi * (std::pow(R + d2, 2) - std::pow(R - d2, 2));
    EXPECT_NEAR(double(count(s, l2)) * dp2 * dp2, pi * R * R, shell2);
    // The bound is not vacuous: a quarter of the area would be far outside it.
    EXPECT_LT(shell2, 0.1 * pi * R * R);
}

TEST(PrimitiveShapes, Cylinder3DAndRectangle2D)
{
    const double dp = 0.01, R = 0.15, L = 0.5;
    // Oblique axis in 3-D.
    const Point p1(0.3, 0.3, 0.3);
    const Point axis = Point(1, 1, 0.5).normalized();
    const CylinderShape c(p1, p1 + L * axis, R);
    const Lattice l3(box({-0.2, -0.2, -0.2}, {1.2, 1.2, 1.2}), dp, 3);
    const double d = std::sqrt(3.0) * dp / 2;
    // Shell of a cylinder: the grown cylinder (radius R + d, length L + 2d, plus the rounded
    // rim, bounded by its circumscribing cylinder) minus the shrunk one.
    const double outer = pi * std::pow(R + d, 2) * (L + 2 * d);
    const double inner = pi * std::pow(R - d, 2) * (L - 2 * d);
    EXPECT_NEAR(double(count(c, l3)) * dp * dp * dp, pi * R * R * L, outer - inner);
    // 2-D: a cylinder along z cut by the x-y plane is a disc; along x it is a rectangle 2R x L.
    const Lattice l2(box({0, 0, 0}, {1, 1, 1}), dp, 2, 2, 0.5);
    const CylinderShape cx({0.2, 0.5, 0.5}, {0.2 + L, 0.5, 0.5}, R);
    const double d2 = std::sqrt(2.0) * dp / 2;
    EXPECT_NEAR(double(count(cx, l2)) * dp * dp, 2 * R * L,
                (2 * R + 2 * d2) * (L + 2 * d2) - (2 * R - 2 * d2) * (L - 2 * d2));
}

TEST(PrimitiveShapes, HalfSpace)
{
    const double dp = 0.01;
    // Below the plane z = 0.3 (normal +z): exactly 30 of 100 layers.
    const Lattice l3(box({0, 0, 0}, {0.2, 0.2, 1}), dp, 3);
    EXPECT_EQ(count(HalfSpaceShape({0, 0, 0.3}, {0, 0, 1}), l3), 20u * 20u * 30u);
    // An inclined plane in 2-D: the triangle under y = x in the unit square, area 1/2; the
    // cut squares lie along the diagonal of length sqrt(2), in a strip of half-width
    // sqrt(2) dp/2.
    const Lattice l2(box({0, 0, 0}, {1, 1, 0.1}), dp, 2, 2, 0.05);
    const HalfSpaceShape h({0, 0, 0}, {-1, 1, 0});
    EXPECT_NEAR(double(count(h, l2)) * dp * dp, 0.5, std::sqrt(2.0) * std::sqrt(2.0) * dp);
    EXPECT_DOUBLE_EQ(h.distanceToSurface({1, 0, 0}), std::sqrt(0.5));
}

TEST(PrimitiveShapes, ExtrudedPolygon)
{
    const double dp = 0.01;
    // An L-shaped hexagon in the x-y plane, extruded 0.4 along z: area 0.6*0.6 - 0.3*0.3.
    const std::vector<Point> v{{0.1, 0.1, 0.1}, {0.7, 0.1, 0.1}, {0.7, 0.4, 0.1},
                               {0.4, 0.4, 0.1}, {0.4, 0.7, 0.1}, {0.1, 0.7, 0.1}};
    const ExtrudedPolygonShape e(v, {0, 0, 0.4});
    EXPECT_NEAR(e.area(), 0.27, 1e-14);
    // Edges on cube boundaries: exact in 3-D and 2-D.
    const Lattice l3(box({0, 0, 0}, {0.8, 0.8, 0.6}), dp, 3);
    EXPECT_EQ(count(e, l3), 2700u * 40u);
    const Lattice l2(box({0, 0, 0}, {0.8, 0.8, 0.6}), dp, 2, 2, 0.3);
    EXPECT_EQ(count(e, l2), 2700u);
    // Rotated triangle (not aligned): within the perimeter strip of half-width sqrt(2) dp/2.
    const std::vector<Point> t{{0.1, 0.13, 0}, {0.73, 0.21, 0}, {0.35, 0.69, 0}};
    const ExtrudedPolygonShape tri(t, {0, 0, 1});
    double perimeter = 0;
    for (int i = 0; i < 3; ++i)
    {
        perimeter += (t[std::size_t((i + 1) % 3)] - t[std::size_t(i)]).norm();
    }
    const Lattice lt(box({0, 0, 0}, {1, 1, 1}), dp, 2, 2, 0.5);
    EXPECT_NEAR(double(count(tri, lt)) * dp * dp, tri.area(),
                perimeter * std::sqrt(2.0) * dp + pi * dp * dp / 2);
    EXPECT_THROW(ExtrudedPolygonShape({{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}}, {0, 0, 1}), FatalError);
}

TEST(PrimitiveShapes, DistanceToSurface)
{
    const BoxShape b({0, 0, 0}, {1, 2, 3});
    EXPECT_DOUBLE_EQ(b.distanceToSurface({0.5, 1, 1.5}), 0.5);
    EXPECT_DOUBLE_EQ(b.distanceToSurface({2, 3, 1}), std::sqrt(2.0));
    const CylinderShape c({0, 0, 0}, {0, 0, 1}, 0.5);
    EXPECT_DOUBLE_EQ(c.distanceToSurface({0.1, 0, 0.5}), 0.4);
    EXPECT_DOUBLE_EQ(c.distanceToSurface({0, 0, 0.05}), 0.05);
    EXPECT_DOUBLE_EQ(c.distanceToSurface({0.8, 0, 1.4}), 0.5);
    EXPECT_THROW(SphereShape({0, 0, 0}, -1), FatalError);
    EXPECT_THROW(BoxShape({0, 0, 0}, {1, -1, 1}), FatalError);
}
