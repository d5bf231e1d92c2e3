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
                                  const std::vector<PhaseEos>& phases, double c0)
{
    const std::size_t n = particles.size();
    HydrostaticState s;
    s.pressure.assign(n, 0.0);
    s.density.assign(n, phases.front().rho0);
    s.region.assign(n, -1);

    // Lattice index -> fluid particle.
    std::unordered_map<std::size_t, std::size_t> fluidAt;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (sph::isFluid(particles.type[i]))
        {
            fluidAt.emplace(particles.lattice[i], i);
        }
    }
    const double g = gravity.norm();
    const Eigen::Vector3d up = g > 0 ? Eigen::Vector3d(-gravity / g) : Eigen::Vector3d::Zero();
    const auto& cnt = lattice.counts();

    // Flood fill of each connected region.
    std::vector<std::size_t> stack;
    for (std::size_t seed = 0; seed < n; ++seed)
    {
        if (!sph::isFluid(particles.type[seed]) || s.region[seed] >= 0)
        {
            continue;
        }
        const int id = int(s.surface.size());
        double top = -std::numeric_limits<double>::max();
        std::vector<std::size_t> members;
        stack.push_back(seed);
        s.region[seed] = id;
        while (!stack.empty())
        {
            const std::size_t i = stack.back();
            stack.pop_back();
            members.push_back(i);
            top = std::max(top, up.dot(particles.position[i]));
            const std::array<std::size_t, 3> c = lattice.ijk(particles.lattice[i]);
            for (int a = 0; a < 3; ++a)
            {
                for (int side = -1; side <= 1; side += 2)
                {
                    std::array<std::size_t, 3> q = c;
                    if ((side < 0 && c[std::size_t(a)] == 0) ||
                        (side > 0 && c[std::size_t(a)] + 1 >= cnt[std::size_t(a)]))
                    {
                        continue;
                    }
                    q[std::size_t(a)] = side < 0 ? c[std::size_t(a)] - 1 : c[std::size_t(a)] + 1;
                    const auto it = fluidAt.find(lattice.index(q[0], q[1], q[2]));
                    if (it != fluidAt.end() && s.region[it->second] < 0)
                    {
                        s.region[it->second] = id;
                        stack.push_back(it->second);
                    }
                }
            }
        }
        const double H = top + 0.5 * lattice.dp();
        s.surface.push_back(H);
        for (std::size_t i : members)
        {
            const PhaseEos& eos = phases[std::size_t(particles.phase[i])];
            const double B = c0 * c0 * eos.rho0 / eos.gamma;
            const double p = eos.rho0 * g * (H - up.dot(particles.position[i]));
            s.pressure[i] = p;
            s.density[i] = eos.rho0 * std::pow(1 + p / B, 1 / eos.gamma);
        }
    }
    return s;
}

} // namespace scour::particles
