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
//   Dry sediment (above the water, or a bed in air): the continuation is anchored only by water.
//   A sediment neighbour's pore pressure p_j is continued with the weight s(p_j) V_j W_ij, and
//   its remaining weight (1 - s) V_j W_ij is an anchor at p = 0 (atmospheric: dry pores), where
//   s(p) = clamp(p / p_wet, 0, 1) and p_wet = rho_w |g| dp, the hydrostatic pressure over one
//   particle spacing.  So a neighbour's pores count as connected to the water in proportion as
//   its pore pressure rises from 0 to p_wet, and the result is never negative (no suction:
//   capillary pressure is not modelled).  Without the anchor a bed with no water neighbours,
//   starting from 0, relaxes to some p = C - rho_w g z (every such field is a fixed point, and the
//   truncated kernel at the bed's top and bottom picks C ~ rho_w g H/2): the sweep then invents a
//   pore pressure of the order of rho_w g H/2 in a dry column (measured: 600 Pa in a dry sand
//   heap 0.1 m high, 40% of its skeleton pressure at the base), and with it a wrong strength.
//   With it a dry bed keeps p_pw = 0, a particle cut off from the water decays to 0 in a few
//   sweeps, and the hydrostatic field of a bed under at least dp of water is still an exact fixed
//   point (every neighbour has s = 1 there and every term of the average equals it).  The ramp is
//   continuous: until session 10 a sediment neighbour counted fully where p_j > 0 and not at all
//   otherwise, a step at the wetting front where one rounding of p_j (one ulp of a reciprocal on
//   the GPU) flipped front particles between 0 and a few Pa and moved their neighbours' pore
//   pressures by ~60 Pa (docs/sedimentModel.md, docs/performance.md session 10).  Near a water
//   table inside a bed the anchors pull the pore pressure down within about one dp of it (a
//   bias below rho_w g dp, the ramp's scale).

#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct HydrostaticPorePressure
{
    Real rhoWater;
    Vec3<Real> gravity;
    Real invWettingPressure; // 1 / p_wet (Parameters::invWettingPressure)
    Real weightedSum = 0, weight = 0;

    // Neighbour j (x_i - x_j = rij) with weight V_j W_ij: a water particle with its EOS
    // pressure pj, or a sediment particle with its pore pressure pj, continued with the weight
    // s(pj) and anchored at 0 with the rest (see above).
    SPH_HD void add(Real pj, Real volumeKernel, const Vec3<Real>& rij, bool water)
    {
        Real s = Real(1);
        if (!water)
        {
            s = pj * invWettingPressure;
            s = s > Real(1) ? Real(1) : (s > Real(0) ? s : Real(0));
        }
        weightedSum += s * volumeKernel * (pj + rhoWater * dot(gravity, rij));
        weight += volumeKernel;
    }

    // Particle i's own previous value p_i, weight V_i W(0) (the relaxation of the sweep).
    SPH_HD void addSelf(Real pi, Real volumeKernel)
    {
        weightedSum += volumeKernel * pi;
        weight += volumeKernel;
    }

    // The new pore pressure, never negative.
    SPH_HD Real value() const
    {
        if (!(weight > Real(0)))
        {
            return Real(0);
        }
        const Real p = weightedSum / weight;
        return p > Real(0) ? p : Real(0);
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
