#include "SphCloud.H"

#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "output/FoamListWriter.H"
#include "output/LagrangianCloud.H"
#include "streams/FileContents.H"
#include "streams/FoamListReader.H"

#include "core/ParticleType.H"

#include <algorithm>
#include <cmath>

namespace scour::sphCase
{

namespace fs = std::filesystem;

void SphCloudData::checkSizes(const std::string& where) const
{
    const std::size_t n = position.size();
    const auto check = [&](std::size_t m, const char* name)
    {
        if (m != n)
        {
            throw FatalError(where + ": field " + name + " has " + std::to_string(m) +
                             " values for " + std::to_string(n) + " particles");
        }
    };
    check(velocity.size(), "U");
    check(density.size(), "rho");
    check(mass.size(), "mass");
    check(phase.size(), "phase");
    check(origId.size(), "origId");
    check(type.size(), "type");
    check(ghostOffset.size(), "ghostOffset");
    const auto optional = [&](std::size_t m, const char* name)
    {
        if (m != 0)
        {
            check(m, name);
        }
    };
    optional(pressure.size(), "p");
    optional(previousVelocity.size(), "previousU");
    optional(previousDensity.size(), "previousRho");
    optional(stress.size(), "stress");
    optional(porePressure.size(), "porePressure");
    optional(skeletonPressure.size(), "pSkeleton");
    optional(apparentViscosity.size(), "muApparent");
    optional(volumeFraction.size(), "cv");
    optional(strainRate.size(), "strainRate");
    optional(yielded.size(), "yielded");
    if (previousVelocity.size() != previousDensity.size())
    {
        throw FatalError(where +
                         ": previousU and previousRho go together (Verlet's previous "
                         "step): " +
                         std::to_string(previousVelocity.size()) + " and " +
                         std::to_string(previousDensity.size()) + " values");
    }
}

namespace
{

const char* const particlesDir = "sphParticles";

template <class T> std::vector<T> pick(const std::vector<T>& v, const std::vector<std::size_t>& idx)
{
    std::vector<T> out;
    out.reserve(idx.size());
    for (std::size_t i : idx)
    {
        out.push_back(v[i]);
    }
    return out;
}

void writeBinaryList(TimeDirectoryWriter& dir, const fs::path& rel, const std::string& className,
                     const std::string& location, const double* data, std::size_t n, int nComp)
{
    WriteOptions o;
    o.format = StreamFormat::binary;
    o.precision = 17;
    std::string text = foamFileHeader(className, location, rel.filename().string(), o.format);
    appendScalarList(text, data, n, nComp, o, rel.string());
    text += "\n";
    text += foamFileFooter();
    dir.writeFile(rel, text);
}

void writeBinaryLabels(TimeDirectoryWriter& dir, const fs::path& rel, const std::string& location,
                       const std::vector<std::int32_t>& v)
{
    std::string text =
        foamFileHeader("labelField", location, rel.filename().string(), StreamFormat::binary);
    appendLabelList(text, v.data(), v.size(), StreamFormat::binary);
    text += "\n";
    text += foamFileFooter();
    dir.writeFile(rel, text);
}

fs::path existing(const fs::path& f)
{
    if (fs::exists(f))
    {
        return f;
    }
    if (fs::exists(fs::path(f.string() + ".gz")))
    {
        return f;
    }
    return {};
}

// The list readers, each list at most "limit" entries long (a corrupt count N of a uniform list
// N{v} would otherwise allocate N entries before anything else is checked).
FoamListReader listReader(const fs::path& f, std::int64_t limit)
{
    FoamListReader r(f);
    r.limitEntries(limit);
    return r;
}
std::vector<std::array<double, 3>> readVectors(const fs::path& f, std::int64_t limit)
{
    return listReader(f, limit).readVectorList();
}
std::vector<double> readScalars(const fs::path& f, std::int64_t limit)
{
    return listReader(f, limit).readScalarList();
}
std::vector<std::int32_t> readLabels(const fs::path& f, std::int64_t limit)
{
    return listReader(f, limit).readLabelList();
}
std::vector<std::array<double, 6>> readSymmTensors(const fs::path& f, std::int64_t limit)
{
    return listReader(f, limit).readSymmTensorList();
}

// The symmetric-tensor slot (xx xy xz yy yz zz) of components a, b.
std::size_t symmSlot(std::size_t a, std::size_t b)
{
    static const std::size_t slot[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
    return slot[a][b];
}

// The case axis of each engine axis: the identity in 3-D; in 2-D the engine's x and z are the
// plane's axes and the engine's y (normal to its x-z plane) is the case's normal axis, so that a
// tensor with all its components (the SPS stress has an isotropic part in yy) maps exactly.
std::array<std::size_t, 3> caseAxisOfEngineAxis(const CaseAxes& axes)
{
    if (axes.dimension() == 3)
    {
        return {0, 1, 2};
    }
    std::array<std::size_t, 3> m{0, 0, 0};
    const auto axisOf = [&](const sph::Vec3<double>& e)
    {
        const std::array<double, 3> c = axes.vectorToCase(e);
        return std::size_t(c[0] != 0 ? 0 : c[1] != 0 ? 1 : 2);
    };
    m[0] = axisOf({1, 0, 0});
    m[1] = std::size_t(axes.normalAxis());
    m[2] = axisOf({0, 0, 1});
    return m;
}

std::array<double, 6> tensorToCase(const sph::SymTensor<double>& t,
                                   const std::array<std::size_t, 3>& m)
{
    const double e[6] = {t.xx, t.xy, t.xz, t.yy, t.yz, t.zz};
    std::array<double, 6> c{};
    for (std::size_t a = 0; a < 3; ++a)
    {
        for (std::size_t b = a; b < 3; ++b)
        {
            c[symmSlot(m[a], m[b])] = e[symmSlot(a, b)];
        }
    }
    return c;
}

sph::SymTensor<double> tensorToEngine(const std::array<double, 6>& c,
                                      const std::array<std::size_t, 3>& m)
{
    double e[6];
    for (std::size_t a = 0; a < 3; ++a)
    {
        for (std::size_t b = a; b < 3; ++b)
        {
            e[symmSlot(a, b)] = c[symmSlot(m[a], m[b])];
        }
    }
    return {e[0], e[1], e[2], e[3], e[4], e[5]};
}

} // namespace

std::size_t writeSphCloud(TimeDirectoryWriter& dir, const std::string& cloudName,
                          const SphCloudData& cloud, const std::vector<std::int32_t>& cells,
                          const WriteOptions& options)
{
    cloud.checkSizes("cloud " + cloudName);
    const std::size_t n = cloud.size();
    std::vector<std::size_t> keep;
    keep.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cells.empty() || cells[i] >= 0)
        {
            keep.push_back(i);
        }
    }
    std::vector<std::int32_t> keptCells =
        cells.empty() ? std::vector<std::int32_t>(n, -1) : pick(cells, keep);

