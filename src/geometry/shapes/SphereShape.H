#pragma once
// A ball |x - centre| <= radius (setFields' sphereToCell).

#include "shapes/Shape.H"

namespace scour::geometry
{

class SphereShape : public Shape
{
public:
    // FatalError unless radius > 0.
    SphereShape(const Point& centre, double radius);
    std::string type() const override { return "sphere"; }
    bool contains(const Point& p) const override;
    double distanceToSurface(const Point& p) const override;
    BoundBox bounds() const override;

private:
    Point centre_;
    double radius_;
};

} // namespace scour::geometry
