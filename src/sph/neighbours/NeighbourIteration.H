#pragma once
// Neighbour search from the cell ranges (no neighbour lists, as in DualSPHysics): the
// (2 range + 1)^d block of cells around a point, each cell's particles a contiguous range of the
// sorted arrays.  Periodic axes wrap the cell index; the pair offset keeps the un-wrapped cell
// difference, so r_ij is the distance to the nearest periodic image.

#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/ParticleView.H"
#include "core/Vec3.H"
#include "neighbours/CellGrid.H"

#include <cstdint>

#if !defined(__CUDA_ARCH__) && defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace scour::sph
{

// The index along an axis of n cells of the cell k cells from the grid's first: wrapped on a
// periodic axis, -1 outside the grid otherwise.
SPH_HD int cellAlong(int k, int n, bool periodic)
{
    if (periodic)
    {
        return (k + n) % n;
    }
    return k < 0 || k >= n ? -1 : k;
}

// Calls f(rowBase, dy, dz) for every row along x of the search block around cell (cx, cy, cz):
// the rows at the offsets (dy, dz) whose cells lie in the grid, periodic axes wrapped (dy, dz:
// the un-wrapped offsets), rowBase the index of the row's cell at x = 0.  The walk stops as soon
// as f returns false; the result tells whether it ran to the end.
template <class Real, class F>
SPH_HD bool forEachSearchRow(int cy, int cz, const CellGridView<Real>& g, F&& f)
{
    const int R = g.range;
    const int yLo = g.dimension == 2 ? 0 : -R;
    const int yHi = g.dimension == 2 ? 0 : R;
    for (int dz = -R; dz <= R; ++dz)
    {
        const int kz = cellAlong(cz + dz, g.nz, g.periodicZ);
        if (kz < 0)
        {
            continue;
        }
        for (int dy = yLo; dy <= yHi; ++dy)
        {
            const int ky = cellAlong(cy + dy, g.ny, g.periodicY);
            if (ky < 0)
            {
                continue;
            }
            const std::uint32_t rowBase =
                std::uint32_t(g.nx) * (std::uint32_t(ky) + std::uint32_t(g.ny) * std::uint32_t(kz));
            if (!f(rowBase, dy, dz))
            {
                return false;
            }
        }
    }
    return true;
}

// Calls f(cell, dx, dy, dz) for every cell of the search block around cell (cx, cy, cz) that lies
// in the grid, periodic axes wrapped (dx, dy, dz: the un-wrapped offset of the cell), row by row
// (forEachSearchRow).  The walk stops as soon as f returns false; the result tells whether it ran
// to the end.
template <class Real, class F>
SPH_HD bool forEachSearchCell(int cx, int cy, int cz, const CellGridView<Real>& g, F&& f)
{
    const int R = g.range;
    return forEachSearchRow(cy, cz, g,
                            [&](std::uint32_t rowBase, int dy, int dz)
                            {
                                for (int dx = -R; dx <= R; ++dx)
                                {
                                    const int kx = cellAlong(cx + dx, g.nx, g.periodicX);
                                    if (kx < 0)
                                    {
                                        continue;
                                    }
                                    if (!f(rowBase + std::uint32_t(kx), dx, dy, dz))
                                    {
                                        return false;
                                    }
                                }
                                return true;
                            });
}

// Squared distance from a point (at rel in its cell [0, size]) to the cell at offset d along one
// axis (that cell spans [d size, (d + 1) size]): summed over the axes, a lower bound of |r_ij|^2
// for every particle of that cell.  The host walk skips the cells whose bound exceeds the support.
template <class Real> SPH_HD Real cellGapAlong(int d, Real rel, Real size)
{
    const Real gap = d > 0 ? Real(d) * size - rel : (d < 0 ? rel - Real(d + 1) * size : Real(0));
    return gap > Real(0) ? gap * gap : Real(0);
}

#if !defined(__CUDA_ARCH__)
// The host (CPU backend) walk: the cells of forEachSearchCell in its order, the candidates of a
// cell in the sorted order and the same r_ij arithmetic as the device walk below, so f sees the
// same (j, r, rr) sequence bit for bit.  Three changes for the CPU (bench/NOTES.md, CPU backend):
// (1) a cell whose nearest point lies beyond the support (squared gaps along the three axes, a
//     lower bound of |r_ij|^2 for any particle of the cell, with 0.1% to spare for the float
//     round-off of r_ij) is not visited: at cell = h, 41 of the 125 cells on average, a third of
//     the candidates, none of them a hit;
// (2) the candidates of a cell are filtered without a branch into a batch of hits (each
//     candidate is written to the next slot, which advances only when it lies in the support):
//     about 30% of the candidates are hits, in no pattern a branch predictor learns;
// (3) f is called on the batch afterwards, and callers that flatten (the CPU backend) get it
//     inlined there with the sums it accumulates kept in registers.
// Appends the candidates [j, stop) of one cell that lie in the support to the hit batch (r_ij and
// |r_ij|^2 in hit[k], j in hitIndex[k]) without a branch per candidate; returns the new count.
// The caller guarantees stop - j <= batch - k.
template <class Real>
inline std::uint32_t
filterCandidatesScalar(std::uint32_t j, std::uint32_t stop, const Vec3<Real>& relPos,
                       const Vec3<Real>& shift, const Real4<Real>* relPosMass, Real support2,
                       Real4<Real>* hit, std::uint32_t* hitIndex, std::uint32_t k)
{
    for (; j < stop; ++j)
    {
        const Real4<Real> pj = relPosMass[j];
        const Vec3<Real> r{(relPos.x - pj.x) - shift.x, (relPos.y - pj.y) - shift.y,
                           (relPos.z - pj.z) - shift.z};
        const Real rr = norm2(r);
        hit[k] = Real4<Real>{r.x, r.y, r.z, rr};
        hitIndex[k] = j;
        k += rr < support2 ? 1u : 0u;
    }
    return k;
}

template <class Real>
inline std::uint32_t filterCandidates(std::uint32_t j, std::uint32_t stop, const Vec3<Real>& relPos,
                                      const Vec3<Real>& shift, const Real4<Real>* relPosMass,
                                      Real support2, Real4<Real>* hit, std::uint32_t* hitIndex,
                                      std::uint32_t k)
{
    return filterCandidatesScalar(j, stop, relPos, shift, relPosMass, support2, hit, hitIndex, k);
}

#if defined(__SSE2__)
// Float: four candidates at a time in SSE2 (the x86-64 baseline, no -march needed).  The four
// (x, y, z, mass) are transposed to x, y, z vectors, r and |r|^2 are computed lane-wise with the
// scalar operations in the scalar order ((x_i - x_j) - shift, then (x^2 + y^2) + z^2; no FMA on
// SSE2), so every value is bitwise the one filterCandidatesScalar computes, and transposed back
// into four (r, |r|^2) slots written at k, k + hit0, ...
template <>
inline std::uint32_t
filterCandidates<float>(std::uint32_t j, std::uint32_t stop, const Vec3<float>& relPos,
                        const Vec3<float>& shift, const Real4<float>* relPosMass, float support2,
                        Real4<float>* hit, std::uint32_t* hitIndex, std::uint32_t k)
{
    const __m128 px = _mm_set1_ps(relPos.x), py = _mm_set1_ps(relPos.y), pz = _mm_set1_ps(relPos.z);
    const __m128 sx = _mm_set1_ps(shift.x), sy = _mm_set1_ps(shift.y), sz = _mm_set1_ps(shift.z);
    const __m128 limit = _mm_set1_ps(support2);
    for (; j + 4 <= stop; j += 4)
    {
        const float* src = &relPosMass[j].x;
        __m128 a = _mm_loadu_ps(src), b = _mm_loadu_ps(src + 4), c = _mm_loadu_ps(src + 8),
               d = _mm_loadu_ps(src + 12);
        _MM_TRANSPOSE4_PS(a, b, c, d); // a: x of the four, b: y, c: z, d: masses
        const __m128 rx = _mm_sub_ps(_mm_sub_ps(px, a), sx);
        const __m128 ry = _mm_sub_ps(_mm_sub_ps(py, b), sy);
        const __m128 rz = _mm_sub_ps(_mm_sub_ps(pz, c), sz);
        __m128 rr =
            _mm_add_ps(_mm_add_ps(_mm_mul_ps(rx, rx), _mm_mul_ps(ry, ry)), _mm_mul_ps(rz, rz));
        const unsigned inside = unsigned(_mm_movemask_ps(_mm_cmplt_ps(rr, limit)));
        __m128 h0 = rx, h1 = ry, h2 = rz;
        _MM_TRANSPOSE4_PS(h0, h1, h2, rr); // h0..rr: (r, |r|^2) of candidates j .. j + 3
        _mm_storeu_ps(&hit[k].x, h0);
        hitIndex[k] = j;
        k += inside & 1u;
        _mm_storeu_ps(&hit[k].x, h1);
        hitIndex[k] = j + 1;
        k += (inside >> 1) & 1u;
        _mm_storeu_ps(&hit[k].x, h2);
        hitIndex[k] = j + 2;
        k += (inside >> 2) & 1u;
        _mm_storeu_ps(&hit[k].x, rr);
        hitIndex[k] = j + 3;
        k += (inside >> 3) & 1u;
    }
    return filterCandidatesScalar(j, stop, relPos, shift, relPosMass, support2, hit, hitIndex, k);
}
#endif

template <class Real, class F>
void forEachNeighbourOfPointHost(const Vec3<Real>& relPos, int cx, int cy, int cz,
                                 const ParticleView<Real>& v, const CellGridView<Real>& g,
                                 Real support2, F&& f)
{
    // 128 hits: a fluid particle has about 270 (h = 2 dp, 3-D), so two or three batches; the
    // batch (2.5 kB in float) stays in L1.
    constexpr std::uint32_t batch = 128;
    Real4<Real> hit[batch]; // xyz: r_ij, w: |r_ij|^2
    std::uint32_t hitIndex[batch];
    std::uint32_t k = 0;
    const auto flush = [&]()
    {
        for (std::uint32_t m = 0; m < k; ++m)
        {
            const Real4<Real> h = hit[m];
            f(unsigned(hitIndex[m]), Vec3<Real>{h.x, h.y, h.z}, h.w);
        }
        k = 0;
    };
    const Real farGap2 = support2 * Real(1.001);
    const int R = g.range;
    const int yLo = g.dimension == 2 ? 0 : -R;
    const int yHi = g.dimension == 2 ? 0 : R;
    for (int dz = -R; dz <= R; ++dz)
    {
        int kz = cz + dz;
        if (g.periodicZ)
        {
            kz = (kz + g.nz) % g.nz;
        }
        else if (kz < 0 || kz >= g.nz)
        {
            continue;
        }
        const Real gapZ2 = cellGapAlong(dz, relPos.z, g.cellSizeReal.z);
        for (int dy = yLo; dy <= yHi; ++dy)
        {
            int ky = cy + dy;
            if (g.periodicY)
            {
                ky = (ky + g.ny) % g.ny;
            }
            else if (ky < 0 || ky >= g.ny)
            {
                continue;
            }
            const Real gapYZ2 = gapZ2 + cellGapAlong(dy, relPos.y, g.cellSizeReal.y);
            if (!(gapYZ2 < farGap2))
            {
                continue;
            }
            const std::uint32_t rowKey =
                std::uint32_t(g.nx) * (std::uint32_t(ky) + std::uint32_t(g.ny) * std::uint32_t(kz));
            for (int dx = -R; dx <= R; ++dx)
            {
                int kx = cx + dx;
                if (g.periodicX)
                {
                    kx = (kx + g.nx) % g.nx;
                }
                else if (kx < 0 || kx >= g.nx)
                {
                    continue;
                }
                if (!(gapYZ2 + cellGapAlong(dx, relPos.x, g.cellSizeReal.x) < farGap2))
                {
                    continue;
                }
                const std::uint32_t cell = std::uint32_t(kx) + rowKey;
                // Offset of the neighbour cell's origin from the point's cell origin.
                const Vec3<Real> shift{Real(dx) * g.cellSizeReal.x, Real(dy) * g.cellSizeReal.y,
                                       Real(dz) * g.cellSizeReal.z};
                const std::uint32_t end = g.cellEnd[cell];
                std::uint32_t j = g.cellBegin[cell];
                while (j < end)
                {
                    if (k == batch)
                    {
                        flush();
                    }
                    // At most batch - k candidates, so that every one of them fits.
                    const std::uint32_t stop = end - j < batch - k ? end : j + (batch - k);
                    k = filterCandidates(j, stop, relPos, shift, v.relPosMass, support2, hit,
                                         hitIndex, k);
                    j = stop;
                }
            }
        }
    }
    flush();
}
#endif

// The device (CUDA backend) walk: the cells of forEachSearchCell one by one and, within a cell,
// the sorted particles, with the r_ij arithmetic of the host walk, so f sees the same
// (j, r, rr) sequence bit for bit.  Plain on purpose: measured on an H100 (2026-12-13,
// docs/performance.md), a walk that skips the cells beyond the support (as the host does) gained
// under 1%, and one that walks each row of cells along x as one index range was 4-12% slower
// (the extra live registers of the row bookkeeping cost more occupancy, or more spills under
// the register cap, than the 100 fewer loop heads saved).  Compiled for the host too: the unit
// test testNeighbourWalk compares it with the host walk.
template <class Real, class F>
SPH_HD void forEachNeighbourOfPointDevice(const Vec3<Real>& relPos, int cx, int cy, int cz,
                                          const ParticleView<Real>& v, const CellGridView<Real>& g,
                                          Real support2, F&& f)
{
    forEachSearchCell(
        cx, cy, cz, g,
        [&](std::uint32_t cell, int dx, int dy, int dz)
        {
            // Offset of the neighbour cell's origin from the point's cell origin.
            const Vec3<Real> shift{Real(dx) * g.cellSizeReal.x, Real(dy) * g.cellSizeReal.y,
                                   Real(dz) * g.cellSizeReal.z};
            const std::uint32_t end = g.cellEnd[cell];
            for (std::uint32_t j = g.cellBegin[cell]; j < end; ++j)
            {
                const Real4<Real> pj = v.relPosMass[j];
                // (x_i - x_j) - shift: bitwise the negative of what j computes for i, so the
                // pair forces are exactly antisymmetric (momentum conserved to round-off).
                const Vec3<Real> r{(relPos.x - pj.x) - shift.x, (relPos.y - pj.y) - shift.y,
                                   (relPos.z - pj.z) - shift.z};
                const Real rr = norm2(r);
                if (rr < support2)
                {
                    f(j, r, rr);
                }
            }
            return true;
        });
}

// The kind of the neighbours a walk hands over, when the walk knows it (forEachNeighbourByKind):
// 0 unknown, 1 fluid, 2 wall; f receives it as a compile-time constant.
template <int Kind> struct NeighbourKind
{
    static constexpr int value = Kind;
};

// The device walk over the particles sorted by (cell, wall) (the wall split, CellGrid.H):
// f(j, r, rr, NeighbourKind<1>{}) for the fluid of each cell [cellBegin, cellFluidEnd), then
// f(j, r, rr, NeighbourKind<2>{}) for its walls [cellFluidEnd, cellEnd) when withWalls (a DBC
// wall particle needs fluid neighbours only).  The cells of forEachSearchCell and, within a
// cell, the sorted order, with the arithmetic of forEachNeighbourOfPointDevice: f sees the
// (j, r, rr) sequence of the one loop over each cell (withWalls) bit for bit.
template <class Real, class F>
SPH_HD void forEachNeighbourByKind(unsigned i, const ParticleView<Real>& v,
                                   const CellGridView<Real>& g, const std::uint32_t* cellFluidEnd,
                                   bool withWalls, Real support2, F&& f)
{
    int cx, cy, cz;
    cellCoordinates(v.cellKey[i], g, cx, cy, cz);
    const Vec3<Real> relPos = v.relPosMass[i].xyz();
    const auto candidates =
        [&](std::uint32_t begin, std::uint32_t end, const Vec3<Real>& shift, auto kind)
    {
        for (std::uint32_t j = begin; j < end; ++j)
        {
            const Real4<Real> pj = v.relPosMass[j];
            const Vec3<Real> r{(relPos.x - pj.x) - shift.x, (relPos.y - pj.y) - shift.y,
                               (relPos.z - pj.z) - shift.z};
            const Real rr = norm2(r);
            if (rr < support2)
            {
                f(j, r, rr, kind);
            }
        }
    };
    forEachSearchCell(cx, cy, cz, g,
                      [&](std::uint32_t cell, int dx, int dy, int dz)
                      {
                          const Vec3<Real> shift{Real(dx) * g.cellSizeReal.x,
                                                 Real(dy) * g.cellSizeReal.y,
                                                 Real(dz) * g.cellSizeReal.z};
                          const std::uint32_t fluidEnd = cellFluidEnd[cell];
                          candidates(g.cellBegin[cell], fluidEnd, shift, NeighbourKind<1>{});
                          if (withWalls)
                          {
                              candidates(fluidEnd, g.cellEnd[cell], shift, NeighbourKind<2>{});
                          }
                          return true;
                      });
}

// The row walk by kind (computeInteraction's RowWalk, the CUDA backend's SCOUR_CUDA_ROW_WALK=1;
// docs/performance.md, session 15): the cells and candidates of forEachNeighbourByKind, each row
// of the search block along x (its 2 range + 1 cells at one (dy, dz)) walked as one loop per
// kind: the fluid of the row's cells one cell after the other, then their walls (withWalls), the
// end of a cell's range taking the loop on to the next cell of the row.  A warp then runs the
// longest of its lanes' rows instead of the sum over the row's cells of its longest lane's cell,
// and leaves one loop a row and kind instead of one a cell and kind: at h = 1.5 dp (the
// tutorials) cells of h hold 3.4 particles, and the loop heads and the lanes' uneven cells are
// much of the walk's cost (bench/warpIssueModel -coefh 1.5: ROWS).  f sees the (j, r_ij,
// |r_ij|^2, kind) of forEachNeighbourByKind bit for bit (the same shifts and arithmetic), in
// another order: per row the fluid of its cells, then their walls; sums therefore differ from
// the walk by kind's by round-off.  A periodic x axis wraps each cell's index as
// forEachSearchCell does.  Host-compiled in testRowWalk.
template <class Real, class F>
SPH_HD void
forEachNeighbourByKindRows(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g,
                           const std::uint32_t* cellFluidEnd, bool withWalls, Real support2, F&& f)
{
    int cx, cy, cz;
    cellCoordinates(v.cellKey[i], g, cx, cy, cz);
    const Vec3<Real> relPos = v.relPosMass[i].xyz();
    const int R = g.range;
    // The row's offsets along x that lie in the grid (all 2 R + 1 on a periodic axis).
    const int dxLo = g.periodicX || cx - R >= 0 ? -R : -cx;
    const int dxHi = g.periodicX || cx + R < g.nx ? R : g.nx - 1 - cx;
    if (dxLo > dxHi)
    {
        return;
    }
    // [dxLo, dxHi] lies in the grid: only a periodic axis wraps (cellAlong's test of the grid's
    // bounds left out: the row walk's kernels spill more with it, ptxas sm_90).
    const auto cellOf = [&](int dx, std::uint32_t rowBase)
    {
        const int kx = cx + dx;
        return rowBase + std::uint32_t(g.periodicX ? (kx + g.nx) % g.nx : kx);
    };
    // One kind's candidates of a row: the ranges [beginOf[cell], endOf[cell]) of its cells in
    // order, as one loop.
    const auto row = [&](const std::uint32_t* beginOf, const std::uint32_t* endOf,
                         std::uint32_t rowBase, Real shiftY, Real shiftZ, auto kind)
    {
        int dx = dxLo;
        std::uint32_t cell = cellOf(dx, rowBase);
        std::uint32_t j = beginOf[cell];
        std::uint32_t stop = endOf[cell];
        Real shiftX = Real(dx) * g.cellSizeReal.x;
        for (;;)
        {
            if (j >= stop)
            {
                if (dx == dxHi)
                {
                    break;
                }
                ++dx;
                cell = cellOf(dx, rowBase);
                j = beginOf[cell];
                stop = endOf[cell];
                shiftX = Real(dx) * g.cellSizeReal.x;
                continue;
            }
            const Real4<Real> pj = v.relPosMass[j];
            const Vec3<Real> r{(relPos.x - pj.x) - shiftX, (relPos.y - pj.y) - shiftY,
                               (relPos.z - pj.z) - shiftZ};
            const Real rr = norm2(r);
            if (rr < support2)
            {
                f(j, r, rr, kind);
            }
            ++j;
        }
    };
    // The rows of forEachSearchCell's block, in its (dz, dy) order.
    forEachSearchRow(
        cy, cz, g,
        [&](std::uint32_t rowBase, int dy, int dz)
        {
            const Real shiftY = Real(dy) * g.cellSizeReal.y;
            const Real shiftZ = Real(dz) * g.cellSizeReal.z;
            row(g.cellBegin, cellFluidEnd, rowBase, shiftY, shiftZ, NeighbourKind<1>{});
            if (withWalls)
            {
                row(cellFluidEnd, g.cellEnd, rowBase, shiftY, shiftZ, NeighbourKind<2>{});
            }
            return true;
        });
}

// Calls f(j, r, rr) for every particle j within radius sqrt(support2) of the point at relPos
// (relative to the origin of cell (cx, cy, cz)): r = x_point - x_j, rr = |r|^2.  The point's own
// particle is included (rr = 0): callers skip j == i.  f is called in the order of the cells of
// forEachSearchCell and, within a cell, of the sorted particles, on the host as on the device.
template <class Real, class F>
SPH_HD void forEachNeighbourOfPoint(const Vec3<Real>& relPos, int cx, int cy, int cz,
                                    const ParticleView<Real>& v, const CellGridView<Real>& g,
                                    Real support2, F&& f)
{
#if !defined(__CUDA_ARCH__)
    forEachNeighbourOfPointHost(relPos, cx, cy, cz, v, g, support2, f);
#else
    forEachNeighbourOfPointDevice(relPos, cx, cy, cz, v, g, support2, f);
#endif
}

// The neighbours of particle i.
template <class Real, class F>
SPH_HD void forEachNeighbour(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g,
                             Real support2, F&& f)
{
    int cx, cy, cz;
    cellCoordinates(v.cellKey[i], g, cx, cy, cz);
    forEachNeighbourOfPoint(v.relPosMass[i].xyz(), cx, cy, cz, v, g, support2, f);
}

// computeInteraction's walk: KnownKinds, forEachNeighbourByKind (cellFluidEnd, withWalls), or
// with RowWalk forEachNeighbourByKindRows; otherwise forEachNeighbour, the kind handed over as
// unknown (NeighbourKind<0>).
template <bool KnownKinds, bool RowWalk = false, class Real, class F>
SPH_HD void
forEachNeighbourMaybeByKind(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g,
                            const std::uint32_t* cellFluidEnd, bool withWalls, Real support2, F&& f)
{
    static_assert(!RowWalk || KnownKinds, "the row walk is a walk by kind");
    if constexpr (RowWalk)
    {
        forEachNeighbourByKindRows(i, v, g, cellFluidEnd, withWalls, support2, f);
    }
    else if constexpr (KnownKinds)
    {
        forEachNeighbourByKind(i, v, g, cellFluidEnd, withWalls, support2, f);
    }
    else
    {
        forEachNeighbour(i, v, g, support2,
                         [&](unsigned j, const Vec3<Real>& r, Real rr)
                         { f(j, r, rr, NeighbourKind<0>{}); });
    }
}

} // namespace scour::sph
