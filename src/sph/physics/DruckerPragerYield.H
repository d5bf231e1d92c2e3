#pragma once
// Yield criterion of the sediment skeleton, a Drucker-Prager cone in the form the seed slides and
// Fourtakas & Rogers (2016, eq. 15) write it,
//   the sediment yields where sqrt(J2) >= alpha_phi P_skeleton + k_c,
// phi the friction (repose) angle, c the cohesion, P_skeleton >= 0 the effective mean pressure.
//
// The cone constants follow from phi and c by a match to Mohr-Coulomb (Parameters::YieldMatch):
// - ShearPlane (the default): alpha_phi = tan(phi), k_c = c, i.e. |tau| = c + tan(phi) P on the
//   plane of shear.  The model's stress is an isotropic pressure plus the viscous deviator
//   2 mu D' (SedimentRheology.H), so in the simple shear of a failing slope or a shear band the
//   normal stresses on the shear plane equal P and sqrt(J2) is the shear stress |tau|: the Coulomb
//   law on that plane is exactly the cone above, and a layer on an incline then stands up to
//   theta = phi and flows beyond it, the angle of repose that defines phi.  This is the yield
//   stress of the Coulomb-viscoplastic and mu(I) models of granular flow (Jop, Forterre &
//   Pouliquen 2006, Nature 441:727: mu_s = tan(theta_1), theta_1 the angle below which a layer on
//   an incline stops; Lagree, Staron & Popinet 2011, J. Fluid Mech. 686:378) and of SPH sediment
//   models with a Mohr-Coulomb yield stress tau_y = c + P tan(phi) (Manenti et al. 2012,
//   J. Hydraul. Eng. 138:272).
// - PlaneStrain: the constants the seed slides give, alpha_phi = tan(phi)/sqrt(9 + 12 tan^2 phi),
//   k_c = 3c/sqrt(9 + 12 tan^2 phi) (Bui et al. 2008).  They belong to the form
//   alpha_phi I1 + sqrt(J2) = k_c of elasto-plastic soil models, with I1 = 3P, and match
//   Mohr-Coulomb in plane strain for unequal normal stresses; taken with P in this viscoplastic
//   model they give a much weaker material: a slope fails at atan(alpha_phi) = 9 degrees for
//   phi = 30 (tests/sph/testSedimentBed.C measures the slope angles with the default).
// For phi = 0 both give k_c = c: a Bingham/Herschel-Bulkley material with the constant yield
// stress c.
// A negative skeleton pressure (tension, the skeleton unloaded) contributes nothing:
// cohesionless sediment at zero effective stress has no strength.

#include "core/HostDevice.H"
#include "core/Parameters.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct DruckerPragerYield
{
    Real alpha, kappa;

    SPH_HD DruckerPragerYield(Real frictionAngle, Real cohesion, YieldMatch match)
    {
        const Real t = std::tan(frictionAngle);
        if (match == YieldMatch::PlaneStrain)
        {
            const Real s = std::sqrt(Real(9) + Real(12) * t * t);
            alpha = t / s;
            kappa = Real(3) * cohesion / s;
        }
        else
        {
            alpha = t;
            kappa = cohesion;
        }
    }

    SPH_HD static Real yieldStress(Real alpha, Real kappa, Real skeletonPressure)
    {
        return alpha * (skeletonPressure > Real(0) ? skeletonPressure : Real(0)) + kappa;
    }
};

} // namespace scour::sph
