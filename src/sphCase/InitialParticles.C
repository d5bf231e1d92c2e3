#include "InitialParticles.H"

#include "core/ParticleType.H"
#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace scour::sphCase
{

namespace
{

double component(const sph::Vec3<double>& x, int k)
{
    return k == 0 ? x.x : k == 1 ? x.y : x.z;
}

std::string at(const CaseAxes& axes, const sph::Vec3<double>& x)
{
    const std::array<double, 3> c = axes.pointToCase(x);
    std::ostringstream os;
    os << '(' << c[0] << ' ' << c[1] << ' ' << c[2] << ')';
    return os.str();
}

const char* kindName(std::uint32_t type)
{
    return sph::isFluid(type) ? "fluid" : "wall";
}

// The case axis name of engine axis k.
char caseAxisName(const CaseAxes& axes, int k)
{
    const sph::Vec3<double> e{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
    const std::array<double, 3> a = axes.vectorToCase(e);
    return a[0] != 0 ? 'x' : a[1] != 0 ? 'y' : 'z';
}

void checkPhasesHaveParticles(const SphCase& c, const sph::ParticleSet& ps)
{
    const CaseSettings& s = c.settings;
    std::vector<std::size_t> count(s.phases.size(), 0);
    std::size_t fluid = 0;
    for (std::uint32_t t : ps.type)
    {
        if (sph::isFluid(t))
        {
            ++fluid;
            const std::uint32_t k = sph::phaseIndex(t);
            if (k < count.size())
            {
                ++count[k];
            }
        }
    }
    const std::string file = s.sphPropertiesFile.string();
    if (fluid == 0)
    {
        throw FatalIOError("the start time has no fluid particle (" + std::to_string(ps.size()) +
                               " wall particles): every region lies outside the domain or in "
                               "the walls; check system/particlesDict and run sphCreateParticles",
                           file, s.phasesLine, "phases");
    }
    // The first liquid phase may be empty when a sediment phase has particles (a dry granular
    // case, or a viscoplastic fluid alone): it then only lends the walls its equation of state,
    // as sphCreateParticles allows.
    bool sedimentFilled = false;
    std::size_t firstLiquid = count.size();
    for (std::size_t k = 0; k < count.size(); ++k)
    {
        const bool liquid = s.phases[k].type == "liquid";
        sedimentFilled = sedimentFilled || (!liquid && count[k] > 0);
        if (liquid && firstLiquid == count.size())
        {
            firstLiquid = k;
        }
    }
    for (std::size_t k = 0; k < count.size(); ++k)
    {
        if (count[k] == 0 && !(k == firstLiquid && sedimentFilled))
        {
            throw FatalIOError("phase " + s.phases[k].name + " of dictionary \"" + file +
                                   "\" has no particle at the start time: give it a region "
                                   "(system/particlesDict) or remove it from phases",
                               file, s.phasesLine, "phases");
        }
    }
}

// The particles sorted by cell of a cubic grid of size "cell" (integer coordinates packed in
// 21 bits per axis) for look-ups of a cell's particles.
class CellIndex
{
public:
    CellIndex(const sph::ParticleSet& ps, double cell) : cell_(cell)
    {
        lo_ = ps.size() > 0 ? ps.position[0] : sph::Vec3<double>{0, 0, 0};
        for (const sph::Vec3<double>& x : ps.position)
        {
            lo_ = {std::min(lo_.x, x.x), std::min(lo_.y, x.y), std::min(lo_.z, x.z)};
        }
        sorted_.reserve(ps.size());
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            sorted_.emplace_back(key(cellOf(ps.position[i])), i);
        }
        std::sort(sorted_.begin(), sorted_.end());
    }
    std::array<std::int64_t, 3> cellOf(const sph::Vec3<double>& x) const
    {
        return {std::int64_t(std::floor((x.x - lo_.x) / cell_)),
                std::int64_t(std::floor((x.y - lo_.y) / cell_)),
                std::int64_t(std::floor((x.z - lo_.z) / cell_))};
    }
    static std::uint64_t key(const std::array<std::int64_t, 3>& c)
    {
        const auto part = [](std::int64_t v)
        { return std::uint64_t(std::clamp<std::int64_t>(v + 1, 0, (1 << 21) - 1)); };
        return (part(c[0]) << 42) | (part(c[1]) << 21) | part(c[2]);
    }
    // Calls f(j) for every particle j in cell c.
    template <class F> void forEachIn(const std::array<std::int64_t, 3>& c, F&& f) const
    {
        const std::uint64_t k = key(c);
        auto it =
            std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(k, std::size_t(0)));
        for (; it != sorted_.end() && it->first == k; ++it)
        {
            f(it->second);
        }
    }

private:
    double cell_;
    sph::Vec3<double> lo_{0, 0, 0};
    std::vector<std::pair<std::uint64_t, std::size_t>> sorted_;
};

void checkNoOverlaps(const SphCase& c, const sph::ParticleSet& ps)
{
    const double dp = c.parameters.dp;
    const double minDistance = 0.5 * dp;
    const CellIndex index(ps, minDistance);
    const int dy = c.parameters.dimension == 3 ? 1 : 0;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    std::size_t total = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        const std::array<std::int64_t, 3> ci = index.cellOf(ps.position[i]);
        for (int a = -1; a <= 1; ++a)
        {
            for (int b = -dy; b <= dy; ++b)
            {
                for (int d = -1; d <= 1; ++d)
                {
                    index.forEachIn({ci[0] + a, ci[1] + b, ci[2] + d},
                                    [&](std::size_t j)
                                    {
                                        if (j <= i)
                                        {
                                            return;
                                        }
                                        const sph::Vec3<double>& xi = ps.position[i];
                                        const sph::Vec3<double>& xj = ps.position[j];
                                        const double r = std::sqrt((xi.x - xj.x) * (xi.x - xj.x) +
                                                                   (xi.y - xj.y) * (xi.y - xj.y) +
                                                                   (xi.z - xj.z) * (xi.z - xj.z));
                                        if (r < minDistance)
                                        {
                                            ++total;
                                            if (pairs.size() < 5)
                                            {
                                                pairs.emplace_back(i, j);
                                            }
                                        }
                                    });
                }
            }
        }
    }
    if (total == 0)
    {
        return;
    }
    std::ostringstream os;
    os << total << " pairs of particles at the start time are closer than dp/2 = " << minDistance
       << " m (overlapping walls, a region that overlaps a wall, or overlapping regions; "
          "sphCreateParticles never makes them, so the cloud was made or edited by hand):";
    for (const auto& [i, j] : pairs)
    {
        const sph::Vec3<double>& xi = ps.position[i];
        const sph::Vec3<double>& xj = ps.position[j];
        const double r = std::sqrt((xi.x - xj.x) * (xi.x - xj.x) + (xi.y - xj.y) * (xi.y - xj.y) +
                                   (xi.z - xj.z) * (xi.z - xj.z));
        os << "\n    " << kindName(ps.type[i]) << " particle " << ps.id[i] << " at "
           << at(c.axes, xi) << " and " << kindName(ps.type[j]) << " particle " << ps.id[j]
           << " at " << at(c.axes, xj) << ": " << r << " m apart";
    }
    if (total > pairs.size())
    {
        os << "\n    ... and " << total - pairs.size() << " more";
    }
    throw FatalError(os.str());
}