    LagrangianCloud lc(cloudName, pick(cloud.position, keep), std::move(keptCells));
    lc.addVectorField("U", pick(cloud.velocity, keep));
    lc.addScalarField("rho", pick(cloud.density, keep));
    if (!cloud.pressure.empty())
    {
        lc.addScalarField("p", pick(cloud.pressure, keep));
    }
    lc.addScalarField("mass", pick(cloud.mass, keep));
    lc.addLabelField("phase", pick(cloud.phase, keep));
    lc.addLabelField("origId", pick(cloud.origId, keep));
    lc.addLabelField("type", pick(cloud.type, keep));
    lc.addVectorField("ghostOffset", pick(cloud.ghostOffset, keep));
    if (!cloud.yielded.empty())
    {
        lc.addLabelField("yielded", pick(cloud.yielded, keep));
    }
    const auto addScalars = [&](const char* name, const std::vector<double>& v)
    {
        if (!v.empty())
        {
            lc.addScalarField(name, pick(v, keep));
        }
    };
    addScalars("pSkeleton", cloud.skeletonPressure);
    addScalars("pPore", cloud.porePressure);
    addScalars("muApparent", cloud.apparentViscosity);
    addScalars("cv", cloud.volumeFraction);
    addScalars("strainRate", cloud.strainRate);
    lc.write(dir, options);

