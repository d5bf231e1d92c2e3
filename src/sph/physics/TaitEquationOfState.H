#pragma once
// Tait equation of state (Batchelor 1967; Monaghan 1994 for WCSPH):
//   P = B [(rho/rho0)^gamma - 1],  B = c0^2 rho0 / gamma,
// and the local speed of sound c = sqrt(dP/drho) = c0 (rho/rho0)^((gamma - 1)/2).
// gamma = 7 (the usual value) takes a multiply-only path.

#include "core/HostDevice.H"
#include "core/Parameters.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct TaitEquationOfState
{
    Real rho0, invRho0, B, gamma, c0;
    bool gamma7;

    SPH_HD explicit TaitEquationOfState(const Parameters<Real>& p)
        : rho0(p.rho0), invRho0(Real(1) / p.rho0), B(p.B), gamma(p.gamma), c0(p.c0),
          gamma7(p.gamma == Real(7))
    {
    }

    // The EOS of one phase (each phase has its own rho0, c0 and gamma).
    SPH_HD explicit TaitEquationOfState(const PhaseParameters<Real>& ph)
        : rho0(ph.rho0), invRho0(Real(1) / ph.rho0), B(ph.B), gamma(ph.gamma), c0(ph.c0),
          gamma7(ph.gamma == Real(7))
    {
    }

    SPH_HD Real pressure(Real rho) const
    {
        if (gamma7)
        {
            return pressureGamma7(B, invRho0, rho);
        }
        const Real x = rho * invRho0;
        return B * (std::pow(x, gamma) - Real(1));
    }

    SPH_HD Real soundSpeed(Real rho) const
    {
        if (gamma7)
        {
            return soundSpeedGamma7(c0, invRho0, rho);
        }
        const Real x = rho * invRho0;
        return c0 * std::pow(x, Real(0.5) * (gamma - Real(1)));
    }

    // The gamma = 7 branches on their own (the same operations), for callers that hold the
    // constants of several phases and select them per neighbour (the lean multiphase interaction).
    SPH_HD static Real pressureGamma7(Real B, Real invRho0, Real rho)
    {
        const Real x = rho * invRho0;
        const Real x2 = x * x;
        const Real x3 = x2 * x;
        return B * (x3 * x3 * x - Real(1));
    }

    SPH_HD static Real soundSpeedGamma7(Real c0, Real invRho0, Real rho)
    {
        const Real x = rho * invRho0;
        return c0 * x * x * x;
    }

    // Inverse: the density giving pressure P (hydrostatic initialisation, Fourtakas correction).
    SPH_HD Real density(Real P) const { return rho0 * std::pow(Real(1) + P / B, Real(1) / gamma); }
};

} // namespace scour::sph
