#pragma once
// Sub-particle-scale (SPS) turbulence, Dalrymple & Rogers (2006), Coastal Eng. 53:141:
// eq. 10, the Smagorinsky-type eddy viscosity and the SPS stress tau (per unit density):
//   tau/rho = 2 nu_t S - (2/3) nu_t tr(S) I - (2/3) C_I Delta^2 |S|^2 I,
//   nu_t = (C_s Delta)^2 |S|,  |S| = sqrt(2 S:S),  Delta = dp,  C_s = 0.12, C_I = 0.0066
// (the turbulent kinetic energy term (2/3)k approximated by (2/3) nu_t tr(S), as in DualSPHysics),
// and eq. 13 its contribution to the momentum equation:
//   a_i += sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij.
// The strain rate S_i comes from the SPH velocity gradient
//   du^a/dx^b|_i = sum_j V_j (u_j^a - u_i^a) dW_ij/dx_i^b,
// accumulated in the force loop; tau is updated from it after the loop (one step lag, as in
// DualSPHysics), so the force loop only reads tau.

#include "core/HostDevice.H"
#include "core/SymTensor.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct SpsTurbulence
{
    Real smagorinsky2; // (C_s Delta)^2
    Real blin2;        // C_I Delta^2

    SPH_HD SpsTurbulence(Real cs, Real ci, Real delta)
        : smagorinsky2(cs * cs * delta * delta), blin2(ci * delta * delta)
    {
    }

    // Adds neighbour j to the velocity gradient, stored symmetrised as the strain rate S.
    SPH_HD static void addStrainRate(SymTensor<Real>& s, Real volumej, Real F,
                                     const Vec3<Real>& rij, const Vec3<Real>& uji)
    {
        const Vec3<Real> g = rij * (F * volumej); // V_j grad_i W_ij
        s.xx += uji.x * g.x;
        s.yy += uji.y * g.y;
        s.zz += uji.z * g.z;
        s.xy += Real(0.5) * (uji.x * g.y + uji.y * g.x);
        s.xz += Real(0.5) * (uji.x * g.z + uji.z * g.x);
        s.yz += Real(0.5) * (uji.y * g.z + uji.z * g.y);
    }

    // SPS stress tau (not divided by rho) from the strain rate and the density.
    SPH_HD SymTensor<Real> stress(const SymTensor<Real>& s, Real rho) const
    {
        const Real ss = s.xx * s.xx + s.yy * s.yy + s.zz * s.zz +
                        Real(2) * (s.xy * s.xy + s.xz * s.xz + s.yz * s.yz);
        const Real magS2 = Real(2) * ss; // |S|^2
        const Real nut = smagorinsky2 * std::sqrt(magS2);
        const Real iso = -(Real(2) / Real(3)) * (nut * (s.xx + s.yy + s.zz) + blin2 * magS2);
        const Real twoNut = Real(2) * nut;
        return {rho * (twoNut * s.xx + iso), rho * twoNut * s.xy, rho * twoNut * s.xz,
                rho * (twoNut * s.yy + iso), rho * twoNut * s.yz, rho * (twoNut * s.zz + iso)};
    }

    // Contribution of neighbour j to a_i.
    SPH_HD static Vec3<Real> acceleration(Real massj, const SymTensor<Real>& taui, Real rhoi,
                                          const SymTensor<Real>& tauj, Real rhoj, Real F,
                                          const Vec3<Real>& rij)
    {
        const Real a = Real(1) / (rhoi * rhoi);
        const Real b = Real(1) / (rhoj * rhoj);
        const Real c = massj * F;
        const Real txx = taui.xx * a + tauj.xx * b, txy = taui.xy * a + tauj.xy * b;
        const Real txz = taui.xz * a + tauj.xz * b, tyy = taui.yy * a + tauj.yy * b;
        const Real tyz = taui.yz * a + tauj.yz * b, tzz = taui.zz * a + tauj.zz * b;
        return {c * (txx * rij.x + txy * rij.y + txz * rij.z),
                c * (txy * rij.x + tyy * rij.y + tyz * rij.z),
                c * (txz * rij.x + tyz * rij.y + tzz * rij.z)};
    }
};

} // namespace scour::sph
