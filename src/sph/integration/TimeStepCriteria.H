#pragma once
// Variable time step (Monaghan & Kos 1999; Dominguez et al. 2022 eqs. 26-27):
//   dt = CFL min(dt_f, dt_cv),
//   dt_f  = min_i sqrt(h / |a_i|)                              (force criterion),
//   dt_cv = min_i h / (c_i + h max_j |u_ij . r_ij| / (r_ij^2 + eta^2))  (sound speed + viscous),
// and, with laminar viscosity, the explicit viscous diffusion limit dt_nu = 0.125 h^2 / nu
// (Morris et al. 1997, eq. 12), also for the apparent viscosity of the multiphase model.  The
// per-particle terms are reduced over all particles by the backend (max |a|, max c, max viscous
// term).

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "physics/TaitEquationOfState.H"

#include <cmath>

namespace scour::sph
{

// The maxima the time step needs (and diagnostics): reduced by Backend::reduce.
template <class Real> struct StepReductions
{
    Real maxAcceleration = 0; // max |a| over fluid particles
    Real maxSoundSpeed = 0;   // max c_i
    Real maxViscousTerm = 0;  // max_i max_j |u_ij . r_ij| / (r_ij^2 + eta^2)
    Real maxSpeed = 0;        // max |u| over fluid particles
    Real maxViscosity = 0;    // multiphase: max apparent kinematic viscosity mu / rho
};

// Particle i's contribution (every member is reduced with max).
template <class Real>
SPH_HD StepReductions<Real> reductionTerms(unsigned i, const ParticleView<Real>& v,
                                           const Parameters<Real>& p)
{
    StepReductions<Real> r;
    if (!isFluid(v.type[i]))
    {
        return r;
    }
    const Real4<Real> a = v.accDrho[i];
    const Real4<Real> u = v.velRho[i];
    const TaitEquationOfState<Real> eos(p.phase[phaseIndex(v.type[i])]);
    r.maxAcceleration = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    r.maxSoundSpeed = eos.soundSpeed(u.w);
    r.maxViscousTerm = v.viscDt[i];
    r.maxSpeed = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
    if (p.multiphase)
    {
        r.maxViscosity = v.sediment[i].y / u.w;
    }
    return r;
}

template <class Real>
SPH_HD StepReductions<Real> combineReductions(const StepReductions<Real>& a,
                                              const StepReductions<Real>& b)
{
    StepReductions<Real> r;
    r.maxAcceleration =
        a.maxAcceleration > b.maxAcceleration ? a.maxAcceleration : b.maxAcceleration;
    r.maxSoundSpeed = a.maxSoundSpeed > b.maxSoundSpeed ? a.maxSoundSpeed : b.maxSoundSpeed;
    r.maxViscousTerm = a.maxViscousTerm > b.maxViscousTerm ? a.maxViscousTerm : b.maxViscousTerm;
    r.maxSpeed = a.maxSpeed > b.maxSpeed ? a.maxSpeed : b.maxSpeed;
    r.maxViscosity = a.maxViscosity > b.maxViscosity ? a.maxViscosity : b.maxViscosity;
    return r;
}

// The time step from the reduced maxima.
template <class Real>
Real timeStepFromCriteria(const StepReductions<Real>& r, const Parameters<Real>& p)
{
    if (p.dtFixed > Real(0))
    {
        return p.dtFixed;
    }
    const Real big = Real(1e30);
    const Real dtf = r.maxAcceleration > Real(0) ? std::sqrt(p.h / r.maxAcceleration) : big;
    const Real c = r.maxSoundSpeed > p.c0 ? r.maxSoundSpeed : p.c0;
    const Real dtcv = p.h / (c + p.h * r.maxViscousTerm);
    Real dt = p.cfl * (dtf < dtcv ? dtf : dtcv);
    if (p.viscosity != ViscosityModel::Artificial && p.nu > Real(0))
    {
        const Real dtnu = Real(0.125) * p.h * p.h / p.nu;
        dt = dtnu < dt ? dtnu : dt;
    }
    if (r.maxViscosity > Real(0))
    {
        // The apparent viscosity of the sediment rheology (capped at muMax) and the suspension.
        const Real dtmu = Real(0.125) * p.h * p.h / r.maxViscosity;
        dt = dtmu < dt ? dtmu : dt;
    }
    return dt < p.dtMin ? p.dtMin : dt;
}

} // namespace scour::sph
