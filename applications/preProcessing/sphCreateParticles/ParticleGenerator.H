#pragma once
// Places the particles of a ParticlesSpec on the lattice:
//   1. with a polyMesh, the owner cell of every lattice point (CellLocator; -1 outside the mesh);
//   2. walls, in order (a point taken by one wall is not taken by the next):
//      polyMeshPatches: the points inside the mesh within layers*dp of the patches;
//      shapes: the points on the solid side within layers*dp of the surface; the points deeper
//      in the solid are marked solid (no fluid there);
//   2b. with wallReach > 0, the wall particles farther than wallReach from every lattice
//      point open to the fluid (not wall, not solid, inside the mesh) are left out: no fluid
//      particle can come within its support of them (wallUnreachable counts them);
//   3. regions, in order (a later region overrides an earlier one, as in setFields): the points
//      inside the region, inside the mesh (when there is one), not wall and not solid.  The
//      region points that fell on walls or solids are counted (fluid overlapping walls) and the
//      ones outside the mesh too.
// mDBC ghost offsets (English et al. 2022: the ghost node is the mirror image of the wall
// particle across the fluid's boundary):
//   polyMeshPatches: the fluid's boundary is the inner face of the wall layers, at layers*dp
//     from the patch along the inward normal n = (x - x_wall)/d: offset 2 (layers dp - d) n;
//   shapes: the fluid's boundary is the surface itself: offset 2 (x_surface - x), the surface
//     point along the gradient of the distance (central differences, step 1e-4 dp).

#include "ParticlesSpec.H"

#include "lattice/Lattice.H"
#include "mesh/CellLocator.H"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace scour::particles
{

struct GeneratedParticles
{
    // One entry per particle, case coordinates.
    std::vector<geometry::Point> position;
    std::vector<geometry::Point> velocity;
    std::vector<geometry::Point> ghostOffset;
    std::vector<std::int32_t> phase;  // fluid: phase index; walls: 0
    std::vector<std::uint32_t> type;  // engine type code (fluid: sph::fluidCode(phase))
    std::vector<std::int32_t> cell;   // owner cell, -1 outside the mesh or without one
    std::vector<std::size_t> lattice; // lattice index
    std::vector<int> source;          // region index (fluid) or wall index (walls)

    std::vector<std::size_t> regionCount;    // particles of each region (after overrides)
    std::vector<std::size_t> regionOnWalls;  // region points that lie in wall layers
    std::vector<std::size_t> regionInSolids; // ... in a wall shape's solid
    std::vector<std::size_t> regionOutsideMesh;
    std::vector<std::size_t> wallCount;
    std::vector<std::size_t> wallUnreachable; // left out: beyond wallReach of any open point

    std::size_t size() const { return position.size(); }
};

// FatalIOError (the region's or wall's file and line, keyword = its name) for a region that
// does not intersect the domain or ends with no particle, or a wall with no particle.
GeneratedParticles generateParticles(const ParticlesSpec& spec, const geometry::Lattice& lattice,
                                     const BoundBox& domain, const PolyMesh* mesh,
                                     const CellLocator* locator, double wallReach = 0);

} // namespace scour::particles
