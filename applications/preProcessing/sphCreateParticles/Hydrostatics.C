#include "Hydrostatics.H"

#include "core/ParticleType.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace scour::particles
{

HydrostaticState hydrostaticState(const GeneratedParticles& particles,
                                  const geometry::Lattice& lattice, const Eigen::Vector3d& gravity,
                                  const std::vector<PhaseEos>& phases)
{
    const std::size_t n = particles.size();
    HydrostaticState s;
    s.pressure.assign(n, 0.0);
    s.density.assign(n, phases.front().rho0);
    s.region.assign(n, -1);

    // Lattice index -> fluid particle, and the lattice points taken by walls.
    std::unordered_map<std::size_t, std::size_t> fluidAt;
    std::unordered_map<std::size_t, std::size_t> wallAt;
    for (std::size_t i = 0; i < n; ++i)
    {
        (sph::isFluid(particles.type[i]) ? fluidAt : wallAt).emplace(particles.lattice[i], i);
    }
    const double g = gravity.norm();
    const Eigen::Vector3d up = g > 0 ? Eigen::Vector3d(-gravity / g) : Eigen::Vector3d::Zero();
    const auto& cnt = lattice.counts();
    const double dp = lattice.dp();
    const auto elevation = [&](std::size_t i) { return up.dot(particles.position[i]); };
    const auto rho0Of = [&](std::size_t i) { return phases[std::size_t(particles.phase[i])].rho0; };

    // The lattice neighbour of point "c" one step along axis a (side -1 or +1), if inside.
    const auto step = [&](const std::array<std::size_t, 3>& c, int a, int side, std::size_t& out)
    {
        const std::size_t ca = c[std::size_t(a)];
        if ((side < 0 && ca == 0) || (side > 0 && ca + 1 >= cnt[std::size_t(a)]))
        {
            return false;
        }
        std::array<std::size_t, 3> q = c;
        q[std::size_t(a)] = side < 0 ? ca - 1 : ca + 1;
        out = lattice.index(q[0], q[1], q[2]);
        return true;
    };

    // Flood fill of each connected region, its free surface H.
    std::vector<std::size_t> stack;
    for (std::size_t seed = 0; seed < n; ++seed)
    {
        if (!sph::isFluid(particles.type[seed]) || s.region[seed] >= 0)
        {
            continue;
        }
        const int id = int(s.surface.size());
        double top = -std::numeric_limits<double>::max();
        stack.push_back(seed);
        s.region[seed] = id;
        while (!stack.empty())
        {
            const std::size_t i = stack.back();
            stack.pop_back();
            top = std::max(top, elevation(i));
            const std::array<std::size_t, 3> c = lattice.ijk(particles.lattice[i]);
            for (int a = 0; a < 3; ++a)
            {
                for (int side = -1; side <= 1; side += 2)
                {
                    std::size_t q = 0;
                    if (!step(c, a, side, q))
                    {
                        continue;
                    }
                    const auto it = fluidAt.find(q);
                    if (it != fluidAt.end() && s.region[it->second] < 0)
                    {
                        s.region[it->second] = id;
                        stack.push_back(it->second);
                    }
                }
            }
        }
        s.surface.push_back(top + 0.5 * dp);
    }

    // Gravity along a lattice axis: "upAxis" and the direction "upSide" of increasing elevation.
    int upAxis = -1, upSide = 0;
    for (int a = 0; a < 3 && g > 0; ++a)
    {
        if (std::abs(up[a]) >= 1 - 1e-12)
        {
            upAxis = a;
            upSide = up[a] > 0 ? 1 : -1;
        }
    }
    s.columns = upAxis >= 0;

    std::vector<std::size_t> fluid;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (sph::isFluid(particles.type[i]))
        {
            fluid.push_back(i);
        }
    }
    if (s.columns)
    {
        // From the top down, so that the point above is done first.
        std::sort(fluid.begin(), fluid.end(),
                  [&](std::size_t a, std::size_t b) { return elevation(a) > elevation(b); });
        for (std::size_t i : fluid)
        {
            const std::array<std::size_t, 3> c = lattice.ijk(particles.lattice[i]);
            std::size_t q = 0;
            double p = 0.5 * rho0Of(i) * g * dp;
            if (step(c, upAxis, upSide, q))
            {
                const auto above = fluidAt.find(q);
                if (above != fluidAt.end())
                {
                    const std::size_t j = above->second;
                    p += s.pressure[j] + 0.5 * rho0Of(j) * g * dp;
                }
                else if (wallAt.count(q) != 0)
                {
                    const double H = s.surface[std::size_t(s.region[i])];
                    p += rho0Of(i) * g * std::max(0.0, H - (elevation(i) + 0.5 * dp));
                }
            }
            s.pressure[i] = p;
        }
    }
    else
    {
        for (std::size_t i : fluid)
        {
            s.pressure[i] = rho0Of(i) * g * (s.surface[std::size_t(s.region[i])] - elevation(i));
        }
    }
    for (std::size_t i : fluid)
    {
        const PhaseEos& eos = phases[std::size_t(particles.phase[i])];
        s.density[i] = eos.rho0 * std::pow(1 + s.pressure[i] / eos.B, 1 / eos.gamma);
    }
    return s;
}

} // namespace scour::particles