    // The complete, exact set.
    const fs::path base = fs::path("uniform") / "lagrangian" / cloudName / particlesDir;
    const std::string location = dir.location(base.string());
    writeBinaryList(dir, base / "positions", "vectorField", location, cloud.position.data()->data(),
                    n, 3);
    writeBinaryList(dir, base / "U", "vectorField", location, cloud.velocity.data()->data(), n, 3);
    writeBinaryList(dir, base / "rho", "scalarField", location, cloud.density.data(), n, 1);
    writeBinaryList(dir, base / "mass", "scalarField", location, cloud.mass.data(), n, 1);
    writeBinaryList(dir, base / "ghostOffset", "vectorField", location,
                    cloud.ghostOffset.data()->data(), n, 3);
    writeBinaryLabels(dir, base / "phase", location, cloud.phase);
    writeBinaryLabels(dir, base / "origId", location, cloud.origId);
    writeBinaryLabels(dir, base / "type", location, cloud.type);
    if (!cloud.previousVelocity.empty())
    {
        writeBinaryList(dir, base / "previousU", "vectorField", location,
                        cloud.previousVelocity.data()->data(), n, 3);
        writeBinaryList(dir, base / "previousRho", "scalarField", location,
                        cloud.previousDensity.data(), n, 1);
    }
    if (!cloud.stress.empty())
    {
        writeBinaryList(dir, base / "stress", "symmTensorField", location,
                        cloud.stress.data()->data(), n, 6);
    }
    if (!cloud.porePressure.empty())
    {
        writeBinaryList(dir, base / "porePressure", "scalarField", location,
                        cloud.porePressure.data(), n, 1);
    }
    if (!cloud.apparentViscosity.empty())
    {
        // The sediment model's viscosity is lagged one force evaluation (ApparentViscosityTerm.H):
        // restart state, in binary like the rest of sphParticles.
        writeBinaryList(dir, base / "muApparent", "scalarField", location,
                        cloud.apparentViscosity.data(), n, 1);
    }
    return n - keep.size();
}

namespace
{

// The values a run starts from must be numbers, the densities and masses positive: a NaN in a
// hand-edited 0/ would otherwise spread to every neighbour in the first step.
void checkValues(const SphCloudData& c, const fs::path& dir)
{
    const auto fail = [&](const char* field, std::size_t i, const std::string& what)
    {
        throw FatalError("field " + std::string(field) + " of particle " + std::to_string(i) +
                         " (origId " + std::to_string(c.origId[i]) + ") " + what + " in \"" +
                         (dir / field).string() + "\"");
    };
    const auto finite3 = [](const std::array<double, 3>& v)
    { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        if (!finite3(c.position[i]))
        {
            fail("positions", i, "is not finite");
        }
        if (!finite3(c.velocity[i]))
        {
            fail("U", i, "is not finite");
        }
        if (!(c.density[i] > 0) || !std::isfinite(c.density[i]))
        {
            fail("rho", i, "is " + std::to_string(c.density[i]) + ", not a positive number");
        }
        if (!(c.mass[i] > 0) || !std::isfinite(c.mass[i]))
        {
            fail("mass", i, "is " + std::to_string(c.mass[i]) + ", not a positive number");
        }
        if (!finite3(c.ghostOffset[i]))
        {
            fail("ghostOffset", i, "is not finite");
        }
        if (!c.previousVelocity.empty() &&
            (!finite3(c.previousVelocity[i]) || !std::isfinite(c.previousDensity[i])))
        {
            fail("previousU", i, "or previousRho is not finite");
        }
        if (!c.stress.empty())
        {
            for (double v : c.stress[i])
            {
                if (!std::isfinite(v))
                {
                    fail("stress", i, "is not finite");
                }
            }
        }
        if (!c.porePressure.empty() && !std::isfinite(c.porePressure[i]))
        {
            fail("porePressure", i, "is not finite");
        }
        if (!c.apparentViscosity.empty() && !std::isfinite(c.apparentViscosity[i]))
        {
            fail("muApparent", i, "is not finite");
        }
    }
}

} // namespace

