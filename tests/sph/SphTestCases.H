#pragma once
// Set-ups shared by the SPH tests (physics cases and the CPU/CUDA agreement test).

#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "core/ParticleType.H"
#include "setup/LatticeFill.H"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef SCOUR_TEST_BACKEND
#define SCOUR_TEST_BACKEND "cpu"
#endif

namespace scour::sph::test
{

// The backend the tests of this executable run on ("cpu", or "cuda" in the CUDA executables).
inline std::string testBackend()
{
    return SCOUR_TEST_BACKEND;
}

// A CSV of ../shared/data/validation: '#' comment lines, one header line, numeric rows.
struct Csv
{
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;

    std::size_t column(const std::string& name) const
    {
        for (std::size_t k = 0; k < header.size(); ++k)
        {
            if (header[k] == name)
            {
                return k;
            }
        }
        throw std::runtime_error("no column " + name);
    }
};

inline Csv readValidationCsv(const std::string& name)
{
    // SCOUR_SHARED_DIR in the environment overrides the configured folder: a test binary built on
    // another machine and carried to a GPU machine (bench/packForDevice) finds the data there.
    const char* shared = std::getenv("SCOUR_SHARED_DIR");
    const std::string path =
        std::string(shared != nullptr && *shared != '\0' ? shared : SCOUR_SHARED_DIR) +
        "/data/validation/" + name;
    std::ifstream in(path);
    if (!in)
    {
        throw std::runtime_error("cannot open " + path);
    }
    Csv csv;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::stringstream ss(line);
        std::string cell;
        std::vector<std::string> cells;
        while (std::getline(ss, cell, ','))
        {
            cells.push_back(cell);
        }
        if (csv.header.empty())
        {
            csv.header = cells;
            continue;
        }
        std::vector<double> row;
        for (const std::string& c : cells)
        {
            row.push_back(std::stod(c));
        }
        csv.rows.push_back(row);
    }
    return csv;
}

struct Case
{
    Parameters<double> params;
    ParticleSet particles;
};

// 2-D tank of width W and water depth H at rest, hydrostatic initial density, walls of 3 layers
// on the bottom and sides (open top, side walls up to 1.5 H).
inline Case hydrostaticTank(double W, double H, double dp, BoundaryModel boundary,
                            int dimension = 2)
{
    Case c;
    Parameters<double>& p = c.params;
    p.dimension = dimension;
    p.dp = dp;
    p.coefh = 1.5;
    p.rho0 = 1000;
    p.c0 = 10 * std::sqrt(9.81 * H);
    p.viscosity = ViscosityModel::Artificial;
    p.alpha = 0.1;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.boundary = boundary;
    const int layers = 3;
    const double margin = (layers + 1) * dp;
    const double Wy = dimension == 3 ? W : 0.0;
    p.domainMin = {-margin, dimension == 3 ? -margin : 0.0, -margin};
    p.domainMax = {W + margin, dimension == 3 ? W + margin : 0.0, 2 * H};
    fillBox(c.particles, {0, 0, 0}, {W, Wy, H}, dp, dimension, p.rho0, kindFluid,
            [&](const Vec3<double>& x) { return hydrostaticDensity(x.z, H, p); });
    const std::size_t first = c.particles.size();
    addTankWalls(c.particles, {0, 0, 0}, {W, Wy, 1.5 * H}, dp, layers, dimension, p.rho0,
                 kindFixedBoundary);
    for (std::size_t i = first; i < c.particles.size(); ++i)
    {
        c.particles.density[i] = hydrostaticDensity(c.particles.position[i].z, H, p);
    }
    setMassesFromDensity(c.particles, 0, c.particles.size(), dp, dimension);
    return c;
}

