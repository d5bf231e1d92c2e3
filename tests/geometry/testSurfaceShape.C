// Closed surfaces written with VTK (vtkSphereSource / vtkCubeSource, triangulated, vtkSTLWriter;
// an OBJ written by hand), read back by TriangleSurface::read and filled on the lattice.
//
// Tolerances:
//  * cube with faces on lattice-cube boundaries: every lattice line crosses the faces exactly
//    through their diagonal edges (the degenerate case of ray casting), and the count must
//    still be exact;
//  * polyhedral sphere: |N dp^3 - V| <= the volume of the shell between r_in - delta and
//    R + delta (delta = sqrt(3) dp/2, r_in the smallest distance from the centre to a face
//    plane, R the vertex radius): every lattice cube the surface cuts lies in it (see
//    testPrimitiveShapes.C); V is the polyhedron's volume from vtkMassProperties;
//  * lengths and volumes read back: STL stores float32 coordinates and vtkOBJReader reads into
//    float32, so coordinates of order 0.5 are exact to 0.5 * 2^-24 = 3e-8: lengths to 1e-7,
//    volumes of order 0.01 (three such factors) to 1e-8.

#include "errors/FatalError.H"
#include "surface/PatchSurface.H"
#include "surface/SurfaceShape.H"
#include "surface/TriangleSurface.H"

#include <vtkCubeSource.h>
#include <vtkMassProperties.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace scour;
using namespace scour::geometry;
namespace fs = std::filesystem;

