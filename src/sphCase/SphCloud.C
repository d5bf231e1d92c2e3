#include "SphCloud.H"

#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "output/FoamListWriter.H"
#include "output/LagrangianCloud.H"
#include "streams/FileContents.H"
#include "streams/FoamListReader.H"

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
    if (!pressure.empty())
    {
        check(pressure.size(), "p");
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

std::vector<std::array<double, 3>> readVectors(const fs::path& f)
{
    FoamListReader r(f);
    return r.readVectorList();
}
std::vector<double> readScalars(const fs::path& f)
{
    FoamListReader r(f);
    return r.readScalarList();
}
std::vector<std::int32_t> readLabels(const fs::path& f)
{
    FoamListReader r(f);
    return r.readLabelList();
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
    return n - keep.size();
}

SphCloudData readSphCloud(const fs::path& timeDir, const std::string& cloudName)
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
        c.position = readVectors(need(full / "positions"));
        c.velocity = readVectors(need(full / "U"));
        c.density = readScalars(need(full / "rho"));
        c.mass = readScalars(need(full / "mass"));
        c.ghostOffset = readVectors(need(full / "ghostOffset"));
        c.phase = readLabels(need(full / "phase"));
        c.origId = readLabels(need(full / "origId"));
        c.type = readLabels(need(full / "type"));
        c.checkSizes(full.string());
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
        FoamListReader r(lag / "positions");
        for (const CloudPosition& p : r.readCloudPositions())
        {
            c.position.push_back(p.position);
        }
    }
    const std::size_t n = c.position.size();
    c.velocity = readVectors(need(lag / "U"));
    c.density = readScalars(need(lag / "rho"));
    c.mass = readScalars(need(lag / "mass"));
    c.type = readLabels(need(lag / "type"));
    c.origId = readLabels(need(lag / "origId"));
    c.phase = existing(lag / "phase").empty() ? std::vector<std::int32_t>(n, 0)
                                              : readLabels(lag / "phase");
    c.ghostOffset = existing(lag / "ghostOffset").empty()
                        ? std::vector<std::array<double, 3>>(n, {0, 0, 0})
                        : readVectors(lag / "ghostOffset");
    c.checkSizes(lag.string());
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
        ps.type[i] = std::uint32_t(cloud.type[i]);
        ps.id[i] = std::uint32_t(cloud.origId[i]);
        ps.ghostOffset[i] = axes.vectorToEngine(cloud.ghostOffset[i]);
    }
    return ps;
}

SphCloudData fromEngine(const sph::ParticleSet& ps, const CaseAxes& axes, double rho0, double B,
                        double gamma)
{
    SphCloudData c;
    const std::size_t n = ps.size();
    c.position.resize(n);
    c.velocity.resize(n);
    c.density = ps.density;
    c.pressure.resize(n);
    c.mass = ps.mass;
    c.phase.assign(n, 0);
    c.origId.resize(n);
    c.type.resize(n);
    c.ghostOffset.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        c.position[i] = axes.pointToCase(ps.position[i]);
        c.velocity[i] = axes.vectorToCase(ps.velocity[i]);
        c.pressure[i] = B * (std::pow(ps.density[i] / rho0, gamma) - 1.0);
        c.origId[i] = std::int32_t(ps.id[i]);
        c.type[i] = std::int32_t(ps.type[i]);
        c.ghostOffset[i] = axes.vectorToCase(ps.ghostOffset[i]);
    }
    return c;
}

} // namespace scour::sphCase
