#pragma once
// External accelerations acting on fluid particles: gravity plus a constant body force (e.g. the
// driving force F of the Morris et al. (1997) Poiseuille flow).  Kept apart from gravity because
// the Fourtakas et al. (2019) density diffusion uses gravity alone for the hydrostatic part.

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/Vec3.H"

namespace scour::sph
{

template <class Real> SPH_HD Vec3<Real> bodyAcceleration(const Parameters<Real>& p)
{
    return p.gravity + p.bodyForce;
}

} // namespace scour::sph