// Martin & Moyce (1952) 2-D dam break: column of width a and height n^2 a = 2a at the left wall
// of a tank of length L >= 5a, released at t = 0.
inline Case damBreak(double a, double dp, double L, BoundaryModel boundary)
{
    Case c;
    Parameters<double>& p = c.params;
    const double H = 2 * a;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = 1.5;
    p.rho0 = 1000;
    p.c0 = 10 * std::sqrt(9.81 * H);
    p.viscosity = ViscosityModel::Artificial;
    p.alpha = 0.1;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.boundary = boundary;
    const int layers = 3;
    p.domainMin = {-(layers + 1) * dp, 0, -(layers + 1) * dp};
    p.domainMax = {L + (layers + 1) * dp, 0, 2 * H};
    fillBox(c.particles, {0, 0, 0}, {a, 0, H}, dp, 2, p.rho0, kindFluid,
            [&](const Vec3<double>& x) { return hydrostaticDensity(x.z, H, p); });
    addTankWalls(c.particles, {0, 0, 0}, {L, 0, 1.5 * H}, dp, layers, 2, p.rho0, kindFixedBoundary);
    return c;
}

} // namespace scour::sph::test

namespace scour::sph::test
{

// Morris et al. (1997) channel: plates at z = 0 and z = L (the paper's y is the 2-D z here),
// periodic along x over `periodicCells` particle spacings, fluid at rest at t = 0.  Poiseuille:
// body force F along x, both plates fixed.  Couette: no force, the top plate moves at V0 along x
// (boundary particles with a prescribed motion).
inline Case morrisChannel(bool couette, int particlesAcross, int periodicCells)
{
    Case c;
    Parameters<double>& p = c.params;
    const double L = 1e-3, nu = 1e-6, F = 2e-4, V0 = 2.5e-5;
    const double dp = L / particlesAcross;
    const double Lx = periodicCells * dp;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = 1.5;
    p.rho0 = 1000;
    // Morris et al. (1997) sec. 4: c^2 must dominate F L and nu U / L by 1/delta (delta ~ 1%
    // density variation): c0 = 0.01 m/s gives F L / c0^2 = 0.2% and nu U/(L c0^2) = 0.025%.
    p.c0 = 0.01;
    p.viscosity = ViscosityModel::Laminar;
    p.nu = nu;
    p.diffusion = DensityDiffusionModel::MolteniColagrossi;
    // mDBC with the no-slip wall velocity: the no-slip point on the wall surface z = 0, L (with
    // DBC's zero-velocity walls it sits on the first wall layer, dp/2 outside, and the profiles
    // come out 5-8% too fast at 40 particles across).
    p.boundary = BoundaryModel::Mdbc;
    p.mdbcNoSlip = 1;
    p.gravity = {0, 0, 0};
    p.bodyForce = {couette ? 0.0 : F, 0, 0};
    const int layers = 3;
    p.periodic[0] = 1;
    p.domainMin = {0, 0, -(layers + 1) * dp};
    p.domainMax = {Lx, 0, L + (layers + 1) * dp};
    fillBox(c.particles, {0, 0, 0}, {Lx, 0, L}, dp, 2, p.rho0, kindFluid);
    TankWalls bottom;
    bottom.xMin = bottom.xMax = false;
    bottom.zMin = true;
    bottom.zMax = false;
    addTankWalls(c.particles, {0, 0, 0}, {Lx, 0, L}, dp, layers, 2, p.rho0, kindFixedBoundary,
                 bottom);
    TankWalls top = bottom;
    top.zMin = false;
    top.zMax = true;
    if (couette)
    {
        p.numMotions = 1;
        p.motion[0].velocity = {V0, 0, 0};
        p.motion[0].tStart = 0;
        const std::size_t first = c.particles.size();
        addTankWalls(c.particles, {0, 0, 0}, {Lx, 0, L}, dp, layers, 2, p.rho0,
                     movingBoundaryCode(0), top);
        for (std::size_t i = first; i < c.particles.size(); ++i)
        {
            c.particles.velocity[i] = {V0, 0, 0};
        }
    }
    else
    {
        addTankWalls(c.particles, {0, 0, 0}, {Lx, 0, L}, dp, layers, 2, p.rho0, kindFixedBoundary,
                     top);
    }
    return c;
}

} // namespace scour::sph::test
