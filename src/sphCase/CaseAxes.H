#pragma once
// Case coordinates <-> engine coordinates.  In 3-D they are the same.  In 2-D the engine works
// in its x-z plane with y = 0 (core/Parameters.H), while the case may move in x-y (OpenFOAM's 2-D
// convention, one cell across z), x-z or y-z: the two in-plane case axes become the engine's x
// and z, and the case coordinate normal to the plane (the mid-plane of the one-cell-thick mesh,
// the same for every particle) is kept here and put back on output.

#include "CaseSettings.H"
#include "core/Vec3.H"

#include <array>

namespace scour::sphCase
{

class CaseAxes
{
public:
    // 3-D: identity.  2-D: "plane" and the case coordinate normal to it.
    CaseAxes(int dimension, Plane plane, double normalCoordinate = 0);

    int dimension() const { return dimension_; }
    Plane plane() const { return plane_; }
    // The case axis (0 x, 1 y, 2 z) normal to the plane; -1 in 3-D.
    int normalAxis() const { return normal_; }
    double normalCoordinate() const { return normalValue_; }
    void setNormalCoordinate(double value) { normalValue_ = value; }

    sph::Vec3<double> pointToEngine(const std::array<double, 3>& x) const;
    sph::Vec3<double> vectorToEngine(const std::array<double, 3>& v) const;
    std::array<double, 3> pointToCase(const sph::Vec3<double>& x) const;
    std::array<double, 3> vectorToCase(const sph::Vec3<double>& v) const;

private:
    int dimension_;
    Plane plane_;
    int normal_ = -1;
    int first_ = 0;  // case axis that becomes engine x
    int second_ = 2; // case axis that becomes engine z
    double normalValue_;
};

} // namespace scour::sphCase
