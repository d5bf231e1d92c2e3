#pragma once
// The benchmark's particles in the order the backends sort them, with the cell table a walk
// reads (host only): by cell, or by (cell, wall) with the fluid end of each cell (the wall
// split, neighbours/CellGrid.H), or (session 13, a model only: no backend sorts so) by the Morton
// code of the cell, then wall: the cells in Z order, so that a warp's particles come from a
// compact block of cells rather than a run along x.  For the host models of the device walk,
// bench/wallSplitCount.C and bench/warpIssueModel.C.

#include "SphericDamBreak.H"
#include "core/ParticleType.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace scour::sph::bench
{

struct Walk
{
    std::vector<std::uint32_t> key;
    std::vector<Vec3<float>> rel;
    std::vector<std::uint32_t> type;
    std::vector<std::uint32_t> begin, end, fluidEnd;
    std::vector<std::uint8_t> fluidCell;
};

// The bits of v (10 of them) spread to every third bit.
inline std::uint64_t spreadBits3(std::uint32_t v)
{
    std::uint64_t x = v & 0x3ffu;
    x = (x | (x << 16)) & 0x030000ffull;
    x = (x | (x << 8)) & 0x0300f00full;
    x = (x | (x << 4)) & 0x030c30c3ull;
    x = (x | (x << 2)) & 0x09249249ull;
    return x;
}

inline Walk sorted(const SphericDamBreak& c, const CellGridView<float>& g, bool split,
                   bool morton = false)
{
    const auto n = unsigned(c.particles.size());
    std::vector<std::uint32_t> key(n);
    std::vector<Vec3<float>> offset(n);
    for (unsigned i = 0; i < n; ++i)
    {
        key[i] = splitPosition(c.particles.position[i], g, offset[i]);
    }
    const auto sortKey = [&](unsigned i) -> std::uint64_t
    {
        const std::uint32_t wall = isFluid(c.particles.type[i]) ? 0u : 1u;
        std::uint64_t cell = key[i];
        if (morton && key[i] < g.numCells)
        {
            int cx = 0, cy = 0, cz = 0;
            cellCoordinates(key[i], g, cx, cy, cz);
            cell = spreadBits3(std::uint32_t(cx)) | (spreadBits3(std::uint32_t(cy)) << 1) |
                   (spreadBits3(std::uint32_t(cz)) << 2);
        }
        else if (morton)
        {
            cell = std::uint64_t(1) << 40; // outside the grid: last, as the backends sort them
        }
        return split ? 2u * cell + wall : cell;
    };
    std::vector<unsigned> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](unsigned a, unsigned b) { return sortKey(a) < sortKey(b); });
    Walk w;
    w.key.resize(n);
    w.rel.resize(n);
    w.type.resize(n);
    for (unsigned d = 0; d < n; ++d)
    {
        w.key[d] = key[order[d]];
        w.rel[d] = offset[order[d]];
        w.type[d] = c.particles.type[order[d]];
    }
    w.begin.assign(g.numCells, 0);
    w.end.assign(g.numCells, 0);
    w.fluidEnd.assign(g.numCells, 0);
    w.fluidCell.assign(g.numCells, 0);
    for (unsigned i = 0; i < n; ++i)
    {
        markCellRange(i, w.key.data(), n, g.numCells, w.begin.data(), w.end.data());
        if (isFluid(w.type[i]))
        {
            w.fluidCell[w.key[i]] = 1;
        }
    }
    for (std::uint32_t cell = 0; cell < g.numCells; ++cell)
    {
        std::uint32_t e = w.begin[cell];
        while (e < w.end[cell] && isFluid(w.type[e]))
        {
            ++e;
        }
        // The old order interleaves the kinds: there a wall's range is the whole cell.
        w.fluidEnd[cell] = split ? e : w.end[cell];
    }
    return w;
}

} // namespace scour::sph::bench
