#pragma once
// What stops a run and why (host code; the application decides what stops it, see
// docs/reliability.md): the kind of fault, the particles involved, and the likely cause read
// from the facts of the step, in words a user can act on.
//
//   * notFinite      a position, velocity or density became NaN or Inf;
//   * beyondLimits   density or speed beyond sphDict limits (with limits { action stop; });
//   * leftDomain     a particle left the domain (with action stop);
//   * escapedWall    a fluid particle is behind a wall it started inside (WallEnclosure.H);
//   * dtCollapse     the time step of the stability criteria fell below the floor (dtFloor).

#include "diagnostics/ParticleExclusion.H"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace scour::sph
{

enum class FaultKind
{
    none,
    notFinite,
    beyondLimits,
    leftDomain,
    escapedWall,
    dtCollapse
};

inline const char* faultName(FaultKind k)
{
    switch (k)
    {
    case FaultKind::notFinite:
        return "numerical instability: values not finite";
    case FaultKind::beyondLimits:
        return "particles beyond the limits of system/sphDict";
    case FaultKind::leftDomain:
        return "particles left the domain";
    case FaultKind::escapedWall:
        return "particles escaped through the walls";
    case FaultKind::dtCollapse:
        return "the time step collapsed";
    default:
        return "no fault";
    }
}

// The facts of the failing step that the likely cause is read from (engine units: m, s, kg).
struct StepFacts
{
    double dt = 0;         // the step taken
    double dtCriteria = 0; // the stability criteria's step (before cuts to write times)
    double dtAtRest = 0;   // CFL h / c0 and the viscous limits (DerivedNumbers)
    double dtFloor = 0;    // the floor of dtCriteria
    double dtFixed = 0;    // sphDict dtFixed (0: none)
    double cfl = 0.2;
    double h = 0;
    double dp = 0;
    double c0 = 0;              // phase 0's speed of sound
    double maxSpeed = 0;        // of the step's reductions
    double maxAcceleration = 0; // of the step's reductions
    double maxSoundSpeed = 0;   // of the step's reductions
    double rhoMinFactor = 0.7, rhoMaxFactor = 1.3, speedMax = 1e30;
};

// The kind of fault of excluded particles of reason "reason".
inline FaultKind faultOfExclusion(int reason)
{
    switch (reason)
    {
    case exclusionNotFinite:
        return FaultKind::notFinite;
    case exclusionOutOfDomain:
        return FaultKind::leftDomain;
    case exclusionDensityTooLow:
    case exclusionDensityTooHigh:
    case exclusionSpeedTooHigh:
        return FaultKind::beyondLimits;
    default:
        return FaultKind::none;
    }
}

// The likely cause of a fault, one paragraph.  "particles": those involved (their velocities
// give the displacement of the last step); "reason": for beyondLimits, the exclusion reason.
inline std::string likelyCause(FaultKind kind, int reason, const StepFacts& f,
                               const std::vector<ExcludedParticle>& particles)
{
    std::ostringstream os;
    double fastest = 0;
    for (const ExcludedParticle& e : particles)
    {
        const double s = std::sqrt(e.velocity.x * e.velocity.x + e.velocity.y * e.velocity.y +
                                   e.velocity.z * e.velocity.z);
        fastest = std::isfinite(s) && s > fastest ? s : fastest;
    }
    const double reach = fastest * f.dt / f.h; // the last step's displacement in h
    switch (kind)
    {
    case FaultKind::notFinite:
        if (f.dtFixed > 0)
        {
            os << "the fixed time step dtFixed = " << f.dtFixed
               << " s is larger than the stability criteria allow (about " << f.dtAtRest
               << " s at rest, CFL h/c0): remove dtFixed or lower it";
        }
        else
        {
            os << "an unstable step: the pressure or viscous forces grew faster than the time "
                  "step can follow (this step dt = "
               << f.dt << " s, " << f.dtAtRest << " s at rest). Lower CFL (now " << f.cfl
               << "), check that c0 = " << f.c0
               << " m/s is at least 10 times the fastest flow (coefSound), and that the initial "
                  "particles neither overlap nor start far from their equilibrium density";
        }
        break;
    case FaultKind::beyondLimits:
        if (reason == exclusionDensityTooHigh)
        {
            os << "compression beyond rhoMaxFactor " << f.rhoMaxFactor
               << ": the flow is too fast for the speed of sound (fastest " << f.maxSpeed
               << " m/s against c0 = " << f.c0
               << " m/s; weakly compressible SPH needs c0 >= 10 max|u|, Monaghan 1994: raise "
                  "coefSound or c0), or fluid is pressed into a wall (more wall layers, mDBC)";
        }
        else if (reason == exclusionDensityTooLow)
        {
            os << "expansion below rhoMinFactor " << f.rhoMinFactor
               << ": the fluid is torn apart (tensile instability at negative pressure, a "
                  "splash); lower rhoMinFactor for splashing flows or use shifting (Lind)";
        }
        else
        {
            os << "a speed above speedMax = " << f.speedMax
               << " m/s: an impact faster than the case expects, or the start of a blow-up "
                  "(fastest "
               << fastest << " m/s)";
        }
        break;
    case FaultKind::leftDomain:
        os << "the fastest of these particles moved " << fastest * f.dt << " m = " << reach
           << " h in the last step; ";
        if (reach > 0.5)
        {
            os << "more than half a smoothing length per step: the time step is too large for "
                  "the speed (lower CFL), and such particles jump through wall layers";
        }
        else
        {
            os << "the domain is too small for the flow (sphDict domain min/max or margin), or "
                  "the particles got past the walls";
        }
        break;
    case FaultKind::escapedWall:
        os << "the wall leaked: particles pass DBC walls that are thinner than the kernel "
              "support (give at least "
           << std::ceil(2 * f.h / f.dp) << " layers for 2h = " << 2 * f.h
           << " m), or that fluid hits faster than the pressure can stop it (fastest " << fastest
           << " m/s, c0 = " << f.c0 << " m/s: c0 >= 10 max|u|); the last step moved them " << reach
           << " h" << (reach > 0.5 ? " (more than 0.5 h a step: lower CFL)" : "")
           << "; mDBC walls hold better";
        break;
    case FaultKind::dtCollapse:
        os << "the stability criteria's time step fell to " << f.dtCriteria
           << " s, below the floor " << f.dtFloor << " s (limits dtFloor; the step at rest is "
           << f.dtAtRest << " s): the largest acceleration is " << f.maxAcceleration
           << " m/s^2 (criterion sqrt(h/|a|) = "
           << (f.maxAcceleration > 0 ? std::sqrt(f.h / f.maxAcceleration) : 0.0)
           << " s), the largest speed of sound " << f.maxSoundSpeed
           << " m/s: a blow-up is under way (lower CFL; check the initial state for overlapping "
              "or over-dense particles)";
        break;
    default:
        break;
    }
    return os.str();
}

} // namespace scour::sph