namespace
{

const double pi = std::acos(-1.0);

fs::path tempDir()
{
    const fs::path d =
        fs::temp_directory_path() /
        ("scourSurface_" +
         std::to_string(::testing::UnitTest::GetInstance()->current_test_info()->line()) + "_" +
         std::to_string(getpid()));
    fs::create_directories(d);
    return d;
}

vtkSmartPointer<vtkPolyData> triangulate(vtkAlgorithm* source)
{
    auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
    tri->SetInputConnection(source->GetOutputPort());
    tri->Update();
    vtkSmartPointer<vtkPolyData> out = tri->GetOutput();
    return out;
}

void writeStl(vtkPolyData* poly, const fs::path& file)
{
    auto w = vtkSmartPointer<vtkSTLWriter>::New();
    w->SetInputData(poly);
    w->SetFileName(file.string().c_str());
    w->SetFileTypeToBinary();
    ASSERT_EQ(w->Write(), 1);
}

vtkSmartPointer<vtkPolyData> sphere(const Point& c, double r, int res)
{
    auto s = vtkSmartPointer<vtkSphereSource>::New();
    s->SetCenter(c.x(), c.y(), c.z());
    s->SetRadius(r);
    s->SetThetaResolution(res);
    s->SetPhiResolution(res);
    return triangulate(s);
}

vtkSmartPointer<vtkPolyData> cube(const Point& lo, const Point& hi)
{
    auto s = vtkSmartPointer<vtkCubeSource>::New();
    s->SetBounds(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
    return triangulate(s);
}

std::size_t count(const std::vector<char>& inside)
{
    std::size_t n = 0;
    for (char c : inside)
    {
        n += c ? 1 : 0;
    }
    return n;
}

BoundBox box(const Point& lo, const Point& hi)
{
    return {lo, hi};
}

} // namespace

TEST(SurfaceShape, CubeFillsExactlyThroughDegenerateEdges)
{
    const fs::path f = tempDir() / "cube.stl";
    writeStl(cube({0.1, 0.2, 0.1}, {0.4, 0.4, 0.35}), f);
    TriangleSurface s = TriangleSurface::read(f);
    EXPECT_EQ(s.triangles().size(), 12u);
    const SurfaceCheck c = s.check();
    EXPECT_TRUE(c.watertight()) << c.describe();
    EXPECT_TRUE(c.consistent());
    EXPECT_FALSE(c.inverted());
    EXPECT_NEAR(c.signedVolume, 0.3 * 0.2 * 0.25, 1e-8);
    const SurfaceShape shape(std::move(s));
    const double dp = 0.01;
    const Lattice l(box({0, 0, 0}, {0.5, 0.5, 0.5}), dp, 3);
    EXPECT_EQ(count(shape.classify(l)), 30u * 20u * 25u);
    // Every single ray agrees on its own too (no double-counted edge).
    for (int axis = 0; axis < 3; ++axis)
    {
        EXPECT_TRUE(shape.rayParity({0.255, 0.305, 0.225}, axis)) << axis;
        EXPECT_FALSE(shape.rayParity({0.455, 0.305, 0.225}, axis)) << axis;
    }
    // 2-D section at z = 0.2: a 0.3 x 0.2 rectangle.
    const Lattice l2(box({0, 0, 0}, {0.5, 0.5, 0.5}), dp, 2, 2, 0.2);
    EXPECT_EQ(count(shape.classify(l2)), 30u * 20u);
}

TEST(SurfaceShape, SphereFillsToTheAnalyticVolume)
{
    const Point centre(0.5013, 0.4987, 0.503);
    const double R = 0.3;
    vtkSmartPointer<vtkPolyData> poly = sphere(centre, R, 48);
    auto mass = vtkSmartPointer<vtkMassProperties>::New();
    mass->SetInputData(poly);
    mass->Update();
    const double volume = mass->GetVolume();
    const fs::path f = tempDir() / "sphere.stl";
    writeStl(poly, f);
    TriangleSurface s = TriangleSurface::read(f);
    const SurfaceCheck c = s.check();
    ASSERT_TRUE(c.watertight()) << c.describe();
    EXPECT_NEAR(c.signedVolume, volume, 1e-8);
    double rIn = R;
    for (const auto& t : s.triangles())
    {
        const Point& a = s.points()[std::size_t(t[0])];
        const Point n = (s.points()[std::size_t(t[1])] - a)
                            .cross(s.points()[std::size_t(t[2])] - a)
                            .normalized();
        rIn = std::min(rIn, std::abs(n.dot(a - centre)));
    }
    const SurfaceShape shape(std::move(s));
    const double dp = 0.02;
    const Lattice l(box({0, 0, 0}, {1, 1, 1}), dp, 3);
    const std::vector<char> inside = shape.classify(l);
    const double delta = std::sqrt(3.0) * dp / 2;
    const double shell = 4 * pi / 3 * (std::pow(R + delta, 3) - std::pow(rIn - delta, 3));
    EXPECT_NEAR(double(count(inside)) * dp * dp * dp, volume, shell);
    // The scan-line fill agrees with the point test everywhere it is tested.
    for (std::size_t i = 0; i < l.size(); i += 97)
    {
        EXPECT_EQ(bool(inside[i]), shape.contains(l.point(i))) << l.point(i).transpose();
    }
    // And no point is inside but further than R from the centre, or outside but within rIn.
    for (std::size_t i = 0; i < l.size(); ++i)
    {
        const double r = (l.point(i) - centre).norm();
        if (inside[i])
        {
            ASSERT_LE(r, R);
        }
        else
        {
            ASSERT_GE(r, rIn);
        }
    }
}

TEST(SurfaceShape, HoleIsReportedWithItsLocation)
{
    const Point centre(0.5, 0.5, 0.5);
    vtkSmartPointer<vtkPolyData> poly = sphere(centre, 0.3, 24);
    const fs::path f = tempDir() / "holed.stl";
    writeStl(poly, f);
    TriangleSurface closed = TriangleSurface::read(f);
    // Remove the triangles whose centroid is near the top pole (z > 0.78): one hole there.
    std::vector<TriangleSurface::Triangle> kept;
    std::size_t removed = 0;
    for (const auto& t : closed.triangles())
    {
        const Point g = (closed.points()[std::size_t(t[0])] + closed.points()[std::size_t(t[1])] +
                         closed.points()[std::size_t(t[2])]) /
                        3;
        if (g.z() > 0.78)
        {
            ++removed;
            continue;
        }
        kept.push_back(t);
    }
    ASSERT_GT(removed, 0u);
    const TriangleSurface holed(closed.points(), kept, "holed");
    const SurfaceCheck c = holed.check();
    EXPECT_FALSE(c.watertight());
    EXPECT_GT(c.boundaryEdges, 0u);
    EXPECT_EQ(c.nonManifoldEdges, 0u);
    ASSERT_EQ(c.holes.size(), 1u);
    // The hole is the rim of the removed cap: centred on the z axis of the sphere, at z ~ 0.78.
    EXPECT_NEAR(c.holes[0].centre.x(), 0.5, 1e-7);
    EXPECT_NEAR(c.holes[0].centre.y(), 0.5, 1e-7);
    EXPECT_GT(c.holes[0].centre.z(), 0.75);
    EXPECT_LT(c.holes[0].bounds.max.z(), 0.8 + 1e-7);
    EXPECT_NE(c.describe().find("hole 0"), std::string::npos);
    // The shape refuses it, and says where the hole is.
    try
    {
        SurfaceShape shape(holed);
        FAIL() << "a surface with a hole was accepted";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(e.message().find("not watertight"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("hole 0"), std::string::npos) << e.message();
    }
}

TEST(SurfaceShape, InvertedAndInconsistentNormals)
{
    const fs::path f = tempDir() / "cube.stl";
    writeStl(cube({0.1, 0.1, 0.1}, {0.3, 0.3, 0.3}), f);
    TriangleSurface s = TriangleSurface::read(f);
    TriangleSurface inverted = s;
    inverted.flip();
    const SurfaceCheck ci = inverted.check();
    EXPECT_TRUE(ci.watertight());
    EXPECT_TRUE(ci.consistent());
    EXPECT_TRUE(ci.inverted());
    EXPECT_NEAR(ci.signedVolume, -0.008, 1e-8);
    // One triangle flipped: its three edges are traversed twice in the same direction.
    std::vector<TriangleSurface::Triangle> t = s.triangles();
    std::swap(t[0][1], t[0][2]);
    const SurfaceCheck cm = TriangleSurface(s.points(), t, "mixed").check();
    EXPECT_EQ(cm.inconsistentEdges, 3u);
    EXPECT_FALSE(cm.inverted());
    // The inside test does not depend on the orientation: the same count for all three.
    const Lattice l(box({0, 0, 0}, {0.4, 0.4, 0.4}), 0.01, 3);
    const std::size_t expected = 20u * 20u * 20u;
    EXPECT_EQ(count(SurfaceShape(s).classify(l)), expected);
    EXPECT_EQ(count(SurfaceShape(inverted).classify(l)), expected);
    EXPECT_EQ(count(SurfaceShape(TriangleSurface(s.points(), t, "mixed")).classify(l)), expected);
}

TEST(SurfaceShape, ObjWithQuadsAndDistance)
{
    const fs::path f = tempDir() / "box.obj";
    {
        std::ofstream o(f);
        o << "# unit box scaled\n";
        const double x0 = 0.1, x1 = 0.5, y0 = 0.1, y1 = 0.3, z0 = 0.2, z1 = 0.3;
        o << "v " << x0 << " " << y0 << " " << z0 << "\nv " << x1 << " " << y0 << " " << z0
          << "\nv " << x1 << " " << y1 << " " << z0 << "\nv " << x0 << " " << y1 << " " << z0
          << "\nv " << x0 << " " << y0 << " " << z1 << "\nv " << x1 << " " << y0 << " " << z1
          << "\nv " << x1 << " " << y1 << " " << z1 << "\nv " << x0 << " " << y1 << " " << z1
          << "\n";
        o << "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    }
    TriangleSurface s = TriangleSurface::read(f);
    EXPECT_EQ(s.triangles().size(), 12u);
    const SurfaceCheck c = s.check();
    EXPECT_TRUE(c.watertight()) << c.describe();
    EXPECT_TRUE(c.consistent());
    EXPECT_NEAR(c.signedVolume, 0.4 * 0.2 * 0.1, 1e-8);
    const SurfaceShape shape(std::move(s));
    const Lattice l(box({0, 0, 0}, {0.6, 0.4, 0.4}), 0.01, 3);
    EXPECT_EQ(count(shape.classify(l)), 40u * 20u * 10u);
    EXPECT_NEAR(shape.distanceToSurface({0.3, 0.2, 0.26}), 0.04, 1e-7);
    EXPECT_NEAR(shape.distanceToSurface({0.3, 0.2, 0.5}), 0.2, 1e-7);
    EXPECT_THROW(TriangleSurface::read(tempDir() / "missing.stl"), FatalError);
    std::ofstream(tempDir() / "box.ply") << "ply\n";
    EXPECT_THROW(TriangleSurface::read(tempDir() / "box.ply"), FatalError);
}
