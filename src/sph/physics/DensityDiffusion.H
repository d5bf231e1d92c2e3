#pragma once
// delta-SPH density diffusion, the term D_i added to the continuity equation:
//   D_i = delta h c0 sum_j psi_ij . grad_i W_ij V_j,   V_j = m_j / rho_j.
// Molteni & Colagrossi (2009), Comput. Phys. Commun. 180:861, eq. 12:
//   psi_ij = 2 (rho_j - rho_i) r_ji / |r_ij|^2.
// Fourtakas et al. (2019), Comput. Fluids 190:346, eq. 15: the dynamic density only, i.e.
//   (rho_j - rho_i) -> (rho_j - rho_i) - (rho_j^H - rho_i^H),
// with rho^H the hydrostatic density of the Tait EOS (see hydrostaticDifference).
// With grad_i W_ij = F r_ij and r_ji = -r_ij, psi_ij . grad_i W_ij = -2 (rho_j - rho_i) F.
// Applied between fluid particles only (both papers; DBC wall densities are not hydrostatic).

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/Vec3.H"

#include <cmath>
#include <type_traits>

namespace scour::sph
{

// a b rounded on its own, never fused with the sum it feeds (CUDA's __fmul_rn: the compilers may
// contract a plain product into a following add as one FMA, rounded once).  TaylorOnly below: in
// the kernels with the range test the series' product ends its branch, so it is rounded before
// drho - it; without the branch it would flow into that subtraction and be fused, a different
// rounding (seen in the PTX: fma.rn.f32 instead of mul.f32 and sub.f32).
template <class Real> SPH_HD Real productRoundedAlone(Real a, Real b)
{
#if defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<Real, float>)
    {
        return __fmul_rn(a, b);
    }
    else
    {
        return __dmul_rn(a, b);
    }
#else
    return a * b;
#endif
}

template <class Real> struct DensityDiffusion
{
    DensityDiffusionModel model;
    Real coefficient; // delta h c0
    Real rho0, rho0OverB, invGamma;
    Vec3<Real> gravity;

    SPH_HD explicit DensityDiffusion(const Parameters<Real>& p)
        : model(p.diffusion), coefficient(p.delta * p.h * p.c0), rho0(p.rho0),
          rho0OverB(p.rho0 / p.B), invGamma(Real(1) / p.gamma), gravity(p.gravity)
    {
    }

    // Between particles of phase ph (the multiphase interaction diffuses density only between
    // particles of the same phase: across the water-sediment interface the density jumps by the
    // density ratio, which the term would smear).
    SPH_HD DensityDiffusion(const Parameters<Real>& p, const PhaseParameters<Real>& ph)
        : model(p.diffusion), coefficient(p.delta * p.h * ph.c0), rho0(ph.rho0),
          rho0OverB(ph.rho0 / ph.B), invGamma(Real(1) / ph.gamma), gravity(p.gravity)
    {
    }

    // rho_j^H - rho_i^H for r_ij = x_i - x_j.  Hydrostatic pressure P^H(x) = rho0 g.(x - x_s)
    // (g points down, so P grows with depth); P_j^H - P_i^H = rho0 g.(x_j - x_i) = -rho0 g.r_ij,
    // converted to a density difference by the Tait EOS linearised about the pair as in
    // Fourtakas et al. (2019) eq. 16: rho0 [(1 + (P_j^H - P_i^H)/B)^(1/gamma) - 1].
    // TaylorOnly (the CUDA backend's SCOUR_CUDA_TAYLOR_DIFFUSION=1, where
    // taylorHydrostaticHolds): the range test and the pow branch left out, the Taylor branch
    // taken always; the same value wherever |e| < 0.01 holds for every pair.
    template <bool TaylorOnly = false>
    SPH_HD Real hydrostaticDifference(const Vec3<Real>& rij) const
    {
        const Real e = -rho0OverB * dot(gravity, rij);
        // (1 + e)^(1/gamma) - 1 by its Taylor series when |e| is small (always, in practice:
        // |e| <= 2 g h gamma / c0^2 ~ 1e-3), which is exact to float round-off for |e| < 0.01
        // (next term ~ e^4 / gamma) and avoids a pow per pair in the force loop.
        if (TaylorOnly || (e > Real(-0.01) && e < Real(0.01)))
        {
            const Real a1 = invGamma;
            const Real a2 = a1 * (a1 - Real(1)) * Real(0.5);
            const Real a3 = a2 * (a1 - Real(2)) * (Real(1) / Real(3));
            if constexpr (TaylorOnly)
            {
                return productRoundedAlone(rho0 * e, a1 + e * (a2 + e * a3));
            }
            return rho0 * e * (a1 + e * (a2 + e * a3));
        }
        return rho0 * (std::pow(Real(1) + e, invGamma) - Real(1));
    }

    // Contribution of fluid neighbour j to D_i.
    template <bool TaylorOnly = false>
    SPH_HD Real term(Real rhoi, Real rhoj, Real volumej, Real F, const Vec3<Real>& rij) const
    {
        Real drho = rhoj - rhoi;
        if (model == DensityDiffusionModel::Fourtakas)
        {
            drho -= hydrostaticDifference<TaylorOnly>(rij);
        }
        return Real(-2) * coefficient * drho * F * volumej;
    }
};

// Whether |e| = (rho0 / B) |g . r_ij| stays below 0.01 for every pair within the support, with
// 1% to spare for the round-off of e (a few ulps): the Taylor branch of hydrostaticDifference is
// then the one taken at every pair, and TaylorOnly gives the same values.  The benchmark (SPHERIC
// #2, single phase / with the bed): (rho0 / B) |g| support = 6.4e-3 / 5.4e-3 at dp 0.05, 2.6e-3 /
// 2.2e-3 at dp 0.02 (it scales with dp).
template <class Real>
SPH_HD bool taylorHydrostaticHolds(Real rho0OverB, const Vec3<Real>& gravity, Real support)
{
    return rho0OverB * std::sqrt(dot(gravity, gravity)) * support < Real(0.0099);
}

} // namespace scour::sph
