#include "setup/LatticeFill.H"

#include <algorithm>
#include <cmath>
#include <vector>

namespace scour::sph
{

namespace
{

// Below this many particles a fill stays on one thread (the tests' small cases).
constexpr std::size_t minParallelFill = 16384;

int cellsAlong(double lo, double hi, double dp)
{
    return int(std::floor((hi - lo) / dp + 0.5));
}

// Writes particle i as ParticleSet::add appends one (its id its index).
void writeParticle(ParticleSet& set, std::size_t i, const Vec3<double>& x, const Vec3<double>& u,
                   double rho, double m, std::uint32_t typeCode, const Vec3<double>& ghost)
{
    set.id[i] = std::uint32_t(i);
    set.position[i] = x;
    set.velocity[i] = u;
    set.density[i] = rho;
    set.mass[i] = m;
    set.type[i] = typeCode;
    set.ghostOffset[i] = ghost;
}

// The lattice index ranges of addTankWalls' bounding box: first[a] <= k < last[a] along axis a,
// n[a] cells inside the tank, and whether axis a can be outside (not y in 2-D).
struct WallLattice
{
    int first[3], last[3], n[3];
    bool walled[3];

    WallLattice(const Vec3<double>& lo, const Vec3<double>& hi, double dp, int layers,
                int dimension, const TankWalls& walls)
    {
        const bool minSide[3] = {walls.xMin, dimension == 3 && walls.yMin, walls.zMin};
        const bool maxSide[3] = {walls.xMax, dimension == 3 && walls.yMax, walls.zMax};
        const double l[3] = {lo.x, lo.y, lo.z};
        const double u[3] = {hi.x, hi.y, hi.z};
        for (int a = 0; a < 3; ++a)
        {
            n[a] = cellsAlong(l[a], u[a], dp);
            first[a] = minSide[a] ? -layers : 0;
            last[a] = maxSide[a] ? n[a] + layers : n[a];
            walled[a] = !(dimension == 2 && a == 1);
        }
        if (dimension == 2)
        {
            first[1] = 0;
            last[1] = 1;
        }
    }

    bool outside(int a, int k) const { return walled[a] && (k < 0 || k >= n[a]); }
    int rows() const { return std::max(0, last[2] - first[2]) * std::max(0, last[1] - first[1]); }
    int rowK(int r) const { return first[2] + r / std::max(1, last[1] - first[1]); }
    int rowJ(int r) const { return first[1] + r % std::max(1, last[1] - first[1]); }

    // The x ranges of row (j, k) holding wall particles: the whole row when j or k is outside,
    // else the parts before 0 and from n[0] on.  Returns how many ranges (0 to 2) are in `ranges`.
    int ranges(int j, int k, int (&range)[2][2]) const
    {
        if (first[0] >= last[0])
        {
            return 0;
        }
        if (outside(1, j) || outside(2, k))
        {
            range[0][0] = first[0];
            range[0][1] = last[0];
            return 1;
        }
        if (!walled[0])
        {
            return 0;
        }
        int count = 0;
        const int belowEnd = std::min(0, last[0]);
        if (first[0] < belowEnd)
        {
            range[count][0] = first[0];
            range[count][1] = belowEnd;
            ++count;
        }
        const int aboveBegin = std::max({n[0], first[0], belowEnd}); // no i counted twice
        if (aboveBegin < last[0])
        {
            range[count][0] = aboveBegin;
            range[count][1] = last[0];
            ++count;
        }
        return count;
    }

