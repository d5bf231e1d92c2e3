#pragma once
// A region of space the pre-processor fills or lines with wall particles: an inside test (the
// closed set: points on the surface are inside) and the distance to the surface, used for the
// wall layers (N layers at spacing dp are the lattice points within N dp of the surface).

#include "lattice/Lattice.H"

#include <memory>
#include <string>
#include <vector>

namespace scour::geometry
{

class Shape
{
public:
    virtual ~Shape() = default;

    // "box", "cylinder", "sphere", "halfSpace", "extrudedPolygon", "surface", ...
    virtual std::string type() const = 0;
    virtual bool contains(const Point& p) const = 0;
    // Unsigned distance from p to the shape's surface.
    virtual double distanceToSurface(const Point& p) const = 0;
    // The bounding box (unbounded shapes: +-1e300 along the open directions).
    virtual BoundBox bounds() const = 0;

    // contains() at every lattice point (1 inside, 0 outside); shapes with a faster whole-lattice
    // algorithm (surfaces: scan lines) override it.
    virtual std::vector<char> classify(const Lattice& lattice) const;
};

using ShapePtr = std::unique_ptr<Shape>;

} // namespace scour::geometry
