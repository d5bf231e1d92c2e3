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

namespace scour::sph
{

// Calls f(cell, dx, dy, dz) for every cell of the search block around cell (cx, cy, cz) that lies
// in the grid, periodic axes wrapped (dx, dy, dz: the un-wrapped offset of the cell).  The walk
// stops as soon as f returns false; the result tells whether it ran to the end.
template <class Real, class F>
SPH_HD bool forEachSearchCell(int cx, int cy, int cz, const CellGridView<Real>& g, F&& f)
{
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
                const std::uint32_t cell =
                    std::uint32_t(kx) +
                    std::uint32_t(g.nx) *
                        (std::uint32_t(ky) + std::uint32_t(g.ny) * std::uint32_t(kz));
                if (!f(cell, dx, dy, dz))
                {
                    return false;
                }
            }
        }
    }
    return true;
}

#if !defined(__CUDA_ARCH__)
// The host (CPU backend) walk: the same cells, the same candidates in the same order and the same
// r_ij arithmetic as the device walk below, so f sees the same (j, r, rr) sequence bit for bit.
// Two changes for the CPU: (1) the candidates of a cell are filtered without a branch into a
// batch of hits (each candidate is written to the next slot, which advances only when it lies in
// the support): on the CPU about 27% of the candidates of the 125-cell block are hits, in an
// unpredictable pattern, and a branch per candidate cost a misprediction at almost every hit;
// (2) f is called on the batch afterwards and inlined there (flatten): the force loop's lambda
// is too large for GCC to inline on its own, and the call kept its accumulators in memory
// (bench/NOTES.md, CPU backend).
#if defined(__GNUC__) && !defined(__CUDACC__)
#define SCOUR_HOST_FLATTEN __attribute__((flatten))
#else
#define SCOUR_HOST_FLATTEN
#endif

template <class Real, class F>
SCOUR_HOST_FLATTEN void forEachNeighbourOfPointHost(const Vec3<Real>& relPos, int cx, int cy,
                                                    int cz, const ParticleView<Real>& v,
                                                    const CellGridView<Real>& g, Real support2,
                                                    F&& f)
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
    forEachSearchCell(
        cx, cy, cz, g,
        [&](std::uint32_t cell, int dx, int dy, int dz)
        {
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
                for (; j < stop; ++j)
                {
                    const Real4<Real> pj = v.relPosMass[j];
                    const Vec3<Real> r{(relPos.x - pj.x) - shift.x, (relPos.y - pj.y) - shift.y,
                                       (relPos.z - pj.z) - shift.z};
                    const Real rr = norm2(r);
                    hit[k] = Real4<Real>{r.x, r.y, r.z, rr};
                    hitIndex[k] = j;
                    k += rr < support2 ? 1u : 0u;
                }
            }
            return true;
        });
    flush();
}
#endif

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
                // (x_i - x_j) - shift: bitwise the negative of what j computes for
                // i, so the pair forces are exactly antisymmetric (momentum
                // conserved to round-off).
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

} // namespace scour::sph
