#pragma once
// An OpenFOAM polyMesh read from <case>/constant/polyMesh (or <case>/<time>/polyMesh): points,
// faces, owner, neighbour and boundary, ascii or binary, plain or gzipped, with the derived
// geometry computed as OpenFOAM computes it (primitiveMeshFaceCentresAndAreas and
// primitiveMeshCellCentresAndVols, face-triangle and face-pyramid decompositions):
//   face centre and area vector: triangles (p_i, p_i+1, c0) around the point average c0; the
//     area vector is half the sum of their normals, the centre their area-weighted centroid;
//   cell centre and volume: pyramids (face, c0) around the face-centre average c0; each has
//     volume |A.(c_f - c0)|/3 and centroid 3/4 c_f + 1/4 c0.
// Conventions (OpenFOAM): internal faces first (their count is the size of neighbour), the face
// normal points from owner to neighbour and out of the domain on boundary faces, patches are
// contiguous ranges [startFace, startFace + nFaces) covering the boundary faces in order.

#include "streams/FoamListReader.H"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace scour
{

struct PolyPatch
{
    std::string name;
    std::string type;                  // patch, wall, empty, symmetryPlane, ...
    std::string physicalType;          // empty when absent
    std::vector<std::string> inGroups; // empty when absent
    FoamLabel nFaces = 0;
    FoamLabel startFace = 0;
};

struct BoundBox
{
    Eigen::Vector3d min{0, 0, 0};
    Eigen::Vector3d max{0, 0, 0};
};

class PolyMesh
{
public:
    using Point = Eigen::Vector3d;

    // Reads the five polyMesh files of "polyMeshDir" (each may be X.gz); FatalIOError naming the
    // file on any malformed, truncated or inconsistent input.
    explicit PolyMesh(const std::filesystem::path& polyMeshDir);
    // The same from readers made by open("points"), open("faces"), open("owner"),
    // open("neighbour") and open("boundary") (e.g. files in memory); "name" names the mesh.
    PolyMesh(const std::string& name,
             const std::function<FoamListReader(const std::string&)>& open);
    // A mesh from arrays (generated meshes, tests); validated as a read one; "name" is used in
    // error messages in place of the file names.
    PolyMesh(std::vector<Point> points, CompactFaceList faces, std::vector<FoamLabel> owner,
             std::vector<FoamLabel> neighbour, std::vector<PolyPatch> patches,
             const std::string& name = "mesh");

    // The polyMesh folder of a case at a time: <case>/<time>/polyMesh when it has a faces file,
    // else <case>/constant/polyMesh (what OpenFOAM does for static meshes).
    static std::filesystem::path polyMeshDir(const std::filesystem::path& caseDir,
                                             const std::string& timeName = "constant");

    FoamLabel nPoints() const { return static_cast<FoamLabel>(points_.size()); }
    FoamLabel nFaces() const { return static_cast<FoamLabel>(owner_.size()); }
    FoamLabel nInternalFaces() const { return static_cast<FoamLabel>(neighbour_.size()); }
    FoamLabel nCells() const { return nCells_; }

    const std::vector<Point>& points() const { return points_; }
    const CompactFaceList& faces() const { return faces_; }
    // The point labels of face f: facePoints(f)[0 .. faceSize(f)).
    FoamLabel faceSize(FoamLabel f) const { return faces_.offsets[f + 1] - faces_.offsets[f]; }
    const FoamLabel* facePoints(FoamLabel f) const
    {
        return faces_.labels.data() + faces_.offsets[f];
    }
    const std::vector<FoamLabel>& owner() const { return owner_; }
    const std::vector<FoamLabel>& neighbour() const { return neighbour_; }
    const std::vector<PolyPatch>& patches() const { return patches_; }
    // The index of the patch named "name", -1 when none.
    int findPatch(const std::string& name) const;

    // Cell-to-face addressing (compact): the faces of cell c are
    // cellFaces()[cellFaceOffsets()[c] .. cellFaceOffsets()[c+1]).
    const std::vector<FoamLabel>& cellFaceOffsets() const { return cellFaceOffsets_; }
    const std::vector<FoamLabel>& cellFaces() const { return cellFaces_; }

    // Derived geometry.
    const std::vector<Point>& faceCentres() const { return faceCentres_; }
    const std::vector<Point>& faceAreas() const { return faceAreas_; } // area vectors
    const std::vector<Point>& cellCentres() const { return cellCentres_; }
    const std::vector<double>& cellVolumes() const { return cellVolumes_; }
    const BoundBox& bounds() const { return bounds_; }

    // Where the mesh came from (the polyMesh folder, or the name given).
    const std::string& name() const { return name_; }

private:
    void validate(const std::string& ownerFile, FoamLabel nCellsFromNote);
    void computeGeometry();

    std::string name_;
    std::vector<Point> points_;
    CompactFaceList faces_;
    std::vector<FoamLabel> owner_;
    std::vector<FoamLabel> neighbour_;
    std::vector<PolyPatch> patches_;
    FoamLabel nCells_ = 0;

    std::vector<FoamLabel> cellFaceOffsets_;
    std::vector<FoamLabel> cellFaces_;
    std::vector<Point> faceCentres_;
    std::vector<Point> faceAreas_;
    std::vector<Point> cellCentres_;
    std::vector<double> cellVolumes_;
    BoundBox bounds_;
};

// Reads a polyBoundaryMesh file (constant/polyMesh/boundary): the patches in order.
std::vector<PolyPatch> readPolyBoundary(const std::filesystem::path& file);
std::vector<PolyPatch> readPolyBoundary(FoamListReader& reader);

} // namespace scour
