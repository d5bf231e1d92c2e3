#pragma once
// Cell keys and positions relative to the cell: the first phase of every force evaluation.
// Pair distances are later computed as
//   r_ij = (relPos_i - relPos_j) - (cell_j - cell_i) * cellSize
// in Real arithmetic; relPos is small (< one cell), so a domain of 30 m at dp = 1 mm keeps the
// accuracy of float that a global float position (ulp 2 um at 30 m) would lose.

#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleView.H"

#include <cmath>
#include <cstdint>

namespace scour::sph
{

// Cell index along one axis, or -1 when outside a non-periodic axis.
SPH_HD int cellIndexAlong(double x, double origin, double size, int n, int periodic)
{
    const double f = std::floor((x - origin) / size);
    if (!(f == f))
    {
        return -1; // NaN: no cell (the particle is excluded as not finite)
    }
    int c = f < -1.0 ? -2 : (f > double(n) ? n + 1 : int(f));
    if (periodic)
    {
        c = ((c % n) + n) % n;
    }
    else if (c == n && x <= origin + size * double(n))
    {
        c = n - 1; // a particle exactly on domainMax belongs to the last cell
    }
    return (c < 0 || c >= n) ? -1 : c;
}

// Cell key of a global position; grid.numCells when the position is outside the domain.
template <class Real>
SPH_HD std::uint32_t cellKeyOfPosition(const Vec3<double>& x, const CellGridView<Real>& g)
{
    const int ix = cellIndexAlong(x.x, g.origin.x, g.cellSize.x, g.nx, g.periodicX);
    const int iy =
        g.dimension == 2 ? 0 : cellIndexAlong(x.y, g.origin.y, g.cellSize.y, g.ny, g.periodicY);
    const int iz = cellIndexAlong(x.z, g.origin.z, g.cellSize.z, g.nz, g.periodicZ);
    if (ix < 0 || iy < 0 || iz < 0)
    {
        return g.numCells;
    }
    return std::uint32_t(ix) +
           std::uint32_t(g.nx) * (std::uint32_t(iy) + std::uint32_t(g.ny) * std::uint32_t(iz));
}

template <class Real>
SPH_HD void cellCoordinates(std::uint32_t key, const CellGridView<Real>& g, int& ix, int& iy,
                            int& iz)
{
    ix = int(key % std::uint32_t(g.nx));
    const std::uint32_t rest = key / std::uint32_t(g.nx);
    iy = int(rest % std::uint32_t(g.ny));
    iz = int(rest / std::uint32_t(g.ny));
}

// Phase 1 of the sort: the key of particle i (numCells once excluded, so it sorts to the end).
template <class Real>
SPH_HD void computeCellKey(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g)
{
    v.cellKey[i] = v.exclusion[i] != 0 ? g.numCells : cellKeyOfPosition(v.pos[i], g);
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

// After the sort: the position of particle i relative to the origin of its cell (double
// subtraction, then rounded to Real).
template <class Real>
SPH_HD void updateRelativePosition(unsigned i, const ParticleView<Real>& v,
                                   const CellGridView<Real>& g)
{
    int ix, iy, iz;
    cellCoordinates(v.cellKey[i], g, ix, iy, iz);
    const Vec3<double> x = v.pos[i];
    Real4<Real>& r = v.relPosMass[i];
    r.x = Real(x.x - (g.origin.x + double(ix) * g.cellSize.x));
    r.y = g.dimension == 2 ? Real(0) : Real(x.y - (g.origin.y + double(iy) * g.cellSize.y));
    r.z = Real(x.z - (g.origin.z + double(iz) * g.cellSize.z));
}

// Host: the grid for a parameter set (throws std::invalid_argument when a periodic axis is too
// short for the neighbour search).
template <class Real> CellGridView<Real> makeCellGrid(const Parameters<Real>& p);

} // namespace scour::sph
