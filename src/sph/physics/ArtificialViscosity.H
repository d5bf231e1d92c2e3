#pragma once
// Artificial viscosity, Monaghan (1992), Annu. Rev. Astron. Astrophys. 30:543, eq. 4.1:
//   a_i += -sum_j m_j Pi_ij grad_i W_ij,
//   Pi_ij = -alpha cbar_ij mu_ij / rhobar_ij  when u_ij . r_ij < 0 (approaching), else 0,
//   mu_ij = h u_ij . r_ij / (r_ij^2 + eta^2),  eta^2 = 0.01 h^2,
// cbar and rhobar the pair means of the sound speed and density.

#include "core/HostDevice.H"
#include "core/Vec3.H"

namespace scour::sph
{

template <class Real> struct ArtificialViscosity
{
    Real alpha, h, eta2;

    // Pi_ij (>= 0 for approaching pairs).
    SPH_HD Real pi(Real uDotR, Real rr, Real ci, Real cj, Real rhoi, Real rhoj) const
    {
        if (uDotR >= Real(0))
        {
            return 0;
        }
        const Real mu = h * uDotR / (rr + eta2);
        // cbar / rhobar = (ci + cj) / (rhoi + rhoj)
        return -alpha * (ci + cj) * mu / (rhoi + rhoj);
    }

    // Pi_ij from the reciprocals invD = 1 / (r_ij^2 + eta^2) and invRhoSum = 1 / (rho_i + rho_j)
    // (the interaction's reciprocal path, ApproximateArithmetic.H: invD is shared with the
    // viscous time-step term): the same formula with two multiplies for the two divisions.
    SPH_HD Real piFromReciprocals(Real uDotR, Real invD, Real ci, Real cj, Real invRhoSum) const
    {
        if (uDotR >= Real(0))
        {
            return 0;
        }
        const Real mu = h * uDotR * invD;
        return -alpha * (ci + cj) * mu * invRhoSum;
    }

    // Contribution of neighbour j to a_i: -m_j Pi_ij F r_ij.
    SPH_HD Vec3<Real> acceleration(Real massj, Real piij, Real F, const Vec3<Real>& rij) const
    {
        return rij * (-massj * piij * F);
    }
};

} // namespace scour::sph
