#pragma once
// Nearest point of a triangulated surface to a query point, with VTK's vtkCellLocator (an
// octree of the triangles).  Queries are serialised by a mutex: vtkCellLocator keeps per-query
// scratch state, so concurrent queries on one locator are not safe.

#include "surface/TriangleSurface.H"

#include <memory>

namespace scour::geometry
{

class SurfaceDistance
{
public:
    explicit SurfaceDistance(const TriangleSurface& surface);
    ~SurfaceDistance();
    SurfaceDistance(const SurfaceDistance&) = delete;
    SurfaceDistance& operator=(const SurfaceDistance&) = delete;

    struct Nearest
    {
        Point point{0, 0, 0};
        double distance = 0;
        long triangle = -1; // -1: none within the radius
    };
    // The nearest surface point to p.
    Nearest nearest(const Point& p) const;
    // The same when it is within "radius" (triangle -1 otherwise).
    Nearest nearestWithin(const Point& p, double radius) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace scour::geometry
