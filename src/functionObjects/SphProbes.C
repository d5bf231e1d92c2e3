#include "SphProbes.H"

#include "InterfaceHeight.H"
#include "ParticleSampler.H"
#include "PhaseFraction.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

namespace scour::functionObjects
{

namespace
{

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string>& validFields()
{
    static const std::vector<std::string> f{"p", "U", "rho", "alpha.water", "alpha.sediment"};
    return f;
}

Eigen::Vector3d toEigen(const Point& p)
{
    return {p[0], p[1], p[2]};
}

double outputValue(double v)
{
    return std::isfinite(v) ? v : probeMissingValue;
}

} // namespace

SphProbes::SphProbes(const std::string& name, const Dictionary& dict, const RunContext& context)
    : FunctionObject(name, dict, context,
                     {"fields", "probeLocations", "interfaceHeight", "heightLocations", "alpha",
                      "direction", "spacing", "regionDownload"}),
      case_(sampling::readSamplingCase(context.caseDir))
{
    fields_ = dict.getOrDefault<std::vector<std::string>>("fields", {"p", "U"});
    for (const std::string& f : fields_)
    {
        if (std::find(validFields().begin(), validFields().end(), f) == validFields().end())
        {
            const Entry& e = dict.lookupEntry("fields");
            throw FatalIOError("sphProbes " + name + ": unknown field " + f +
                                   " (valid: p U rho alpha.water alpha.sediment)",
                               e.file(), e.line(), "fields");
        }
    }
    probes_ = dict.getOrDefault<std::vector<Point>>("probeLocations", {});
    interfaceHeight_ = dict.getOrDefault<bool>("interfaceHeight", true);
    heightLocations_ = dict.getOrDefault<std::vector<Point>>("heightLocations", probes_);
    if (!interfaceHeight_)
    {
        heightLocations_.clear();
    }
    if (probes_.empty() && heightLocations_.empty())
    {
        throw FatalIOError("sphProbes " + name +
                               ": give probeLocations ((x y z) ...) and/or heightLocations",
                           dict.name(), dict.startLine(), "probeLocations");
    }
    if (probes_.empty())
    {
        fields_.clear();
    }
    sediment_ = dict.getCheckOrDefault<std::string>(
                    "alpha", "alpha.water", oneOf({"alpha.water", "alpha.sediment"}),
                    "alpha.water or alpha.sediment") == "alpha.sediment";
    // The down of the water levels: constant/g unless given; probes alone need none (a channel
    // driven by a body force has no gravity).
    Eigen::Vector3d g(0, -1, 0);
    if (!dict.found("direction") && !heightLocations_.empty())
    {
        g = -case_.up();
    }
    if (dict.found("direction"))
    {
        const Point d = dict.get<Point>("direction");
        g = toEigen(d);
        if (!(g.norm() > 0))
        {
            const Entry& e = dict.lookupEntry("direction");
            throw FatalIOError("sphProbes " + name + ": direction (0 0 0) has no direction",
                               e.file(), e.line(), "direction");
        }
        g.normalize();
    }
    gHat_ = {g.x(), g.y(), g.z()};
    spacing_ = dict.getCheckOrDefault<double>("spacing", case_.dp / 4, positive(), "> 0");
    regionDownload_ = dict.getOrDefault<bool>("regionDownload", true);
}

SampledRegion SphProbes::region() const
{
    if (!regionDownload_)
    {
        return SampledRegion::everything();
    }
    const sampling::SamplingKernel kernel = case_.kernel();
    const double support = kernel.support(), inf = std::numeric_limits<double>::infinity();
    // In 2-D the sampler ignores the coordinate normal to the plane (SamplingKernel::project):
    // the boxes span it.
    const int normal = kernel.normalAxis();
    const auto around = [&](const Point& x, int unbounded)
    {
        RegionBox b;
        for (int a = 0; a < 3; ++a)
        {
            const auto k = std::size_t(a);
            const bool open = a == normal || a == unbounded;
            b.min[k] = open ? -inf : x[k] - support;
            b.max[k] = open ? inf : x[k] + support;
        }
        return b;
    };
    SampledRegion r;
    for (const Point& x : probes_)
    {
        r.add(around(x, -1));
    }
    if (!heightLocations_.empty())
    {
        // The column of a line along a case axis (in the plane in 2-D); any other line crosses
        // the domain obliquely: everything.
        int axis = -1, nonZero = 0;
        for (int a = 0; a < 3; ++a)
        {
            if (gHat_[std::size_t(a)] != 0)
            {
                axis = a;
                ++nonZero;
            }
        }
        if (nonZero != 1 || axis == normal)
        {
            return SampledRegion::everything();
        }
        for (const Point& x : heightLocations_)
        {
            r.add(around(x, axis));
        }
    }
    return r;
}

void SphProbes::openFiles()
{
    const int prec = context().writePrecision;
    for (const std::string& f : fields_)
    {
        probeFiles_.push_back(std::make_unique<ProbesFileWriter>(
            outputDir() / f, probes_, std::vector<bool>(probes_.size(), true), prec));
    }
    if (!heightLocations_.empty())
    {
        heightFile_ = std::make_unique<InterfaceHeightWriter>(outputDir(), heightLocations_, prec);
    }
}

void SphProbes::sample(double time, const std::string& timeName, const sphCase::SphCloudData& cloud,
                       std::ostream& log)
{
    using namespace sampling;
    const SamplingKernel kernel = case_.kernel();
    const std::vector<int> groups = particleGroups(cloud, case_);
    const ParticleSampler sampler(cloud.position, particleVolumes(cloud), kernel, groups,
                                  nPhaseGroups);
    const double reference = referenceKernelSum(kernel);

    // ---- probes
    lastValues_.assign(fields_.size(), {});
    if (!fields_.empty())
    {
        const bool needP = std::find(fields_.begin(), fields_.end(), "p") != fields_.end();
        if (needP && cloud.pressure.size() != cloud.size())
        {
            throw FatalError("sphProbes " + name() + ": the cloud of time " + timeName +
                             " has no pressure");
        }
        const ParticleField p = ParticleField::scalar(
            "p", needP ? cloud.pressure : std::vector<double>(cloud.size(), 0.0));
        const ParticleField U = ParticleField::vector("U", cloud.velocity);
        const ParticleField rho = ParticleField::scalar("rho", cloud.density);
        std::vector<Eigen::Vector3d> points;
        for (const Point& x : probes_)
        {
            points.push_back(toEigen(x));
        }
        const Interpolation r = sampler.interpolate(points, {&p, &U, &rho}, fluidGroupsMask, nan);
        for (std::size_t f = 0; f < fields_.size(); ++f)
        {
            const std::string& name = fields_[f];
            for (std::size_t i = 0; i < probes_.size(); ++i)
            {
                const double sw = r.kernelSum(i, waterGroup), ss = r.kernelSum(i, sedimentGroup),
                             sb = r.kernelSum(i, boundaryGroup);
                if (name == "alpha.water" || name == "alpha.sediment")
                {
                    lastValues_[f].push_back(
                        phaseFraction(name == "alpha.water" ? sw : ss, sw + ss, sb, reference));
                }
                else if (name == "U")
                {
                    for (int k = 0; k < 3; ++k)
                    {
                        lastValues_[f].push_back(r.value(1, i, k));
                    }
                }
                else
                {
                    lastValues_[f].push_back(r.value(name == "p" ? 0 : 2, i));
                }
            }
        }
    }

    // ---- water levels
    lastHeights_.clear();
    const Eigen::Vector3d up(-gHat_[0], -gHat_[1], -gHat_[2]);
    for (const Point& location : heightLocations_)
    {
        const Eigen::Vector3d x0 = toEigen(location);
        // The extent of the particles within the support of the line (those that reach its
        // samples): the same from the whole cloud as from a region download of the column.
        double lo = 0, hi = 0;
        bool found = false;
        const double support2 = kernel.support() * kernel.support();
        for (std::size_t j = 0; j < cloud.size(); ++j)
        {
            const Eigen::Vector3d d =
                kernel.project(toEigen(cloud.position[j])) - kernel.project(x0);
            const double s = d.dot(up);
            if ((d - s * up).squaredNorm() >= support2)
            {
                continue;
            }
            lo = found ? std::min(lo, s) : s;
            hi = found ? std::max(hi, s) : s;
            found = true;
        }
        lo -= kernel.support();
        hi += kernel.support();
        const std::size_t n = std::size_t(std::ceil((hi - lo) / spacing_)) + 1;
        std::vector<double> s(n);
        std::vector<Eigen::Vector3d> points(n);
        for (std::size_t k = 0; k < n; ++k)
        {
            s[k] = std::min(lo + double(k) * spacing_, hi);
            points[k] = x0 + s[k] * up;
        }
        if (n > 1 && s[n - 1] <= s[n - 2])
        {
            s.pop_back();
            points.pop_back();
        }
        const Interpolation r = sampler.interpolate(points, {}, fluidGroupsMask, 0);
        std::vector<double> alpha(s.size()), wall(s.size());
        for (std::size_t k = 0; k < s.size(); ++k)
        {
            const double sw = r.kernelSum(k, waterGroup), ss = r.kernelSum(k, sedimentGroup),
                         sb = r.kernelSum(k, boundaryGroup);
            alpha[k] = phaseFraction(sediment_ ? ss : sw, sw + ss, sb, reference);
            wall[k] = sb / reference;
        }
        // The bed: the top of the highest wall stretch below the location (s <= 0).
        std::size_t below = 0;
        while (below < s.size() && s[below] <= 0)
        {
            ++below;
        }
        double bed = s.front();
        if (below > 0)
        {
            const std::vector<double> sb(s.begin(), s.begin() + std::ptrdiff_t(below));
            const std::vector<double> wb(wall.begin(), wall.begin() + std::ptrdiff_t(below));
            if (const auto top = crossingHeight(sb, wb, 0.5))
            {
                bed = *top;
            }
        }
        // alpha from the bed up.  At the bed itself alpha is cut to 0 (the wall particles fill
        // half the support there: sampling/PhaseFraction.H), its limit from above is that of the
        // fluid next to the wall: the value of the first sample above the bed is taken for it.
        std::vector<double> sUp{bed}, aUp;
        std::size_t k0 = 0;
        while (k0 < s.size() && s[k0] <= bed)
        {
            ++k0;
        }
        aUp.push_back(k0 < s.size() ? alpha[k0] : 0.0);
        for (std::size_t k = k0; k < s.size(); ++k)
        {
            if (s[k] > bed)
            {
                sUp.push_back(s[k]);
                aUp.push_back(alpha[k]);
            }
        }
        const double hB = integratedHeight(sUp, aUp) - bed;
        lastHeights_.push_back(makeInterfaceHeight(hB, -bed, location, gHat_));
    }

    // ---- output
    if (probeFiles_.empty() && !heightFile_)
    {
        openFiles();
    }
    for (std::size_t f = 0; f < fields_.size(); ++f)
    {
        if (fields_[f] == "U")
        {
            std::vector<Point> v;
            for (std::size_t i = 0; i < probes_.size(); ++i)
            {
                v.push_back({outputValue(lastValues_[f][3 * i]),
                             outputValue(lastValues_[f][3 * i + 1]),
                             outputValue(lastValues_[f][3 * i + 2])});
            }
            probeFiles_[f]->writeVectors(time, v);
        }
        else
        {
            std::vector<double> v;
            for (double x : lastValues_[f])
            {
                v.push_back(outputValue(x));
            }
            probeFiles_[f]->writeScalars(time, v);
        }
    }
    if (heightFile_)
    {
        heightFile_->write(timeName, lastHeights_);
    }
    log << "sphProbes " << name() << " write:";
    for (const InterfaceHeight& h : lastHeights_)
    {
        log << " hB " << h.hB;
    }
    log << '\n';
}

void SphProbes::write(const StepInfo& step, CloudAccess& cloud, std::ostream& log)
{
    sample(step.time, step.timeName, cloud.cloud(), log);
}

} // namespace scour::functionObjects
