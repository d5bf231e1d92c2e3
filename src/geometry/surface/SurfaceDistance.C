#include "surface/SurfaceDistance.H"

#include "errors/FatalError.H"

#ifdef SCOUR_HAVE_VTK
#include <vtkCellArray.h>
#include <vtkCellLocator.h>
#include <vtkGenericCell.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#endif

#include <cmath>
#include <mutex>

namespace scour::geometry
{

#ifndef SCOUR_HAVE_VTK
// A build without VTK has no locator: the constructor says so (nothing else can be reached).
struct SurfaceDistance::Impl
{
};

SurfaceDistance::SurfaceDistance(const TriangleSurface& surface)
{
    throw FatalError("the distance to surface " + surface.name() +
                     " (vtkCellLocator) needs VTK, and this ScourSPH was built without it (VTK "
                     "not found or SCOUR_ENABLE_VTK=OFF at configure time): rebuild with VTK "
                     "(Debian: libvtk9-dev)");
}

SurfaceDistance::~SurfaceDistance() = default;

SurfaceDistance::Nearest SurfaceDistance::nearest(const Point&) const
{
    return {};
}

SurfaceDistance::Nearest SurfaceDistance::nearestWithin(const Point&, double) const
{
    return {};
}
#else
struct SurfaceDistance::Impl
{
    vtkSmartPointer<vtkPolyData> poly;
    vtkSmartPointer<vtkCellLocator> locator;
    vtkSmartPointer<vtkGenericCell> cell;
    std::mutex mutex;
};

SurfaceDistance::SurfaceDistance(const TriangleSurface& surface) : impl_(std::make_unique<Impl>())
{
    auto pts = vtkSmartPointer<vtkPoints>::New();
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(vtkIdType(surface.points().size()));
    for (std::size_t i = 0; i < surface.points().size(); ++i)
    {
        pts->SetPoint(vtkIdType(i), surface.points()[i].data());
    }
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& t : surface.triangles())
    {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        cells->InsertNextCell(3, ids);
    }
    impl_->poly = vtkSmartPointer<vtkPolyData>::New();
    impl_->poly->SetPoints(pts);
    impl_->poly->SetPolys(cells);
    impl_->locator = vtkSmartPointer<vtkCellLocator>::New();
    impl_->locator->SetDataSet(impl_->poly);
    impl_->locator->BuildLocator();
    impl_->cell = vtkSmartPointer<vtkGenericCell>::New();
}

SurfaceDistance::~SurfaceDistance() = default;

SurfaceDistance::Nearest SurfaceDistance::nearest(const Point& p) const
{
    std::lock_guard<std::mutex> lock(impl_->mutex);
    Nearest n;
    double x[3] = {p.x(), p.y(), p.z()};
    vtkIdType cellId = -1;
    int subId = 0;
    double d2 = 0;
    impl_->locator->FindClosestPoint(x, n.point.data(), impl_->cell, cellId, subId, d2);
    n.triangle = long(cellId);
    n.distance = std::sqrt(d2);
    return n;
}

SurfaceDistance::Nearest SurfaceDistance::nearestWithin(const Point& p, double radius) const
{
    std::lock_guard<std::mutex> lock(impl_->mutex);
    Nearest n;
    double x[3] = {p.x(), p.y(), p.z()};
    vtkIdType cellId = -1;
    int subId = 0;
    double d2 = 0;
    const vtkIdType found = impl_->locator->FindClosestPointWithinRadius(
        x, radius, n.point.data(), impl_->cell, cellId, subId, d2);
    if (found == 0)
    {
        n.triangle = -1;
        return n;
    }
    n.triangle = long(cellId);
    n.distance = std::sqrt(d2);
    return n;
}
#endif

} // namespace scour::geometry
