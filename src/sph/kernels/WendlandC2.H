#pragma once
// Wendland C2 kernel (Wendland 1995, Adv. Comput. Math. 4:389), support 2h, as used by
// DualSPHysics (Dominguez et al. 2022, eq. 3):
//   W(q) = alpha (1 - q/2)^4 (2q + 1),  q = r/h in [0, 2],
//   alpha = 7 / (4 pi h^2) in 2-D, 21 / (16 pi h^3) in 3-D.
// gradF returns F = (dW/dr) / r, so that grad_i W_ij = F r_ij (r_ij = x_i - x_j):
//   dW/dq = -5 q (1 - q/2)^3  ->  F = -5 alpha (1 - q/2)^3 / h^2.

#include "core/HostDevice.H"

namespace scour::sph
{

struct WendlandC2
{
    template <class Real> static Real alpha(int dimension, Real h)
    {
        const Real pi = Real(3.14159265358979323846);
        return dimension == 2 ? Real(7) / (Real(4) * pi * h * h)
                              : Real(21) / (Real(16) * pi * h * h * h);
    }

    template <class Real> SPH_HD static Real value(Real q, Real alpha)
    {
        if (q >= Real(2))
        {
            return 0;
        }
        const Real t = Real(1) - Real(0.5) * q;
        const Real t2 = t * t;
        return alpha * t2 * t2 * (Real(2) * q + Real(1));
    }

    template <class Real> SPH_HD static Real gradF(Real q, Real alpha, Real h)
    {
        if (q >= Real(2))
        {
            return 0;
        }
        const Real t = Real(1) - Real(0.5) * q;
        return Real(-5) * alpha * t * t * t / (h * h);
    }

    // gradF with its constant -5 alpha / h^2 computed once (gradFactor): no division a pair
    // (the interaction's reciprocal path, ApproximateArithmetic.H); within an ulp or two of gradF.
    template <class Real> SPH_HD static Real gradFactor(Real alpha, Real h)
    {
        return Real(-5) * alpha / (h * h);
    }

    template <class Real> SPH_HD static Real gradFScaled(Real q, Real factor)
    {
        if (q >= Real(2))
        {
            return 0;
        }
        const Real t = Real(1) - Real(0.5) * q;
        return factor * t * t * t;
    }
};

} // namespace scour::sph
