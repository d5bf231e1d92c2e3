#include "diagnostics/WallEnclosure.H"

#include "core/ParticleType.H"

#include <algorithm>
#include <cmath>

namespace scour::sph
{

namespace
{

double axis(const Vec3<double>& x, int k)
{
    return k == 0 ? x.x : k == 1 ? x.y : x.z;
}

} // namespace

WallEnclosure::WallEnclosure(const ParticleSet& particles, const Parameters<double>& p)
    : dimension_(p.dimension), cell_(p.dp)
{
    if (p.numMotions > 0)
    {
        reason_ = "walls move (sphDict motions)";
        return;
    }
    bool any = false;
    Vec3<double> lo{0, 0, 0}, hi{0, 0, 0};
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (isFluid(particles.type[i]))
        {
            continue;
        }
        const Vec3<double>& x = particles.position[i];
        lo = any ? Vec3<double>{std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)} : x;
        hi = any ? Vec3<double>{std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)} : x;
        any = true;
    }
    if (!any)
    {
        reason_ = "there is no wall particle";
        return;
    }
    // One voxel beyond the outermost wall particles, so that their neighbour voxels are inside.
    lo_ = {lo.x - 1.5 * cell_, lo.y - 1.5 * cell_, lo.z - 1.5 * cell_};
    double count = 1;
    for (int k = 0; k < 3; ++k)
    {
        if (dimension_ == 2 && k == 1)
        {
            n_[1] = 1;
            continue;
        }
        n_[std::size_t(k)] = std::int64_t(std::ceil((axis(hi, k) - axis(lo_, k)) / cell_ + 1.5));
        count *= double(n_[std::size_t(k)]);
    }
    if (count > double(1 << 26))
    {
        reason_ = "the walls' box needs " + std::to_string(count) + " voxels of dp (at most 2^26)";
        return;
    }
    voxels_.assign(std::size_t(count), empty);
    const std::int64_t nx = n_[0], ny = n_[1], nz = n_[2];
    const auto index = [&](std::int64_t i, std::int64_t j, std::int64_t k)
    { return std::size_t((k * ny + j) * nx + i); };
    const int dy = dimension_ == 3 ? 1 : 0;
    for (std::size_t q = 0; q < particles.size(); ++q)
    {
        if (isFluid(particles.type[q]))
        {
            continue;
        }
        int face = -1;
        const std::int64_t v = voxelOf(particles.position[q], face);
        if (v < 0)
        {
            continue;
        }
        const std::int64_t i = v % nx, j = (v / nx) % ny, k = v / (nx * ny);
        for (std::int64_t c = -1; c <= 1; ++c)
        {
            for (std::int64_t b = -dy; b <= dy; ++b)
            {
                for (std::int64_t a = -1; a <= 1; ++a)
                {
                    if (i + a >= 0 && i + a < nx && j + b >= 0 && j + b < ny && k + c >= 0 &&
                        k + c < nz)
                    {
                        voxels_[index(i + a, j + b, k + c)] = wall;
                    }
                }
            }
        }
    }
    // Flood fill of the fluid's space from the voxels of the fluid particles.
    std::vector<std::size_t> stack;
    for (std::size_t q = 0; q < particles.size(); ++q)
    {
        if (!isFluid(particles.type[q]))
        {
            continue;
        }
        int face = -1;
        const std::int64_t v = voxelOf(particles.position[q], face);
        if (v >= 0 && voxels_[std::size_t(v)] == empty)
        {
            voxels_[std::size_t(v)] = fluid;
            stack.push_back(std::size_t(v));
        }
    }
    while (!stack.empty())
    {
        const std::size_t v = stack.back();
        stack.pop_back();
        const std::int64_t s = std::int64_t(v);
        const std::int64_t i = s % nx, j = (s / nx) % ny, k = s / (nx * ny);
        const std::array<std::int64_t, 3> c{i, j, k};
        for (int f = 0; f < 6; ++f)
        {
            const int a = f / 2;
            if (dimension_ == 2 && a == 1)
            {
                continue;
            }
            std::array<std::int64_t, 3> m = c;
            m[std::size_t(a)] += f % 2 == 0 ? -1 : 1;
            if (m[std::size_t(a)] < 0 || m[std::size_t(a)] >= n_[std::size_t(a)])
            {
                open_[std::size_t(f)] = true; // the fluid's space reaches this face of the box
                continue;
            }
            const std::size_t w = index(m[0], m[1], m[2]);
            if (voxels_[w] == empty)
            {
                voxels_[w] = fluid;
                stack.push_back(w);
            }
        }
    }
    active_ = true;
}

std::int64_t WallEnclosure::voxelOf(const Vec3<double>& x, int& outsideFace) const
{
    std::array<std::int64_t, 3> c{0, 0, 0};
    outsideFace = -1;
    for (int k = 0; k < 3; ++k)
    {
        if (dimension_ == 2 && k == 1)
        {
            continue;
        }
        const double t = std::floor((axis(x, k) - axis(lo_, k)) / cell_);
        if (!(t >= 0))
        {
            outsideFace = 2 * k;
            return -1;
        }
        if (t >= double(n_[std::size_t(k)]))
        {
            outsideFace = 2 * k + 1;
            return -1;
        }
        c[std::size_t(k)] = std::int64_t(t);
    }
    return (c[2] * n_[1] + c[1]) * n_[0] + c[0];
}

std::vector<std::size_t> WallEnclosure::escaped(const ParticleSet& particles) const
{
    std::vector<std::size_t> out;
    if (!active_)
    {
        return out;
    }
    for (std::size_t q = 0; q < particles.size(); ++q)
    {
        if (!isFluid(particles.type[q]))
        {
            continue;
        }
        int face = -1;
        const std::int64_t v = voxelOf(particles.position[q], face);
        const bool out_ =
            v >= 0 ? voxels_[std::size_t(v)] == empty : face >= 0 && !open_[std::size_t(face)];
        if (out_)
        {
            out.push_back(q);
        }
    }
    return out;
}

} // namespace scour::sph
