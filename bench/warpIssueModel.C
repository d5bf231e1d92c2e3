// warpIssueModel: the instructions the CUDA interaction kernel's warps issue, modelled on the
// host (no GPU) from the SASS budget of docs/performance.md ("Session 8: the interaction kernel
// is issue-bound (ncu)"; bench/sassBudget counts the weights): the SPHERIC #2 dam break
// (SphericDamBreak.H) at its initial state, sorted as the backends sort it, and warps of 32
// consecutive particles walking the (dz, dy, dx) loop of forEachNeighbourOfPointDevice in step,
// with the wall pruning of InteractionKernel.H (bench/wallSplitCount's SIMT model).  At each cell
// the warp runs the longest of its lanes' candidate loops; each candidate step costs a candidate
// test, the early end of a hit if a lane hits (j == i, wall-wall), the wall pair body if a wall
// lane has a pair and the fluid pair body if a fluid lane has one: the warp issues the union of
// its lanes' paths.  Also: the lanes' own work (no divergence), and two compacting walks, each
// lane buffering its pairs (3 instructions a candidate) and the warp then running the bodies
// densely (12 a body to read a buffer entry back and recompute r): per row of 5 cells (the most
// pairs of any lane in the row) and over the whole walk (the most of any lane: the bound).
// Weights (SASS of the lean single-phase kernel, variant 2, sm_90): default and with the
// reciprocal path (SCOUR_CUDA_RECIPROCAL=1); with -sediment 1 those of the lean multiphase kernel
// with its branches (a warp runs a branch where one of its lanes' pairs takes it; session 9).
//
// Session 10: with -knownKinds 1 single phase the weights of the reciprocal kernel on the walk by
// kind and of levers B and C by their instruction cuts; and, for every weighting, the hit buffer
// (bufferedWalks: 8, 16 or 32 entries a lane, flushed by a vote a candidate or a cell, r_ij
// recomputed or stored), one BUFFERED line each (a few minutes a run: every lane's buffer is
// simulated).
//
// Session 13: -startTime T models a late state instead of the initial one: the CPU backend (float,
// the case's options) advances the case to T s first, so that the warps of the spread, splashing
// water can be set beside those of the column at rest (docs/performance.md: over a whole run
// the GPU step costs 32% more than over its first 100 steps).
//
// -order takes a comma list (1,3: each order of the same state), order 3 the cells in Morton
// (Z) order, then wall (bench/SortedWalk.H: a model of a sort no backend has); -weights NAME
// keeps that weighting only (and no BUFFERED lines: they take minutes).
//
// Session 14: the warp queue (queuedWalks): the lanes' pairs appended to one queue a warp in shared
// memory (a ballot and a prefix count a candidate step, the lane's r_ij and j written where it has
// a pair), and the warp running 32 queued pairs at a time, one a lane, whenever 32 are waiting:
// the bodies run at 32 lanes but the last flush's, whatever the lanes' imbalance; each queued pair
// reads its entry and its particle i's state back and adds its sums to i's accumulators in shared
// memory (atomics).  One QUEUED line each.
//
// Usage: warpIssueModel [-dp 0.01] [-sediment 0|1] [-order 0|1|2|3[,...]] [-knownKinds 0|1]
//                       [-startTime T] [-weights NAME] [-coefh C] [-cell h|2h]
//   -coefh C: h = C dp instead of the case's 2 dp (the tutorials' 1.5); -cell: the cell size.
//   order: 0 by cell (the default sort), 1 by (cell, wall) (the wall split), 2 the walls in warps
//   of their own (fluid by cell, then the walls by cell; the cells' ranges as with 1), 3 by
//   (Morton code of the cell, wall).
// Prints one line per weighting, MODEL ...

#include "SortedWalk.H"
#include "SphericDamBreak.H"
#include "core/FinaliseParameters.H"
#include "neighbours/CellGrid.H"
#include "solver/Simulation.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

