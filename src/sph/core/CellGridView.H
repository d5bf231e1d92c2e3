#pragma once
// The cell grid: a dense box of cells over [domainMin, domainMax]; cell size 2h (or h) along
// non-periodic axes, L/floor(L/size) along a periodic axis of length L so that the cells tile it
// exactly.  Cell key = ix + nx (iy + ny iz).  After the sort, the particles of cell k are
// [cellBegin[k], cellEnd[k]).  Built on the host by makeCellGrid (neighbours/CellGrid.H).

#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cstdint>

namespace scour::sph
{

template <class Real> struct CellGridView
{
    Vec3<double> origin{0, 0, 0};   // domainMin: origin of cell (0, 0, 0)
    Vec3<double> cellSize{1, 1, 1}; // per axis, double: cell origins exact far from 0
    Vec3<Real> cellSizeReal{1, 1, 1};
    int nx = 1, ny = 1, nz = 1;
    int range = 1; // neighbour cells searched each side: 1 (cell 2h) or 2 (cell h)
    int periodicX = 0, periodicY = 0, periodicZ = 0;
    int dimension = 2;
    std::uint32_t numCells = 1;

    const std::uint32_t* cellBegin = nullptr;
    const std::uint32_t* cellEnd = nullptr;
};

} // namespace scour::sph
