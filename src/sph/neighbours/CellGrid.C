#include "neighbours/CellGrid.H"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace scour::sph
{

namespace
{

// Cells along one axis and their size: ceil(L/size) cells of the nominal size, or, along a
// periodic axis, floor(L/size) cells that tile L exactly (each at least the nominal size).
void axisCells(double L, double nominal, bool periodic, int range, const char* axis, int& n,
               double& size)
{
    if (!(L > 0))
    {
        throw std::invalid_argument(std::string("sph: the domain has no extent along ") + axis);
    }
    if (periodic)
    {
        n = int(std::floor(L / nominal));
        if (n < 2 * range + 1)
        {
            throw std::invalid_argument(std::string("sph: the periodic length along ") + axis +
                                        " is " + std::to_string(L) + ", shorter than " +
                                        std::to_string(2 * range + 1) + " neighbour cells of " +
                                        std::to_string(nominal));
        }
        size = L / double(n);
    }
    else
    {
        n = std::max(1, int(std::ceil(L / nominal)));
        size = nominal;
    }
}

} // namespace

template <class Real> CellGridView<Real> makeCellGrid(const Parameters<Real>& p)
{
    CellGridView<Real> g;
    g.dimension = p.dimension;
    g.range = p.cellSizeMode == CellSizeMode::H ? 2 : 1;
    const double nominal = double(p.support) / double(g.range);
    g.origin = p.domainMin;
    g.periodicX = p.periodic[0];
    g.periodicY = p.dimension == 3 ? p.periodic[1] : 0;
    g.periodicZ = p.periodic[2];
    axisCells(p.domainMax.x - p.domainMin.x, nominal, g.periodicX, g.range, "x", g.nx,
              g.cellSize.x);
    if (p.dimension == 3)
    {
        axisCells(p.domainMax.y - p.domainMin.y, nominal, g.periodicY, g.range, "y", g.ny,
                  g.cellSize.y);
    }
    else
    {
        g.ny = 1;
        g.cellSize.y = nominal;
    }
    axisCells(p.domainMax.z - p.domainMin.z, nominal, g.periodicZ, g.range, "z", g.nz,
              g.cellSize.z);
    const double cells = double(g.nx) * double(g.ny) * double(g.nz);
    if (cells >= double(std::numeric_limits<std::uint32_t>::max() / 2))
    {
        throw std::invalid_argument("sph: the domain has " + std::to_string(cells) +
                                    " cells, too many for 32-bit cell keys");
    }
    g.numCells = std::uint32_t(cells);
    g.cellSizeReal = {Real(g.cellSize.x), Real(g.cellSize.y), Real(g.cellSize.z)};
    return g;
}

template CellGridView<float> makeCellGrid(const Parameters<float>&);
template CellGridView<double> makeCellGrid(const Parameters<double>&);

} // namespace scour::sph
