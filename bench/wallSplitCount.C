// wallSplitCount: what the wall/fluid split of each cell's key range (docs/performance.md,
// session 7) removes from the CUDA interaction kernel's neighbour walk, counted on the host
// (no GPU): the SPHERIC #2 dam break (SphericDamBreak.H) at its initial state, the particles
// sorted as the backends sort them, by cell only (the old order) and by (cell, wall) (the split),
// and for every particle the device walk of forEachNeighbourOfPointDevice with the wall pruning
// of InteractionKernel.H (a DBC wall with no fluid in its search block walks its own cell only).
// Per particle: cells visited, candidates loaded (one relPosMass each), hits within the support,
// pairs evaluated (wall-wall skipped).  The split changes only the walls' walk: a wall's cell
// ranges end at the cell's last fluid particle.
//
// A SIMT model of the kernel's warps (32 consecutive sorted particles): the lanes walk the same
// (dz, dy, dx) loop in step; at each cell the warp runs the longest of its lanes' candidate
// loops, and each step of it costs a candidate test, plus the wall pair body (continuity only) if
// a wall lane hits, plus the fluid pair body if a fluid lane hits.  Weighted by instruction
// counts (cell head, candidate, wall pair, fluid pair), the sum over the warps is a relative cost
// of the kernel: its ratio new / old is the prediction of the interaction time's change.
//
// Usage: wallSplitCount [-dp 0.01] [-sediment 0|1]   (prints one line per count, COUNT ...)

#include "SortedWalk.H"
#include "SphericDamBreak.H"
#include "core/FinaliseParameters.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

namespace
{

using namespace scour::sph;

using bench::sorted;
using bench::Walk;

struct Totals
{
    double cells = 0, candidates = 0, hits = 0, pairs = 0;
    double wallCells = 0, wallCandidates = 0, wallPairs = 0;
    double prunedWalls = 0, wallsWithFluidNeighbour = 0, wallsWalking = 0;
    double cost = 0; // the SIMT model (instructions summed over the warps)
};

// The model's instruction weights (sm_90 SASS of the lean float kernel, rounded): a cell's loop
// head (key, wrap tests, two table loads), a candidate (one 16-byte load, three subtractions,
// |r|^2, the compare), a wall pair's body (type load, sqrt, Wendland gradient, u_ij . r_ij,
// V_j, continuity) and a fluid pair's (all the terms of the lean path).
struct Weights
{
    double cell, candidate, wallPair, fluidPair;
};

Totals count(const Walk& w, const CellGridView<float>& g, float support2, const Weights& wt)
{
    const auto n = unsigned(w.key.size());
    Totals t;
    // Per lane: its cell coordinates, whether it walks (range) and its kind.
    constexpr unsigned warp = 32;
    std::vector<int> cx(warp), cy(warp), cz(warp), range(warp);
    std::vector<bool> fluid(warp);
    const int R = g.range;
    for (unsigned first = 0; first < n; first += warp)
    {
        const unsigned lanes = std::min(warp, n - first);
        std::vector<double> laneWallHits(lanes, 0);
        for (unsigned l = 0; l < lanes; ++l)
        {
            const unsigned i = first + l;
            cellCoordinates(w.key[i], g, cx[l], cy[l], cz[l]);
            fluid[l] = isFluid(w.type[i]);
            range[l] = R;
            if (!fluid[l])
            {
                // Wall pruning: no fluid cell in the search block -> own cell only.
                bool any = false;
                for (int dz = -R; dz <= R && !any; ++dz)
                    for (int dy = -R; dy <= R && !any; ++dy)
                        for (int dx = -R; dx <= R && !any; ++dx)
                        {
                            const int kx = cx[l] + dx, ky = cy[l] + dy, kz = cz[l] + dz;
                            if (kx < 0 || ky < 0 || kz < 0 || kx >= g.nx || ky >= g.ny ||
                                kz >= g.nz)
                            {
                                continue;
                            }
                            any = w.fluidCell[std::uint32_t(kx) +
                                              std::uint32_t(g.nx) *
                                                  (std::uint32_t(ky) +
                                                   std::uint32_t(g.ny) * std::uint32_t(kz))] != 0;
                        }
                if (!any)
                {
                    range[l] = 0;
                    t.prunedWalls += 1;
                }
                else
                {
                    t.wallsWalking += 1;
                }
            }
        }
        // The (dz, dy, dx) loop in step: a pruned lane walks only (0, 0, 0).
        for (int dz = -R; dz <= R; ++dz)
            for (int dy = -R; dy <= R; ++dy)
                for (int dx = -R; dx <= R; ++dx)
                {
                    bool anyLane = false;
                    std::uint32_t longest = 0;
                    std::vector<std::uint32_t> lb(lanes, 0), le(lanes, 0);
                    for (unsigned l = 0; l < lanes; ++l)
                    {
                        if (std::abs(dx) > range[l] || std::abs(dy) > range[l] ||
                            std::abs(dz) > range[l])
                        {
                            continue;
                        }
                        const int kx = cx[l] + dx, ky = cy[l] + dy, kz = cz[l] + dz;
                        if (kx < 0 || ky < 0 || kz < 0 || kx >= g.nx || ky >= g.ny || kz >= g.nz)
                        {
                            continue;
                        }
                        anyLane = true;
                        const std::uint32_t cell =
                            std::uint32_t(kx) +
                            std::uint32_t(g.nx) *
                                (std::uint32_t(ky) + std::uint32_t(g.ny) * std::uint32_t(kz));
                        lb[l] = w.begin[cell];
                        le[l] = fluid[l] ? w.end[cell] : w.fluidEnd[cell];
                        longest = std::max(longest, le[l] - lb[l]);
                        t.cells += 1;
                        t.candidates += le[l] - lb[l];
                        if (!fluid[l])
                        {
                            t.wallCells += 1;
                            t.wallCandidates += le[l] - lb[l];
                        }
                    }
                    if (!anyLane)
                    {
                        continue;
                    }
                    t.cost += wt.cell;
                    const Vec3<float> shift{float(dx) * g.cellSizeReal.x,
                                            float(dy) * g.cellSizeReal.y,
                                            float(dz) * g.cellSizeReal.z};
                    for (std::uint32_t k = 0; k < longest; ++k)
                    {
                        bool wallBody = false, fluidBody = false;
                        for (unsigned l = 0; l < lanes; ++l)
                        {
                            const std::uint32_t j = lb[l] + k;
                            if (j >= le[l])
                            {
                                continue;
                            }
                            const unsigned i = first + l;
                            const Vec3<float>& a = w.rel[i];
                            const Vec3<float>& b = w.rel[j];
                            const Vec3<float> r{(a.x - b.x) - shift.x, (a.y - b.y) - shift.y,
                                                (a.z - b.z) - shift.z};
                            const float rr = norm2(r);
                            if (!(rr < support2))
                            {
                                continue;
                            }
                            t.hits += 1;
                            if (j == i || (!fluid[l] && !isFluid(w.type[j])))
                            {
                                continue;
                            }
                            t.pairs += 1;
                            if (fluid[l])
                            {
                                fluidBody = true;
                            }
                            else
                            {
                                wallBody = true;
                                t.wallPairs += 1;
                                laneWallHits[l] += 1;
                            }
                        }
                        t.cost += wt.candidate + (wallBody ? wt.wallPair : 0) +
                                  (fluidBody ? wt.fluidPair : 0);
                    }
                }
        for (unsigned l = 0; l < lanes; ++l)
        {
            if (!fluid[l] && laneWallHits[l] > 0)
            {
                t.wallsWithFluidNeighbour += 1;
            }
        }
    }
    return t;
}

} // namespace

