#pragma once
// What system/particlesDict (and, with "setFields yes", system/setFieldsDict) asks for: the
// spacing, the domain, the wall entries and the fluid regions, each with the file and line it
// came from for error messages.  Every entry is documented in etc/caseDicts/annotated/
// particlesDict.

#include "mesh/PolyMesh.H"
#include "shapes/Shape.H"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace scour::sphCase
{
struct SphCase;
}

namespace scour::particles
{

// A fluid region: the lattice points inside "shape" become particles of "phase".
struct RegionSpec
{
    std::string name; // the particlesDict entry, or "boxToCell" etc. of setFieldsDict
    geometry::ShapePtr shape;
    int phase = 0; // index into sphProperties phases
    Eigen::Vector3d velocity{0, 0, 0};
    std::string file;
    int line = 0;
};

// A wall: boundary particles in "layers" layers of spacing dp.
//   polyMeshPatches: on the fluid side of the patches (inside the mesh), within layers dp;
//   a shape: on its solid side (inside it unless fluidSide inside), within layers dp of its
//            surface; the rest of the solid side is kept free of fluid.
struct WallSpec
{
    std::string name;
    std::string type;                 // "polyMeshPatches" or a shape type
    geometry::ShapePtr shape;         // shapes
    std::vector<std::string> patches; // polyMeshPatches
    int layers = 3;
    bool fluidInside = false;   // shapes: fluidSide inside (a container)
    std::uint32_t typeCode = 1; // sph::kindFixedBoundary or a moving-boundary code
    std::string file;
    int line = 0;
};

struct ParticlesSpec
{
    std::filesystem::path file; // system/particlesDict
    int line = 0;               // its first entry's line
    double dp = 0;
    int layers = 3;
    bool domainGiven = false;
    BoundBox domain;
    int domainLine = 0;
    std::vector<WallSpec> walls;
    std::vector<RegionSpec> regions;
    std::string log; // notes for the log (surface checks, ...)
};

// Reads <case>/system/particlesDict (and setFieldsDict when asked), resolving phase names against
// constant/sphProperties and motion names against sphDict's motions.  FatalIOError (file, line,
// keyword) for a missing or unknown keyword, a bad value, an unknown phase, patch or motion, a
// surface with holes, or a dp that contradicts sphDict's.
ParticlesSpec readParticlesSpec(const std::filesystem::path& caseDir, const sphCase::SphCase& c);

} // namespace scour::particles
