#pragma once
// A right prism: a simple (not self-intersecting) polygon, whose vertices lie in a plane normal
// to the extrusion vector, swept along that vector: { v + t e : v in the polygon, 0 <= t <= 1 }.
// In 2-D cases this is the general region of the lattice plane (extrude across the thickness).

#include "shapes/Shape.H"

#include <vector>

namespace scour::geometry
{

class ExtrudedPolygonShape : public Shape
{
public:
    // FatalError for fewer than 3 vertices, a zero extrusion vector, vertices off the plane
    // through the first one normal to it (beyond 1e-9 of the polygon size), or a zero area.
    ExtrudedPolygonShape(const std::vector<Point>& vertices, const Point& extrusion);
    std::string type() const override { return "extrudedPolygon"; }
    bool contains(const Point& p) const override;
    double distanceToSurface(const Point& p) const override;
    BoundBox bounds() const override { return bounds_; }

    // The polygon's area (in its plane) and the prism's length |e|.
    double area() const { return area_; }
    double length() const { return length_; }

private:
    // 2-D coordinates in the polygon plane and the axial coordinate t |e|.
    Eigen::Vector2d planar(const Point& p) const;
    bool insidePolygon(const Eigen::Vector2d& q) const;
    double distanceToEdges(const Eigen::Vector2d& q) const;

    Point origin_, axis_, u_, w_; // axis_: unit extrusion direction; u_, w_: in-plane basis
    double length_ = 0, area_ = 0;
    std::vector<Eigen::Vector2d> polygon_;
    BoundBox bounds_;
};

} // namespace scour::geometry
