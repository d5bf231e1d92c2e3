#pragma once
// A half-space: the points x with (x - point) . normal <= 0, i.e. the side the normal points away
// from (the normal is the outward normal of the solid, as on a mesh boundary face).

#include "shapes/Shape.H"

namespace scour::geometry
{

class HalfSpaceShape : public Shape
{
public:
    // FatalError if the normal is zero.
    HalfSpaceShape(const Point& point, const Point& normal);
    std::string type() const override { return "halfSpace"; }
    bool contains(const Point& p) const override;
    double distanceToSurface(const Point& p) const override;
    BoundBox bounds() const override;

private:
    Point point_, normal_; // unit normal
};

} // namespace scour::geometry