namespace
{

using namespace scour::sph;

using bench::sorted;
using bench::Walk;

// Instructions: a cell's loop head, a candidate (to the distance branch and the latch), a hit
// that ends early, a wall particle's pair body, a fluid particle's.
struct Weights
{
    const char* name;
    double cell, candidate, earlyEnd, wallPair, fluidPair;
    // Multiphase (bench/sassBudget -multiphase -regions): fluidPair is the common part of a fluid
    // particle's pair, and these the branches a warp runs when one of its lanes' pairs takes
    // them: a fluid neighbour (W, c_v), a pair with a sediment particle (the apparent-viscosity
    // term), a sediment particle's fluid neighbour (the pore-pressure sweep), a water-sediment
    // pair (the seepage force).
    double fluidNeighbour = 0, sedimentPair = 0, pore = 0, seepage = 0;
};

// Session 10: a buffer of C hits a lane (the hit's j and its cell offset, or its r_ij), the warp
// flushing every lane's buffer when one lane may overflow: the flush runs the bodies m = 0, 1, ...
// up to the fullest lane's count, each step issuing the fluid-fluid body where a lane's m-th entry
// is one, the fluid-wall body (the walk by kind: its own code) and the wall's body likewise.
// check: 0 a vote after every candidate step (flush when a lane is full), 1 a vote before every
// cell (flush when a lane's count plus the cell's candidates may exceed C; the candidate loop
// itself stays the lanes' own).  The costs (SASS estimates, to be counted by bench/sassBudget on
// the kernel): write a hit's entry, a candidate step's vote (check 0), a cell's vote (check 1),
// read an entry back (with r recomputed from j and the cell offset, or read as stored), a flush's
// fixed cost.
struct Buffered
{
    const char* name;
    unsigned capacity;
    int check;
    double write, candidateVote, cellVote, read, flush;
};

const Buffered bufferedWalks[] = {
    {"buf8-candidate-recompute", 8, 0, 4, 5, 0, 25, 10},
    {"buf16-candidate-recompute", 16, 0, 4, 5, 0, 25, 10},
    {"buf8-cell-recompute", 8, 1, 4, 0, 12, 25, 10},
    {"buf16-cell-recompute", 16, 1, 4, 0, 12, 25, 10},
    {"buf8-candidate-stored-r", 8, 0, 5, 5, 0, 9, 10},
    {"buf16-candidate-stored-r", 16, 0, 5, 5, 0, 9, 10},
    {"buf16-cell-stored-r", 16, 1, 5, 0, 12, 9, 10},
    {"buf32-cell-recompute", 32, 1, 4, 0, 12, 25, 10},
};
constexpr unsigned numBuffered = sizeof(bufferedWalks) / sizeof(bufferedWalks[0]);

// Session 14: one queue a warp (SASS estimates, to be counted on the kernel): write, a candidate
// step's ballot, prefix count, the write of the lanes that hit, the count's update and the flush
// test; read, a queued pair's entry (r_ij, j, the owner lane and the neighbour's kind), the owner's
// state (u_i, rho_i, P_i, c_i, 1 / rho_i) and its sums' atomics in shared memory; general, what the
// fluid body gains by taking the neighbour's kind from the entry at run time (viscosity factor,
// diffusion gate) instead of at compile time; wallsQueued: a wall particle's pairs queued too (a
// flush then runs the wall body where one of its entries is a wall's), else run where they are
// found, as today.
struct Queued
{
    const char* name;
    bool wallsQueued;
    double write, read, general;
};

const Queued queuedWalks[] = {
    {"queue-fluid", false, 8, 14, 4},
    {"queue-all", true, 8, 14, 4},
    {"queue-fluid-dear", false, 12, 22, 8},
};
constexpr unsigned numQueued = sizeof(queuedWalks) / sizeof(queuedWalks[0]);

// One warp's queue: the entries waiting (bit 0 a wall particle's pair, then the multiphase
// branches of LaneBuffers).
struct WarpQueue
{
    std::vector<int> waiting;
    double issued = 0, flushes = 0;

    // Runs the first min(32, waiting) entries: one body step.
    void flushOnce(const Queued& q, const Weights& wt)
    {
        const std::size_t m = std::min<std::size_t>(32, waiting.size());
        bool fluidBody = false, wallBody = false;
        int branches = 0;
        for (std::size_t k = 0; k < m; ++k)
        {
            (waiting[k] & 1 ? wallBody : fluidBody) = true;
            branches |= waiting[k];
        }
        flushes += 1;
        issued += q.read + (fluidBody ? wt.fluidPair + q.general : 0) +
                  (wallBody ? wt.wallPair : 0) + ((branches & 4) ? wt.fluidNeighbour : 0) +
                  ((branches & 8) ? wt.sedimentPair : 0) + ((branches & 16) ? wt.pore : 0) +
                  ((branches & 32) ? wt.seepage : 0);
        waiting.erase(waiting.begin(), waiting.begin() + std::ptrdiff_t(m));
    }
};

// One lane's buffer: the kinds of its entries (0 fluid-fluid, 1 fluid-wall, 2 wall-fluid).
struct LaneBuffers
{
    std::vector<std::vector<int>> entries;
    double issued = 0, flushes = 0, bodySteps = 0, fluidBodySteps = 0;

