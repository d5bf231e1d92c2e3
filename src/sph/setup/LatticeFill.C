#include "setup/LatticeFill.H"

#include <cmath>

namespace scour::sph
{

namespace
{

int cellsAlong(double lo, double hi, double dp)
{
    return int(std::floor((hi - lo) / dp + 0.5));
}

} // namespace

std::size_t fillBox(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi, double dp,
                    int dimension, double rho0, std::uint32_t typeCode,
                    const std::function<double(const Vec3<double>&)>& density,
                    const Vec3<double>& velocity)
{
    const int nx = cellsAlong(lo.x, hi.x, dp);
    const int ny = dimension == 3 ? cellsAlong(lo.y, hi.y, dp) : 1;
    const int nz = cellsAlong(lo.z, hi.z, dp);
    const double mass = rho0 * std::pow(dp, dimension);
    std::size_t added = 0;
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                const Vec3<double> x{lo.x + (i + 0.5) * dp,
                                     dimension == 3 ? lo.y + (j + 0.5) * dp : 0.0,
                                     lo.z + (k + 0.5) * dp};
                set.add(x, velocity, density ? density(x) : rho0, mass, typeCode);
                ++added;
            }
        }
    }
    return added;
}

std::size_t addTankWalls(ParticleSet& set, const Vec3<double>& lo, const Vec3<double>& hi,
                         double dp, int layers, int dimension, double rho0, std::uint32_t typeCode,
                         const TankWalls& walls)
{
    const double mass = rho0 * std::pow(dp, dimension);
    const bool minSide[3] = {walls.xMin, dimension == 3 && walls.yMin, walls.zMin};
    const bool maxSide[3] = {walls.xMax, dimension == 3 && walls.yMax, walls.zMax};
    const double l[3] = {lo.x, lo.y, lo.z};
    const double u[3] = {hi.x, hi.y, hi.z};
    int first[3], last[3]; // lattice index range per axis (index k: l + (k + 1/2) dp)
    for (int a = 0; a < 3; ++a)
    {
        const int n = cellsAlong(l[a], u[a], dp);
        first[a] = minSide[a] ? -layers : 0;
        last[a] = maxSide[a] ? n + layers : n;
    }
    if (dimension == 2)
    {
        first[1] = 0;
        last[1] = 1;
    }
    std::size_t added = 0;
    for (int k = first[2]; k < last[2]; ++k)
    {
        for (int j = first[1]; j < last[1]; ++j)
        {
            for (int i = first[0]; i < last[0]; ++i)
            {
                const int idx[3] = {i, j, k};
                double x[3];
                double ghost[3] = {0, 0, 0};
                bool outside = false;
                for (int a = 0; a < 3; ++a)
                {
                    x[a] = (dimension == 2 && a == 1) ? 0.0 : l[a] + (idx[a] + 0.5) * dp;
                    if (dimension == 2 && a == 1)
                    {
                        continue;
                    }
                    const int n = cellsAlong(l[a], u[a], dp);
                    if (idx[a] < 0)
                    {
                        ghost[a] = 2.0 * (l[a] - x[a]);
                        outside = true;
                    }
                    else if (idx[a] >= n)
                    {
                        ghost[a] = 2.0 * (u[a] - x[a]);
                        outside = true;
                    }
                }
                if (!outside)
                {
                    continue;
                }
                set.add({x[0], x[1], x[2]}, {0, 0, 0}, rho0, mass, typeCode,
                        {ghost[0], ghost[1], ghost[2]});
                ++added;
            }
        }
    }
    return added;
}

void setMassesFromDensity(ParticleSet& set, std::size_t first, std::size_t last, double dp,
                          int dimension)
{
    const double volume = std::pow(dp, dimension);
    for (std::size_t i = first; i < last && i < set.size(); ++i)
    {
        set.mass[i] = set.density[i] * volume;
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
