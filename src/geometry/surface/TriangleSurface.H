#pragma once
// A triangulated surface (an STL or OBJ file read with VTK, or the wall patches of a polyMesh)
// and the checks that decide whether it bounds a solid: watertight (every edge shared by exactly
// two triangles: no boundary edges, i.e. holes, and no non-manifold edges, counted with
// vtkFeatureEdges), consistently oriented (the two triangles of an edge traverse it in opposite
// directions) and oriented outwards (positive enclosed volume, sum of v0.(v1 x v2)/6 over the
// triangles: the divergence theorem).

#include "lattice/Lattice.H"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace scour::geometry
{

// A loop of boundary edges: where a hole is.
struct SurfaceHole
{
    std::size_t edges = 0;
    Point centre{0, 0, 0}; // mean of the edge mid-points
    BoundBox bounds;
};

struct SurfaceCheck
{
    std::size_t points = 0;
    std::size_t triangles = 0;
    std::size_t boundaryEdges = 0;     // edges of one triangle only (vtkFeatureEdges)
    std::size_t nonManifoldEdges = 0;  // edges of three or more triangles (vtkFeatureEdges)
    std::size_t inconsistentEdges = 0; // edges traversed twice in the same direction
    std::vector<SurfaceHole> holes;    // connected loops of boundary edges
    double signedVolume = 0;           // > 0: outward normals

    bool watertight() const { return boundaryEdges == 0 && nonManifoldEdges == 0; }
    bool consistent() const { return inconsistentEdges == 0; }
    // Consistent, closed, and enclosing a negative volume: every normal points inwards.
    bool inverted() const { return watertight() && consistent() && signedVolume < 0; }
    // One paragraph for the log and error messages: counts, then each hole's centre and extent.
    std::string describe() const;
};

// False in a build without VTK (VTK not found or SCOUR_ENABLE_VTK=OFF at configure time):
// TriangleSurface::read, TriangleSurface::check and SurfaceDistance then raise a FatalError
// that says so (the rest works without VTK).
bool surfacesSupported();

class TriangleSurface
{
public:
    using Triangle = std::array<int, 3>;

    TriangleSurface() = default;
    TriangleSurface(std::vector<Point> points, std::vector<Triangle> triangles, std::string name);

    // Reads an .stl (ascii or binary, vtkSTLReader) or .obj (vtkOBJReader) file; coincident
    // points are merged (vtkCleanPolyData, tolerance 0) and polygons triangulated
    // (vtkTriangleFilter).  FatalError for another extension, an unreadable file or no triangle.
    static TriangleSurface read(const std::filesystem::path& file);

    const std::string& name() const { return name_; }
    const std::vector<Point>& points() const { return points_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    BoundBox bounds() const;

    SurfaceCheck check() const;
    // Reverses every triangle (turns inverted normals outwards).
    void flip();

private:
    std::string name_;
    std::vector<Point> points_;
    std::vector<Triangle> triangles_;
};

} // namespace scour::geometry
