#pragma once
// The regular lattice the pre-processor places particles on: points origin + (i, j, k) dp, with
// origin = domain min + dp/2, so that a particle stands for the cube (square in 2-D) of side dp
// around it and a box aligned with the domain holds exactly (extent/dp)^d particles
// (DualSPHysics GenCase and fillBox in src/sph/setup use the same half-offset lattice).
// In 2-D the lattice lies in a plane normal to one axis (normalAxis) at planeCoordinate, e.g. the
// x-y plane at mid-depth of OpenFOAM's one-cell-thick 2-D meshes.

#include "mesh/PolyMesh.H"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <string>

namespace scour::geometry
{

using Point = Eigen::Vector3d;

class Lattice
{
public:
    // The lattice covering "domain": along each in-plane axis the points min + (k + 1/2) dp,
    // k = 0 .. floor(extent/dp) - 1 (every point inside the domain); in 2-D one layer at
    // planeCoordinate along normalAxis.  FatalError for dp <= 0, dimension not 2 or 3, an
    // empty domain or more than 2^40 points.
    Lattice(const BoundBox& domain, double dp, int dimension, int normalAxis = -1,
            double planeCoordinate = 0);

    double dp() const { return dp_; }
    int dimension() const { return dimension_; }
    int normalAxis() const { return normalAxis_; } // -1 in 3-D
    const Point& origin() const { return origin_; }
    const std::array<std::size_t, 3>& counts() const { return n_; }
    std::size_t size() const { return n_[0] * n_[1] * n_[2]; }

    // Linear index i + n0 (j + n1 k) and back.
    std::size_t index(std::size_t i, std::size_t j, std::size_t k) const
    {
        return i + n_[0] * (j + n_[1] * k);
    }
    std::array<std::size_t, 3> ijk(std::size_t index) const
    {
        return {index % n_[0], (index / n_[0]) % n_[1], index / (n_[0] * n_[1])};
    }
    Point point(std::size_t index) const;
    Point point(std::size_t i, std::size_t j, std::size_t k) const
    {
        return origin_ + dp_ * Point(double(i), double(j), double(k));
    }

private:
    double dp_;
    int dimension_;
    int normalAxis_;
    Point origin_;
    std::array<std::size_t, 3> n_{1, 1, 1};
};

// "x", "y" or "z" for axis 0, 1, 2.
std::string axisName(int axis);

} // namespace scour::geometry
