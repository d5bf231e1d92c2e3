#pragma once
// Viscous term of the generalised Newtonian sediment (the apparent viscosities mu_i, mu_j of
// SedimentRheology.H, lagged by one force evaluation): the Morris et al. (1997, J. Comput. Phys.
// 136:214, eq. 8) operator with a pair viscosity,
//   a_i += sum_j m_j 2 mu_ij (r_ij . grad_i W_ij) / (rho_i rho_j (r_ij^2 + eta^2)) u_ij,
// the form Shao & Lo (2003) use for their Bingham fluid; with mu_i = mu_j = rho nu it is the
// laminar term of LaminarViscosity.H.  It approximates div(mu grad u), which equals the divergence
// of tau = 2 mu D' for a shear flow u_x(z) (every channel and bed-parallel flow) and differs from
// it in general by (grad u)^T . grad mu (and the trace, zero for a nearly incompressible flow).
//
// Why not the divergence of the stress, sum_j m_j (tau_i + tau_j) / (rho_i rho_j) . grad_i W_ij
// with tau = 2 mu D' from the SPH velocity gradient (Fourtakas & Rogers 2016 eq. 21, the first
// form of this engine): two nested SPH first derivatives do not see a velocity that alternates
// from one particle row to the next (the SPH gradient of it vanishes on a lattice), so that mode
// has no viscous resistance.  In the Bingham channel of testSedimentRheology (no artificial
// viscosity) it grew from the start-up to a row-to-row oscillation of 50% of the plug velocity.
// The Morris operator acts on u_i - u_j directly and damps every mode.
//
// Pair viscosity: the harmonic mean mu_ij = 2 mu_i mu_j / (mu_i + mu_j), the series average that
// keeps the shear stress continuous across a jump of mu (the yield surface of a plug, the top of
// a bed, where mu changes by orders of magnitude within a kernel support; the arithmetic mean lets
// the stiff side drag the sheared side and widens the plug by about a smoothing length).

#include "core/HostDevice.H"
#include "core/Real4.H"
#include "core/SymTensor.H"
#include "core/Vec3.H"
#include "physics/SedimentRheology.H"

