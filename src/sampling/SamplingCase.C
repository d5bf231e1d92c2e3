#include "SamplingCase.H"

#include "SphCase.H"
#include "core/ParticleType.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <cmath>

namespace scour::sampling
{

namespace fs = std::filesystem;

namespace
{

fs::path required(const fs::path& f)
{
    if (!fs::exists(f) && !fs::exists(fs::path(f.string() + ".gz")))
    {
        throw FatalError("cannot find file \"" + f.string() + "\"");
    }
    return f;
}

void readPhaseTypes(const Dictionary& d, SamplingCase& c)
{
    std::vector<std::string> names{"liquid"};
    d.readIfPresent("phases", names);
    for (const std::string& name : names)
    {
        std::string type = "liquid";
        if (const Dictionary* pd = d.findDict(name))
        {
            type = pd->getCheckOrDefault<std::string>(
                "type", "liquid", oneOf({"liquid", "sediment"}), "one of (liquid sediment)");
        }
        c.phaseNames.push_back(name);
        c.phaseTypes.push_back(type);
    }
    if (c.phaseNames.empty())
    {
        const Entry* e = d.findEntry("phases");
        throw FatalIOError("phases must name at least one phase in dictionary \"" + d.name() + "\"",
                           e ? e->file() : d.file(), e ? e->line() : d.startLine(), "phases");
    }
}

} // namespace

SamplingKernel SamplingCase::kernel() const
{
    return SamplingKernel(dimension, kernelType, dp, coefh, normalAxis);
}

Eigen::Vector3d SamplingCase::up() const
{
    const double g = gravity.norm();
    if (!(g > 0))
    {
        throw FatalError("the gravity of constant/g is zero: no vertical direction to measure "
                         "heights along");
    }
    return -gravity / g;
}

SamplingCase readSamplingCase(const fs::path& caseDir)
{
    const fs::path sphDict = required(caseDir / "system" / "sphDict");
    const fs::path sphProperties = required(caseDir / "constant" / "sphProperties");
    const fs::path g = required(caseDir / "constant" / "g");
    // sphDict and g through sphCase's parser; its phase parser sees an empty dictionary (all
    // defaults), the phase types are read below.
    const Dictionary noPhases = Dictionary::parse("", sphProperties.string());
    const sphCase::SphCase sc =
        sphCase::parseSphCase(Dictionary::read(sphDict), noPhases, Dictionary::read(g));
    SamplingCase c;
    c.caseDir = caseDir;
    c.dimension = sc.settings.dimension;
    c.plane = sc.settings.plane;
    c.normalAxis = sc.axes.normalAxis();
    c.kernelType = sc.parameters.kernel;
    c.dp = sc.parameters.dp;
    c.coefh = sc.parameters.coefh;
    c.cloudName = sc.settings.cloudName;
    c.gravity = sc.settings.gravity;
    c.sphPropertiesFile = sphProperties;
    readPhaseTypes(Dictionary::read(sphProperties), c);
    return c;
}

std::vector<int> particleGroups(const sphCase::SphCloudData& cloud, const SamplingCase& c)
{
    std::vector<int> groups(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (i < cloud.type.size() && sph::isBoundary(std::uint32_t(cloud.type[i])))
        {
            groups[i] = boundaryGroup;
            continue;
        }
        const int ph = i < cloud.phase.size() ? cloud.phase[i] : 0;
        if (ph < 0 || std::size_t(ph) >= c.phaseTypes.size())
        {
            throw FatalError("particle " + std::to_string(i) + " of cloud " + c.cloudName +
                             " has phase " + std::to_string(ph) + ", but " +
                             c.sphPropertiesFile.string() + " lists " +
                             std::to_string(c.phaseTypes.size()) + " phase(s)");
        }
        groups[i] = c.phaseTypes[std::size_t(ph)] == "sediment" ? sedimentGroup : waterGroup;
    }
    return groups;
}

std::vector<double> particleVolumes(const sphCase::SphCloudData& cloud)
{
    if (cloud.mass.size() != cloud.size() || cloud.density.size() != cloud.size())
    {
        throw FatalError("cloud: " + std::to_string(cloud.size()) + " particles but " +
                         std::to_string(cloud.mass.size()) + " masses and " +
                         std::to_string(cloud.density.size()) + " densities");
    }
    std::vector<double> v(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        const double m = cloud.mass[i], rho = cloud.density[i];
        if (!(m > 0) || !(rho > 0) || !std::isfinite(m / rho))
        {
            throw FatalError("cloud: particle " + std::to_string(i) + " has mass " +
                             std::to_string(m) + " and density " + std::to_string(rho) +
                             ": its volume m/rho is not positive and finite");
        }
        v[i] = m / rho;
    }
    return v;
}

} // namespace scour::sampling
