#pragma once
// Particle exclusion: a particle that leaves the domain, or whose density or speed goes beyond
// the limits of Parameters, is taken out of the simulation, counted and reported with its id,
// the time, its position and the reason: never silently (the most common complaint about
// DualSPHysics is particles "excluded" without explanation).
// checkExclusion is evaluated by integrateParticle after every update, on both backends.

#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/Real4.H"
#include "core/Vec3.H"
#include "neighbours/CellGrid.H"

#include <cmath>
#include <cstdint>
#include <string>

namespace scour::sph
{

enum ExclusionReason : int
{
    exclusionNone = 0,
    exclusionOutOfDomain = 1,
    exclusionDensityTooLow = 2,
    exclusionDensityTooHigh = 3,
    exclusionSpeedTooHigh = 4,
    exclusionNotFinite = 5
};

inline const char* exclusionReasonName(int reason)
{
    switch (reason)
    {
    case exclusionOutOfDomain:
        return "left the domain";
    case exclusionDensityTooLow:
        return "density below the limit";
    case exclusionDensityTooHigh:
        return "density above the limit";
    case exclusionSpeedTooHigh:
        return "speed above the limit";
    case exclusionNotFinite:
        return "position, velocity or density not finite";
    default:
        return "not excluded";
    }
}

// The reason particle (type, position x, velocity and density vr) must leave, or exclusionNone.
template <class Real>
SPH_HD int checkExclusion(std::uint32_t type, const Vec3<double>& x, const Real4<Real>& vr,
                          const CellGridView<Real>& g, const Parameters<Real>& p)
{
    const Real s2 = vr.x * vr.x + vr.y * vr.y + vr.z * vr.z;
    if (!(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) && std::isfinite(s2) &&
          std::isfinite(vr.w)))
    {
        return exclusionNotFinite;
    }
    // Outside [domainMin, domainMax] along a non-periodic axis (the cell grid may extend a little
    // beyond domainMax: whole cells), or outside the grid.
    const bool outside =
        (!p.periodic[0] && (x.x < p.domainMin.x || x.x > p.domainMax.x)) ||
        (p.dimension == 3 && !p.periodic[1] && (x.y < p.domainMin.y || x.y > p.domainMax.y)) ||
        (!p.periodic[2] && (x.z < p.domainMin.z || x.z > p.domainMax.z));
    if (outside || cellKeyOfPosition(x, g) >= g.numCells)
    {
        return exclusionOutOfDomain;
    }
    if (!isFluid(type))
    {
        return exclusionNone;
    }
    // Limits relative to the particle's own phase (after finaliseParameters, phase[0] is the
    // single phase of a one-phase run).
    const Real rho0 = p.phase[phaseIndex(type)].rho0;
    if (vr.w < p.rhoMinFactor * rho0)
    {
        return exclusionDensityTooLow;
    }
    if (vr.w > p.rhoMaxFactor * rho0)
    {
        return exclusionDensityTooHigh;
    }
    if (s2 > p.speedMax * p.speedMax)
    {
        return exclusionSpeedTooHigh;
    }
    return exclusionNone;
}

// One excluded particle, as reported (host side).
struct ExcludedParticle
{
    std::uint32_t id = 0;
    double time = 0;
    Vec3<double> position{0, 0, 0};
    Vec3<double> velocity{0, 0, 0};
    double density = 0;
    int reason = exclusionNone;
};

inline std::string describe(const ExcludedParticle& e)
{
    return "particle " + std::to_string(e.id) + " excluded at t = " + std::to_string(e.time) +
           " s, position (" + std::to_string(e.position.x) + " " + std::to_string(e.position.y) +
           " " + std::to_string(e.position.z) + "), density " + std::to_string(e.density) + ": " +
           exclusionReasonName(e.reason);
}

} // namespace scour::sph
