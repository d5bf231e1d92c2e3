#include "shapes/BoxShape.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <sstream>

namespace scour::geometry
{

BoxShape::BoxShape(const Point& min, const Point& max) : min_(min), max_(max)
{
    if (!(min.array() < max.array()).all())
    {
        std::ostringstream m;
        m << "box min (" << min.transpose() << ") is not below max (" << max.transpose()
          << ") along every axis";
        throw FatalError(m.str());
    }
}

bool BoxShape::contains(const Point& p) const
{
    return (p.array() >= min_.array()).all() && (p.array() <= max_.array()).all();
}

double BoxShape::distanceToSurface(const Point& p) const
{
    // Outside: distance to the box; inside: to the nearest face.
    const Eigen::Array3d below = (min_ - p).array().max(0.0);
    const Eigen::Array3d above = (p - max_).array().max(0.0);
    const double outside = (below + above).matrix().norm();
    if (outside > 0)
    {
        return outside;
    }
    const Eigen::Array3d toFaces = (p - min_).array().min((max_ - p).array());
    return toFaces.minCoeff();
}

} // namespace scour::geometry
