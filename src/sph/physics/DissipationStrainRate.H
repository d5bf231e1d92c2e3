#pragma once
// The strain-rate magnitude that the viscous operator dissipates (PhaseParameters::strainRate =
// Dissipation; the default, Gradient, is sqrt(2 D':D') of the SPH velocity gradient,
// SedimentRheology.H).
//
// The Morris et al. (1997) term of the sediment (ApparentViscosityTerm.H),
//   a_i = sum_j m_j 2 mu_ij F_ij u_ij / (rho_i rho_j)   (F = (1/r) dW/dr < 0, eta^2 left out),
// dissipates sum_i m_i u_i . a_i = sum_i m_i (mu/rho_i) sum_j V_j F_ij |u_ij|^2 (the pairs
// symmetrised, mu_ij = mu), i.e. per unit volume mu gammaM^2 with
//   gammaM_i^2 = -sum_j V_j F_ij |u_ij|^2 r_ij^2 / (r_ij^2 + eta^2),
// where the continuum dissipates 2 mu D':D' = mu |gammaDot|^2.  For a linear field the two
// agree: in simple shear u_x = gamma z, -sum_j V_j F z_ij^2 -> -(1/d) int F r^2 dV = 1 (the
// kernel's normalisation, int r . grad W dV = -d), so gammaM = gamma.  They differ where the
// velocity is not linear over a support: particle-scale fluctuations (the disordered particles
// of a granular flow), a wall neighbour's no-slip velocity, a yield surface.  With
// mu = tau_y / |gammaDot| the operator then dissipates tau_y gammaM^2 / gammaDot per unit volume,
// more than the plastic work tau_y |gammaDot| of a Coulomb material wherever gammaM > gammaDot,
// which acts as an excess of friction.  Taking gammaM as the rate of the apparent viscosity makes
// the operator's dissipation the plastic work tau_y gammaM exactly, for any velocity field.
// Wall neighbours count with their wall velocity (the no-slip wall of the Morris term).
// Rigid rotation: gammaM^2 = d Omega^2 (the Morris operator is not invariant under rotation),
// the plastic viscosity of a rotating rigid block is lowered accordingly.

#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

// Pair j's share of gammaM_i^2: volumej = m_j / rho_j, F = (1/r) dW/dr, rr = r_ij^2, uij = u_i -
// u_j.
template <class Real>
SPH_HD Real dissipationRateTerm(Real volumej, Real F, Real rr, Real eta2, const Vec3<Real>& uij)
{
    return -volumej * F * dot(uij, uij) * rr / (rr + eta2);
}

// gammaM from the summed square (a truncated kernel can leave a rounding below 0).
template <class Real> SPH_HD Real dissipationStrainRate(Real sum)
{
    return sum > Real(0) ? std::sqrt(sum) : Real(0);
}

} // namespace scour::sph
