#pragma once
// Drucker-Prager yield criterion of the sediment skeleton (the seed slides; Fourtakas & Rogers
// 2016 eq. 15; Bui et al. 2008 for the plane-strain match to Mohr-Coulomb):
//   the sediment yields where sqrt(J2) >= alpha_phi P_skeleton + k_c,
//   alpha_phi = tan(phi) / sqrt(9 + 12 tan^2 phi),  k_c = 3 c / sqrt(9 + 12 tan^2 phi),
// phi the friction (repose) angle and c the cohesion.  A negative skeleton pressure (tension,
// the skeleton unloaded) contributes nothing: cohesionless sediment at zero effective stress has
// no strength.

#include "core/HostDevice.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct DruckerPragerYield
{
    Real alpha, kappa;

    SPH_HD DruckerPragerYield(Real frictionAngle, Real cohesion)
    {
        const Real t = std::tan(frictionAngle);
        const Real s = std::sqrt(Real(9) + Real(12) * t * t);
        alpha = t / s;
        kappa = Real(3) * cohesion / s;
    }

    SPH_HD static Real yieldStress(Real alpha, Real kappa, Real skeletonPressure)
    {
        return alpha * (skeletonPressure > Real(0) ? skeletonPressure : Real(0)) + kappa;
    }
};

} // namespace scour::sph
