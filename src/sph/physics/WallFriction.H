#pragma once
// Coulomb friction of a cohesionless sediment on its base (PhaseParameters::wallFriction =
// Coulomb; the default, Viscous, is the Morris wall term alone).  The tangential part of the
// viscous force that the wall particles exert on a sediment particle (the Morris wall term with
// the particle's own apparent viscosity, ApparentViscosityTerm.H) is bounded by alpha_phi times
// the normal force they exert on it (their pressure term):
//   |T| <= alpha_phi N,
// the friction law of a rough base whose wall friction angle is the sediment's own (the basal
// friction of the Coulomb-viscoplastic and mu(I) collapse models, Lagree, Staron & Popinet 2011,
// J. Fluid Mech. 686:378).  Summed over the particles, N is the force the walls carry (the pair
// forces between sediment particles cancel), so the bound is Coulomb's law for the whole base.
// Why: the wall term's rate, (u_i - u_w) over the pair distances, and the kernel-averaged
// |gammaDot_i| that sets mu_i = tau_y/|gammaDot_i| are different stencils, so for a row sliding on
// the floor the wall's shear stress is not tan(phi) P but more (about 1.3 times it, a rough
// estimate over three wall layers), and every row within a support of the wall feels it: the
// thin front of a collapsing column stopped too early (docs/sedimentModel.md, "Basal friction").
// Below the bound (a slow creep, a bed at rest) nothing changes; the normal part of the viscous
// wall force is kept.
//
// Only on the base: walls whose normal force on the particle is within 45 degrees of the upward
// vertical (-g), i.e. the walls that carry the weight.  A side wall keeps the viscous wall term:
// measured with the bound on the back wall of a collapsing column (a = 2), the column of particles
// next to it slid down the wall (its top 0.78 L0 against 1.07 L0 next to it) and the final height
// fell from 0.86 to 0.845 of the law (docs/sedimentModel.md, "Granular collapse (session 5)").
// Without gravity every wall is a base.

#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

// viscousWall, pressureWall: the sums over the wall neighbours of the viscous and the pressure
// accelerations of particle i; alpha: the yield cone's friction coefficient alpha_phi; gravity:
// the body acceleration g.  Returns the wall's viscous acceleration to apply.
template <class Real>
SPH_HD Vec3<Real> coulombWallFriction(const Vec3<Real>& viscousWall, const Vec3<Real>& pressureWall,
                                      Real alpha, const Vec3<Real>& gravity)
{
    const Real pn = std::sqrt(dot(pressureWall, pressureWall));
    if (!(pn > Real(0)))
    {
        return viscousWall;
    }
    const Vec3<Real> n = pressureWall * (Real(1) / pn);
    const Real gg = dot(gravity, gravity);
    // A side wall: the normal more than 45 degrees from -g (cos^2 45 = 1/2).
    const Real up = -dot(n, gravity);
    if (gg > Real(0) && !(up > Real(0) && up * up >= Real(0.5) * gg))
    {
        return viscousWall;
    }
    const Vec3<Real> normal = n * dot(viscousWall, n);
    Vec3<Real> tangential = viscousWall - normal;
    const Real t = std::sqrt(dot(tangential, tangential));
    const Real bound = alpha * pn;
    if (t > bound)
    {
        tangential *= bound / t;
    }
    return normal + tangential;
}

} // namespace scour::sph
