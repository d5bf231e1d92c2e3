#pragma once
// Free-surface detection by the divergence of position (Lee et al. 2008; Lind et al. 2012
// sec. 3.3):
//   div(r)_i = -sum_j V_j r_ij . grad_i W_ij = -sum_j V_j F r_ij^2,
// about 2 inside a 2-D fluid and 3 inside a 3-D one, smaller where the kernel support is truncated
// by the free surface.  Wall particles count as neighbours, so walls are not taken for a surface.
// Default thresholds 1.5 (2-D) and 2.4 (3-D), as used by DualSPHysics for its shifting.

#include "core/HostDevice.H"

namespace scour::sph
{

struct FreeSurfaceDetection
{
    template <class Real> SPH_HD static Real divergenceTerm(Real volumej, Real F, Real rr)
    {
        return -volumej * F * rr;
    }

    template <class Real> SPH_HD static bool isFreeSurface(Real divr, Real threshold)
    {
        return divr < threshold;
    }

    template <class Real> static Real defaultThreshold(int dimension)
    {
        return dimension == 2 ? Real(1.5) : Real(2.4);
    }
};

} // namespace scour::sph
