#pragma once
// Rheology of yielded sediment (Fourtakas & Rogers 2016, section 2.4; the seed slides):
// the apparent viscosity of a generalised Newtonian fluid, tau = 2 mu D, from
// - Herschel-Bulkley-Papanastasiou (eq. 20):
//     mu = tau_y (1 - exp(-m |gammaDot|)) / |gammaDot| + K |gammaDot|^(n - 1),
//   the Papanastasiou (1987) regularisation of the Herschel-Bulkley law |tau| = tau_y + K
//   |gammaDot|^n (recovered as m -> infinity); mu -> tau_y m + K |gammaDot|^(n-1) as gammaDot -> 0;
// - Bingham: mu = tau_y / |gammaDot| + mu_d;
// both capped at muMax, which enters the viscous time-step limit 0.125 h^2 rho / muMax.
// tau_y is the Drucker-Prager yield stress (DruckerPragerYield.H).
//
// Strain rate: D = (grad u + grad u^T) / 2 from the SPH velocity gradient, its deviatoric part
// D' = D - tr(D)/d I (d the dimension: the 2-D engine works in the x-z plane), and the magnitude
// |gammaDot| = sqrt(2 D':D') (= |du/dy| in simple shear), written sqrt(II_D) in model.md.  Then
// tau = 2 mu D' has sqrt(J2) = sqrt(tau':tau' / 2) = mu |gammaDot|: the yield check compares the
// stress the particle carries with tau_y.

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/SymTensor.H"

#include <cmath>

namespace scour::sph
{

template <class Real> SPH_HD SymTensor<Real> deviatoric(const SymTensor<Real>& d, int dimension)
{
    const Real m = (d.xx + d.yy + d.zz) / Real(dimension);
    SymTensor<Real> r = d;
    r.xx -= m;
    r.zz -= m;
    if (dimension == 3)
    {
        r.yy -= m;
    }
    return r;
}

// sqrt(2 D:D) of a (deviatoric) strain rate.
template <class Real> SPH_HD Real strainRateMagnitude(const SymTensor<Real>& d)
{
    const Real dd = d.xx * d.xx + d.yy * d.yy + d.zz * d.zz +
                    Real(2) * (d.xy * d.xy + d.xz * d.xz + d.yz * d.yz);
    return std::sqrt(Real(2) * dd);
}

template <class Real> SPH_HD SymTensor<Real> scaled(const SymTensor<Real>& d, Real f)
{
    return {d.xx * f, d.xy * f, d.xz * f, d.yy * f, d.yz * f, d.zz * f};
}

// Apparent viscosity [Pa s] of a sediment phase at strain rate gammaDot and yield stress tauY.
template <class Real>
SPH_HD Real apparentViscosity(const PhaseParameters<Real>& ph, Real gammaDot, Real tauY)
{
    Real mu;
    if (ph.rheology == RheologyModel::Bingham)
    {
        mu = gammaDot > Real(0) ? tauY / gammaDot + ph.consistency : ph.muMax;
    }
    else
    {
        // (1 - exp(-m g)) / g -> m as g -> 0; expm1 keeps it accurate for small m g.
        const Real mg = ph.papanastasiouM * gammaDot;
        const Real plastic = mg > Real(1e-6) ? -std::expm1(-mg) / gammaDot
                                             : ph.papanastasiouM * (Real(1) - Real(0.5) * mg);
        const Real power =
            ph.powerIndex == Real(1)
                ? ph.consistency
                : (gammaDot > Real(0) ? ph.consistency * std::pow(gammaDot, ph.powerIndex - Real(1))
                                      : (ph.powerIndex > Real(1) ? Real(0) : ph.muMax));
        mu = tauY * plastic + power;
    }
    return mu < ph.muMax ? mu : ph.muMax;
}

} // namespace scour::sph
