#pragma once
// Simple particle set-up for tests and examples (the real pre-processor comes later): regular
// lattice fills of boxes and layers of wall particles around a rectangular tank, with the mDBC
// ghost offsets of the walls.

#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "core/Vec3.H"

#include <cstdint>
#include <functional>

namespace scour::sph
{

// Fills [lo, hi] with particles at lo + (k + 1/2) dp (y = 0 in 2-D).  density(x) gives each
// particle's density (e.g. hydrostatic), mass is rho0 dp^dimension.  Returns the number added.
std::size_t fillBox(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi, double dp,
                    int dimension, double rho0, std::uint32_t typeCode,
                    const std::function<double(const Vec3<double>&)>& density = {},
                    const Vec3<double>& velocity = {0, 0, 0});

// The sides of a rectangular tank [lo, hi] that have walls.
struct TankWalls
{
    bool xMin = true, xMax = true;
    bool yMin = true, yMax = true;  // 3-D only
    bool zMin = true, zMax = false; // open top by default
};

// Adds `layers` layers of wall particles (spacing dp, continuing the lattice of fillBox) outside
// the walled sides of [lo, hi], with type typeCode, density rho0, mass rho0 dp^dimension and the
// mDBC ghost offset: the mirror image across the wall plane (through the corner point at edges
// and corners, English et al. 2022).  Returns the number added.
std::size_t addTankWalls(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi,
                         double dp, int layers, int dimension, double rho0, std::uint32_t typeCode,
                         const TankWalls& walls = {});

// Hydrostatic density of the Tait EOS at depth surfaceZ - z (0 above the surface: rho0).
double hydrostaticDensity(double z, double surfaceZ, const Parameters<double>& p);

} // namespace scour::sph