SphCloudData readSphCloud(const fs::path& timeDir, const std::string& cloudName,
                          std::int64_t maxParticles)
{
    SphCloudData c;
    const fs::path full = timeDir / "uniform" / "lagrangian" / cloudName / particlesDir;
    const fs::path lag = timeDir / "lagrangian" / cloudName;
    const auto need = [](const fs::path& f)
    {
        if (existing(f).empty())
        {
            throw FatalError("cannot find file \"" + f.string() + "\" (the SPH cloud)");
        }
        return f;
    };
    if (!existing(full / "positions").empty())
    {
        c.position = readVectors(need(full / "positions"), maxParticles);
        const auto n = std::int64_t(c.position.size());
        c.velocity = readVectors(need(full / "U"), n);
        c.density = readScalars(need(full / "rho"), n);
        c.mass = readScalars(need(full / "mass"), n);
        c.ghostOffset = readVectors(need(full / "ghostOffset"), n);
        c.phase = readLabels(need(full / "phase"), n);
        c.origId = readLabels(need(full / "origId"), n);
        c.type = readLabels(need(full / "type"), n);
        if (!existing(full / "previousU").empty())
        {
            c.previousVelocity = readVectors(full / "previousU", n);
            c.previousDensity = readScalars(need(full / "previousRho"), n);
        }
        if (!existing(full / "stress").empty())
        {
            c.stress = readSymmTensors(full / "stress", n);
        }
        if (!existing(full / "porePressure").empty())
        {
            c.porePressure = readScalars(full / "porePressure", n);
        }
        if (!existing(full / "muApparent").empty())
        {
            c.apparentViscosity = readScalars(full / "muApparent", n);
        }
        c.checkSizes(full.string());
        checkValues(c, full);
        return c;
    }
    if (existing(lag / "positions").empty())
    {
        throw FatalError("cannot find the SPH cloud '" + cloudName + "' in \"" + timeDir.string() +
                         "\": neither " + (full / "positions").string() + " nor " +
                         (lag / "positions").string() +
                         " exists (create it with sphCreateParticles)");
    }
    {
        FoamListReader r = listReader(lag / "positions", maxParticles);
        for (const CloudPosition& p : r.readCloudPositions())
        {
            c.position.push_back(p.position);
        }
    }
    const std::size_t count = c.position.size();
    const auto n = std::int64_t(count);
    c.velocity = readVectors(need(lag / "U"), n);
    c.density = readScalars(need(lag / "rho"), n);
    c.mass = readScalars(need(lag / "mass"), n);
    c.type = readLabels(need(lag / "type"), n);
    c.origId = readLabels(need(lag / "origId"), n);
    c.phase = existing(lag / "phase").empty() ? std::vector<std::int32_t>(count, 0)
                                              : readLabels(lag / "phase", n);
    c.ghostOffset = existing(lag / "ghostOffset").empty()
                        ? std::vector<std::array<double, 3>>(count, {0, 0, 0})
                        : readVectors(lag / "ghostOffset", n);
    c.checkSizes(lag.string());
    checkValues(c, lag);
    return c;
}

sph::ParticleSet toEngine(const SphCloudData& cloud, CaseAxes& axes)
{
    cloud.checkSizes("cloud");
    const std::size_t n = cloud.size();
    if (axes.dimension() == 2 && n > 0)
    {
        const std::size_t k = std::size_t(axes.normalAxis());
        double lo = 1e300, hi = -1e300, extent = 0;
        std::array<double, 3> bmin{1e300, 1e300, 1e300}, bmax{-1e300, -1e300, -1e300};
        for (const auto& x : cloud.position)
        {
            lo = std::min(lo, x[k]);
            hi = std::max(hi, x[k]);
            for (std::size_t a = 0; a < 3; ++a)
            {
                bmin[a] = std::min(bmin[a], x[a]);
                bmax[a] = std::max(bmax[a], x[a]);
            }
        }
        for (std::size_t a = 0; a < 3; ++a)
        {
            extent = std::max(extent, bmax[a] - bmin[a]);
        }
        if (hi - lo > 1e-9 * std::max(extent, 1e-300))
        {
            throw FatalError("2-D case in plane " + std::string(planeName(axes.plane())) +
                             ": the particles' coordinate normal to the plane ranges from " +
                             std::to_string(lo) + " to " + std::to_string(hi) +
                             "; it must be the same for all (the mesh's mid-plane)");
        }
        axes.setNormalCoordinate(0.5 * (lo + hi));
    }
    sph::ParticleSet ps;
    ps.resize(n);
    const std::array<std::size_t, 3> m = caseAxisOfEngineAxis(axes);
    for (std::size_t i = 0; i < n; ++i)
    {
        ps.position[i] = axes.pointToEngine(cloud.position[i]);
        ps.velocity[i] = axes.vectorToEngine(cloud.velocity[i]);
        ps.density[i] = cloud.density[i];
        ps.mass[i] = cloud.mass[i];
        if (cloud.type[i] < 0 || cloud.origId[i] < 0)
        {
            throw FatalError("cloud: particle " + std::to_string(i) +
                             " has a negative type or origId");
        }
        const std::uint32_t type = std::uint32_t(cloud.type[i]);
        const bool fluid = sph::isFluid(type);
        if (cloud.phase[i] < 0 || cloud.phase[i] >= sph::maxPhases ||
            (sph::phaseIndex(type) != 0 &&
             (!fluid || sph::phaseIndex(type) != std::uint32_t(cloud.phase[i]))))
        {
            throw FatalError("cloud: particle " + std::to_string(i) + " (origId " +
                             std::to_string(cloud.origId[i]) + ") has phase " +
                             std::to_string(cloud.phase[i]) + " and type " +
                             std::to_string(cloud.type[i]) + ": the phase must be in [0, " +
                             std::to_string(sph::maxPhases) +
                             ") and a type's phase bits (16-23) must be the phase of a fluid "
                             "particle");
        }
        ps.type[i] = fluid ? type | sph::fluidCode(std::uint32_t(cloud.phase[i])) : type;
        ps.id[i] = std::uint32_t(cloud.origId[i]);
        ps.ghostOffset[i] = axes.vectorToEngine(cloud.ghostOffset[i]);
    }
    if (!cloud.previousVelocity.empty())
    {
        ps.previousVelocity.resize(n);
        ps.previousDensity = cloud.previousDensity;
        for (std::size_t i = 0; i < n; ++i)
        {
            ps.previousVelocity[i] = axes.vectorToEngine(cloud.previousVelocity[i]);
        }
    }
    if (!cloud.stress.empty())
    {
        ps.stress.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            ps.stress[i] = tensorToEngine(cloud.stress[i], m);
        }
    }
    ps.porePressure = cloud.porePressure;
    ps.apparentViscosity = cloud.apparentViscosity;
    return ps;
}

