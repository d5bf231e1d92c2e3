#pragma once
// The solid bounded by a closed triangulated surface.
//
// Inside test (written here: VTK's vtkSelectEnclosedPoints tests one ray per point with a
// tolerance, so a ray through a shared edge or vertex can be counted twice or not at all):
// parity of the crossings of rays along +x, +y and +z, with a majority vote of the three.
// Each crossing test is the point-in-triangle test of the projection onto the plane normal to
// the ray, with the orientation of every edge evaluated in one canonical vertex order and exact
// zeros resolved by a symbolic perturbation of the query point (Edelsbrunner & Muecke 1990,
// "Simulation of Simplicity"): the two triangles of an edge then agree on which of them a ray
// through that edge crosses, so a ray crosses a watertight surface an even number of times
// whatever it grazes.  The vote of three rays covers what rounding leaves (nearly degenerate
// triangles).  The crossings do not depend on the triangles' orientation, so inverted normals
// give the same solid.  For a lattice all rays are lattice lines: each triangle is crossed only
// by the lines inside its projected bounding box (scan-line fill, O(points + crossings)).
//
// A surface that is not watertight does not bound a solid: the constructor refuses it.

#include "shapes/Shape.H"
#include "surface/SurfaceDistance.H"
#include "surface/TriangleSurface.H"

namespace scour::geometry
{

class SurfaceShape : public Shape
{
public:
    // FatalError (with SurfaceCheck::describe(): counts and hole locations) unless the surface
    // is watertight.
    explicit SurfaceShape(TriangleSurface surface);

    std::string type() const override { return "surface"; }
    bool contains(const Point& p) const override;
    double distanceToSurface(const Point& p) const override;
    BoundBox bounds() const override { return bounds_; }
    std::vector<char> classify(const Lattice& lattice) const override;

    const TriangleSurface& surface() const { return surface_; }
    const SurfaceCheck& check() const { return check_; }

    // Parity of the crossings of the ray from p along +axis (a single-ray test, for tests).
    bool rayParity(const Point& p, int axis) const;

private:
    // Adds +1 to votes[i] for every lattice point whose ray along +axis crosses the surface an
    // odd number of times.
    void scanLines(const Lattice& lattice, int axis, std::vector<unsigned char>& votes) const;

    TriangleSurface surface_;
    SurfaceCheck check_;
    BoundBox bounds_;
    SurfaceDistance distance_;
};

} // namespace scour::geometry
