#pragma once
// No-slip wall velocity of the viscous terms.  A wall particle b carries, in every pair term with
// a fluid particle (the Morris et al. 1997 viscous operator of LaminarViscosity.H and
// ApparentViscosityTerm.H, the strain rate), the velocity mirrored about the wall's own velocity
// u_w across the wall surface:
//   u_b = 2 u_w - u~,
// u~ the fluid velocity interpolated at the point mirrored from b across the wall, so that the
// velocity interpolated along the normal through b and its mirror passes through u_w on the wall
// surface, midway between them.  Adami, Hu & Adams (2012, J. Comput. Phys. 231:7057, eq. 22-23)
// take u~ as the Shepard average around the wall particle itself; Morris, Fox & Zhu (1997, J.
// Comput. Phys. 136:214) mirror each fluid neighbour's velocity by the ratio of the distances to
// the wall; mDBC (English et al. 2022, Comp. Part. Mech. 9:1; DualSPHysics 5.2's no-slip
// variant) interpolates u~ at the ghost node, with the first-order corrected interpolation that
// extrapolates the density (ModifiedDynamicBoundary.H), which makes the wall velocity exact for
// a velocity linear along the normal (a shear layer at the wall), i.e. the no-slip point exactly
// on the wall surface.  The Shepard average is exact only for a uniform velocity: for a shear
// layer it is the velocity at the kernel-weighted mean distance of the fluid from the ghost node,
// further into the fluid, and the wall drags the fluid (measured in the viscoplastic channel of
// tests/sph/testSedimentRheology.C: -3.9% of u_max in the first row; docs/sedimentModel.md,
// "No-slip walls").

#include "core/HostDevice.H"
#include "core/Vec3.H"

namespace scour::sph
{

// uWall: the wall's own (prescribed) velocity; uMirror: the fluid velocity at the mirror point.
template <class Real>
SPH_HD Vec3<Real> noSlipWallVelocity(const Vec3<Real>& uWall, const Vec3<Real>& uMirror)
{
    return {Real(2) * uWall.x - uMirror.x, Real(2) * uWall.y - uMirror.y,
            Real(2) * uWall.z - uMirror.z};
}

} // namespace scour::sph
