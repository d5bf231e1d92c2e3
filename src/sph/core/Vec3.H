#pragma once
// A small 3-vector usable on host and device.  2-D runs use x and z (the OpenFOAM/DualSPHysics
// convention for vertical 2-D slices: gravity along -z) with y = 0.

#include "core/HostDevice.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct Vec3
{
    Real x, y, z;

    SPH_HD Vec3& operator+=(const Vec3& b)
    {
        x += b.x;
        y += b.y;
        z += b.z;
        return *this;
    }
    SPH_HD Vec3& operator-=(const Vec3& b)
    {
        x -= b.x;
        y -= b.y;
        z -= b.z;
        return *this;
    }
    SPH_HD Vec3& operator*=(Real s)
    {
        x *= s;
        y *= s;
        z *= s;
        return *this;
    }
};

template <class Real> SPH_HD Vec3<Real> operator+(Vec3<Real> a, const Vec3<Real>& b)
{
    return a += b;
}
template <class Real> SPH_HD Vec3<Real> operator-(Vec3<Real> a, const Vec3<Real>& b)
{
    return a -= b;
}
template <class Real> SPH_HD Vec3<Real> operator-(const Vec3<Real>& a)
{
    return {-a.x, -a.y, -a.z};
}
template <class Real> SPH_HD Vec3<Real> operator*(Vec3<Real> a, Real s)
{
    return a *= s;
}
template <class Real> SPH_HD Vec3<Real> operator*(Real s, Vec3<Real> a)
{
    return a *= s;
}
template <class Real> SPH_HD Real dot(const Vec3<Real>& a, const Vec3<Real>& b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class Real> SPH_HD Real norm2(const Vec3<Real>& a)
{
    return dot(a, a);
}
template <class Real> SPH_HD Real norm(const Vec3<Real>& a)
{
    return std::sqrt(dot(a, a));
}

} // namespace scour::sph
