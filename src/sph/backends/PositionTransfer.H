#pragma once
// Host side of the cell + offset positions (core/ParticleView.H, neighbours/CellGrid.H): the
// upload splits every global position into its cell key and offset, the download rebuilds the
// global position in double.  Both backends use these, so that their states are the same bits.

#include "core/CellGridView.H"
#include "core/ParticleSet.H"
#include "core/ParticleType.H"
#include "core/Real4.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace scour::sph
{

// out = make(i) for each i in [0, n) with keep(i), in the order of i.  On the OpenMP threads when
// large (each thread counts, then writes, its own contiguous range of i): the tables a backend
// keeps by id of a few of hundreds of millions of particles, without a one-thread pass over all.
template <class T, class Keep, class Make>
void compactInOrder(std::size_t n, std::vector<T>& out, const Keep& keep, const Make& make)
{
#if defined(_OPENMP)
    const int threads = n >= 65536 ? omp_get_max_threads() : 1;
#else
    const int threads = 1;
#endif
    std::vector<std::size_t> start(std::size_t(threads) + 1, 0);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
#if defined(_OPENMP)
        const auto t = std::size_t(omp_get_thread_num());
        const auto used = std::size_t(omp_get_num_threads());
#else
        const std::size_t t = 0, used = 1;
#endif
        const std::size_t first = n * t / used, last = n * (t + 1) / used;
        std::size_t kept = 0;
        for (std::size_t i = first; i < last; ++i)
        {
            kept += keep(i) ? 1 : 0;
        }
        start[t + 1] = kept;
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t k = 0; k < used; ++k)
            {
                start[k + 1] += start[k];
            }
            out.resize(start[used]);
        }
        std::size_t at = start[t];
        for (std::size_t i = first; i < last; ++i)
        {
            if (keep(i))
            {
                out[at++] = make(i);
            }
        }
    }
}

// The cell keys of the particles (grid.numCells outside the grid: the first sort drops them, as
// it drops flagged particles) and their offsets into relPosMass.xyz (resized to the particle
// count; w left to the caller).  A particle outside the grid keeps its offset from the grid's
// origin, so that a download before the first sort still gives its position back.  In 2-D the
// offsets' y is 0 and planeY is the particles' common y (an error when they differ: the 2-D
// engine has no y; the first such particle is named).  On the OpenMP threads when large (the
// upload of hundreds of millions of particles): the same keys and offsets.
template <class Real>
std::vector<std::uint32_t> splitPositions(const ParticleSet& ps, const CellGridView<Real>& g,
                                          std::vector<Real4<Real>>& relPosMass, double& planeY)
{
    const std::size_t n = ps.size();
    std::vector<std::uint32_t> keys(n);
    relPosMass.resize(n);
    planeY = n > 0 ? ps.position[0].y : 0.0;
    const auto count = (long long)n;
    long long offPlane = count; // the first particle of a 2-D run off the plane y = planeY
#pragma omp parallel for schedule(static) reduction(min : offPlane) if (count >= 65536)
    for (long long k = 0; k < count; ++k)
    {
        const auto i = std::size_t(k);
        const Vec3<double>& x = ps.position[i];
        if (g.dimension == 2 && !(x.y == planeY))
        {
            offPlane = k < offPlane ? k : offPlane;
            continue;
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
    if (offPlane < count)
    {
        const auto i = std::size_t(offPlane);
        throw std::invalid_argument("sph: particle " + std::to_string(ps.id[i]) +
                                    " of a 2-D run is at y = " + std::to_string(ps.position[i].y) +
                                    ", not in the plane y = " + std::to_string(planeY) +
                                    " of the others");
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

// The fixed walls' global positions as uploaded, on the host by id.  A fixed wall never moves
// (integrateParticle changes the offset of fluid and moving walls only), but its offset is the
// uploaded position rounded to Real: rebuilt, a wall laid on the mesh boundary would come back
// up to half a float ulp of a cell (~1e-9 m at a 2 cm cell) outside it, and the application's
// owner-cell location (tolerance 1e-9 of the mesh diagonal) would lose it.  The download gives
// the uploaded double back instead: what the run was given, which the upload splits into the
// same cell and offset again (restarts stay bitwise).  Host memory only (28 B a wall particle);
// not used when ids repeat (the rebuilt positions are given then).
class FixedWallPositions
{
public:
    void capture(const ParticleSet& ps)
    {
        byId_.clear();
        compactInOrder(
            ps.size(), byId_,
            [&](std::size_t i) { return particleKind(ps.type[i]) == kindFixedBoundary; },
            [&](std::size_t i) { return std::make_pair(ps.id[i], ps.position[i]); });
        // A fresh set-up's ids are increasing already: the check costs one pass, the sort of
        // tens of millions of walls seconds.
        const auto less = [](const auto& a, const auto& b) { return a.first < b.first; };
        if (!std::is_sorted(byId_.begin(), byId_.end(), less))
        {
            std::sort(byId_.begin(), byId_.end(), less);
        }
        const auto same = [](const auto& a, const auto& b) { return a.first == b.first; };
        repeated_ = std::adjacent_find(byId_.begin(), byId_.end(), same) != byId_.end();
        if (repeated_)
        {
            byId_.clear();
        }
    }

    // Adds the fixed walls of ps to those held (Backend::keepCellsAndAppend: the appended
    // particles), replacing an entry of the same id (a particle that left and came back; a
    // fixed wall's position never changes).  Not when ids repeat within ps or since capture.
    void add(const ParticleSet& ps)
    {
        if (repeated_)
        {
            return;
        }
        const std::size_t held = byId_.size();
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            if (particleKind(ps.type[i]) == kindFixedBoundary)
            {
                byId_.push_back({ps.id[i], ps.position[i]});
            }
        }
        if (byId_.size() == held)
        {
            return;
        }
        const auto less = [](const auto& a, const auto& b) { return a.first < b.first; };
        const auto same = [](const auto& a, const auto& b) { return a.first == b.first; };
        std::sort(byId_.begin() + std::ptrdiff_t(held), byId_.end(), less);
        if (std::adjacent_find(byId_.begin() + std::ptrdiff_t(held), byId_.end(), same) !=
            byId_.end())
        {
            byId_.clear();
            repeated_ = true;
            return;
        }
        // Merge (the new entries first among equal ids), then keep the first of each id.
        std::vector<std::pair<std::uint32_t, Vec3<double>>> merged;
        merged.reserve(byId_.size());
        std::merge(byId_.begin() + std::ptrdiff_t(held), byId_.end(), byId_.begin(),
                   byId_.begin() + std::ptrdiff_t(held), std::back_inserter(merged), less);
        merged.erase(std::unique(merged.begin(), merged.end(), same), merged.end());
        byId_.swap(merged);
    }

    // The uploaded position of particle id when it is a fixed wall, else rebuilt.
    Vec3<double> position(std::uint32_t id, std::uint32_t type, const Vec3<double>& rebuilt) const
    {
        if (particleKind(type) != kindFixedBoundary)
        {
            return rebuilt;
        }
        const auto it = std::lower_bound(byId_.begin(), byId_.end(), id,
                                         [](const std::pair<std::uint32_t, Vec3<double>>& a,
                                            std::uint32_t b) { return a.first < b; });
        return it != byId_.end() && it->first == id ? it->second : rebuilt;
    }

private:
    std::vector<std::pair<std::uint32_t, Vec3<double>>> byId_; // sorted by id
    bool repeated_ = false; // ids repeat: the rebuilt positions are given
};

} // namespace scour::sph