    // An entry: its kind in bits 0-1, then the multiphase branches its pair takes (bit 2 a fluid
    // neighbour, 3 a sediment pair, 4 the pore-pressure sweep, 5 the seepage force).
    void flush(const Buffered& b, const Weights& wt)
    {
        std::size_t most = 0;
        for (const auto& e : entries)
        {
            most = std::max(most, e.size());
        }
        if (most == 0)
        {
            return;
        }
        flushes += 1;
        issued += b.flush;
        for (std::size_t m = 0; m < most; ++m)
        {
            bool kinds[3] = {false, false, false};
            int branches = 0;
            for (const auto& e : entries)
            {
                if (m < e.size())
                {
                    kinds[e[m] & 3] = true;
                    branches |= e[m];
                }
            }
            bodySteps += 1;
            fluidBodySteps += kinds[0] || kinds[1] ? 1 : 0;
            // The fluid-wall body of the walk by kind: the fluid body's weight (its own code).
            issued += b.read + (kinds[0] ? wt.fluidPair : 0) + (kinds[1] ? wt.fluidPair : 0) +
                      (kinds[2] ? wt.wallPair : 0) + ((branches & 4) ? wt.fluidNeighbour : 0) +
                      ((branches & 8) ? wt.sedimentPair : 0) + ((branches & 16) ? wt.pore : 0) +
                      ((branches & 32) ? wt.seepage : 0);
        }
        for (auto& e : entries)
        {
            e.clear();
        }
    }
};

struct Totals
{
    double cells = 0, candidates = 0, pairs = 0, fluidLanes = 0, fluidLanePairs = 0;
    double cellSteps = 0, candidateSteps = 0, earlySteps = 0, wallBodies = 0, fluidBodies = 0;
    double fluidNeighbourSteps = 0, sedimentPairSteps = 0, poreSteps = 0, seepageSteps = 0;
    double issued = 0;     // the warps' instructions (the union of the lanes' paths)
    double laneWork = 0;   // the lanes' own instructions, summed
    double rowBodies = 0;  // bodies a warp runs with the per-row compaction
    double walkBodies = 0; // with the whole-walk compaction
    // The buffered walks (bufferedWalks): instructions, flushes, body steps, fluid body steps.
    double bufIssued[numBuffered] = {}, bufFlushes[numBuffered] = {};
    double bufBodySteps[numBuffered] = {}, bufFluidBodySteps[numBuffered] = {};
    // Session 14, the row walk: each (dz, dy) row of cells walked as one range (its cells are
    // contiguous in the sorted order), the warp running the longest of its lanes' rows: rows,
    // candidate steps, early ends, wall bodies, fluid bodies (any neighbour kind: the kind is
    // read).
    double rowWalkRows = 0, rowWalkCandidateSteps = 0, rowWalkEarly = 0, rowWalkWallBodies = 0,
           rowWalkFluidBodies = 0;
    // The warp queues (queuedWalks): instructions, flushes.
    double queueIssued[numQueued] = {}, queueFlushes[numQueued] = {};
    // Session 13, multiphase: the warps whose lanes' cells (every cell a lane walks) hold no
    // sediment particle, and the instructions with those warps on the single-phase weights.
    double sedimentFreeWarps = 0, splitIssued = 0;
};

// The instructions of a warp's walk from its counts (Totals' fields, one warp's share).
double issuedBy(const Totals& t, const Weights& wt)
{
    return t.cellSteps * wt.cell + t.candidateSteps * wt.candidate + t.earlySteps * wt.earlyEnd +
           t.wallBodies * wt.wallPair + t.fluidBodies * wt.fluidPair +
           t.fluidNeighbourSteps * wt.fluidNeighbour + t.sedimentPairSteps * wt.sedimentPair +
           t.poreSteps * wt.pore + t.seepageSteps * wt.seepage;
}

constexpr double bufferWrite = 3, bufferRead = 12;

// The benchmark's sediment is its phase 1 (SphericDamBreak.H).
bool sedimentType(std::uint32_t type)
{
    return isFluid(type) && phaseIndex(type) == 1;
}

bool inGrid(int kx, int ky, int kz, const CellGridView<float>& g)
{
    return kx >= 0 && ky >= 0 && kz >= 0 && kx < g.nx && ky < g.ny && kz < g.nz;
}

std::uint32_t cellIndex(int kx, int ky, int kz, const CellGridView<float>& g)
{
    return std::uint32_t(kx) +
           std::uint32_t(g.nx) * (std::uint32_t(ky) + std::uint32_t(g.ny) * std::uint32_t(kz));
}

Totals count(const Walk& w, const std::vector<unsigned>& order, const CellGridView<float>& g,
             float support2, const Weights& wt, bool knownKinds,
             const Weights* singlePhaseWeights = nullptr, bool simulateBuffers = true)
{
    const unsigned buffered = simulateBuffers ? numBuffered : 0u;
    const auto n = unsigned(w.key.size());
    Totals t;
    // The cells that hold a sediment particle (for the split of the multiphase warps).
    std::vector<std::uint8_t> sedimentCell(w.begin.size(), 0);
    for (std::size_t cell = 0; cell < w.begin.size(); ++cell)
    {
        for (std::uint32_t j = w.begin[cell]; j < w.end[cell] && sedimentCell[cell] == 0; ++j)
        {
            sedimentCell[cell] = sedimentType(w.type[j]) ? 1 : 0;
        }
    }
    constexpr unsigned warp = 32;
    std::vector<int> cx(warp), cy(warp), cz(warp), range(warp);
    std::vector<bool> fluid(warp);
    const int R = g.range;
    for (unsigned first = 0; first < n; first += warp)
    {
        const unsigned lanes = std::min(warp, n - first);
        std::vector<double> walkFluid(lanes, 0), walkWall(lanes, 0);
        std::vector<LaneBuffers> buf(numBuffered);
        for (LaneBuffers& lb : buf)
        {
            lb.entries.assign(lanes, {});
        }
        std::vector<WarpQueue> queue(numQueued);
        const Totals before = t;
        for (unsigned l = 0; l < lanes; ++l)
        {
            const unsigned i = order[first + l];
            cellCoordinates(w.key[i], g, cx[l], cy[l], cz[l]);
            fluid[l] = isFluid(w.type[i]);
            t.fluidLanes += fluid[l] ? 1 : 0;
            range[l] = R;
            bool any = fluid[l];
            for (int dz = -R; dz <= R && !any; ++dz)
                for (int dy = -R; dy <= R && !any; ++dy)
                    for (int dx = -R; dx <= R && !any; ++dx)
                    {
                        const int kx = cx[l] + dx, ky = cy[l] + dy, kz = cz[l] + dz;
                        any = inGrid(kx, ky, kz, g) && w.fluidCell[cellIndex(kx, ky, kz, g)] != 0;
                    }
            if (!any)
            {
                range[l] = 0; // wall pruning: its own cell only
            }
        }
        for (int dz = -R; dz <= R; ++dz)
            for (int dy = -R; dy <= R; ++dy)
            {
                std::vector<double> rowFluid(lanes, 0), rowWall(lanes, 0);
                {
                    // The row walk: each lane's candidates of the row's cells in order, with their
                    // cells' shifts.
                    std::vector<std::vector<std::pair<std::uint32_t, int>>> row(lanes);
                    std::size_t longestRow = 0;
                    for (unsigned l = 0; l < lanes; ++l)
                    {
                        for (int dx = -R; dx <= R; ++dx)
                        {
                            const int kx = cx[l] + dx, ky = cy[l] + dy, kz = cz[l] + dz;
                            if (std::abs(dx) > range[l] || std::abs(dy) > range[l] ||
                                std::abs(dz) > range[l] || !inGrid(kx, ky, kz, g))
                            {
                                continue;
                            }
                            const std::uint32_t cell = cellIndex(kx, ky, kz, g);
                            for (std::uint32_t j = w.begin[cell]; j < w.end[cell]; ++j)
                            {
                                row[l].push_back({j, dx});
                            }
                        }
                        longestRow = std::max(longestRow, row[l].size());
                    }
                    bool anyRow = false;
                    for (unsigned l = 0; l < lanes; ++l)
                    {
                        anyRow = anyRow || (std::abs(dy) <= range[l] && std::abs(dz) <= range[l]);
                    }
                    t.rowWalkRows += anyRow ? 1 : 0;
                    t.rowWalkCandidateSteps += double(longestRow);
                    for (std::size_t k = 0; k < longestRow; ++k)
                    {
                        bool early = false, wallBody = false, fluidBody = false;
                        for (unsigned l = 0; l < lanes; ++l)
                        {
                            if (k >= row[l].size())
                            {
                                continue;
                            }
                            const auto [j, dx] = row[l][k];
                            const unsigned i = order[first + l];
                            const Vec3<float>& a = w.rel[i];
                            const Vec3<float>& b = w.rel[j];
                            const Vec3<float> r{(a.x - b.x) - float(dx) * g.cellSizeReal.x,
                                                (a.y - b.y) - float(dy) * g.cellSizeReal.y,
                                                (a.z - b.z) - float(dz) * g.cellSizeReal.z};
                            if (!(norm2(r) < support2))
                            {
                                continue;
                            }
                            if (j == i || (!fluid[l] && !isFluid(w.type[j])))
                            {
                                early = true;
                                continue;
                            }
                            (fluid[l] ? fluidBody : wallBody) = true;
                        }
                        t.rowWalkEarly += early ? 1 : 0;
                        t.rowWalkWallBodies += wallBody ? 1 : 0;
                        t.rowWalkFluidBodies += fluidBody ? 1 : 0;
                    }
                }
                for (int dx = -R; dx <= R; ++dx)
                {
                    bool anyLane = false;
                    std::uint32_t longest = 0;
                    std::vector<std::uint32_t> lb(lanes, 0), le(lanes, 0);
                    for (unsigned l = 0; l < lanes; ++l)
                    {
                        const int kx = cx[l] + dx, ky = cy[l] + dy, kz = cz[l] + dz;
                        if (std::abs(dx) > range[l] || std::abs(dy) > range[l] ||
                            std::abs(dz) > range[l] || !inGrid(kx, ky, kz, g))
                        {
                            continue;
                        }
                        anyLane = true;
                        const std::uint32_t cell = cellIndex(kx, ky, kz, g);
                        lb[l] = w.begin[cell];
                        le[l] = w.end[cell];
                        longest = std::max(longest, le[l] - lb[l]);
                        t.cells += 1;
                        t.candidates += le[l] - lb[l];
                        t.laneWork += wt.cell + double(le[l] - lb[l]) * wt.candidate;
                    }
                    if (!anyLane)
                    {
                        continue;
                    }
                    t.cellSteps += 1;
                    t.candidateSteps += longest;
                    for (unsigned b = 0; b < buffered; ++b)
                    {
                        const Buffered& bw = bufferedWalks[b];
                        if (bw.check != 1)
                        {
                            continue;
                        }
                        buf[b].issued += bw.cellVote;
                        bool overflow = false;
                        for (unsigned l = 0; l < lanes; ++l)
                        {
                            overflow = overflow ||
                                       buf[b].entries[l].size() +
                                               std::min<std::size_t>(le[l] - lb[l], bw.capacity) >
                                           bw.capacity;
                        }
                        if (overflow)
                        {
                            buf[b].flush(bw, wt);
                        }
                    }
                    const Vec3<float> shift{float(dx) * g.cellSizeReal.x,
                                            float(dy) * g.cellSizeReal.y,
                                            float(dz) * g.cellSizeReal.z};
                    for (std::uint32_t k = 0; k < longest; ++k)
                    {
                        std::vector<int> laneEntry(lanes, -1);
                        bool early = false, wallBody = false, fluidBody = false;
                        bool fluidJ = false, sedimentPair = false, pore = false, seepage = false;
                        for (unsigned l = 0; l < lanes; ++l)
                        {
                            const std::uint32_t j = lb[l] + k;
                            if (j >= le[l])
                            {
                                continue;
                            }
                            const unsigned i = order[first + l];
                            const Vec3<float>& a = w.rel[i];
                            const Vec3<float>& b = w.rel[j];
                            const Vec3<float> r{(a.x - b.x) - shift.x, (a.y - b.y) - shift.y,
                                                (a.z - b.z) - shift.z};
                            if (!(norm2(r) < support2))
                            {
                                continue;
                            }
                            early = true;
                            if (j == i || (!fluid[l] && !isFluid(w.type[j])))
                            {
                                t.laneWork += wt.earlyEnd;
                                continue;
                            }
                            t.pairs += 1;
                            if (fluid[l])
                            {
                                const bool fj = isFluid(w.type[j]);
                                const bool si = sedimentType(w.type[i]);
                                const bool sj = fj && sedimentType(w.type[j]);
                                fluidJ = fluidJ || fj;
                                sedimentPair = sedimentPair || si || sj;
                                pore = pore || (si && fj);
                                seepage = seepage || (fj && si != sj);
                                fluidBody = true;
                                laneEntry[l] = (knownKinds && !fj ? 1 : 0) | (fj ? 4 : 0) |
                                               (si || sj ? 8 : 0) | (si && fj ? 16 : 0) |
                                               (fj && si != sj ? 32 : 0);
                                rowFluid[l] += 1;
                                t.fluidLanePairs += 1;
                                t.laneWork += wt.fluidPair;
                            }
                            else
                            {
                                wallBody = true;
                                laneEntry[l] = 2;
                                rowWall[l] += 1;
                                t.laneWork += wt.wallPair;
                            }
                        }
                        // The buffered walks: a hit that ends early (j == i; wall-wall with the
                        // one loop) is not written (the write's predicate).
                        for (unsigned b = 0; b < buffered; ++b)
                        {
                            const Buffered& bw = bufferedWalks[b];
                            buf[b].issued += wt.candidate + bw.write + bw.candidateVote;
                            bool full = false;
                            for (unsigned l = 0; l < lanes; ++l)
                            {
                                if (laneEntry[l] >= 0)
                                {
                                    buf[b].entries[l].push_back(laneEntry[l]);
                                }
                                full = full || buf[b].entries[l].size() >= bw.capacity;
                            }
                            if (full)
                            {
                                // check 1: a cell of more than C candidates, taken in pieces.
                                buf[b].issued += bw.check == 1 ? bw.cellVote : 0;
                                buf[b].flush(bw, wt);
                            }
                        }
                        // The warp queues: every lane's pair appended; a wall lane's run in
                        // place (the wall body where one hits) unless wallsQueued.
                        for (unsigned q = 0; q < queue.size(); ++q)
                        {
                            const Queued& qw = queuedWalks[q];
                            queue[q].issued += wt.candidate + qw.write;
                            bool wallInPlace = false;
                            for (unsigned l = 0; l < lanes; ++l)
                            {
                                if (laneEntry[l] < 0)
                                {
                                    continue;
                                }
                                const bool wallLane = laneEntry[l] == 2;
                                if (wallLane && !qw.wallsQueued)
                                {
                                    wallInPlace = true;
                                    continue;
                                }
                                queue[q].waiting.push_back(wallLane ? 1 : (laneEntry[l] & ~3));
                            }
                            queue[q].issued +=
                                (early ? wt.earlyEnd : 0) + (wallInPlace ? wt.wallPair : 0);
                            while (queue[q].waiting.size() >= 32)
                            {
                                queue[q].flushOnce(qw, wt);
                            }
                        }
                        t.earlySteps += early ? 1 : 0;
                        t.wallBodies += wallBody ? 1 : 0;
                        t.fluidBodies += fluidBody ? 1 : 0;
                        t.fluidNeighbourSteps += fluidJ ? 1 : 0;
                        t.sedimentPairSteps += sedimentPair ? 1 : 0;
                        t.poreSteps += pore ? 1 : 0;
                        t.seepageSteps += seepage ? 1 : 0;
                    }
                }
                double mostFluid = 0, mostWall = 0;
                for (unsigned l = 0; l < lanes; ++l)
                {
                    mostFluid = std::max(mostFluid, rowFluid[l]);
                    mostWall = std::max(mostWall, rowWall[l]);
                    walkFluid[l] += rowFluid[l];
                    walkWall[l] += rowWall[l];
                }
                t.rowBodies +=
                    mostFluid * (wt.fluidPair + bufferRead) + mostWall * (wt.wallPair + bufferRead);
            }
        for (unsigned b = 0; b < buffered; ++b)
        {
            buf[b].flush(bufferedWalks[b], wt);
            t.bufIssued[b] += buf[b].issued;
            t.bufFlushes[b] += buf[b].flushes;
            t.bufBodySteps[b] += buf[b].bodySteps;
            t.bufFluidBodySteps[b] += buf[b].fluidBodySteps;
        }
        for (unsigned q = 0; q < queue.size(); ++q)
        {
            while (!queue[q].waiting.empty())
            {
                queue[q].flushOnce(queuedWalks[q], wt);
            }
            t.queueIssued[q] += queue[q].issued;
            t.queueFlushes[q] += queue[q].flushes;
        }
        t.walkBodies +=
            *std::max_element(walkFluid.begin(), walkFluid.end()) * (wt.fluidPair + bufferRead) +
            *std::max_element(walkWall.begin(), walkWall.end()) * (wt.wallPair + bufferRead);
        if (singlePhaseWeights != nullptr)
        {
            // Sediment-free: no lane's walked cell holds sediment (decidable before the walk from
            // a per-cell flag), so the warp could take the single-phase body.
            bool sedimentFree = true;
            for (unsigned l = 0; l < lanes && sedimentFree; ++l)
            {
                for (int dz = -range[l]; dz <= range[l] && sedimentFree; ++dz)
                    for (int dy = -range[l]; dy <= range[l] && sedimentFree; ++dy)
                        for (int dx = -range[l]; dx <= range[l] && sedimentFree; ++dx)
                        {
                            const int kx = cx[l] + dx, ky = cy[l] + dy, kz = cz[l] + dz;
                            sedimentFree = !inGrid(kx, ky, kz, g) ||
                                           sedimentCell[cellIndex(kx, ky, kz, g)] == 0;
                        }
            }
            t.sedimentFreeWarps += sedimentFree ? 1 : 0;
            // issuedBy is linear in the counts: this warp's share is the difference of the totals.
            const Weights& warpWeights = sedimentFree ? *singlePhaseWeights : wt;
            t.splitIssued += issuedBy(t, warpWeights) - issuedBy(before, warpWeights);
        }
    }
    t.issued = issuedBy(t, wt);
    return t;
}

} // namespace

