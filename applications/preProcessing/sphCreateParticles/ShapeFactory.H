#pragma once
// Shapes from particlesDict entries: "type" selects the shape and its keywords,
//   box             min (x y z); max (x y z);
//   cylinder        p1 (x y z); p2 (x y z); radius r;
//   sphere          centre (x y z); radius r;
//   halfSpace       point (x y z); normal (x y z);   the solid side is the one the normal
//                                                    points away from
//   extrudedPolygon points ((x y z) ...); extrusion (x y z);
//   stl | obj       file "constant/triSurface/x.stl";  (relative to the case folder)
// A shape's own errors (radius <= 0, a surface with holes, ...) become FatalIOErrors at the
// dictionary's line naming the offending keyword.

#include "dictionary/Dictionary.H"
#include "shapes/Shape.H"

#include <filesystem>
#include <string>
#include <vector>

namespace scour::particles
{

// The shape types and, for each, its keywords.
const std::vector<std::string>& shapeTypes();
std::vector<std::string> shapeKeywords(const std::string& type);

// The "type" of dictionary "d", checked against shapeTypes() (FatalIOError at its line).
std::string shapeType(const Dictionary& d);

// The shape of dictionary "d" (its "type" must be one of shapeTypes()).  Surfaces are read
// relative to caseDir; their check (holes, orientation) goes into "log".
geometry::ShapePtr makeShape(const Dictionary& d, const std::filesystem::path& caseDir,
                             std::string& log);

} // namespace scour::particles
