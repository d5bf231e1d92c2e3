#pragma once
// Divergence of the viscous stress tau = 2 mu D in SPH form (model.md; Fourtakas & Rogers 2016
// eq. 21):  (1/rho) d tau^ab/dx^b |_i = sum_j m_j (tau_i^ab + tau_j^ab) / (rho_i rho_j)
// dW_ij/dx_i^b. Used for every pair that involves a sediment particle (the liquid's stress is 2
// mu_w D). A wall neighbour carries the stress of particle i itself (zero normal gradient of the
// stress through the wall), so that the wall transmits the shear of the adjacent sediment.

#include "core/HostDevice.H"
#include "core/SymTensor.H"
#include "core/Vec3.H"

namespace scour::sph
{

template <class Real>
SPH_HD Vec3<Real> stressDivergenceTerm(Real massj, const SymTensor<Real>& taui, Real rhoi,
                                       const SymTensor<Real>& tauj, Real rhoj, Real F,
                                       const Vec3<Real>& rij)
{
    const Real c = massj * F / (rhoi * rhoj);
    const Real txx = taui.xx + tauj.xx, txy = taui.xy + tauj.xy, txz = taui.xz + tauj.xz;
    const Real tyy = taui.yy + tauj.yy, tyz = taui.yz + tauj.yz, tzz = taui.zz + tauj.zz;
    return {c * (txx * rij.x + txy * rij.y + txz * rij.z),
            c * (txy * rij.x + tyy * rij.y + tyz * rij.z),
            c * (txz * rij.x + tyz * rij.y + tzz * rij.z)};
}

} // namespace scour::sph
