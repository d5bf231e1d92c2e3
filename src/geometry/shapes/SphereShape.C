#include "shapes/SphereShape.H"

#include "errors/FatalError.H"

#include <cmath>

namespace scour::geometry
{

SphereShape::SphereShape(const Point& centre, double radius) : centre_(centre), radius_(radius)
{
    if (!(radius > 0))
    {
        throw FatalError("sphere radius " + std::to_string(radius) + " is not > 0");
    }
}

bool SphereShape::contains(const Point& p) const
{
    return (p - centre_).squaredNorm() <= radius_ * radius_;
}

double SphereShape::distanceToSurface(const Point& p) const
{
    return std::abs((p - centre_).norm() - radius_);
}

BoundBox SphereShape::bounds() const
{
    const Point r = Point::Constant(radius_);
    return {centre_ - r, centre_ + r};
}

} // namespace scour::geometry
