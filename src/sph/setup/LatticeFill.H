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
// The particles are appended in the order of a loop over z, y, x (x fastest), ids their indices,
// whatever the number of threads: a large fill runs on the OpenMP threads, so density must be
// safe to call from several threads at once (a function of x only).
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

// The number of particles fillBox(lo, hi, dp, dimension, ...) adds (counted, not built: a caller
// sizes a large set-up before building it).
std::size_t boxLatticeCount(const Vec3<double>& lo, const Vec3<double>& hi, double dp,
                            int dimension);

// Adds `layers` layers of wall particles (spacing dp, continuing the lattice of fillBox) outside
// the walled sides of [lo, hi], with type typeCode, density rho0, mass rho0 dp^dimension and the
// mDBC ghost offset: the mirror image across the wall plane (through the corner point at edges
// and corners, English et al. 2022).  Returns the number added.  Appended in the order of a loop
// over z, y, x of the walls' bounding box that skips the tank's inside, on the OpenMP threads
// when large.
std::size_t addTankWalls(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi,
                         double dp, int layers, int dimension, double rho0, std::uint32_t typeCode,
                         const TankWalls& walls = {});

// The number of wall particles addTankWalls(lo, hi, dp, layers, dimension, ..., walls) adds.
std::size_t tankWallCount(const Vec3<double>& lo, const Vec3<double>& hi, double dp, int layers,
                          int dimension, const TankWalls& walls = {});

// Sets the mass of particles [first, last) to density * dp^dimension, so that each particle's
// volume m/rho is exactly dp^dimension: with a hydrostatic density on a regular lattice the
// kernel sums are then consistent and the column starts in equilibrium (with the common
// m = rho0 dp^d the lattice is too loose at depth, and the pressure gradient settles about
// 2 g (H - z) / c0^2 too high).
void setMassesFromDensity(ParticleSet& set, std::size_t first, std::size_t last, double dp,
                          int dimension);

// Hydrostatic density of the Tait EOS at depth d = surfaceZ - z (rho0 above the surface): the
// exact solution of dP/dz = -rho(P) g with P = B[(rho/rho0)^gamma - 1],
//   rho = rho0 [1 + (gamma - 1)/gamma rho0 g d / B]^(1/(gamma - 1)),
// not the common rho0 [1 + rho0 g d / B]^(1/gamma), which has P = rho0 g d and so is out of
// balance by (rho - rho0) g (about 1% of g at the bottom with c0 = 10 sqrt(g H)).
double hydrostaticDensity(double z, double surfaceZ, const Parameters<double>& p);

} // namespace scour::sph