namespace
{

// fromEngine with the pressure of particle i from eos(i, rho).
template <class Eos>
SphCloudData cloudFromEngine(const sph::ParticleSet& ps, const CaseAxes& axes, const Eos& eos)
{
    SphCloudData c;
    const std::size_t n = ps.size();
    c.position.resize(n);
    c.velocity.resize(n);
    c.density = ps.density;
    c.pressure.resize(n);
    c.mass = ps.mass;
    c.phase.resize(n);
    c.origId.resize(n);
    c.type.resize(n);
    c.ghostOffset.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        c.position[i] = axes.pointToCase(ps.position[i]);
        c.velocity[i] = axes.vectorToCase(ps.velocity[i]);
        c.pressure[i] = eos(ps.type[i], ps.density[i]);
        c.origId[i] = std::int32_t(ps.id[i]);
        // The phase apart from the type (toEngine combines them again).
        c.phase[i] = std::int32_t(sph::phaseIndex(ps.type[i]));
        c.type[i] = std::int32_t(ps.type[i] & 0xffffu);
        c.ghostOffset[i] = axes.vectorToCase(ps.ghostOffset[i]);
    }
    const auto sized = [n](const auto& v) { return v.size() == n; };
    if (sized(ps.previousVelocity) && sized(ps.previousDensity))
    {
        c.previousVelocity.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            c.previousVelocity[i] = axes.vectorToCase(ps.previousVelocity[i]);
        }
        c.previousDensity = ps.previousDensity;
    }
    if (sized(ps.stress))
    {
        const std::array<std::size_t, 3> m = caseAxisOfEngineAxis(axes);
        c.stress.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            c.stress[i] = tensorToCase(ps.stress[i], m);
        }
    }
    if (sized(ps.porePressure))
    {
        c.porePressure = ps.porePressure;
    }
    if (sized(ps.skeletonPressure) && sized(ps.apparentViscosity) && sized(ps.volumeFraction) &&
        sized(ps.strainRate) && sized(ps.yielded))
    {
        c.skeletonPressure = ps.skeletonPressure;
        c.apparentViscosity = ps.apparentViscosity;
        c.volumeFraction = ps.volumeFraction;
        c.strainRate = ps.strainRate;
        c.yielded.assign(ps.yielded.begin(), ps.yielded.end());
    }
    return c;
}

} // namespace

SphCloudData fromEngine(const sph::ParticleSet& ps, const CaseAxes& axes, double rho0, double B,
                        double gamma)
{
    return cloudFromEngine(ps, axes,
                           [&](std::uint32_t, double rho)
                           { return B * (std::pow(rho / rho0, gamma) - 1.0); });
}

SphCloudData fromEngine(const sph::ParticleSet& ps, const CaseAxes& axes,
                        const sph::Parameters<double>& p)
{
    const int phases = std::max(p.numPhases, 1);
    return cloudFromEngine(ps, axes,
                           [&](std::uint32_t type, double rho)
                           {
                               // Walls use phase 0's equation of state (Parameters.H).
                               const int k = sph::isFluid(type) ? int(sph::phaseIndex(type)) : 0;
                               if (k >= phases || p.phase[k].B <= 0)
                               {
                                   return p.B * (std::pow(rho / p.rho0, p.gamma) - 1.0);
                               }
                               const sph::PhaseParameters<double>& ph = p.phase[k];
                               return ph.B * (std::pow(rho / ph.rho0, ph.gamma) - 1.0);
                           });
}

} // namespace scour::sphCase
