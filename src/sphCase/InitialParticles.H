#pragma once
// Checks of the particles a run starts from (not a restart), before any time step: faults of
// the geometry that the dictionaries alone cannot show.
//   * every phase of constant/sphProperties has fluid particles (a phase without any is a
//     region that was forgotten or lies entirely in a wall);
//   * no two particles closer than half a particle spacing (overlapping walls, a region that
//     overlaps a wall, two regions on top of each other: DBC walls inside fluid blow up at the
//     first step, and co-located particles make a zero pair distance);
//   * no wall across a periodic axis (a periodic flow must pass the periodic boundary: wall
//     particles that cover the fluid's whole cross-section at one position along that axis
//     block it).
// Each fault is a FatalIOError naming the dictionary entry that governs it (sphProperties
// phases, sphDict domain), the particle ids and positions (case coordinates) and what to fix.

#include "SphCase.H"
#include "core/ParticleSet.H"

namespace scour::sphCase
{

// "c" completed (completeParameters); "particles" in engine coordinates.
void checkInitialParticles(const SphCase& c, const sph::ParticleSet& particles);

} // namespace scour::sphCase