// A wall across periodic axis k: at one position along k (a slab one dp thick), wall particles
// (each covering its cross-section bin of size dp and the bins next to it: SPH fluid cannot
// pass a gap narrower than about two spacings) cover every cross-section bin the fluid occupies.
void checkPeriodicWalls(const SphCase& c, const sph::ParticleSet& ps)
{
    const sph::Parameters<double>& p = c.parameters;
    const double dp = p.dp;
    for (int k = 0; k < 3; ++k)
    {
        if (!p.periodic[k] || (p.dimension == 2 && k == 1))
        {
            continue;
        }
        std::vector<int> cross;
        for (int a = 0; a < 3; ++a)
        {
            if (a != k && !(p.dimension == 2 && a == 1))
            {
                cross.push_back(a);
            }
        }
        const auto bin = [&](double v) { return std::int64_t(std::floor(v / dp)); };
        const auto crossKey = [&](std::int64_t u, std::int64_t v)
        { return (std::uint64_t(u + (1 << 30)) << 32) | std::uint64_t(v + (1 << 30)); };
        std::unordered_set<std::uint64_t> fluidBins;
        std::map<std::int64_t, std::unordered_set<std::uint64_t>> wallSlabs;
        std::map<std::int64_t, std::size_t> firstWall;
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            const sph::Vec3<double>& x = ps.position[i];
            const std::int64_t u = bin(component(x, cross[0]));
            const std::int64_t v = cross.size() > 1 ? bin(component(x, cross[1])) : 0;
            if (sph::isFluid(ps.type[i]))
            {
                fluidBins.insert(crossKey(u, v));
                continue;
            }
            const std::int64_t slab = bin(component(x, k));
            firstWall.emplace(slab, i);
            std::unordered_set<std::uint64_t>& covered = wallSlabs[slab];
            const int dv = cross.size() > 1 ? 1 : 0;
            for (int a = -1; a <= 1; ++a)
            {
                for (int b = -dv; b <= dv; ++b)
                {
                    covered.insert(crossKey(u + a, v + b));
                }
            }
        }
        if (fluidBins.empty())
        {
            continue;
        }
        for (const auto& slabCover : wallSlabs)
        {
            // (Not a structured binding: C++17 lambdas cannot capture those.)
            const std::int64_t slab = slabCover.first;
            const std::unordered_set<std::uint64_t>& covered = slabCover.second;
            const bool blocks = std::all_of(fluidBins.begin(), fluidBins.end(),
                                            [&](std::uint64_t b) { return covered.count(b) > 0; });
            if (blocks)
            {
                const std::size_t i = firstWall.at(slab);
                std::ostringstream os;
                os << "axis " << caseAxisName(c.axes, k)
                   << " is periodic but wall particles lie across it: at "
                   << caseAxisName(c.axes, k) << " = " << (double(slab) + 0.5) * dp
                   << " (e.g. wall particle " << ps.id[i] << " at " << at(c.axes, ps.position[i])
                   << ") the walls cover the whole cross-section of the fluid, so nothing can "
                      "flow through the periodic boundary; remove that wall or the periodic "
                      "axis";
                throw FatalIOError(os.str(), c.settings.sphDictFile.string(), c.settings.domainLine,
                                   "periodic");
            }
        }
    }
}

} // namespace

void checkInitialParticles(const SphCase& c, const sph::ParticleSet& particles)
{
    checkPhasesHaveParticles(c, particles);
    checkNoOverlaps(c, particles);
    checkPeriodicWalls(c, particles);
}

} // namespace scour::sphCase