namespace scour::sph
{

template <class Real> SPH_HD Real pairViscosity(Real mui, Real muj)
{
    const Real sum = mui + muj;
    return sum > Real(0) ? Real(2) * mui * muj / sum : Real(0);
}

// F = (1/r) dW/dr (grad_i W_ij = F r_ij), rr = r_ij^2, uij = u_i - u_j.
template <class Real>
SPH_HD Vec3<Real> apparentViscosityTerm(Real massj, Real mui, Real rhoi, Real muj, Real rhoj,
                                        Real F, Real rr, Real eta2, const Vec3<Real>& uij)
{
    const Real c = massj * Real(2) * pairViscosity(mui, muj) * F * rr / (rhoi * rhoj * (rr + eta2));
    return uij * c;
}

// --- The rest of div(2 mu D'): the pairwise divergence of S = mu (G^T - (2/d) tr(G) I) ---------
// With G = grad u (G_ab = du_a/dx_b) and 2 D' = G + G^T - (2/d) tr(G) I,
//   div(2 mu D') = div(mu G) + div(S),  S = mu (G^T - (2/d) tr(G) I) = tau - mu G,
// exactly, for any mu(x) and d.  The Morris term above is the div(mu G) part (a pairwise
// difference operator that damps every mode, the row-to-row one included); the second part is
// added as the SPH divergence of a stress in the difference form
//   a_i += sum_j m_j (S_j - S_i) / (rho_i rho_j) . grad_i W_ij
// (the symmetric form (S_i + S_j) applies the traction S_i . n at a free surface through the
// kernel's deficiency: measured, the a = 0.5 column then hardly moves), with S from the lagged
// stress tau = 2 mu D' (ParticleView::stress), the lagged viscosity and the lagged spin W = (G -
// G^T)/2 and divergence tr G of each particle (ParticleView::spinDiv):
//   S = tau/2 - mu (tr G / d) I - mu W.
// For constant mu and an incompressible flow div(S) = mu grad(div u) = 0: the term then adds
// nothing to the Morris operator; it carries (grad u)^T . grad mu (and the trace part), which
// the Morris operator drops where mu varies (the yield surface, the free surface of a granular
// flow), so that the pair sum is the divergence of the objective stress 2 mu D' (for a rigid
// rotation, mu G = mu W, S = -mu W: the Morris term's spurious torque where mu varies is
// cancelled).  A nested SPH derivative does not see the row-to-row mode (its SPH gradient
// vanishes on a lattice), so this term neither damps nor drives it: the Morris term damps it.

// The spin W = (G - G^T)/2 of the SPH velocity gradient G = sum_j V_j (u_j - u_i) (x) grad_i W_ij
// (the sum SpsTurbulence::addStrainRate makes for D), accumulated as {W_yz, W_xz, W_xy}.
template <class Real>
SPH_HD void addSpin(Vec3<Real>& w, Real volumej, Real F, const Vec3<Real>& rij,
                    const Vec3<Real>& uji)
{
    const Vec3<Real> g = rij * (F * volumej); // V_j grad_i W_ij
    w.x += Real(0.5) * (uji.y * g.z - uji.z * g.y);
    w.y += Real(0.5) * (uji.x * g.z - uji.z * g.x);
    w.z += Real(0.5) * (uji.x * g.y - uji.y * g.x);
}

// S = sym + anti: sym = tau/2 - mu (tr G / d) I, anti = -mu W stored as {A_yz, A_xz, A_xy}.
template <class Real> struct TransposedGradientStress
{
    SymTensor<Real> sym;
    Vec3<Real> anti;

    // tau = 2 mu D' (the lagged stress), mu, and {W_yz, W_xz, W_xy, tr G} (the lagged spinDiv).
    SPH_HD TransposedGradientStress(const SymTensor<Real>& tau, Real mu, const Real4<Real>& spinDiv,
                                    int dimension)
    {
        const Real p = mu * spinDiv.w / Real(dimension);
        sym = {Real(0.5) * tau.xx - p, Real(0.5) * tau.xy, Real(0.5) * tau.xz,
               Real(0.5) * tau.yy - p, Real(0.5) * tau.yz, Real(0.5) * tau.zz - p};
        anti = {-mu * spinDiv.x, -mu * spinDiv.y, -mu * spinDiv.z};
    }

    // (S_i + S_j) . r
    SPH_HD static Vec3<Real> pairApply(const TransposedGradientStress& a,
                                       const TransposedGradientStress& b, const Vec3<Real>& r)
    {
        const Real xx = a.sym.xx + b.sym.xx, xy = a.sym.xy + b.sym.xy, xz = a.sym.xz + b.sym.xz;
        const Real yy = a.sym.yy + b.sym.yy, yz = a.sym.yz + b.sym.yz, zz = a.sym.zz + b.sym.zz;
        const Real Ayz = a.anti.x + b.anti.x, Axz = a.anti.y + b.anti.y, Axy = a.anti.z + b.anti.z;
        return {xx * r.x + (xy + Axy) * r.y + (xz + Axz) * r.z,
                (xy - Axy) * r.x + yy * r.y + (yz + Ayz) * r.z,
                (xz - Axz) * r.x + (yz - Ayz) * r.y + zz * r.z};
    }
};

// F = (1/r) dW/dr (grad_i W_ij = F r_ij).
template <class Real>
SPH_HD Vec3<Real> transposedGradientTerm(Real massj, Real rhoi, Real rhoj, Real F,
                                         const Vec3<Real>& rij,
                                         const TransposedGradientStress<Real>& si,
                                         const TransposedGradientStress<Real>& sj)
{
    TransposedGradientStress<Real> mi = si;
    mi.sym = scaled(si.sym, Real(-1));
    mi.anti = si.anti * Real(-1);
    return TransposedGradientStress<Real>::pairApply(mi, sj, rij) * (massj * F / (rhoi * rhoj));
}

} // namespace scour::sph
