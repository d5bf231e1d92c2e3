#include "shapes/ExtrudedPolygonShape.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scour::geometry
{

ExtrudedPolygonShape::ExtrudedPolygonShape(const std::vector<Point>& vertices,
                                           const Point& extrusion)
{
    if (vertices.size() < 3)
    {
        throw FatalError("extrudedPolygon needs at least 3 points, got " +
                         std::to_string(vertices.size()));
    }
    length_ = extrusion.norm();
    if (!(length_ > 0))
    {
        throw FatalError("extrudedPolygon extrusion vector is zero");
    }
    origin_ = vertices.front();
    axis_ = extrusion / length_;
    // Any unit vector normal to the axis, and the third one completing a right-handed basis.
    const Point helper = std::abs(axis_.x()) < 0.9 ? Point::UnitX() : Point::UnitY();
    u_ = axis_.cross(helper).normalized();
    w_ = axis_.cross(u_);
    double size = 0;
    for (const Point& v : vertices)
    {
        size = std::max(size, (v - origin_).norm());
    }
    for (std::size_t i = 0; i < vertices.size(); ++i)
    {
        if (std::abs((vertices[i] - origin_).dot(axis_)) > 1e-9 * std::max(size, length_))
        {
            throw FatalError("extrudedPolygon point " + std::to_string(i) +
                             " is not in the plane through the first point normal to the "
                             "extrusion vector");
        }
        polygon_.push_back(planar(vertices[i]));
    }
    // Shoelace formula.
    double twiceArea = 0;
    for (std::size_t i = 0; i < polygon_.size(); ++i)
    {
        const Eigen::Vector2d& a = polygon_[i];
        const Eigen::Vector2d& b = polygon_[(i + 1) % polygon_.size()];
        twiceArea += a.x() * b.y() - b.x() * a.y();
    }
    area_ = 0.5 * std::abs(twiceArea);
    if (!(area_ > 0))
    {
        throw FatalError("extrudedPolygon has zero area");
    }
    bounds_.min = Point::Constant(std::numeric_limits<double>::max());
    bounds_.max = Point::Constant(-std::numeric_limits<double>::max());
    for (const Point& v : vertices)
    {
        bounds_.min = bounds_.min.cwiseMin(v).cwiseMin(v + extrusion);
        bounds_.max = bounds_.max.cwiseMax(v).cwiseMax(v + extrusion);
    }
}

Eigen::Vector2d ExtrudedPolygonShape::planar(const Point& p) const
{
    const Point d = p - origin_;
    return {d.dot(u_), d.dot(w_)};
}

bool ExtrudedPolygonShape::insidePolygon(const Eigen::Vector2d& q) const
{
    // Crossing number (even-odd rule) with half-open edges, plus points on an edge counted
    // inside (the shapes are closed sets).
    bool inside = false;
    const std::size_t n = polygon_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    {
        const Eigen::Vector2d& a = polygon_[i];
        const Eigen::Vector2d& b = polygon_[j];
        if ((a.y() > q.y()) != (b.y() > q.y()))
        {
            const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (q.x() < x)
            {
                inside = !inside;
            }
        }
    }
    return inside || distanceToEdges(q) <= 1e-12 * std::sqrt(area_);
}

double ExtrudedPolygonShape::distanceToEdges(const Eigen::Vector2d& q) const
{
    double best = std::numeric_limits<double>::max();
    const std::size_t n = polygon_.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const Eigen::Vector2d& a = polygon_[i];
        const Eigen::Vector2d& b = polygon_[(i + 1) % n];
        const Eigen::Vector2d ab = b - a;
        const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (q - a - t * ab).norm());
    }
    return best;
}

bool ExtrudedPolygonShape::contains(const Point& p) const
{
    const double s = (p - origin_).dot(axis_);
    return s >= 0 && s <= length_ && insidePolygon(planar(p));
}

double ExtrudedPolygonShape::distanceToSurface(const Point& p) const
{
    // As for a cylinder: the prism is (polygon) x [0, L]; combine the in-plane and the axial
    // signed distances.
    const double s = (p - origin_).dot(axis_);
    const Eigen::Vector2d q = planar(p);
    const double edge = distanceToEdges(q);
    const double dPlane = insidePolygon(q) ? -edge : edge; // < 0 inside the polygon
    const double dAxis = std::max(-s, s - length_);        // < 0 between the end planes
    if (dPlane <= 0 && dAxis <= 0)
    {
        return std::min(-dPlane, -dAxis);
    }
    return std::hypot(std::max(dPlane, 0.0), std::max(dAxis, 0.0));
}

} // namespace scour::geometry
