#pragma once
// The decomposition of the engine's cell grid into boxes of whole cells, one per rank, from
// system/decomposeParDict (OpenFOAM's dictionary: numberOfSubdomains, method simple or
// hierarchical, n (nx ny nz) in <method>Coeffs or coeffs).  The boxes are the tensor product
// of n_a slabs along each axis a:
//   simple        slabs of equal numbers of cells (OpenFOAM's simple: equal extents);
//   hierarchical  slab boundaries at equal particle counts along each axis in turn (x, y, z)
//                 of the marginal particle histogram: each slab of an axis holds about the same
//                 number of particles (unlike OpenFOAM's nested split, the slabs of one axis
//                 are shared by all boxes, so that a box is found by one search per axis).
// Rank r = i + n_x (j + n_y k) owns the box (i, j, k).  Dynamic load balancing moves the slab
// boundaries by one cell towards the slower slab (rebalance()).

#include "SphCase.H"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace scour::parallel
{

enum class DecompositionMethod : int
{
    Simple = 0,
    Hierarchical = 1
};

struct DecompositionSettings
{
    int subdomains = 1;
    DecompositionMethod method = DecompositionMethod::Simple;
    std::array<int, 3> n{1, 1, 1}; // slabs along the engine's x, y, z
};

// Reads caseDir/system/decomposeParDict.  n is given in case axes and mapped here to the
// engine's (2-D: the axis normal to the plane must have n = 1).  FatalIOError (file, line,
// keyword) for a missing or bad entry, and when the product of n is not numberOfSubdomains.
DecompositionSettings readDecomposeParDict(const std::filesystem::path& caseDir,
                                           const sphCase::CaseAxes& axes);

class Decomposition
{
public:
    Decomposition() = default;

    // cells: the grid's cells per axis (nx, ny, nz); cellOfParticle: the cell coordinates of
    // every particle (hierarchical only); periodic: per axis (a periodic axis cannot be split:
    // its halo would wrap); haloCells: the width of the halo in cells.  FatalError when an
    // axis has fewer cells than slabs or a periodic axis is split.
    Decomposition(const DecompositionSettings& settings, const std::array<int, 3>& cells,
                  const std::vector<std::array<int, 3>>& cellOfParticle,
                  const std::array<int, 3>& periodic, int haloCells);

    int subdomains() const { return n_[0] * n_[1] * n_[2]; }
    int haloCells() const { return halo_; }
    const std::array<int, 3>& slabs() const { return n_; }
    // The first cell of slab k along axis a (k = n_a: the number of cells).
    int bound(int axis, int k) const { return bounds_[std::size_t(axis)][std::size_t(k)]; }

    int ownerOf(const std::array<int, 3>& cell) const;
    // Chebyshev distance in cells from "cell" to the box of "rank" (0 inside).
    int distance(int rank, const std::array<int, 3>& cell) const;

    // Dynamic load balancing: moves each slab boundary of a split axis by one cell towards the
    // slab whose ranks took longer (the sum of their "rankSeconds"), when it took more than
    // (1 + tolerance) times its neighbour's; a slab keeps at least one cell.  Returns whether a
    // boundary moved.  Every rank calls it with the same times, so all agree.
    bool rebalance(const std::vector<double>& rankSeconds, double tolerance);

    // For the broadcast from rank 0.
    std::vector<int> serialize() const;
    static Decomposition deserialize(const std::vector<int>& data);

    // "2 x 1 x 1 boxes; x cells [0 40) [40 80); halo 8 cells"
    std::string describe() const;

private:
    std::array<int, 3> n_{1, 1, 1};
    std::array<int, 3> cells_{1, 1, 1};
    std::array<std::vector<int>, 3> bounds_{};
    int halo_ = 0;
};

} // namespace scour::parallel
