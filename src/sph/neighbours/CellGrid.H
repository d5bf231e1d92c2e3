#pragma once
// Cell keys and positions as cell + offset: the first phase of every force evaluation.
// Pair distances are later computed as
//   r_ij = (relPos_i - relPos_j) - (cell_j - cell_i) * cellSize
// in Real arithmetic; relPos is small (< one cell), so a domain of 30 m at dp = 1 mm keeps the
// accuracy of float that a global float position (ulp 2 um at 30 m) would lose.

#include "boundaries/Periodicity.H"
#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"

#include <cmath>
#include <cstdint>

namespace scour::sph
{

template <class Real>
SPH_HD void cellCoordinates(std::uint32_t key, const CellGridView<Real>& g, int& ix, int& iy,
                            int& iz)
{
    ix = int(key % std::uint32_t(g.nx));
    const std::uint32_t rest = key / std::uint32_t(g.nx);
    iy = int(rest % std::uint32_t(g.ny));
    iz = int(rest / std::uint32_t(g.ny));
}

// --- positions as cell + offset (as DualSPHysics' PosCell): the persistent position of a particle
// is its cell key and relPosMass.xyz, the offset from the origin of that cell in Real; no global
// position is stored.  The global position, in double, is origin + cell * cellSize + offset
// (cellPosition); a global position is split into cell and offset by splitPosition.  Along a
// periodic axis the cell index wraps (the cells tile the length exactly), so the split is also
// the periodic wrap.  In 2-D the y offset is 0 (the interaction's r_ij.y is then 0).

// Origin of cell c along an axis (double: exact far from 0).
SPH_HD double cellOriginAlong(long long c, double origin, double size)
{
    return origin + double(c) * size;
}

// One axis of a split: the cell whose origins bracket x (c, possibly outside [0, n) along a
// periodic axis before the wrap) and the offset from its origin, rounded to Real.  False when x
// is not finite or outside a non-periodic axis (a coordinate on the far end belongs to the
// last cell).  A periodic coordinate further than 2 lengths away (a particle that blew up) is
// also refused: checkExclusion, which splits with this, flags it before a sort would drop it.
template <class Real>
SPH_HD bool splitAlongOnce(double x, double origin, double size, int n, int periodic, int& c,
                           Real& offset)
{
    const double f = std::floor((x - origin) / size);
    if (!(f == f) || f < -2.0 * double(n) - 1.0 || f > 3.0 * double(n))
    {
        return false;
    }
    long long k = (long long)f;
    // The floor of the quotient may disagree by one with the cell origins (both rounded):
    // the cell is the one whose computed origins bracket x.
    if (x < cellOriginAlong(k, origin, size) && (periodic || k > 0))
    {
        --k;
    }
    else if (x >= cellOriginAlong(k + 1, origin, size) && (periodic || k + 1 < n))
    {
        ++k;
    }
    if (!periodic)
    {
        // A coordinate on the far end belongs to the last cell, also up to the rounding of an
        // offset of one cell to Real (2^-20 of the size covers float), so that the reconstruction
        // of an offset rounded up to the cell size is still in the grid.
        if (k == n && x <= cellOriginAlong(n, origin, size) + size * 0x1p-20)
        {
            k = n - 1;
        }
        if (k < 0 || k >= n)
        {
            return false;
        }
    }
    offset = Real(x - cellOriginAlong(k, origin, size));
    c = wrapCellIndex(k, n);
    return true;
}

// The split of one axis, canonical: a fixed point of split(reconstruct(.)), so that a download
// (cellPosition, double) and an upload (this) give back the same cell and offset bit for bit
// (the exact restart) and a sort re-bins an unmoved particle to itself.  One pass is already a
// fixed point except within a few double ulps of a cell boundary or for an offset below 2^-29 of
// the coordinate, where a second pass settles it (tests/sph/testCellPosition.C checks the edge
// cases).
template <class Real>
SPH_HD bool splitAlong(double x, double origin, double size, int n, int periodic, int& c,
                       Real& offset)
{
    if (!splitAlongOnce(x, origin, size, n, periodic, c, offset))
    {
        return false;
    }
    for (int pass = 0; pass < 4; ++pass)
    {
        int c2 = c;
        Real o2 = offset;
        const double back = cellOriginAlong(c, origin, size) + double(offset);
        if (!splitAlongOnce(back, origin, size, n, periodic, c2, o2) || (c2 == c && o2 == offset))
        {
            break;
        }
        c = c2;
        offset = o2;
    }
    return true;
}

// Global position of the particle in cell `key` at `offset` (double; y = origin.y in 2-D, where
// the backends keep the plane coordinate themselves).
template <class Real>
SPH_HD Vec3<double> cellPosition(std::uint32_t key, const Vec3<Real>& offset,
                                 const CellGridView<Real>& g)
{
    const std::uint32_t nx = std::uint32_t(g.nx), ny = std::uint32_t(g.ny);
    const std::uint32_t ix = key % nx, rest = key / nx;
    const std::uint32_t iy = rest % ny, iz = rest / ny;
    return {cellOriginAlong(ix, g.origin.x, g.cellSize.x) + double(offset.x),
            g.dimension == 2 ? g.origin.y
                             : cellOriginAlong(iy, g.origin.y, g.cellSize.y) + double(offset.y),
            cellOriginAlong(iz, g.origin.z, g.cellSize.z) + double(offset.z)};
}

// The cell key and offset of global position x; grid.numCells (offset unspecified) when x is
// outside the grid.
template <class Real>
SPH_HD std::uint32_t splitPosition(const Vec3<double>& x, const CellGridView<Real>& g,
                                   Vec3<Real>& offset)
{
    int ix = 0, iy = 0, iz = 0;
    offset = {0, 0, 0};
    if (!splitAlong(x.x, g.origin.x, g.cellSize.x, g.nx, g.periodicX, ix, offset.x) ||
        (g.dimension == 3 &&
         !splitAlong(x.y, g.origin.y, g.cellSize.y, g.ny, g.periodicY, iy, offset.y)) ||
        !splitAlong(x.z, g.origin.z, g.cellSize.z, g.nz, g.periodicZ, iz, offset.z))
    {
        return g.numCells;
    }
    return std::uint32_t(ix) +
           std::uint32_t(g.nx) * (std::uint32_t(iy) + std::uint32_t(g.ny) * std::uint32_t(iz));
}

// Cell key of a global position (splitPosition's: the host code that orders or places particles
// by cell, the exclusion check and the engine's sort agree on every cell boundary);
// grid.numCells when the position is outside the grid.
template <class Real>
SPH_HD std::uint32_t cellKeyOfPosition(const Vec3<double>& x, const CellGridView<Real>& g)
{
    Vec3<Real> offset;
    return splitPosition(x, g, offset);
}

// Phase 1 of the sort: the key of particle i (numCells once excluded, so it sorts to the end),
// and its re-binning: a particle whose offset left its cell (the integration advances the
// offset, never the cell) moves to the cell it is in now, periodic axes wrapped, its offset
// (and pos0, the Symplectic start of step, kept relative to the same cell) shifted by the same
// frame change: pos0' = pos0 - offset + offset', which keeps the step's displacement.
template <class Real>
SPH_HD void computeCellKey(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g)
{
    const std::uint32_t key = v.cellKey[i];
    if (v.exclusion[i] != 0 || key >= g.numCells)
    {
        v.cellKey[i] = g.numCells;
        return;
    }
    Real4<Real>& r = v.relPosMass[i];
    const Vec3<Real> offset = r.xyz();
    Vec3<Real> moved;
    const std::uint32_t newKey = splitPosition(cellPosition(key, offset, g), g, moved);
    v.cellKey[i] = newKey;
    if (newKey >= g.numCells)
    {
        return; // left the grid (integrateParticle flagged it): dropped by the sort
    }
    if (v.pos0 != nullptr)
    {
        Vec3<Real>& x0 = v.pos0[i];
        x0.x = Real(double(x0.x) - double(offset.x) + double(moved.x));
        x0.y = Real(double(x0.y) - double(offset.y) + double(moved.y));
        x0.z = Real(double(x0.z) - double(offset.z) + double(moved.z));
    }
    r.x = moved.x;
    r.y = moved.y;
    r.z = moved.z;
}

// After the sort (keys sorted): marks where each cell's range begins and ends.  cellBegin/cellEnd
// must be zeroed first (empty cells stay [0, 0)).  keys are the sorted keys of all n particles.
SPH_HD void markCellRange(unsigned i, const std::uint32_t* keys, unsigned n, std::uint32_t numCells,
                          std::uint32_t* cellBegin, std::uint32_t* cellEnd)
{
    const std::uint32_t k = keys[i];
    if (k >= numCells)
    {
        return;
    }
    if (i == 0 || keys[i - 1] != k)
    {
        cellBegin[k] = i;
    }
    if (i + 1 == n || keys[i + 1] != k)
    {
        cellEnd[k] = i + 1;
    }
}

// The wall/fluid split of the cell ranges (both backends; docs/performance.md, session 7): the
// particles are sorted by (cell, wall), fluid first in each cell, so that a DBC wall particle,
// which sums over fluid neighbours only, walks [cellBegin, cellFluidEnd) of its neighbour cells
// and skips the walls [cellFluidEnd, cellEnd).  The sort is stable, as by the cell alone: the
// fluid particles keep among themselves the order the cell-only sort gives them, and so do the
// walls; only the interleaving of the two kinds within a cell differs.
// The sort key of a particle of cell key (numCells: excluded or outside, sorted last).
SPH_HD std::uint32_t wallSplitSortKey(std::uint32_t key, std::uint32_t type, std::uint32_t numCells)
{
    return key >= numCells ? 2u * numCells : 2u * key + (isFluid(type) ? 0u : 1u);
}

// Whether the split's keys 0 .. 2 numCells fit in 32 bits (else the backends sort by cell only).
SPH_HD bool wallSplitFits(std::uint32_t numCells)
{
    return numCells <= 0x7fffffffu;
}

// After a split sort (keys: the sorted cells): the end of each cell's fluid, where its walls
// begin.  fluidEnd must be zeroed first (empty cells stay 0, as their [0, 0) range).
SPH_HD void markFluidEnd(unsigned i, const std::uint32_t* keys, const std::uint32_t* type,
                         unsigned n, std::uint32_t numCells, std::uint32_t* fluidEnd)
{
    const std::uint32_t k = keys[i];
    if (k >= numCells)
    {
        return;
    }
    if (isFluid(type[i]))
    {
        if (i + 1 == n || keys[i + 1] != k || !isFluid(type[i + 1]))
        {
            fluidEnd[k] = i + 1; // the last fluid particle of the cell
        }
    }
    else if (i == 0 || keys[i - 1] != k)
    {
        fluidEnd[k] = i; // the cell begins with a wall: it holds no fluid
    }
}

// Host: the grid for a parameter set (throws std::invalid_argument when a periodic axis is too
// short for the neighbour search).
template <class Real> CellGridView<Real> makeCellGrid(const Parameters<Real>& p);

} // namespace scour::sph
