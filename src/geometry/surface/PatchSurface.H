#pragma once
// The boundary patches of an OpenFOAM polyMesh as a triangulated surface: each face split into
// the triangles (p_i, p_i+1, face centre), the decomposition OpenFOAM itself uses for face
// geometry (PolyMesh.H), so the surface passes exactly through the mesh's boundary faces.

#include "mesh/PolyMesh.H"
#include "surface/TriangleSurface.H"

#include <string>
#include <vector>

namespace scour::geometry
{

// The faces of the named patches (each must exist: FatalError naming the mesh and the valid
// patch names otherwise).
TriangleSurface patchSurface(const PolyMesh& mesh, const std::vector<std::string>& patches);

// The names of the patches of type wall.
std::vector<std::string> wallPatches(const PolyMesh& mesh);

// The axis normal to a 2-D mesh: the one all faces of its empty patches are normal to (OpenFOAM's
// one-cell-thick 2-D meshes, e.g. z for the damBreak tutorial); -1 when the mesh has no empty
// patch.  FatalError if empty faces are not all normal to one axis.
int emptyNormalAxis(const PolyMesh& mesh);

} // namespace scour::geometry
