#pragma once
// Laminar viscosity, the Lo & Shao (2002) form of the Morris et al. (1997, J. Comput. Phys.
// 136:214, eq. 8) viscous term:
//   a_i += sum_j m_j 4 nu (r_ij . grad_i W_ij) / ((rho_i + rho_j)(r_ij^2 + eta^2)) u_ij,
// eta^2 = 0.01 h^2.  With grad_i W_ij = F r_ij, r_ij . grad_i W_ij = F r^2 (< 0: the term
// damps the relative velocity u_ij = u_i - u_j).

#include "core/HostDevice.H"
#include "core/Vec3.H"

namespace scour::sph
{

template <class Real> struct LaminarViscosity
{
    Real nu, eta2;

    SPH_HD Vec3<Real> acceleration(Real massj, Real rhoi, Real rhoj, Real F, Real rr,
                                   const Vec3<Real>& uij) const
    {
        const Real c = massj * Real(4) * nu * F * rr / ((rhoi + rhoj) * (rr + eta2));
        return uij * c;
    }
};

} // namespace scour::sph
