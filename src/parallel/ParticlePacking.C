#include "ParticlePacking.H"

namespace scour::parallel
{

namespace
{

enum : std::uint32_t
{
    hasPrevious = 1u << 0, // previousVelocity and previousDensity (Verlet)
    hasStress = 1u << 1,
    hasPore = 1u << 2,
    hasSkeleton = 1u << 3,
    hasViscosity = 1u << 4,
    hasFraction = 1u << 5,
    hasStrain = 1u << 6,
    hasYielded = 1u << 7
};

template <class V> bool full(const V& v, std::size_t n)
{
    return v.size() == n && n > 0;
}

} // namespace

std::uint32_t optionalFlags(const sph::ParticleSet& ps)
{
    const std::size_t n = ps.size();
    std::uint32_t f = 0;
    f |= full(ps.previousVelocity, n) && full(ps.previousDensity, n) ? hasPrevious : 0u;
    f |= full(ps.stress, n) ? hasStress : 0u;
    f |= full(ps.porePressure, n) ? hasPore : 0u;
    f |= full(ps.skeletonPressure, n) ? hasSkeleton : 0u;
    f |= full(ps.apparentViscosity, n) ? hasViscosity : 0u;
    f |= full(ps.volumeFraction, n) ? hasFraction : 0u;
    f |= full(ps.strainRate, n) ? hasStrain : 0u;
    f |= full(ps.yielded, n) ? hasYielded : 0u;
    return f;
}

void packBlock(ByteWriter& out, const sph::ParticleSet& ps, const std::vector<std::size_t>& rows,
               const std::vector<std::uint64_t>& tags)
{
    const std::uint32_t f = optionalFlags(ps);
    out.put(std::uint64_t(rows.size()));
    out.put(f);
    for (std::size_t k = 0; k < rows.size(); ++k)
    {
        const std::size_t i = rows[k];
        out.put(tags[k]);
        out.put(ps.position[i]);
        out.put(ps.velocity[i]);
        out.put(ps.density[i]);
        out.put(ps.mass[i]);
        out.put(ps.type[i]);
        out.put(ps.id[i]);
        out.put(ps.ghostOffset[i]);
        if (f & hasPrevious)
        {
            out.put(ps.previousVelocity[i]);
            out.put(ps.previousDensity[i]);
        }
        if (f & hasStress)
        {
            out.put(ps.stress[i]);
        }
        if (f & hasPore)
        {
            out.put(ps.porePressure[i]);
        }
        if (f & hasSkeleton)
        {
            out.put(ps.skeletonPressure[i]);
        }
        if (f & hasViscosity)
        {
            out.put(ps.apparentViscosity[i]);
        }
        if (f & hasFraction)
        {
            out.put(ps.volumeFraction[i]);
        }
        if (f & hasStrain)
        {
            out.put(ps.strainRate[i]);
        }
        if (f & hasYielded)
        {
            out.put(ps.yielded[i]);
        }
    }
}

void unpackBlock(ByteReader& in, sph::ParticleSet& ps, std::vector<std::uint64_t>& tags)
{
    const auto n = std::size_t(in.get<std::uint64_t>());
    const auto f = in.get<std::uint32_t>();
    if (n == 0)
    {
        return;
    }
    if (ps.size() > 0 && optionalFlags(ps) != f)
    {
        throw std::logic_error("parallel: particle blocks with different optional state");
    }
    for (std::size_t k = 0; k < n; ++k)
    {
        tags.push_back(in.get<std::uint64_t>());
        ps.position.push_back(in.get<sph::Vec3<double>>());
        ps.velocity.push_back(in.get<sph::Vec3<double>>());
        ps.density.push_back(in.get<double>());
        ps.mass.push_back(in.get<double>());
        ps.type.push_back(in.get<std::uint32_t>());
        ps.id.push_back(in.get<std::uint32_t>());
        ps.ghostOffset.push_back(in.get<sph::Vec3<double>>());
        if (f & hasPrevious)
        {
            ps.previousVelocity.push_back(in.get<sph::Vec3<double>>());
            ps.previousDensity.push_back(in.get<double>());
        }
        if (f & hasStress)
        {
            ps.stress.push_back(in.get<sph::SymTensor<double>>());
        }
        if (f & hasPore)
        {
            ps.porePressure.push_back(in.get<double>());
        }
        if (f & hasSkeleton)
        {
            ps.skeletonPressure.push_back(in.get<double>());
        }
        if (f & hasViscosity)
        {
            ps.apparentViscosity.push_back(in.get<double>());
        }
        if (f & hasFraction)
        {
            ps.volumeFraction.push_back(in.get<double>());
        }
        if (f & hasStrain)
        {
            ps.strainRate.push_back(in.get<double>());
        }
        if (f & hasYielded)
        {
            ps.yielded.push_back(in.get<std::uint8_t>());
        }
    }
}

sph::ParticleSet selectRows(const sph::ParticleSet& ps, const std::vector<std::size_t>& order)
{
    const std::size_t n = ps.size();
    sph::ParticleSet out;
    const auto pick = [&](const auto& src, auto& dst)
    {
        if (src.size() != n || n == 0)
        {
            return;
        }
        dst.resize(order.size());
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            dst[k] = src[order[k]];
        }
    };
    pick(ps.position, out.position);
    pick(ps.velocity, out.velocity);
    pick(ps.density, out.density);
    pick(ps.mass, out.mass);
    pick(ps.type, out.type);
    pick(ps.id, out.id);
    pick(ps.ghostOffset, out.ghostOffset);
    pick(ps.previousVelocity, out.previousVelocity);
    pick(ps.previousDensity, out.previousDensity);
    pick(ps.stress, out.stress);
    pick(ps.porePressure, out.porePressure);
    pick(ps.skeletonPressure, out.skeletonPressure);
    pick(ps.apparentViscosity, out.apparentViscosity);
    pick(ps.volumeFraction, out.volumeFraction);
    pick(ps.strainRate, out.strainRate);
    pick(ps.yielded, out.yielded);
    return out;
}

} // namespace scour::parallel
