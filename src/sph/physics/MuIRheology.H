#pragma once
// The mu(I) rheology of dense granular flow (Jop, Forterre & Pouliquen 2006, Nature 441:727), the
// continuum model with which Lagree, Staron & Popinet (2011, J. Fluid Mech. 686:378) reproduce the
// planar column collapse: a friction coefficient that grows with the inertial number
//   I = |gammaDot| d / sqrt(p / rho_s)          (Jop et al. 2006, eq. 1; GDR MiDi 2004)
// from mu_s at I -> 0 (the static friction, tan of the angle at which a layer on an incline
// stops) to mu_2 at I -> infinity,
//   mu(I) = mu_s + (mu_2 - mu_s) / (I0 / I + 1),
// and the stress tau = mu(I) p D'/|D'| of a viscous fluid with the apparent viscosity
//   eta = (mu(I) p + k_c) / |gammaDot|        (Jop et al. 2006, eq. 2; k_c the cohesion, 0 for
// the cohesionless grains of the paper), regularised as the other rheologies (SedimentRheology.H):
// capped at muMax, which enters the viscous time-step limit 0.125 h^2 rho / muMax.
// p is the skeleton pressure the Drucker-Prager yield stress uses (max(P', 0), Terzaghi: the
// total EOS pressure less the pore pressure; the whole pressure of a dry bed), d the grain
// diameter, rho_s the grain density; |gammaDot| = sqrt(2 D':D'), Jop's |gammaDot| (=
// |du/dz| in simple shear), so that as I -> 0 the stress is the Coulomb yield stress mu_s p + k_c
// of DruckerPragerYield.H with alpha_phi = mu_s (the shear-plane match).
// The defaults (PhaseParameters): Jop et al.'s glass beads, mu_s = tan(20.9 deg), mu_2 =
// tan(32.76 deg), I0 = 0.279, d = 0.5 mm; mu_s follows the phase's friction angle unless given,
// mu_2 = mu_s + (tan(32.76 deg) - tan(20.9 deg)) unless given.

#include "core/HostDevice.H"
#include "core/Parameters.H"

#include <cmath>

namespace scour::sph
{

// The default mu_2 - mu_s: the friction increment of Jop et al.'s (2006) glass beads,
// tan(32.76 deg) - tan(20.9 deg) = 0.2616 (host only: the case reader and finaliseParameters).
inline double muIDefaultFrictionIncrement()
{
    const double degree = 3.14159265358979323846 / 180.0;
    return std::tan(32.76 * degree) - std::tan(20.9 * degree);
}

// I / (I0 + I) with I = gammaDot d sqrt(rho_s / p), written without the quotient by p so that it
// is 1 at p = 0 (no confinement: any shear is fast) and 0 at gammaDot = 0 (also for p = 0).
template <class Real>
SPH_HD Real muIRateFraction(Real gammaDot, Real p, Real grainDiameter, Real grainDensity, Real i0)
{
    const Real fast = gammaDot * grainDiameter * std::sqrt(grainDensity);
    const Real slow = i0 * std::sqrt(p > Real(0) ? p : Real(0));
    return fast > Real(0) ? fast / (slow + fast) : Real(0);
}

// The inertial number itself (for output and tests; infinite at p = 0 with gammaDot > 0).
template <class Real>
SPH_HD Real inertialNumber(Real gammaDot, Real p, Real grainDiameter, Real grainDensity)
{
    return gammaDot * grainDiameter / std::sqrt(p / grainDensity);
}

// mu(I) of a sediment phase at strain rate gammaDot and skeleton pressure p.
template <class Real>
SPH_HD Real muIFriction(const PhaseParameters<Real>& ph, Real gammaDot, Real p)
{
    return ph.muS + (ph.mu2 - ph.muS) * muIRateFraction(gammaDot, p, ph.muIGrainDiameter,
                                                        ph.muIGrainDensity, ph.muI0);
}

// Apparent viscosity [Pa s] (mu(I) max(p, 0) + k_c) / |gammaDot|, capped at muMax; 0 where the
// material carries no stress (cohesionless at p <= 0).
template <class Real>
SPH_HD Real muIViscosity(const PhaseParameters<Real>& ph, Real gammaDot, Real skeletonPressure)
{
    const Real p = skeletonPressure > Real(0) ? skeletonPressure : Real(0);
    const Real tau = muIFriction(ph, gammaDot, p) * p + ph.yieldKappa;
    if (!(tau > Real(0)))
    {
        return Real(0);
    }
    return tau < ph.muMax * gammaDot ? tau / gammaDot : ph.muMax;
}

// Yielded: sheared below the cap.  The model's flag mu |gammaDot| > tau_y (ComputeInteraction.H)
// is the same for p > 0 (the uncapped stress mu(I) p + k_c exceeds mu_s p + k_c for any I > 0)
// but not at p = 0 without cohesion, where mu(I) carries no stress at all and the grain is free:
// it must not be held as unyielded.
template <class Real>
SPH_HD bool muIYielded(const PhaseParameters<Real>& ph, Real gammaDot, Real mu)
{
    return gammaDot > Real(0) && mu < ph.muMax;
}

} // namespace scour::sph
