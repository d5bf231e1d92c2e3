#pragma once
// Run-time selection of the smoothing kernel (Parameters::kernel): a uniform branch, the same for
// every thread, so it costs nothing measurable on the GPU and keeps one instantiation per Real.

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "kernels/CubicSpline.H"
#include "kernels/WendlandC2.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct SmoothingKernel
{
    KernelType type;
    Real h, invH, alpha;

    SPH_HD explicit SmoothingKernel(const Parameters<Real>& p)
        : type(p.kernel), h(p.h), invH(Real(1) / p.h), alpha(p.kernelAlpha)
    {
    }

    // W(r) from the squared distance.
    SPH_HD Real value(Real r) const
    {
        const Real q = r * invH;
        return type == KernelType::WendlandC2 ? WendlandC2::value(q, alpha)
                                              : CubicSpline::value(q, alpha);
    }

    // F = (dW/dr)/r: grad_i W_ij = F r_ij with r_ij = x_i - x_j.
    SPH_HD Real gradF(Real r) const
    {
        const Real q = r * invH;
        return type == KernelType::WendlandC2 ? WendlandC2::gradF(q, alpha, h)
                                              : CubicSpline::gradF(q, alpha, h);
    }
};

// Normalisation constant of the selected kernel (host side, used by finaliseParameters).
template <class Real> Real kernelNormalisation(KernelType type, int dimension, Real h)
{
    return type == KernelType::WendlandC2 ? WendlandC2::alpha(dimension, h)
                                          : CubicSpline::alpha(dimension, h);
}

} // namespace scour::sph
