#include "shapes/CylinderShape.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>

namespace scour::geometry
{

CylinderShape::CylinderShape(const Point& p1, const Point& p2, double radius)
    : p1_(p1), p2_(p2), length_((p2 - p1).norm()), radius_(radius)
{
    if (!(radius > 0))
    {
        throw FatalError("cylinder radius " + std::to_string(radius) + " is not > 0");
    }
    if (!(length_ > 0))
    {
        throw FatalError("cylinder p1 and p2 coincide");
    }
    axis_ = (p2 - p1) / length_;
}

bool CylinderShape::contains(const Point& p) const
{
    const double s = (p - p1_).dot(axis_);
    if (s < 0 || s > length_)
    {
        return false;
    }
    return (p - p1_ - s * axis_).squaredNorm() <= radius_ * radius_;
}

double CylinderShape::distanceToSurface(const Point& p) const
{
    // In the (axial s, radial r) half-plane the cylinder is the rectangle [0, L] x [0, R].
    const double s = (p - p1_).dot(axis_);
    const double r = (p - p1_ - s * axis_).norm();
    const double ds = std::max(-s, s - length_); // > 0 beyond an end plane
    const double dr = r - radius_;               // > 0 outside the mantle
    if (ds <= 0 && dr <= 0)
    {
        return std::min(-ds, -dr);
    }
    return std::hypot(std::max(ds, 0.0), std::max(dr, 0.0));
}

BoundBox CylinderShape::bounds() const
{
    // Extent of a disc of radius R normal to a along axis i: R sqrt(1 - a_i^2).
    Point e;
    for (int i = 0; i < 3; ++i)
    {
        e[i] = radius_ * std::sqrt(std::max(0.0, 1 - axis_[i] * axis_[i]));
    }
    return {p1_.cwiseMin(p2_) - e, p1_.cwiseMax(p2_) + e};
}

} // namespace scour::geometry
