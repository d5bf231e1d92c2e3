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
#include "core/Vec3.H"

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

} // namespace scour::sph
