#pragma once
// Host-side particle container, in double whatever the engine's Real: what set-up code fills,
// Backend::uploadParticles reads and Backend::downloadParticles writes.  Header-only (the CUDA
// backend uses it without linking the CPU library).

#include "core/Vec3.H"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace scour::sph
{

struct ParticleSet
{
    std::vector<Vec3<double>> position;
    std::vector<Vec3<double>> velocity;
    std::vector<double> density;
    std::vector<double> mass;
    std::vector<std::uint32_t> type; // ParticleType code
    std::vector<std::uint32_t> id;
    std::vector<Vec3<double>> ghostOffset; // mDBC ghost node minus position (walls), else 0

    std::size_t size() const { return position.size(); }

    // Appends one particle; its id is its index unless given.
    void add(const Vec3<double>& x, const Vec3<double>& u, double rho, double m,
             std::uint32_t typeCode, const Vec3<double>& ghost = {0, 0, 0})
    {
        id.push_back(std::uint32_t(position.size()));
        position.push_back(x);
        velocity.push_back(u);
        density.push_back(rho);
        mass.push_back(m);
        type.push_back(typeCode);
        ghostOffset.push_back(ghost);
    }

    void clear()
    {
        position.clear();
        velocity.clear();
        density.clear();
        mass.clear();
        type.clear();
        id.clear();
        ghostOffset.clear();
    }

    void resize(std::size_t n)
    {
        position.resize(n);
        velocity.resize(n);
        density.resize(n);
        mass.resize(n);
        type.resize(n);
        id.resize(n);
        ghostOffset.resize(n);
    }
};

} // namespace scour::sph
