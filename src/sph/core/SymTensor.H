#pragma once
// Symmetric 3x3 tensor (6 components): strain rate and SPS stress of Dalrymple & Rogers (2006).

#include "core/HostDevice.H"

namespace scour::sph
{

template <class Real> struct SymTensor
{
    Real xx, xy, xz, yy, yz, zz;
};

template <class Real> SPH_HD SymTensor<Real> zeroSymTensor()
{
    return {0, 0, 0, 0, 0, 0};
}

template <class To, class From> SPH_HD SymTensor<To> convertSymTensor(const SymTensor<From>& t)
{
    return {To(t.xx), To(t.xy), To(t.xz), To(t.yy), To(t.yz), To(t.zz)};
}

} // namespace scour::sph
