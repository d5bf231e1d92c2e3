#pragma once
// Symplectic position Verlet (Leimkuhler, Reich & Skeel 1996), as in DualSPHysics
// (Dominguez et al. 2022, eqs. 23-25):
//   predictor: u^{n+1/2} = u^n + dt/2 a^n,  rho^{n+1/2} = rho^n + dt/2 (drho/dt)^n,
//              x^{n+1/2} = x^n + dt/2 u^n;
//   corrector: u^{n+1} = u^n + dt a^{n+1/2},
//              rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(drho/dt)^{n+1/2} dt / rho^{n+1/2},
//              x^{n+1} = x^n + dt (u^n + u^{n+1})/2.
// The density update is the exact solution of drho/dt = -rho div(u) over the step (Monaghan
// 2005), which keeps rho positive.
// x is the offset from the origin of the particle's cell (Real; core/ParticleView.H): x0 is
// relative to the same cell.

#include "core/HostDevice.H"
#include "core/Real4.H"
#include "core/Vec3.H"

namespace scour::sph
{

struct Symplectic
{
    template <class Real>
    SPH_HD static void predict(Vec3<Real>& x, Real4<Real>& vr, const Real4<Real>& accDrho, Real dt)
    {
        const Real half = Real(0.5) * dt;
        x.x += half * vr.x;
        x.y += half * vr.y;
        x.z += half * vr.z;
        vr.x += half * accDrho.x;
        vr.y += half * accDrho.y;
        vr.z += half * accDrho.z;
        vr.w += half * accDrho.w;
    }

    // x0, vr0: the state at t^n; vr: the state at t^{n+1/2}, overwritten with t^{n+1}.
    template <class Real>
    SPH_HD static void correct(Vec3<Real>& x, Real4<Real>& vr, const Vec3<Real>& x0,
                               const Real4<Real>& vr0, const Real4<Real>& accDrho, Real dt)
    {
        const Real eps = -accDrho.w / vr.w * dt;
        const Real rho = vr0.w * (Real(2) - eps) / (Real(2) + eps);
        const Vec3<Real> u{vr0.x + dt * accDrho.x, vr0.y + dt * accDrho.y, vr0.z + dt * accDrho.z};
        const Real half = Real(0.5) * dt;
        x.x = x0.x + half * (vr0.x + u.x);
        x.y = x0.y + half * (vr0.y + u.y);
        x.z = x0.z + half * (vr0.z + u.z);
        vr = makeReal4(u, rho);
    }

    // Density only (DBC walls).
    template <class Real>
    SPH_HD static Real correctDensity(Real rho0, Real rhoHalf, Real drho, Real dt)
    {
        const Real eps = -drho / rhoHalf * dt;
        return rho0 * (Real(2) - eps) / (Real(2) + eps);
    }
};

} // namespace scour::sph