int main(int argc, char** argv)
{
    double dp = 0.01;
    int sediment = 0;
    for (int a = 1; a + 1 < argc; a += 2)
    {
        const std::string opt = argv[a];
        if (opt == "-dp")
        {
            dp = std::atof(argv[a + 1]);
        }
        else if (opt == "-sediment")
        {
            sediment = std::atoi(argv[a + 1]);
        }
        else
        {
            std::fprintf(stderr, "wallSplitCount: unknown option %s (-dp, -sediment)\n",
                         opt.c_str());
            return 1;
        }
    }
    const bench::SphericDamBreak c =
        sediment != 0 ? bench::makeSphericSedimentDamBreak(dp) : bench::makeSphericDamBreak(dp);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> g = makeCellGrid(p);
    const float support2 = p.support * p.support;
    std::size_t walls = 0;
    for (const std::uint32_t t : c.particles.type)
    {
        walls += isFluid(t) ? 0 : 1;
    }
    const double n = double(c.particles.size());
    std::printf("COUNT case dp %g sediment %d: %zu particles, %zu walls (%.1f%%), %u cells "
                "(range %d)\n",
                dp, sediment, c.particles.size(), walls, 100.0 * double(walls) / n, g.numCells,
                g.range);
    // Two weightings: the candidate as cheap as its arithmetic, and as a latency-bound load;
    // models 2 and 3: the same with the walk by kind (SCOUR_CUDA_WALL_SPLIT=2: a pair body
    // without the neighbour's type load and kind test, about 6 instructions fewer for a fluid
    // particle's pair and 4 for a wall's, single phase), on the split order only.
    const Weights weights[4] = {
        {12, 10, 40, 170}, {20, 25, 40, 170}, {12, 10, 36, 164}, {20, 25, 36, 164}};
    for (int split = 0; split <= 1; ++split)
    {
        const Walk w = sorted(c, g, split != 0);
        for (int m = 0; m < (split != 0 ? 4 : 2); ++m)
        {
            const Totals t = count(w, g, support2, weights[m]);
            if (m == 0)
            {
                std::printf("COUNT %s: per particle %.1f cells, %.1f candidates, %.1f hits, "
                            "%.1f pairs; walls: %.0f pruned, %.0f walking, %.0f with a fluid "
                            "neighbour; wall candidates %.4g (%.1f a walking wall), wall cells "
                            "%.4g, wall pairs %.4g; all candidates %.4g\n",
                            split ? "split" : "old  ", t.cells / n, t.candidates / n, t.hits / n,
                            t.pairs / n, t.prunedWalls, t.wallsWalking, t.wallsWithFluidNeighbour,
                            t.wallCandidates, t.wallCandidates / std::max(1.0, t.wallsWalking),
                            t.wallCells, t.wallPairs, t.candidates);
            }
            std::printf("COUNT %s model %d (cell %g, candidate %g, wall pair %g, fluid pair %g): "
                        "cost %.5g\n",
                        split ? "split" : "old  ", m, weights[m].cell, weights[m].candidate,
                        weights[m].wallPair, weights[m].fluidPair, t.cost);
        }
    }
    return 0;
}
