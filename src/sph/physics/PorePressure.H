#pragma once
// Pore-water pressure and skeleton pressure of saturated sediment (Terzaghi):
//   P_skeleton = P_total - p_pw,  P_total from the sediment phase's own Tait EOS.
// Two models (Parameters::porePressure):
// - EquationOfState, the seed slides / Fourtakas & Rogers (2016) eq. 17: the water EOS on the
//   sediment density ratio, p_pw = B_w ((rho/rho_sat0)^gamma - 1), B_w = c_w^2 rho_w0 / gamma.
//   p_pw is then proportional to P_total (ratio B_w / B_sat), so under a water column of depth h_w
//   the skeleton pressure at rest is (rho_sat - rho_w) g d + (1 - B_w/B_sat) rho_w g h_w: it
//   carries part of the water load, an error that grows with the water depth.
// - Hydrostatic (the default): the pore water is connected to the free water above the bed, so
//   the pore pressure is the water pressure continued into the bed with the water's weight,
//   p_pw(x_i) = p(x_j) + rho_w g.(x_i - x_j).  It is computed as a Shepard average over the
//   neighbours (water: their EOS pressure; sediment: their pore pressure of the previous force
//   evaluation), one Jacobi sweep per force evaluation, so the water pressure diffuses into the
//   bed by about h per evaluation.  Any field p = p_s + rho_w g.(x - x_s) is an exact fixed
//   point for any neighbourhood (each term equals it), so at rest the skeleton pressure is the
//   Terzaghi effective stress (1 - n)(rho_s - rho_w) g d under any water depth, the relation the
//   slides give as P_total = h_w gamma_w + h_s gamma'_sat.  Transient excess pore pressure
//   (consolidation) is not modelled: the pore water drains instantly (the sand beds of the
//   validation cases have permeabilities of mm/s and more).

#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct HydrostaticPorePressure
{
    Real rhoWater;
    Vec3<Real> gravity;
    Real weightedSum = 0, weight = 0;

    // Neighbour j (x_i - x_j = rij) with pressure pj and weight V_j W_ij.
    SPH_HD void add(Real pj, Real volumeKernel, const Vec3<Real>& rij)
    {
        weightedSum += volumeKernel * (pj + rhoWater * dot(gravity, rij));
        weight += volumeKernel;
    }

    SPH_HD Real value(Real fallback) const
    {
        return weight > Real(0) ? weightedSum / weight : fallback;
    }
};

// The slides' pore pressure: the water EOS constant B_w on the sediment density ratio.
template <class Real>
SPH_HD Real equationOfStatePorePressure(Real rho, Real rhoSat0, Real gamma, Real waterB)
{
    const Real x = rho / rhoSat0;
    Real xg;
    if (gamma == Real(7))
    {
        const Real x3 = x * x * x;
        xg = x3 * x3 * x;
    }
    else
    {
        xg = std::pow(x, gamma);
    }
    return waterB * (xg - Real(1));
}

} // namespace scour::sph
