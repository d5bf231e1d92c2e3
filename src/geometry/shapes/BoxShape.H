#pragma once
// An axis-aligned box [min, max] (setFields' boxToCell).

#include "shapes/Shape.H"

namespace scour::geometry
{

class BoxShape : public Shape
{
public:
    // FatalError unless min < max along every axis.
    BoxShape(const Point& min, const Point& max);
    std::string type() const override { return "box"; }
    bool contains(const Point& p) const override;
    double distanceToSurface(const Point& p) const override;
    BoundBox bounds() const override { return {min_, max_}; }

private:
    Point min_, max_;
};

} // namespace scour::geometry
