#pragma once
// Dynamic boundary conditions (DBC), Crespo, Gomez-Gesteira & Dalrymple (2007), CMC 5:173:
// wall particles obey the same continuity equation as the fluid (summed over fluid neighbours,
// computeInteraction) and the equation of state, but their positions are fixed or prescribed
// (PrescribedMotion).  The fluid feels them through the pressure and viscous terms.  As in
// DualSPHysics, a wall density is not allowed below rho0 (a wall never pulls the fluid).

#include "core/HostDevice.H"

namespace scour::sph
{

template <class Real> SPH_HD Real clampWallDensity(Real rho, Real rho0)
{
    return rho < rho0 ? rho0 : rho;
}

} // namespace scour::sph
