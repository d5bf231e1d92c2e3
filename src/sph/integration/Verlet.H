#pragma once
// Verlet scheme of DualSPHysics (Dominguez et al. 2022, eqs. 20-22; Monaghan 1989):
//   u^{n+1} = u^{n-1} + 2 dt a^n,  rho^{n+1} = rho^{n-1} + 2 dt (drho/dt)^n,
//   x^{n+1} = x^n + dt u^n + dt^2/2 a^n,
// and every verletEulerEvery steps the Euler step u^{n+1} = u^n + dt a^n (same for rho), which
// decouples the two interleaved solutions of the leap-frog.

#include "core/HostDevice.H"
#include "core/Real4.H"
#include "core/Vec3.H"

namespace scour::sph
{

struct Verlet
{
    // x: offset from the particle's cell origin; vr: state at n (overwritten with n+1); vrPrev:
    // state at n-1 (overwritten with n).
    template <class Real>
    SPH_HD static void step(Vec3<Real>& x, Real4<Real>& vr, Real4<Real>& vrPrev,
                            const Real4<Real>& accDrho, Real dt, bool euler)
    {
        const Real hdt2 = Real(0.5) * dt * dt;
        x.x += dt * vr.x + hdt2 * accDrho.x;
        x.y += dt * vr.y + hdt2 * accDrho.y;
        x.z += dt * vr.z + hdt2 * accDrho.z;
        const Real4<Real> base = euler ? vr : vrPrev;
        const Real f = euler ? dt : Real(2) * dt;
        vrPrev = vr;
        vr = {base.x + f * accDrho.x, base.y + f * accDrho.y, base.z + f * accDrho.z,
              base.w + f * accDrho.w};
    }
};

} // namespace scour::sph
