#include "surface/TriangleSurface.H"

#include "errors/FatalError.H"

#ifdef SCOUR_HAVE_VTK
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkFeatureEdges.h>
#include <vtkIdList.h>
#include <vtkOBJReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#endif

#include <algorithm>
#include <cctype>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

namespace scour::geometry
{

namespace
{

#ifdef SCOUR_HAVE_VTK
vtkSmartPointer<vtkPolyData> toPolyData(const std::vector<Point>& points,
                                        const std::vector<TriangleSurface::Triangle>& tris)
{
    auto pts = vtkSmartPointer<vtkPoints>::New();
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(vtkIdType(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        pts->SetPoint(vtkIdType(i), points[i].data());
    }
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& t : tris)
    {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        cells->InsertNextCell(3, ids);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(pts);
    poly->SetPolys(cells);
    return poly;
}

// The edges vtkFeatureEdges extracts with only the boundary or only the non-manifold kind on.
vtkSmartPointer<vtkPolyData> featureEdges(vtkPolyData* poly, bool boundary)
{
    auto fe = vtkSmartPointer<vtkFeatureEdges>::New();
    fe->SetInputData(poly);
    fe->FeatureEdgesOff();
    fe->ManifoldEdgesOff();
    fe->SetBoundaryEdges(boundary);
    fe->SetNonManifoldEdges(!boundary);
    fe->ColoringOff();
    fe->Update();
    vtkSmartPointer<vtkPolyData> out = fe->GetOutput();
    return out;
}

int findRoot(std::vector<int>& parent, int i)
{
    while (parent[std::size_t(i)] != i)
    {
        parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
        i = parent[std::size_t(i)];
    }
    return i;
}

std::string lowerExtension(const std::filesystem::path& file)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}
#else
// The FatalError of the steps that need VTK in a build without it.
[[noreturn]] void needsVtk(const std::string& what)
{
    throw FatalError(what + " needs VTK, and this ScourSPH was built without it (VTK not found or "
                            "SCOUR_ENABLE_VTK=OFF at configure time): describe the geometry "
                            "with the primitive shapes (box, cylinder, sphere, halfSpace, "
                            "extrudedPolygon), or rebuild with VTK (Debian: libvtk9-dev)");
}
#endif

} // namespace

bool surfacesSupported()
{
#ifdef SCOUR_HAVE_VTK
    return true;
#else
    return false;
#endif
}

TriangleSurface::TriangleSurface(std::vector<Point> points, std::vector<Triangle> triangles,
                                 std::string name)
    : name_(std::move(name)), points_(std::move(points)), triangles_(std::move(triangles))
{
    for (const Triangle& t : triangles_)
    {
        for (int v : t)
        {
            if (v < 0 || std::size_t(v) >= points_.size())
            {
                throw FatalError("surface " + name_ + ": triangle vertex " + std::to_string(v) +
                                 " out of range");
            }
        }
    }
}

TriangleSurface TriangleSurface::read(const std::filesystem::path& file)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
    {
        throw FatalError("cannot read surface file \"" + file.string() + "\": no such file");
    }
#ifndef SCOUR_HAVE_VTK
    needsVtk("reading the surface file \"" + file.string() + "\"");
#else
    const std::string ext = lowerExtension(file);
    vtkSmartPointer<vtkPolyData> raw;
    if (ext == ".stl")
    {
        auto reader = vtkSmartPointer<vtkSTLReader>::New();
        reader->SetFileName(file.string().c_str());
        reader->MergingOn();
        reader->Update();
        raw = reader->GetOutput();
    }
    else if (ext == ".obj")
    {
        auto reader = vtkSmartPointer<vtkOBJReader>::New();
        reader->SetFileName(file.string().c_str());
        reader->Update();
        raw = reader->GetOutput();
    }
    else
    {
        throw FatalError("surface file \"" + file.string() +
                         "\": unknown format (the extension must be .stl or .obj)");
    }
    auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
    clean->SetInputData(raw);
    clean->SetTolerance(0.0);
    clean->PointMergingOn();
    auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
    tri->SetInputConnection(clean->GetOutputPort());
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->Update();
    vtkPolyData* poly = tri->GetOutput();
    std::vector<Point> points(std::size_t(poly->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
    {
        poly->GetPoint(i, points[std::size_t(i)].data());
    }
    std::vector<Triangle> tris;
    tris.reserve(std::size_t(poly->GetNumberOfPolys()));
    auto ids = vtkSmartPointer<vtkIdList>::New();
    vtkCellArray* polys = poly->GetPolys();
    polys->InitTraversal();
    while (polys->GetNextCell(ids))
    {
        if (ids->GetNumberOfIds() == 3)
        {
            tris.push_back({int(ids->GetId(0)), int(ids->GetId(1)), int(ids->GetId(2))});
        }
    }
    if (tris.empty())
    {
        throw FatalError("surface file \"" + file.string() + "\" has no triangles (unreadable?)");
    }
    return TriangleSurface(std::move(points), std::move(tris), file.string());
#endif
}

BoundBox TriangleSurface::bounds() const
{
    BoundBox b{Point::Constant(std::numeric_limits<double>::max()),
               Point::Constant(-std::numeric_limits<double>::max())};
    for (const Point& p : points_)
    {
        b.min = b.min.cwiseMin(p);
        b.max = b.max.cwiseMax(p);
    }
    return b;
}

void TriangleSurface::flip()
{
    for (Triangle& t : triangles_)
    {
        std::swap(t[1], t[2]);
    }
}

SurfaceCheck TriangleSurface::check() const
{
#ifndef SCOUR_HAVE_VTK
    needsVtk("checking surface " + name_ + " (vtkFeatureEdges)");
#else
    SurfaceCheck c;
    c.points = points_.size();
    c.triangles = triangles_.size();
    vtkSmartPointer<vtkPolyData> poly = toPolyData(points_, triangles_);

    vtkSmartPointer<vtkPolyData> nonManifold = featureEdges(poly, false);
    c.nonManifoldEdges = std::size_t(nonManifold->GetNumberOfLines());

    vtkSmartPointer<vtkPolyData> boundary = featureEdges(poly, true);
    c.boundaryEdges = std::size_t(boundary->GetNumberOfLines());
    if (c.boundaryEdges > 0)
    {
        // Group the boundary edges into connected loops (union-find on their end points).
        const int np = int(boundary->GetNumberOfPoints());
        std::vector<int> parent(static_cast<std::size_t>(np));
        std::iota(parent.begin(), parent.end(), 0);
        std::vector<std::array<vtkIdType, 2>> edges;
        auto ids = vtkSmartPointer<vtkIdList>::New();
        vtkCellArray* lines = boundary->GetLines();
        lines->InitTraversal();
        while (lines->GetNextCell(ids))
        {
            for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k)
            {
                const vtkIdType a = ids->GetId(k), b = ids->GetId(k + 1);
                edges.push_back({a, b});
                parent[std::size_t(findRoot(parent, int(a)))] = findRoot(parent, int(b));
            }
        }
        std::map<int, std::size_t> loopOf;
        for (const auto& e : edges)
        {
            const int root = findRoot(parent, int(e[0]));
            auto it = loopOf.find(root);
            if (it == loopOf.end())
            {
                it = loopOf.emplace(root, c.holes.size()).first;
                SurfaceHole h;
                h.bounds = {Point::Constant(std::numeric_limits<double>::max()),
                            Point::Constant(-std::numeric_limits<double>::max())};
                c.holes.push_back(h);
            }
            SurfaceHole& h = c.holes[it->second];
            Point a, b;
            boundary->GetPoint(e[0], a.data());
            boundary->GetPoint(e[1], b.data());
            h.centre += 0.5 * (a + b);
            h.bounds.min = h.bounds.min.cwiseMin(a).cwiseMin(b);
            h.bounds.max = h.bounds.max.cwiseMax(a).cwiseMax(b);
            ++h.edges;
        }
        for (SurfaceHole& h : c.holes)
        {
            h.centre /= double(h.edges);
        }
    }

    // Orientation: the two triangles of a manifold edge traverse it in opposite directions.
    std::map<std::pair<int, int>, std::array<int, 2>> uses; // (lo, hi) -> {lo->hi, hi->lo}
    for (const Triangle& t : triangles_)
    {
        for (std::size_t k = 0; k < 3; ++k)
        {
            const int a = t[k], b = t[(k + 1) % 3];
            std::array<int, 2>& u = uses[{std::min(a, b), std::max(a, b)}];
            ++u[a < b ? 0 : 1];
        }
    }
    for (const auto& entry : uses)
    {
        const std::array<int, 2>& u = entry.second;
        if (u[0] + u[1] == 2 && (u[0] == 2 || u[1] == 2))
        {
            ++c.inconsistentEdges;
        }
    }

    // Enclosed volume by the divergence theorem, about the bounding-box centre (less rounding).
    const BoundBox b = bounds();
    const Point o = 0.5 * (b.min + b.max);
    double v6 = 0;
    for (const Triangle& t : triangles_)
    {
        const Point a = points_[std::size_t(t[0])] - o;
        const Point p = points_[std::size_t(t[1])] - o;
        const Point q = points_[std::size_t(t[2])] - o;
        v6 += a.dot(p.cross(q));
    }
    c.signedVolume = v6 / 6;
    return c;
#endif
}

std::string SurfaceCheck::describe() const
{
    std::ostringstream s;
    s << triangles << " triangles, " << points << " points; " << boundaryEdges
      << " boundary (open) edges, " << nonManifoldEdges << " non-manifold edges, "
      << inconsistentEdges << " edges with inconsistent orientation; enclosed volume "
      << signedVolume;
    if (!holes.empty())
    {
        s << "; " << holes.size() << (holes.size() == 1 ? " hole" : " holes") << ":";
        for (std::size_t i = 0; i < holes.size(); ++i)
        {
            const SurfaceHole& h = holes[i];
            s << "\n    hole " << i << ": " << h.edges << " edges around (" << h.centre.transpose()
              << "), bounding box (" << h.bounds.min.transpose() << ") ("
              << h.bounds.max.transpose() << ")";
        }
    }
    return s.str();
}

} // namespace scour::geometry
