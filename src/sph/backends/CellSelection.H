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
    Vec3<Real> moved;
    const std::uint32_t k = splitPosition(cellPosition(key, v.relPosMass[i].xyz(), g), g, moved);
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