    std::size_t rowCount(int r) const
    {
        int range[2][2];
        const int count = ranges(rowJ(r), rowK(r), range);
        std::size_t added = 0;
        for (int c = 0; c < count; ++c)
        {
            added += std::size_t(range[c][1] - range[c][0]);
        }
        return added;
    }
};

} // namespace

std::size_t boxLatticeCount(const Vec3<double>& lo, const Vec3<double>& hi, double dp,
                            int dimension)
{
    const long long nx = std::max(0, cellsAlong(lo.x, hi.x, dp));
    const long long ny = dimension == 3 ? std::max(0, cellsAlong(lo.y, hi.y, dp)) : 1;
    const long long nz = std::max(0, cellsAlong(lo.z, hi.z, dp));
    return std::size_t(nx * ny * nz);
}

std::size_t tankWallCount(const Vec3<double>& lo, const Vec3<double>& hi, double dp, int layers,
                          int dimension, const TankWalls& walls)
{
    const WallLattice w(lo, hi, dp, layers, dimension, walls);
    std::size_t total = 0;
    for (int r = 0; r < w.rows(); ++r)
    {
        total += w.rowCount(r);
    }
    return total;
}

std::size_t fillBox(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi, double dp,
                    int dimension, double rho0, std::uint32_t typeCode,
                    const std::function<double(const Vec3<double>&)>& density,
                    const Vec3<double>& velocity)
{
    const int nx = cellsAlong(lo.x, hi.x, dp);
    const int ny = dimension == 3 ? cellsAlong(lo.y, hi.y, dp) : 1;
    const int nz = cellsAlong(lo.z, hi.z, dp);
    const double mass = rho0 * std::pow(dp, dimension);
    const std::size_t added = boxLatticeCount(lo, hi, dp, dimension);
    if (added == 0)
    {
        return 0;
    }
    const std::size_t start = set.size();
    set.resize(start + added);
    // Particle (i, j, k) at start + (k ny + j) nx + i: the order of one loop over k, j, i.
    const long long rows = (long long)nz * ny;
#pragma omp parallel for schedule(static) if (added >= minParallelFill)
    for (long long r = 0; r < rows; ++r)
    {
        const int k = int(r / ny), j = int(r % ny);
        std::size_t at = start + std::size_t(r) * std::size_t(nx);
        for (int i = 0; i < nx; ++i, ++at)
        {
            const Vec3<double> x{lo.x + (i + 0.5) * dp,
                                 dimension == 3 ? lo.y + (j + 0.5) * dp : 0.0,
                                 lo.z + (k + 0.5) * dp};
            writeParticle(set, at, x, velocity, density ? density(x) : rho0, mass, typeCode,
                          {0, 0, 0});
        }
    }
    return added;
}

std::size_t addTankWalls(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi,
                         double dp, int layers, int dimension, double rho0, std::uint32_t typeCode,
                         const TankWalls& walls)
{
    const double mass = rho0 * std::pow(dp, dimension);
    const double l[3] = {lo.x, lo.y, lo.z};
    const double u[3] = {hi.x, hi.y, hi.z};
    const WallLattice w(lo, hi, dp, layers, dimension, walls);
    // Each row (j, k) of the bounding box starts where the rows before it end: the order of one
    // loop over k, j, i that skips the tank's inside.
    const int rows = w.rows();
    std::vector<std::size_t> rowStart(std::size_t(rows) + 1, 0);
    for (int r = 0; r < rows; ++r)
    {
        rowStart[std::size_t(r) + 1] = rowStart[std::size_t(r)] + w.rowCount(r);
    }
    const std::size_t added = rowStart[std::size_t(rows)];
    if (added == 0)
    {
        return 0;
    }
    const std::size_t start = set.size();
    set.resize(start + added);
#pragma omp parallel for schedule(dynamic, 16) if (added >= minParallelFill)
    for (int r = 0; r < rows; ++r)
    {
        const int j = w.rowJ(r), k = w.rowK(r);
        int range[2][2];
        const int count = w.ranges(j, k, range);
        std::size_t at = start + rowStart[std::size_t(r)];
        for (int c = 0; c < count; ++c)
        {
            for (int i = range[c][0]; i < range[c][1]; ++i, ++at)
            {
                const int idx[3] = {i, j, k};
                double x[3];
                double ghost[3] = {0, 0, 0};
                for (int a = 0; a < 3; ++a)
                {
                    x[a] = w.walled[a] ? l[a] + (idx[a] + 0.5) * dp : 0.0;
                    if (!w.walled[a])
                    {
                        continue;
                    }
                    // The mirror image across the wall plane (through the corner point at edges
                    // and corners).
                    if (idx[a] < 0)
                    {
                        ghost[a] = 2.0 * (l[a] - x[a]);
                    }
                    else if (idx[a] >= w.n[a])
                    {
                        ghost[a] = 2.0 * (u[a] - x[a]);
                    }
                }
                writeParticle(set, at, {x[0], x[1], x[2]}, {0, 0, 0}, rho0, mass, typeCode,
                              {ghost[0], ghost[1], ghost[2]});
            }
        }
    }
    return added;
}

void setMassesFromDensity(ParticleSet& set, std::size_t first, std::size_t last, double dp,
                          int dimension)
{
    const double volume = std::pow(dp, dimension);
    const auto end = (long long)std::min(last, set.size());
#pragma omp parallel for schedule(static) if (end - (long long)first >= (long long)minParallelFill)
    for (long long i = (long long)first; i < end; ++i)
    {
        set.mass[std::size_t(i)] = set.density[std::size_t(i)] * volume;
    }
}

double hydrostaticDensity(double z, double surfaceZ, const Parameters<double>& p)
{
    const double depth = surfaceZ - z;
    if (depth <= 0)
    {
        return p.rho0;
    }
    const double g = std::sqrt(p.gravity.x * p.gravity.x + p.gravity.y * p.gravity.y +
                               p.gravity.z * p.gravity.z);
    const double B = p.c0 * p.c0 * p.rho0 / p.gamma;
    return p.rho0 * std::pow(1.0 + (p.gamma - 1.0) / p.gamma * p.rho0 * g * depth / B,
                             1.0 / (p.gamma - 1.0));
}

} // namespace scour::sph
