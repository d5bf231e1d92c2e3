#pragma once
// Boundary particles with a prescribed motion: a gate lifted at a given speed, a wall (plate)
// moving at constant velocity.  Each motion is a constant velocity applied during [tStart, tEnd);
// outside that interval the particles are at rest.  A sequence of segments (accelerate, hold)
// is written as several motions applied to different particle groups, or later as a table.

#include "core/HostDevice.H"
#include "core/Vec3.H"

namespace scour::sph
{

template <class Real> struct PrescribedMotion
{
    Vec3<Real> velocity{0, 0, 0};
    double tStart = 0;
    double tEnd = 1e30;

    // Velocity of the particles at time t.
    SPH_HD Vec3<Real> velocityAt(double t) const
    {
        if (t >= tStart && t < tEnd)
        {
            return velocity;
        }
        return {0, 0, 0};
    }

    // Exact displacement over [t, t + dt]: the integral of velocityAt, so a gate lifted for a
    // given time ends exactly where it should whatever the time steps.
    SPH_HD Vec3<double> displacement(double t, double dt) const
    {
        const double a = t > tStart ? t : tStart;
        const double b = (t + dt) < tEnd ? (t + dt) : tEnd;
        const double active = b > a ? b - a : 0.0;
        return {double(velocity.x) * active, double(velocity.y) * active,
                double(velocity.z) * active};
    }
};

} // namespace scour::sph
