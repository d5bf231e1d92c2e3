#pragma once
// Phase fractions along vertical lines (against gravity) and the levels read from them: the
// floor under the fluid, the sediment bed and the water surface, per column.  sphBedProfile
// evaluates one column per sample point of its lines; sphProbes-like tools one per location.
//
// The elevation of a point x is e = up . x (up = -g/|g|).  A column through the point p is
// sampled at e = eMin, eMin + de, ..., eMax (the points p + (e - up.p) up), all columns in one
// ParticleSampler::interpolate call.  The sampler must carry the three phase groups
// (PhaseFraction.H).  Levels (InterfaceHeight.H):
//   floor   = the top of the wall under the fluid: the highest elevation below the fluid's first
//             sample with alpha_water + alpha_sediment >= 0.5 where the boundary fraction
//             beta = S_boundary / S_ref crosses 0.5 (the wall surface, halfway between the
//             wall particles and the fluid); lowestCrossing(alpha_water + alpha_sediment, 0.5)
//             when the column has no wall particles
//   crossing method (default)
//     bed     = crossingHeight(alpha_sediment, 0.5), the floor when the column holds no
//               sediment reaching 0.5 (a bed scoured down to the rigid bottom)
//     surface = crossingHeight(alpha_water + alpha_sediment, 0.5)
//   integral method (OpenFOAM's interfaceHeight: thickness from the boundary)
//     bed     = floor + integral from the floor of alpha_sediment de
//     surface = floor + integral from the floor of (alpha_water + alpha_sediment) de
// A column with no fluid reaching 0.5 is "dry" and has no levels.

#include "ParticleSampler.H"

#include <Eigen/Core>

#include <vector>

namespace scour::sampling
{

struct VerticalProfile
{
    std::vector<double> elevation;
    std::vector<double> water;    // alpha.water
    std::vector<double> sediment; // alpha.sediment
    std::vector<double> boundary; // beta = S_boundary / S_ref (not clipped)
};

enum class HeightMethod
{
    crossing,
    integral
};

struct ColumnLevels
{
    bool wet = false; // false: no level below is meaningful
    double floor = 0;
    double bed = 0;
    double surface = 0;
};

// FatalError unless eMax > eMin, de > 0, |up| = 1 and the sampler has nPhaseGroups groups.
std::vector<VerticalProfile> sampleColumns(const ParticleSampler& sampler,
                                           const std::vector<Eigen::Vector3d>& through,
                                           const Eigen::Vector3d& up, double eMin, double eMax,
                                           double de, double reference);

ColumnLevels columnLevels(const VerticalProfile& profile, HeightMethod method);

} // namespace scour::sampling
