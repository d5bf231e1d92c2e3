#pragma once
// Periodic boundaries along any axis: a particle leaving through one side re-enters through the
// opposite one (positions wrapped into [domainMin, domainMax) after every update), and the
// neighbour search wraps the cell index (neighbours/NeighbourIteration.H) so that pairs across
// the periodic boundary see each other at their nearest-image distance.

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/Vec3.H"

namespace scour::sph
{

SPH_HD double wrapPeriodic(double x, double lo, double hi)
{
    const double L = hi - lo;
    if (x >= hi)
    {
        x -= L * double(long(((x - hi) / L)) + 1);
    }
    else if (x < lo)
    {
        x += L * double(long(((lo - x) / L)) + 1);
    }
    // Round-off can leave x == hi after the shift.
    return x >= hi ? lo : x;
}

template <class Real> SPH_HD Vec3<double> wrapPosition(Vec3<double> x, const Parameters<Real>& p)
{
    if (p.periodic[0])
    {
        x.x = wrapPeriodic(x.x, p.domainMin.x, p.domainMax.x);
    }
    if (p.periodic[1] && p.dimension == 3)
    {
        x.y = wrapPeriodic(x.y, p.domainMin.y, p.domainMax.y);
    }
    if (p.periodic[2])
    {
        x.z = wrapPeriodic(x.z, p.domainMin.z, p.domainMax.z);
    }
    return x;
}

} // namespace scour::sph
