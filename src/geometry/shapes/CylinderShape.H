#pragma once
// A finite circular cylinder: the points within radius of the segment p1-p2, between the end
// planes through p1 and p2 normal to the axis (setFields' cylinderToCell).

#include "shapes/Shape.H"

namespace scour::geometry
{

class CylinderShape : public Shape
{
public:
    // FatalError unless radius > 0 and p1 != p2.
    CylinderShape(const Point& p1, const Point& p2, double radius);
    std::string type() const override { return "cylinder"; }
    bool contains(const Point& p) const override;
    double distanceToSurface(const Point& p) const override;
    BoundBox bounds() const override;

private:
    Point p1_, p2_, axis_; // axis_: unit vector p1 -> p2
    double length_, radius_;
};

} // namespace scour::geometry
