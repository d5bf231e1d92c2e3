#include "shapes/HalfSpaceShape.H"

#include "errors/FatalError.H"

#include <cmath>

namespace scour::geometry
{

HalfSpaceShape::HalfSpaceShape(const Point& point, const Point& normal) : point_(point)
{
    const double n = normal.norm();
    if (!(n > 0))
    {
        throw FatalError("halfSpace normal is zero");
    }
    normal_ = normal / n;
}

bool HalfSpaceShape::contains(const Point& p) const
{
    return (p - point_).dot(normal_) <= 0;
}

double HalfSpaceShape::distanceToSurface(const Point& p) const
{
    return std::abs((p - point_).dot(normal_));
}

BoundBox HalfSpaceShape::bounds() const
{
    // Bounded only along an axis the normal is parallel to.
    const double big = 1e300;
    BoundBox b{Point::Constant(-big), Point::Constant(big)};
    for (int a = 0; a < 3; ++a)
    {
        if (std::abs(std::abs(normal_[a]) - 1) < 1e-12)
        {
            if (normal_[a] > 0)
            {
                b.max[a] = point_[a];
            }
            else
            {
                b.min[a] = point_[a];
            }
        }
    }
    return b;
}

} // namespace scour::geometry
