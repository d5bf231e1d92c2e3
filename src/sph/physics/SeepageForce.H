#pragma once
// Seepage force between water and saturated sediment at the bed surface: the generalised Darcy
// law S = K (u_w - u_s), K = n gamma_w / k (SaturatedSediment.H), in the SPH form of the seed
// slides (Fourtakas & Rogers 2016 eq. 24):
//   a_i += sum_{j of the other phase} m_j / (rho_i rho_j) K (u_j - u_i) W_ij.
// The pair term is antisymmetric, so momentum is conserved.

#include "core/HostDevice.H"
#include "core/Vec3.H"

namespace scour::sph
{

// uij = u_i - u_j; K the Darcy coefficient of the sediment of the pair.
template <class Real>
SPH_HD Vec3<Real> seepageTerm(Real massj, Real rhoi, Real rhoj, Real K, Real W,
                              const Vec3<Real>& uij)
{
    return uij * (-massj * K * W / (rhoi * rhoj));
}

// The same term on the interaction's reciprocal path (computeInteraction with Reciprocal = true):
// invRhoiRhoj = (1 / rho_i)(1 / rho_j), the pressure term's, for the division.
template <class Real>
SPH_HD Vec3<Real> seepageTermFromReciprocal(Real massj, Real invRhoiRhoj, Real K, Real W,
                                            const Vec3<Real>& uij)
{
    return uij * (-massj * K * W * invRhoiRhoj);
}

} // namespace scour::sph
