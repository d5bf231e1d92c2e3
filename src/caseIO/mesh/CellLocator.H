#pragma once
// Point-to-cell location on a PolyMesh: which cell contains a point, or -1 when the point is
// outside the mesh.  ScourSPH needs it to write correct owner-cell indices of cloud positions
// (foamToVTK tracks from a wrong hint across non-convex meshes, and a -1 index costs ~70 us per
// particle there: ../shared/docs/openfoam-interop.md section 3).
//
// Spatial index: a uniform grid of bins over the mesh bounding box; each bin lists, in increasing
// cell order, the cells whose bounding box (grown by the tolerance) overlaps it.  The bin size is
// about 2/3 of the mean cell extent along each axis, so a bin holds a handful of candidates.
//
// Containment, exact for any polyhedron that is star-shaped about its centre:
//   * convex cells (every point of the cell on the inner side of every face plane, to 1e-8 of
//     the cell size, so also every face planar): the point is inside when it is on the inner side
//     of every face plane, n_f . (p - c_f) <= tol;
//   * other cells (non-convex, warped faces): OpenFOAM's decomposition into tetrahedra
//     (cell centre, face centre, p_i, p_i+1) over all face edges; the point is inside when it is
//     inside one of them (again within tol).  Neighbouring cells share the face triangles, so
//     the tetrahedra of the mesh tile it without gaps.
// tol is 1e-9 of the mesh bounding-box diagonal: a point on a face belongs to both cells (the
// lowest-numbered one is returned), a point on the boundary is inside.

#include "mesh/PolyMesh.H"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace scour
{

class CellLocator
{
public:
    using Point = PolyMesh::Point;

    // Builds the index; the mesh must outlive the locator.
    explicit CellLocator(const PolyMesh& mesh);

    // The lowest-numbered cell containing p, -1 when none.
    FoamLabel findCell(const Point& p) const;
    // The same, trying first the hint cell and its face neighbours (consecutive or moving points:
    // the previous cell is a good hint).  A point on a face shared by two cells may get either.
    FoamLabel findCell(const Point& p, FoamLabel hint) const;
    // All points, in parallel (OpenMP); with hints (one per point, -1 for none) when given.
    std::vector<FoamLabel> findCells(const std::vector<Point>& points) const;
    std::vector<FoamLabel> findCells(const std::vector<Point>& points,
                                     const std::vector<FoamLabel>& hints) const;

    // The exact containment test of cell c, and a linear search over all cells with it (a
    // reference for tests).
    bool cellContains(FoamLabel c, const Point& p) const;
    FoamLabel findCellBruteForce(const Point& p) const;

    bool convex(FoamLabel c) const { return convex_[c] != 0; }
    double tolerance() const { return tol_; }
    const PolyMesh& mesh() const { return mesh_; }
    // The bin grid's size along x, y and z.
    const std::array<int, 3>& binCounts() const { return nBins_; }

    // The points that were located outside the mesh (cell -1): how many, and the first few.
    struct OutsideReport
    {
        std::size_t count = 0;
        std::vector<std::size_t> first; // indices into the points, at most nFirst
        std::string message;            // e.g. "2 of 1000 points are outside the mesh ...: #3 (..)"
    };
    OutsideReport outside(const std::vector<Point>& points, const std::vector<FoamLabel>& cells,
                          std::size_t nFirst = 5) const;

private:
    bool insideTets(FoamLabel c, const Point& p) const;
    bool insideBox(FoamLabel c, const Point& p) const
    {
        const std::array<double, 6>& b = boxes_[c];
        return p.x() >= b[0] && p.y() >= b[1] && p.z() >= b[2] && p.x() <= b[3] && p.y() <= b[4] &&
               p.z() <= b[5];
    }

    const PolyMesh& mesh_;
    double tol_ = 0;
    std::vector<std::array<double, 6>> boxes_; // cell bounding boxes grown by tol: min, max
    // Outward unit face normals and offsets, n.x <= d inside, in the order of mesh.cellFaces().
    std::vector<std::array<double, 4>> planes_;
    std::vector<char> convex_;

    std::array<double, 3> origin_{};
    std::array<double, 3> invBinSize_{};
    std::array<int, 3> nBins_{1, 1, 1};
    std::vector<FoamLabel> binOffsets_;
    std::vector<FoamLabel> binCells_;
};

} // namespace scour
