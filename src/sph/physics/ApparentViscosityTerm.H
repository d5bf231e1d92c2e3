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
//
// Two forms (Parameters::sedimentPairs, sphDict viscosity { sedimentPairs ...; }):
// - Harmonic (the default): the operator as above, r^2 + eta^2 in the denominator (Morris et al.
//   1997 eq. 8, eta^2 = 0.01 h^2) and the harmonic mean for every pair;
// - Series: the guard as a floor, max(r^2, eta^2), and between two particles of the same fluid
//   phase the series mean of a viscosity that varies exponentially between them,
//     mu_ij = 1 / int_0^1 ds / (mu_i (mu_j/mu_i)^s) = mu_i mu_j ln(mu_j/mu_i) / (mu_j - mu_i)
//           = sqrt(mu_i mu_j) (x/2) / sinh(x/2),  x = ln(mu_j/mu_i)
//   (between the harmonic and the geometric mean, (x/2)/sinh(x/2) against 1/cosh(x/2) and 1 times
//   sqrt(mu_i mu_j): the three agree to first order in x for a smooth mu); a wall pair, and a pair
//   across a material boundary (liquid-sediment: a jump of mu, not a smooth variation), keep the
//   harmonic mean.
// Why Series: r^2 + eta^2 weakens every lattice pair (by 2.2% at r = dp, h = 1.5 dp; the SPH
// Laplacian of the lattice by 1.5%) at every resolution, since eta^2 scales with h^2; the floor
// keeps the guard's job (a finite quotient as r -> 0, which two particles never reach) without
// that bias.  In a Bingham channel the 1.5% acts as a 1.5% larger driving gradient, which the
// plug amplifies to (1 + 2 y0/(h - y0)) 1.5% of u_max: 4.5% at y0 = h/2, an error that does not
// fall with dp.  Near a yield surface mu grows by two orders of magnitude over a few particle
// spacings (mu = tau_y/|gammaDot| + mu_p, |gammaDot| -> 0 at the plug edge): an exponential
// variation is the closer model of it than a jump at the pair's midpoint, and the harmonic mean
// lets the plug-edge pairs shear too easily (with the floor, at y0 = h/2 and 30-40 particles
// across: the plug 3.8-3.4% fast, against 0.8-1.2% with the series mean).
// Measured in tests/sph/testSedimentRheology.C and docs/sedimentModel.md ("Bingham xi = 0.5
// (session 7)"): the Bingham channel at y0 = h/2 within 1.9% of u_max at 40 particles across
// with Series and the scaled ghost system, against 4.0-4.4% with Harmonic at every resolution
// from 30 to 80 across.  Not the default: the rest of the steep wedge of testSedimentBed.C (a
// creep state of the capped viscosity) moves with any change of the pair weights at the lattice
// distances, and fails its 1-degree steadiness with Series (see that document).

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/Vec3.H"
#include "kernels/ApproximateArithmetic.H"

#include <cmath>

namespace scour::sph
{

template <class Real> SPH_HD Real pairViscosity(Real mui, Real muj)
{
    const Real sum = mui + muj;
    return sum > Real(0) ? Real(2) * mui * muj / sum : Real(0);
}

// The series mean of a viscosity varying exponentially from mui to muj (above); 0 where either
// is not positive (a grain without confinement under mu(I) carries no stress).  The square roots
// taken apart keep the product within float range for any cap; |x| < 1e-3: the series of
// (x/2)/sinh(x/2) to x^2 (the next term, 7 x^4/5760, is below float's epsilon there).
template <class Real> SPH_HD Real seriesViscosity(Real mui, Real muj)
{
    if (!(mui > Real(0)) || !(muj > Real(0)))
    {
        return Real(0);
    }
    const Real x = std::log(muj / mui);
    const Real geometric = std::sqrt(mui) * std::sqrt(muj);
    if (std::fabs(x) < Real(1e-3))
    {
        return geometric * (Real(1) - x * x / Real(24));
    }
    const Real half = Real(0.5) * x;
    return geometric * half / std::sinh(half);
}

// F = (1/r) dW/dr (grad_i W_ij = F r_ij), rr = r_ij^2, uij = u_i - u_j; samePhase: j is a fluid
// particle of i's phase (not a wall, not another phase).
template <class Real>
SPH_HD Vec3<Real> apparentViscosityTerm(Real massj, Real mui, Real rhoi, Real muj, Real rhoj,
                                        Real F, Real rr, Real eta2, const Vec3<Real>& uij,
                                        SedimentViscousPairs form, bool samePhase)
{
    const bool series = form == SedimentViscousPairs::Series;
    const Real mu = series && samePhase ? seriesViscosity(mui, muj) : pairViscosity(mui, muj);
    const Real guarded = series ? (rr > eta2 ? rr : eta2) : rr + eta2;
    const Real c = massj * Real(2) * mu * F * rr / (rhoi * rhoj * guarded);
    return uij * c;
}

// The same term on the interaction's reciprocal path (computeInteraction with Reciprocal = true,
// kernels/ApproximateArithmetic.H): its divisions as multiplies by reciprocals.  The caller holds
// invRhoiRhoj = (1 / rho_i)(1 / rho_j) (the pressure term's) and invD = 1 / (r^2 + eta^2) (the
// viscous time-step term's), which is the Harmonic form's guard, so that this form takes one
// approximate reciprocal of its own, the harmonic mean's 1 / (mu_i + mu_j); the Series form adds
// the reciprocal of its floor max(r^2, eta^2) (and keeps the IEEE operations of its series mean,
// seriesViscosity, a rarely chosen form).  On the host and in double the reciprocals are IEEE
// divisions: within an ulp or two of apparentViscosityTerm.
template <class Real> SPH_HD Real pairViscosityFromReciprocal(Real mui, Real muj)
{
    const Real sum = mui + muj;
    return sum > Real(0) ? Real(2) * mui * muj * approximateReciprocal(sum) : Real(0);
}

template <class Real>
SPH_HD Vec3<Real> apparentViscosityTermFromReciprocals(Real massj, Real mui, Real muj, Real F,
                                                       Real rr, Real eta2, Real invD,
                                                       Real invRhoiRhoj, const Vec3<Real>& uij,
                                                       SedimentViscousPairs form, bool samePhase)
{
    const bool series = form == SedimentViscousPairs::Series;
    const Real mu =
        series && samePhase ? seriesViscosity(mui, muj) : pairViscosityFromReciprocal(mui, muj);
    const Real invGuarded = series ? approximateReciprocal(rr > eta2 ? rr : eta2) : invD;
    const Real c = massj * Real(2) * mu * F * rr * (invRhoiRhoj * invGuarded);
    return uij * c;
}

} // namespace scour::sph