int main(int argc, char** argv)
{
    double dp = 0.01;
    int sediment = 0;
    std::vector<int> sortOrders{0};
    bool knownKinds = false;
    double startTime = 0;
    double coefh = 0; // > 0: h = coefh dp (the tutorials' 1.5) instead of the case's 2
    CellSizeMode cell = CellSizeMode::H;
    std::string onlyWeights;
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
        else if (opt == "-order")
        {
            sortOrders.clear();
            for (const char* q = argv[a + 1]; *q != 0;)
            {
                char* next = nullptr;
                sortOrders.push_back(int(std::strtol(q, &next, 10)));
                q = *next == ',' ? next + 1 : next;
                if (next == q && *q != 0)
                {
                    std::fprintf(stderr, "warpIssueModel: -order takes 0-3[,...]\n");
                    return 1;
                }
            }
        }
        else if (opt == "-weights")
        {
            onlyWeights = argv[a + 1];
        }
        else if (opt == "-knownKinds")
        {
            knownKinds = std::atoi(argv[a + 1]) != 0;
        }
        else if (opt == "-startTime")
        {
            startTime = std::atof(argv[a + 1]);
        }
        else if (opt == "-coefh")
        {
            coefh = std::atof(argv[a + 1]);
        }
        else if (opt == "-cell")
        {
            cell = std::string(argv[a + 1]) == "2h" ? CellSizeMode::TwoH : CellSizeMode::H;
        }
        else
        {
            std::fprintf(stderr,
                         "warpIssueModel: unknown option %s (-dp, -sediment, -order, -knownKinds, "
                         "-startTime, -coefh, -cell, -weights)\n",
                         opt.c_str());
            return 1;
        }
    }
    bench::SphericDamBreak c = sediment != 0 ? bench::makeSphericSedimentDamBreak(dp, cell)
                                             : bench::makeSphericDamBreak(dp, cell);
    if (coefh > 0)
    {
        c.params.coefh = coefh;
    }
    if (startTime > 0)
    {
        Simulation<float> sim("cpu", convertParameters<float>(c.params), c.particles);
        sim.advanceTo(startTime);
        c.particles = sim.particles();
        std::printf("warpIssueModel: the state at t = %.4f s after %llu steps (%zu excluded)\n",
                    sim.time(), static_cast<unsigned long long>(sim.stepCount()),
                    sim.excluded().size());
    }
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> g = makeCellGrid(p);
    const float support2 = p.support * p.support;
    // The weights of the single-phase lean kernel (bench/sassBudget); with the bed they
    // understate the pair bodies (the multiphase ones are 2-3x longer): -sediment 1 takes those
    // of the lean multiphase kernel, variant 2 (64 registers) and variant 1 (80), the cell walk
    // (bench/sassBudget -multiphase [-reciprocal] -minBlocks 8|6 -regions, 2026-12-14): the
    // default, session 8's reciprocal path and session 9's.  Two bounds each: "hi" with the
    // instructions ptxas placed under a guard predicate counted in the common part
    // (if-converted: issued by every pair), "lo" with them in their branches (predicated inside
    // a branch the warp skips); the truth lies between.  "jumps": each instruction placed by
    // the jumps of its branch's `if` line (sassBudget's BRA targets; the central estimate). The
    // cell (18) and early-end (8) weights are the single-phase kernel's.
    const std::vector<Weights> singlePhase = {{"default", 18, 24, 8, 87, 229},
                                              {"reciprocal", 18, 27, 8, 47, 135}};
    // Session 10, single phase on the walk by kind (-knownKinds 1 -order 1), the reciprocal
    // kernel at variant 2 (bench/sassBudget -reciprocal -knownKinds: a candidate 22 + 3, a
    // fluid pair 126, a wall's 42), and the levers by their instruction cuts: (B) the
    // neighbour's pressure and sound speed read from a per-particle array (-12 of the EOS, +3
    // for the 8-byte load and its address), (C) the density diffusion's per-particle constants
    // (-8 of its 22).
    const std::vector<Weights> singlePhaseByKind = {
        {"kk-reciprocal", 18, 25, 8, 42, 126},
        {"kk-reciprocal-B", 18, 25, 8, 42, 117},
        {"kk-reciprocal-C", 18, 25, 8, 42, 118},
        {"kk-reciprocal-BC", 18, 25, 8, 42, 109},
        // (C) as implemented: the Taylor branch of
        // the hydrostatic difference only
        // (SCOUR_CUDA_TAYLOR_DIFFUSION=1), counted.
        {"kk-reciprocal-taylor", 18, 25, 8, 40, 114},
        // Session 11: (B) as implemented
        // (SCOUR_CUDA_PARTICLE_EOS=1), counted
        // (-particleEos), alone and with (C).
        {"kk-reciprocal-eos", 18, 25, 8, 40, 111},
        {"kk-reciprocal-taylor-eos", 18, 25, 8, 40, 102}};
    const std::vector<Weights> multiphase = {
        {"mp-default-v2-hi", 18, 34, 8, 89, 358, 7, 82, 3, 25},
        {"mp-default-v2-lo", 18, 34, 8, 89, 308, 16, 98, 18, 33},
        {"mp-reciprocal-s8-v2-hi", 18, 34, 8, 44, 246, 7, 91, 3, 25},
        {"mp-reciprocal-s8-v2-lo", 18, 34, 8, 44, 197, 15, 107, 18, 33},
        {"mp-reciprocal-s9-v2-hi", 18, 27, 8, 42, 230, 7, 24, 4, 5},
        {"mp-reciprocal-s9-v2-lo", 18, 27, 8, 42, 184, 15, 35, 19, 17},
        {"mp-default-v1-hi", 18, 28, 8, 89, 349, 7, 78, 3, 24},
        {"mp-default-v1-lo", 18, 28, 8, 89, 299, 16, 94, 18, 32},
        {"mp-reciprocal-s9-v1-hi", 18, 26, 8, 42, 212, 7, 24, 3, 5},
        {"mp-reciprocal-s9-v1-lo", 18, 26, 8, 42, 167, 15, 35, 17, 17},
        {"mp-default-v2-jumps", 18, 34, 8, 89, 322, 17, 120, 16, 28},
        {"mp-reciprocal-s8-v2-jumps", 18, 34, 8, 44, 211, 16, 130, 16, 28},
        {"mp-reciprocal-s9-v2-jumps", 18, 27, 8, 42, 191, 17, 33, 16, 13},
        {"mp-default-v1-jumps", 18, 28, 8, 89, 312, 17, 114, 16, 28},
        {"mp-reciprocal-s9-v1-jumps", 18, 26, 8, 42, 174, 16, 33, 15, 13}};
    // The walk by kind's weights (-knownKinds 1, with -order 1: its sort; the model still walks
    // one loop a cell, the fluid and the walls of a cell as one range): its fluid loop's
    // candidate and pair (bench/sassBudget -multiphase -knownKinds [-reciprocal] -minBlocks 8).
    const std::vector<Weights> multiphaseByKind = {
        {"mp-kk-default-v2-hi", 18, 29, 8, 77, 319, 7, 51, 3, 26},
        {"mp-kk-default-v2-lo", 18, 29, 8, 77, 281, 15, 57, 20, 33},
        {"mp-kk-reciprocal-s8-v2-hi", 18, 29, 8, 40, 219, 7, 50, 5, 25},
        {"mp-kk-reciprocal-s8-v2-lo", 18, 29, 8, 40, 181, 14, 56, 22, 33},
        {"mp-kk-reciprocal-s9-v2-hi", 18, 29, 8, 37, 211, 7, 27, 8, 6},
        {"mp-kk-reciprocal-s9-v2-lo", 18, 29, 8, 37, 168, 14, 34, 25, 18},
        {"mp-kk-default-v2-jumps", 18, 29, 8, 77, 306, 0, 55, 17, 28},
        {"mp-kk-reciprocal-s8-v2-jumps", 18, 29, 8, 40, 205, 0, 54, 19, 28},
        {"mp-kk-reciprocal-s9-v2-jumps", 18, 29, 8, 37, 193, 0, 32, 21, 13},
        // Session 10's levers on it: (B) the neighbour's EOS (16) from a per-particle array
        // (+3), (C) the density diffusion's per-particle constants (-8 of ~30).
        {"mp-kk-reciprocal-s9-v2-jumps-B", 18, 29, 8, 37, 180, 0, 32, 21, 13},
        {"mp-kk-reciprocal-s9-v2-jumps-C", 18, 29, 8, 37, 185, 0, 32, 21, 13},
        // (C) as implemented (SCOUR_CUDA_TAYLOR_DIFFUSION=1), counted by bench/sassBudget
        // -multiphase -knownKinds -reciprocal -taylor -regions.
        {"mp-kk-reciprocal-taylor-v2-jumps", 18, 29, 8, 36, 185, 0, 32, 18, 14},
        // Session 11: today's reciprocal kernel counted again (main at 3de2f86: the base impact
        // damping since session 9), and (B) as implemented (SCOUR_CUDA_PARTICLE_EOS=1), alone
        // and with (C), counted by bench/sassBudget -multiphase -knownKinds -reciprocal
        // [-taylor] -particleEos -regions.
        {"mp-kk-reciprocal-today-v2-jumps", 18, 29, 8, 37, 191, 0, 32, 21, 14},
        {"mp-kk-reciprocal-eos-v2-jumps", 18, 29, 8, 37, 172, 0, 33, 18, 14},
        {"mp-kk-reciprocal-taylor-eos-v2-jumps", 18, 27, 8, 36, 167, 0, 33, 18, 14}};
    for (const int sortOrder : sortOrders)
    {
        const Walk w = sorted(c, g, sortOrder != 0, sortOrder == 3);
        std::vector<unsigned> order(w.key.size());
        std::iota(order.begin(), order.end(), 0u);
        if (sortOrder == 2)
        {
            std::stable_partition(order.begin(), order.end(),
                                  [&](unsigned i) { return isFluid(w.type[i]); });
        }
        const double n = double(w.key.size());
        const double warps = std::ceil(n / 32.0);
        for (const Weights& wt : sediment == 0 ? (knownKinds ? singlePhaseByKind : singlePhase)
                                 : knownKinds  ? multiphaseByKind
                                               : multiphase)
        {
            if (!onlyWeights.empty() && onlyWeights != wt.name)
            {
                continue;
            }
            // Session 13: with the bed, the warps that meet no sediment on the single-phase weights
            // of today's kernel (the reciprocal walk by kind with the Taylor branch and the
            // per-particle EOS: kk-reciprocal-taylor-eos).  Session 14: and on the weights of the
            // liquid split's LiquidOnly kernel as built (bench/sassBudget -liquidOnly -taylor
            // -regions: a candidate 22 + 3, a pair 120, a wall's pair 34), a second SPLIT line.
            const Weights singleToday = singlePhaseByKind.back();
            const Weights liquidOnly = {"mp-kk-liquid-only-taylor-eos-v2", 18, 25, 8, 34, 120};
            const Totals t =
                count(w, order, g, support2, wt, knownKinds,
                      sediment != 0 && knownKinds ? &singleToday : nullptr, onlyWeights.empty());
            if (sediment != 0 && knownKinds)
            {
                const Totals tl = count(w, order, g, support2, wt, knownKinds, &liquidOnly, false);
                for (const auto& [split, name] :
                     {std::pair{&t, singleToday.name}, std::pair{&tl, liquidOnly.name}})
                {
                    std::printf("SPLIT %s: %.1f%% of the warps meet no sediment in their cells; "
                                "with those on the weights %s %.0f instructions a warp "
                                "(%+.1f%%)\n",
                                wt.name, 100.0 * split->sedimentFreeWarps / warps, name,
                                split->splitIssued / warps,
                                100.0 * (split->splitIssued / split->issued - 1.0));
                }
            }
            const double walk =
                t.cellSteps * wt.cell + t.candidateSteps * (wt.candidate + bufferWrite);
            std::printf(
                "MODEL %s dp %g sediment %d order %d: per particle %.1f cells, %.1f "
                "candidates, %.1f pairs (%.1f a fluid particle); per warp %.1f cell steps, "
                "%.1f candidate steps, %.1f early ends, %.1f wall bodies, %.1f fluid bodies: "
                "%.0f instructions a warp (%.4g in all), lanes' own work %.0f a particle "
                "(%.1f lanes active); compacting a row %.0f a warp, the whole walk %.0f; "
                "multiphase branches a warp: %.1f fluid neighbour, %.1f sediment pair, %.1f "
                "pore, %.1f seepage\n",
                wt.name, dp, sediment, sortOrder, t.cells / n, t.candidates / n, t.pairs / n,
                t.fluidLanePairs / std::max(1.0, t.fluidLanes), t.cellSteps / warps,
                t.candidateSteps / warps, t.earlySteps / warps, t.wallBodies / warps,
                t.fluidBodies / warps, t.issued / warps, t.issued, t.laneWork / n,
                t.laneWork / t.issued, (walk + t.earlySteps * wt.earlyEnd + t.rowBodies) / warps,
                (walk + t.earlySteps * wt.earlyEnd + t.walkBodies) / warps,
                t.fluidNeighbourSteps / warps, t.sedimentPairSteps / warps, t.poreSteps / warps,
                t.seepageSteps / warps);
            // The row walk (session 14; estimates, not counted SASS: a row's head 30 instructions,
            // its bounds and the lanes' cell shifts; a candidate +4, its cell's shift found from
            // its key; a fluid body +4, the neighbour's kind read and tested at run time).
            {
                const double rowHead = 30, candidateExtra = 4, kindExtra = 4;
                const double issued = t.rowWalkRows * rowHead +
                                      t.rowWalkCandidateSteps * (wt.candidate + candidateExtra) +
                                      t.rowWalkEarly * wt.earlyEnd +
                                      t.rowWalkWallBodies * wt.wallPair +
                                      t.rowWalkFluidBodies * (wt.fluidPair + kindExtra);
                std::printf("ROWS %s: %.1f rows, %.1f candidate steps, %.1f early ends, %.1f wall "
                            "bodies, %.1f fluid bodies a warp: %.0f instructions a warp (%+.1f%% "
                            "against the walk above)\n",
                            wt.name, t.rowWalkRows / warps, t.rowWalkCandidateSteps / warps,
                            t.rowWalkEarly / warps, t.rowWalkWallBodies / warps,
                            t.rowWalkFluidBodies / warps, issued / warps,
                            100.0 * (issued / t.issued - 1.0));
            }
            for (unsigned q = 0; q < numQueued; ++q)
            {
                const double issued = t.cellSteps * wt.cell + t.queueIssued[q];
                std::printf("QUEUED %s %s: %.0f instructions a warp (%+.1f%% against the walk "
                            "above), %.1f flushes a warp (%.1f a lane's pairs / 32)\n",
                            wt.name, queuedWalks[q].name, issued / warps,
                            100.0 * (issued / t.issued - 1.0), t.queueFlushes[q] / warps,
                            t.pairs / warps / 32.0);
            }
            for (unsigned b = 0; b < numBuffered && onlyWeights.empty(); ++b)
            {
                const double issued = t.cellSteps * wt.cell + t.bufIssued[b];
                std::printf(
                    "BUFFERED %s %s: %.0f instructions a warp (%+.1f%% against the walk "
                    "above), %.1f flushes, %.1f body steps (%.1f with a fluid body) a warp\n",
                    wt.name, bufferedWalks[b].name, issued / warps,
                    100.0 * (issued / t.issued - 1.0), t.bufFlushes[b] / warps,
                    t.bufBodySteps[b] / warps, t.bufFluidBodySteps[b] / warps);
            }
        }
    }
    return 0;
}
