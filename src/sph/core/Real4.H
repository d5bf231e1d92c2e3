#pragma once
// Four packed reals: one 16-byte (float) or 32-byte (double) load on the GPU, the way DualSPHysics
// keeps velocity and density together in a float4.  Used for (velocity, density),
// (position relative to the cell, mass) and (acceleration, drho/dt).

#include "core/HostDevice.H"
#include "core/Vec3.H"

namespace scour::sph
{

template <class Real> struct alignas(4 * sizeof(Real)) Real4
{
    Real x, y, z, w;

    SPH_HD Vec3<Real> xyz() const { return {x, y, z}; }
};

// Two packed reals: one 8-byte (float) or 16-byte (double) load on the GPU.  Used for a
// particle's (pressure, sound speed) of one force evaluation (ParticleView::pressureSound).
template <class Real> struct alignas(2 * sizeof(Real)) Real2
{
    Real x, y;
};

template <class Real> SPH_HD Real4<Real> makeReal4(const Vec3<Real>& v, Real w)
{
    return {v.x, v.y, v.z, w};
}

} // namespace scour::sph
