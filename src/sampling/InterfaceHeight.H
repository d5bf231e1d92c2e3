#pragma once
// Interface heights along a vertical line (the direction of gravity), from a phase fraction
// sampled at increasing heights s_0 < s_1 < ... < s_n on it:
//
//  * crossingHeight: the highest s where alpha crosses "level" (0.5) going up, i.e. the top of
//    the highest stretch with alpha >= level, linearly interpolated between the two samples
//    around it.  It is where the kernel sum is half the bulk one: the surface of a half-space
//    of particles (PhaseFraction.H).  Used by sphBedProfile (its "crossing" method, the
//    default) for the bed (alpha.sediment) and the water surface (alpha.water +
//    alpha.sediment): it is insensitive to a wall or a rigid floor below the line's start, where
//    alpha is 0, and to entrained bubbles; only a splash dense enough to reach alpha >= 0.5
//    at a sample above the surface moves it.
//  * integratedHeight: s_0 + the trapezoid integral of alpha ds along the line, the thickness
//    of the phase added to the line's start; what OpenFOAM's interfaceHeight function object
//    (Foundation versions; not in v1912) reports as hB: the "integral" method of
//    sphBedProfile.  Robust to splashes above the surface, but it counts bubbles and suspended
//    sediment, and needs the line to start on the floor.
//  * lowestCrossing: the lowest s where alpha rises through "level" going up (the bottom of
//    the lowest stretch with alpha >= level): the floor under a fluid column.

#include <optional>
#include <vector>

namespace scour::sampling
{

// nullopt when no sample reaches "level"; s_n when the top sample still does.  FatalError when
// the sizes differ or s does not increase.
std::optional<double> crossingHeight(const std::vector<double>& s, const std::vector<double>& alpha,
                                     double level = 0.5);

// nullopt when no sample reaches "level"; s_0 when the first does.
std::optional<double> lowestCrossing(const std::vector<double>& s, const std::vector<double>& alpha,
                                     double level = 0.5);

// s_0 + integral of alpha ds (trapezoid rule); s_0 for fewer than two samples.
double integratedHeight(const std::vector<double>& s, const std::vector<double>& alpha);

} // namespace scour::sampling
