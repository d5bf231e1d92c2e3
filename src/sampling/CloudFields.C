#include "CloudFields.H"

#include "errors/FatalError.H"
#include "streams/FileContents.H"
#include "streams/FoamListReader.H"

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace scour::sampling
{

namespace fs = std::filesystem;

namespace
{

ParticleField labelsField(const std::string& name, const std::vector<std::int32_t>& v)
{
    return ParticleField::scalar(name, std::vector<double>(v.begin(), v.end()));
}

// The values of a field file: 1 or 3 components per entry.
ParticleField readFile(const fs::path& file, const std::string& name)
{
    FoamListReader r(file);
    const std::string& cls = r.header().className;
    if (cls == "scalarField")
    {
        return ParticleField::scalar(name, r.readScalarList());
    }
    if (cls == "vectorField")
    {
        return ParticleField::vector(name, r.readVectorList());
    }
    if (cls == "labelField")
    {
        const std::vector<FoamLabel> l = r.readLabelList();
        return ParticleField::scalar(name, std::vector<double>(l.begin(), l.end()));
    }
    throw FatalError("particle field " + r.fileName() + " is of class " + cls +
                     ": only scalarField, vectorField and labelField can be sampled");
}

} // namespace

ParticleField readParticleField(const fs::path& timeDir, const std::string& cloudName,
                                const sphCase::SphCloudData& cloud, const std::string& name)
{
    if (name == "U")
    {
        return ParticleField::vector(name, cloud.velocity);
    }
    if (name == "rho")
    {
        return ParticleField::scalar(name, cloud.density);
    }
    if (name == "mass")
    {
        return ParticleField::scalar(name, cloud.mass);
    }
    if (name == "ghostOffset")
    {
        return ParticleField::vector(name, cloud.ghostOffset);
    }
    if (name == "phase")
    {
        return labelsField(name, cloud.phase);
    }
    if (name == "origId")
    {
        return labelsField(name, cloud.origId);
    }
    if (name == "type")
    {
        return labelsField(name, cloud.type);
    }
    const std::size_t n = cloud.size();
    const fs::path full = timeDir / "uniform" / "lagrangian" / cloudName / "sphParticles" / name;
    if (fileOrGzExists(full))
    {
        ParticleField f = readFile(full, name);
        if (f.size() != n)
        {
            throw FatalError("particle field " + full.string() + " has " +
                             std::to_string(f.size()) + " values for " + std::to_string(n) +
                             " particles");
        }
        return f;
    }
    const fs::path lag = timeDir / "lagrangian" / cloudName;
    if (!fileOrGzExists(lag / name))
    {
        throw FatalError("cannot find the particle field " + name + " of cloud " + cloudName +
                         ": neither " + full.string() + " nor " + (lag / name).string() +
                         " exists");
    }
    const ParticleField part = readFile(lag / name, name);
    std::vector<FoamLabel> ids;
    {
        FoamListReader r(lag / "origId");
        ids = r.readLabelList();
    }
    if (ids.size() != part.size())
    {
        throw FatalError("particle field " + (lag / name).string() + " has " +
                         std::to_string(part.size()) + " values but " + (lag / "origId").string() +
                         " " + std::to_string(ids.size()));
    }
    const std::size_t nc = std::size_t(part.nComponents);
    if (std::equal(ids.begin(), ids.end(), cloud.origId.begin(), cloud.origId.end()))
    {
        return part; // every particle in the lagrangian cloud, in the same order
    }
    std::unordered_map<std::int32_t, std::size_t> slot;
    slot.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        slot.emplace(cloud.origId[i], i);
    }
    ParticleField f;
    f.name = name;
    f.nComponents = part.nComponents;
    f.values.assign(n * nc, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
        const auto it = slot.find(ids[k]);
        if (it == slot.end())
        {
            throw FatalError((lag / "origId").string() + ": particle id " + std::to_string(ids[k]) +
                             " is not in the SPH cloud of " + timeDir.string());
        }
        std::copy_n(part.values.data() + k * nc, nc, f.values.data() + it->second * nc);
    }
    return f;
}

bool particleFieldExists(const fs::path& timeDir, const std::string& cloudName,
                         const std::string& name)
{
    for (const char* own : {"U", "rho", "mass", "ghostOffset", "phase", "origId", "type"})
    {
        if (name == own)
        {
            return true;
        }
    }
    return fileOrGzExists(timeDir / "uniform" / "lagrangian" / cloudName / "sphParticles" / name) ||
           fileOrGzExists(timeDir / "lagrangian" / cloudName / name);
}

} // namespace scour::sampling
