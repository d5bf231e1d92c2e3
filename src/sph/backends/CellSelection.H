#pragma once
// The cell of a particle's current position (Backend::downloadCells, keepCellsAndAppend): the
// key that the next sort's computeCellKey (neighbours/CellGrid.H) gives it, computed the same way
// but without re-binning, so that selecting particles by cell changes nothing they hold.

#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/ParticleView.H"
#include "neighbours/CellGrid.H"

#include <cstdint>

namespace scour::sph
{

// True when an offset along an axis of cell size "size" is at least 1/1024 of the cell from
// both faces: the split of the rebuilt coordinate then brackets it in the same cell (its error
// is a few double ulps of the coordinate), so the full split can be skipped.
template <class Real> SPH_HD bool wellInside(Real offset, double size)
{
    const double o = double(offset);
    return o > size * (1.0 / 1024.0) && o < size * (1023.0 / 1024.0);
}

// numCells when particle i is flagged or outside the grid (it has no cell: the sort drops it).
template <class Real>
SPH_HD std::uint32_t currentCellKey(unsigned i, const ParticleView<Real>& v,
                                    const CellGridView<Real>& g)
{
    const std::uint32_t key = v.cellKey[i];
    if (v.exclusion[i] != 0 || key >= g.numCells)
    {
        return g.numCells;
    }
    const Vec3<Real> offset = v.relPosMass[i].xyz();
    if (wellInside(offset.x, g.cellSize.x) &&
        (g.dimension == 2 || wellInside(offset.y, g.cellSize.y)) &&
        wellInside(offset.z, g.cellSize.z))
    {
        return key; // the particle is still in the cell it was sorted into
    }
    Vec3<Real> moved;
    const std::uint32_t k = splitPosition(cellPosition(key, offset, g), g, moved);
    return k < g.numCells ? k : g.numCells;
}

// True when particle i's current cell is marked (cells: one flag a cell).
template <class Real>
SPH_HD bool inMarkedCell(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g,
                         const std::uint8_t* cells)
{
    const std::uint32_t k = currentCellKey(i, v, g);
    return k < g.numCells && cells[k] != 0;
}

} // namespace scour::sph
