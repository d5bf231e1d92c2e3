#pragma once
// The benchmark's particles in the order the backends sort them, with the cell table a walk
// reads (host only): by cell, or by (cell, wall) with the fluid end of each cell (the wall
// split, neighbours/CellGrid.H).  For the host models of the device walk, bench/wallSplitCount.C
// and bench/warpIssueModel.C.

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

inline Walk sorted(const SphericDamBreak& c, const CellGridView<float>& g, bool split)
{
    const auto n = unsigned(c.particles.size());
    std::vector<std::uint32_t> key(n);
    std::vector<Vec3<float>> offset(n);
    for (unsigned i = 0; i < n; ++i)
    {
        key[i] = splitPosition(c.particles.position[i], g, offset[i]);
    }
    const auto sortKey = [&](unsigned i)
    {
        const std::uint32_t wall = isFluid(c.particles.type[i]) ? 0u : 1u;
        return split ? 2u * key[i] + wall : key[i];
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
