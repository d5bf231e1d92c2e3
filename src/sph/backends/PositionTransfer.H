#pragma once
// Host side of the cell + offset positions (core/ParticleView.H, neighbours/CellGrid.H): the
// upload splits every global position into its cell key and offset, the download rebuilds the
// global position in double.  Both backends use these, so that their states are the same bits.

#include "core/CellGridView.H"
#include "core/ParticleSet.H"
#include "core/Real4.H"
#include "neighbours/CellGrid.H"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace scour::sph
{

// The cell keys of the particles (grid.numCells outside the grid: the first sort drops them, as
// it drops flagged particles) and their offsets into relPosMass.xyz (resized to the particle
// count; w left to the caller).  A particle outside the grid keeps its offset from the grid's
// origin, so that a download before the first sort still gives its position back.  In 2-D the
// offsets' y is 0 and planeY is the particles' common y (an error when they differ: the 2-D
// engine has no y).
template <class Real>
std::vector<std::uint32_t> splitPositions(const ParticleSet& ps, const CellGridView<Real>& g,
                                          std::vector<Real4<Real>>& relPosMass, double& planeY)
{
    const std::size_t n = ps.size();
    std::vector<std::uint32_t> keys(n);
    relPosMass.resize(n);
    planeY = n > 0 ? ps.position[0].y : 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Vec3<double>& x = ps.position[i];
        if (g.dimension == 2 && !(x.y == planeY))
        {
            throw std::invalid_argument("sph: particle " + std::to_string(ps.id[i]) +
                                        " of a 2-D run is at y = " + std::to_string(x.y) +
                                        ", not in the plane y = " + std::to_string(planeY) +
                                        " of the others");
        }
        Vec3<Real> offset;
        keys[i] = splitPosition(x, g, offset);
        if (keys[i] >= g.numCells)
        {
            offset = {Real(x.x - g.origin.x), g.dimension == 2 ? Real(0) : Real(x.y - g.origin.y),
                      Real(x.z - g.origin.z)};
        }
        Real4<Real>& r = relPosMass[i];
        r.x = offset.x;
        r.y = offset.y;
        r.z = offset.z;
    }
    return keys;
}

// The global position of a particle in cell key at relPosMass.xyz (key numCells: from the
// grid's origin, as splitPositions left it).
template <class Real>
Vec3<double> globalPosition(std::uint32_t key, const Real4<Real>& relPosMass,
                            const CellGridView<Real>& g, double planeY)
{
    Vec3<double> x;
    if (key < g.numCells)
    {
        x = cellPosition(key, relPosMass.xyz(), g);
    }
    else
    {
        x = {g.origin.x + double(relPosMass.x), g.origin.y + double(relPosMass.y),
             g.origin.z + double(relPosMass.z)};
    }
    if (g.dimension == 2)
    {
        x.y = planeY;
    }
    return x;
}

} // namespace scour::sph
