#pragma once
// Cubic spline (M4) kernel, Monaghan & Lattanzio (1985), support 2h:
//   W(q) = alpha (1 - 1.5 q^2 + 0.75 q^3)  for 0 <= q < 1,
//   W(q) = alpha 0.25 (2 - q)^3            for 1 <= q < 2,
//   alpha = 10 / (7 pi h^2) in 2-D, 1 / (pi h^3) in 3-D.
// gradF returns F = (dW/dr) / r:  F = alpha/h^2 (-3 + 2.25 q)  (q < 1),
//                                 F = -0.75 alpha/h^2 (2 - q)^2 / q  (1 <= q < 2).

#include "core/HostDevice.H"

namespace scour::sph
{

struct CubicSpline
{
    template <class Real> static Real alpha(int dimension, Real h)
    {
        const Real pi = Real(3.14159265358979323846);
        return dimension == 2 ? Real(10) / (Real(7) * pi * h * h) : Real(1) / (pi * h * h * h);
    }

    template <class Real> SPH_HD static Real value(Real q, Real alpha)
    {
        if (q < Real(1))
        {
            return alpha * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q);
        }
        if (q < Real(2))
        {
            const Real t = Real(2) - q;
            return alpha * Real(0.25) * t * t * t;
        }
        return 0;
    }

    template <class Real> SPH_HD static Real gradF(Real q, Real alpha, Real h)
    {
        if (q < Real(1))
        {
            return alpha * (Real(-3) + Real(2.25) * q) / (h * h);
        }
        if (q < Real(2))
        {
            const Real t = Real(2) - q;
            return Real(-0.75) * alpha * t * t / (q * h * h);
        }
        return 0;
    }
};

} // namespace scour::sph
