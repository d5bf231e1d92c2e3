#pragma once
// Coulomb friction of a cohesionless sediment on a wall: the tangential part of the viscous force
// that the wall particles exert on a sediment particle (the Morris wall term with the particle's
// own apparent viscosity, ApparentViscosityTerm.H) is bounded by alpha_phi times the normal force
// they exert on it (their pressure term), |T| <= alpha_phi N: the friction law of a rough base
// whose wall friction angle is the sediment's own (Lube et al. 2005's rough floors; the basal
// friction of the Coulomb-viscoplastic and mu(I) collapse models, Lagree, Staron & Popinet 2011).
// Why: the wall term's rate, (u_i - u_w) over the pair distances, and the kernel-averaged
// |gammaDot_i| that sets mu_i = tau_y/|gammaDot_i| are different stencils, so for a row sliding on
// the floor the wall's shear stress is not tan(phi) P but about 1.3 times it (a rough estimate
// over three wall layers), and every row within a support of the wall feels it.
// Below the bound (a slow creep, a bed at rest) nothing changes; the normal part of the viscous
// wall force is kept.

#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

// viscousWall, pressureWall: the sums over the wall neighbours of the viscous and the pressure
// accelerations of particle i; alpha: the yield cone's friction coefficient alpha_phi.
template <class Real>
SPH_HD Vec3<Real> coulombWallFriction(const Vec3<Real>& viscousWall, const Vec3<Real>& pressureWall,
                                      Real alpha)
{
    const Real pn = std::sqrt(dot(pressureWall, pressureWall));
    if (!(pn > Real(0)))
    {
        return viscousWall;
    }
    const Vec3<Real> n = pressureWall * (Real(1) / pn);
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
