#pragma once
// The particle fields of a time directory's SPH cloud (sphCase/SphCloud.H) by name, as the
// sampler takes them: one value (or vector) per particle of readSphCloud's cloud, in its order.
//   U, rho, mass, ghostOffset, phase, origId, type   the cloud's own fields
//   any other name (p, or a field a solver adds)     <t>/uniform/lagrangian/<cloud>/sphParticles/
//                                                    <name> when present (every particle), else
//                                                    <t>/lagrangian/<cloud>/<name> (only the
//                                                    particles inside the mesh) matched to the
//                                                    cloud's particles by origId
// A particle the file does not cover (outside the mesh: in practice wall particles) gets NaN:
// ParticleSampler leaves it out of that field's Shepard sums.  scourSphFoam writes p into the
// lagrangian cloud only (the Tait pressure of its equation of state), hence the look-up.

#include "ParticleSampler.H"

#include "SphCloud.H"

#include <filesystem>
#include <string>

namespace scour::sampling
{

// FatalError naming the file when the field is missing, is not a scalarField, vectorField or
// labelField, or its length does not match its cloud (or when the lagrangian origId does not
// name the cloud's particles).
ParticleField readParticleField(const std::filesystem::path& timeDir, const std::string& cloudName,
                                const sphCase::SphCloudData& cloud, const std::string& name);

// True when readParticleField would find the field (the cloud's own fields always exist).
bool particleFieldExists(const std::filesystem::path& timeDir, const std::string& cloudName,
                         const std::string& name);

} // namespace scour::sampling
