#pragma once
// Coulomb friction of a cohesionless sediment on its base (PhaseParameters::wallFriction; the
// default, Viscous, is the Morris wall term alone).  Two forms:
//
// Coulomb: the tangential part of the viscous force that the wall particles exert on a sediment
// particle (the Morris wall term with the particle's own apparent viscosity,
// ApparentViscosityTerm.H) is bounded by alpha_phi times the normal force they exert on it (their
// pressure term):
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
// wall force is kept.  What it lacks: below the bound the friction is still the viscous term,
// proportional to the particle's own mu_i = tau_i/|gammaDot_i|, and mu_i vanishes with the
// particle's pressure (mu(I): mu(I) p/|gammaDot|; HBP: tan(phi) P'/|gammaDot| + K).  In a thin
// layer (a front, the toe of a slope: one to three particles) p_i is a fraction of the pressure
// on the wall, so the base holds less than alpha_phi N and the layer slides: a 42-degree wedge of
// sand (phi = 32) slid to 26.7-28 degrees (docs/sedimentModel.md, "Granular collapse (session
// 7)").
//
// StaticCoulomb: Coulomb's law with static friction, |T| <= alpha_phi N with T the force the
// base needs to hold the particle while that stays within the bound, and alpha_phi N against the
// slip when it does not.  The holding force is the Morris wall term at the rheology's cap muMax
// instead of mu_i: the same regularisation of "rigid" as the unyielded sediment itself (a creep
// below tau/muMax, the stress the viscous time step 0.125 h^2 rho/muMax already resolves), so it
// is a velocity-proportional stick that reaches the bound at a slip of order alpha_phi N dp
// / (muMax / rho) (about 1e-4 m/s for the collapses): beyond it the particle slides with the
// Coulomb force alpha_phi N, whatever its own pressure and strain rate.  Measured
// (docs/sedimentModel.md, "Granular collapse (session 7)"): the wedge rests at 30.2 degrees at
// dp = 5 mm (at 3.125 mm it fails, 27.0 degrees, as does every model there: the viscous wall
// 27.7, the default HBP sand 27.9); a variant that holds only below the bound and slides with the
// Coulomb form above (static at rest, the viscous term when sliding) gave the Coulomb form's 26.7
// -> 28.0 degrees exactly: the wedge fails by the sliding friction of the thin layer, not by a
// creep at rest.
//
// Both only on the base: walls whose normal force on the particle is within 45 degrees of the
// upward vertical (-g), i.e. the walls that carry the weight.  A side wall keeps the viscous wall
// term: measured with the bound on the back wall of a collapsing column (a = 2), the column of
// particles next to it slid down the wall (its top 0.78 L0 against 1.07 L0 next to it) and the
// final height fell from 0.86 to 0.845 of the law (docs/sedimentModel.md, "Granular collapse
// (session 5)").  Without gravity every wall is a base.

#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

// Whether the walls' pressure acceleration pressureWall on a particle comes from its base (its
// direction within 45 degrees of -g; every wall without gravity); n, pn: its direction and size.
template <class Real>
SPH_HD bool wallIsBase(const Vec3<Real>& pressureWall, const Vec3<Real>& gravity, Vec3<Real>& n,
                       Real& pn)
{
    pn = std::sqrt(dot(pressureWall, pressureWall));
    if (!(pn > Real(0)))
    {
        return false;
    }
    n = pressureWall * (Real(1) / pn);
    const Real gg = dot(gravity, gravity);
    // A side wall: the normal more than 45 degrees from -g (cos^2 45 = 1/2).
    const Real up = -dot(n, gravity);
    return !(gg > Real(0) && !(up > Real(0) && up * up >= Real(0.5) * gg));
}

// The normal part (along n) of viscousWall plus the part of tangentialFrom across n, the latter
// bounded by alpha pn.
template <class Real>
SPH_HD Vec3<Real> boundedTangential(const Vec3<Real>& viscousWall, const Vec3<Real>& tangentialFrom,
                                    const Vec3<Real>& n, Real alpha, Real pn)
{
    const Vec3<Real> normal = n * dot(viscousWall, n);
    Vec3<Real> tangential = tangentialFrom - n * dot(tangentialFrom, n);
    const Real t = std::sqrt(dot(tangential, tangential));
    const Real bound = alpha * pn;
    if (t > bound)
    {
        tangential *= bound / t;
    }
    return normal + tangential;
}

// Coulomb.  viscousWall, pressureWall: the sums over the wall neighbours of the viscous and the
// pressure accelerations of particle i; alpha: the yield cone's friction coefficient alpha_phi;
// gravity: the body acceleration g.  Returns the wall's viscous acceleration to apply.
template <class Real>
SPH_HD Vec3<Real> coulombWallFriction(const Vec3<Real>& viscousWall, const Vec3<Real>& pressureWall,
                                      Real alpha, const Vec3<Real>& gravity)
{
    Vec3<Real> n{0, 0, 0};
    Real pn = 0;
    if (!wallIsBase(pressureWall, gravity, n, pn))
    {
        return viscousWall;
    }
    return boundedTangential(viscousWall, viscousWall, n, alpha, pn);
}

// StaticCoulomb.  stickWall: the sum over the wall neighbours of the Morris wall term with the
// viscosity muMax (the holding force); the rest as above.  On the base: the normal part of
// viscousWall and the tangential part of stickWall bounded by alpha |pressureWall|; on a side
// wall viscousWall.
template <class Real>
SPH_HD Vec3<Real>
staticCoulombWallFriction(const Vec3<Real>& viscousWall, const Vec3<Real>& stickWall,
                          const Vec3<Real>& pressureWall, Real alpha, const Vec3<Real>& gravity)
{
    Vec3<Real> n{0, 0, 0};
    Real pn = 0;
    if (!wallIsBase(pressureWall, gravity, n, pn))
    {
        return viscousWall;
    }
    return boundedTangential(viscousWall, stickWall, n, alpha, pn);
}

} // namespace scour::sph
