#include "BedProfile.H"

#include "ParticleSampler.H"
#include "PhaseFraction.H"
#include "SamplingCase.H"
#include "SphCloud.H"
#include "VerticalProfile.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "streams/FileContents.H"
#include "time/ControlDict.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

namespace scour::bedProfile
{

namespace fs = std::filesystem;

namespace
{

Axis axisFromName(const Dictionary& d)
{
    const std::string a = d.getCheckOrDefault<std::string>(
        "axis", "distance", oneOf({"x", "y", "z", "distance", "xyz"}),
        "one of (x y z distance xyz)");
    if (a == "x")
    {
        return Axis::x;
    }
    if (a == "y")
    {
        return Axis::y;
    }
    if (a == "z")
    {
        return Axis::z;
    }
    return a == "xyz" ? Axis::xyz : Axis::distance;
}

SampleSet readSet(const Dictionary& d, const std::string& name)
{
    SampleSet s;
    s.name = name;
    if (!isValidFoamWord(name))
    {
        d.failAt("type", "set name '" + name + "' is not a valid word");
    }
    const std::string type =
        d.getCheck<std::string>("type", oneOf({"uniform", "cloud"}), "one of (uniform cloud)");
    s.axis = axisFromName(d);
    if (type == "uniform")
    {
        d.checkKeywords({"type", "axis", "start", "end", "nPoints"});
        const Eigen::Vector3d a = d.get<Eigen::Vector3d>("start");
        const Eigen::Vector3d b = d.get<Eigen::Vector3d>("end");
        const int n = d.getCheck<int>(
            "nPoints", [](double v) { return v >= 2; }, ">= 2");
        for (int k = 0; k < n; ++k)
        {
            s.points.push_back(a + (b - a) * (double(k) / double(n - 1)));
        }
    }
    else
    {
        d.checkKeywords({"type", "axis", "points"});
        s.points = d.get<std::vector<Eigen::Vector3d>>("points");
        if (s.points.empty())
        {
            d.failAt("points", "a cloud set needs at least one point");
        }
    }
    return s;
}

std::string fmt(double v, int precision)
{
    std::ostringstream os;
    os.precision(precision);
    os << v;
    return os.str();
}

} // namespace

std::vector<std::string> axisNames(Axis axis)
{
    switch (axis)
    {
    case Axis::x:
        return {"x"};
    case Axis::y:
        return {"y"};
    case Axis::z:
        return {"z"};
    case Axis::xyz:
        return {"x", "y", "z"};
    case Axis::distance:
        break;
    }
    return {"distance"};
}

std::vector<double> axisCoordinates(const SampleSet& set, std::size_t k)
{
    const Eigen::Vector3d& p = set.points[k];
    switch (set.axis)
    {
    case Axis::x:
        return {p.x()};
    case Axis::y:
        return {p.y()};
    case Axis::z:
        return {p.z()};
    case Axis::xyz:
        return {p.x(), p.y(), p.z()};
    case Axis::distance:
        break;
    }
    // OpenFOAM's curve distance: the length along the polyline of the points.
    double d = 0;
    for (std::size_t i = 1; i <= k; ++i)
    {
        d += (set.points[i] - set.points[i - 1]).norm();
    }
    return {d};
}

Settings readSettings(const Dictionary& dict)
{
    dict.checkKeywords({"name", "method", "resolution", "sets"});
    Settings s;
    s.name = dict.getOrDefault<std::string>("name", "sphBedProfile");
    if (!isValidFoamWord(s.name))
    {
        dict.failAt("name", "name '" + s.name + "' is not a valid word");
    }
    s.integral =
        dict.getCheckOrDefault<std::string>("method", "crossing", oneOf({"crossing", "integral"}),
                                            "one of (crossing integral)") == "integral";
    s.resolution =
        dict.getCheckOrDefault<double>("resolution", 0.25, between(1e-3, 1), "in [0.001, 1]");
    const Entry& e = dict.lookupEntry("sets");
    if (e.isDict())
    {
        const Dictionary& sets = e.dict();
        for (std::size_t i = 0; i < sets.size(); ++i)
        {
            const Entry& se = sets.entry(i);
            if (!se.isDict())
            {
                sets.failAt(se.keyword(), "set " + se.keyword() + " must be a dictionary");
            }
            s.sets.push_back(readSet(se.dict(), se.keyword()));
        }
    }
    else
    {
        // The list form of OpenFOAM's sets: ( name { ... } name { ... } ).
        const Dictionary sets = Dictionary::parse(
            [&]
            {
                std::string text = tokensToString(e.tokens());
                const std::size_t a = text.find('('), b = text.rfind(')');
                if (a == std::string::npos || b == std::string::npos || b < a)
                {
                    dict.failAt("sets", "sets must be a list ( name { ... } ... )");
                }
                return text.substr(a + 1, b - a - 1);
            }(),
            dict.name() + ".sets");
        for (std::size_t i = 0; i < sets.size(); ++i)
        {
            const Entry& se = sets.entry(i);
            if (!se.isDict())
            {
                dict.failAt("sets", "set " + se.keyword() + " must be a dictionary");
            }
            s.sets.push_back(readSet(se.dict(), se.keyword()));
        }
    }
    if (s.sets.empty())
    {
        dict.failAt("sets", "sets must name at least one set");
    }
    return s;
}

int run(const Options& o, std::ostream& log)
{
    const fs::path dictFile =
        o.dictFile.empty() ? o.caseDir / "system" / "sphBedProfileDict" : o.dictFile;
    const Settings settings = readSettings(Dictionary::read(dictFile));
    const sampling::SamplingCase sc = sampling::readSamplingCase(o.caseDir);
    const sampling::SamplingKernel kernel = sc.kernel();
    const double reference = sampling::referenceKernelSum(kernel);
    const Eigen::Vector3d up = sc.up();
    const int precision = readTimeSettings(o.caseDir).write.precision;
    const std::vector<TimeInstant> times = sampling::selectTimes(listTimes(o.caseDir), o.times);
    if (times.empty())
    {
        throw FatalError("no time directory of case \"" + o.caseDir.string() +
                         "\" matches the time selection");
    }
    log << "Bed elevation and water surface by the "
        << (settings.integral ? "integral" : "alpha = 0.5 crossing") << " method, vertical ("
        << up.transpose() << "), column step " << settings.resolution * kernel.dp() << "\n";

    std::vector<Eigen::Vector3d> through;
    for (const SampleSet& s : settings.sets)
    {
        through.insert(through.end(), s.points.begin(), s.points.end());
    }
    const std::vector<std::string> fields{"bedElevation", "waterDepth", "waterSurface"};
    std::string suffix;
    for (const std::string& f : fields)
    {
        suffix += "_" + f;
    }

    int done = 0;
    for (const TimeInstant& t : times)
    {
        log << "\nTime = " << t.name << "\n";
        const sphCase::SphCloudData cloud = sphCase::readSphCloud(o.caseDir / t.name, sc.cloudName);
        if (cloud.size() == 0)
        {
            throw FatalError("the SPH cloud of " + (o.caseDir / t.name).string() + " is empty");
        }
        double eLo = std::numeric_limits<double>::max(), eHi = -eLo;
        for (const auto& x : cloud.position)
        {
            const double e = up.dot(Eigen::Vector3d(x[0], x[1], x[2]));
            eLo = std::min(eLo, e);
            eHi = std::max(eHi, e);
        }
        const sampling::ParticleSampler sampler(cloud.position, sampling::particleVolumes(cloud),
                                                kernel, sampling::particleGroups(cloud, sc),
                                                sampling::nPhaseGroups);
        const std::vector<sampling::VerticalProfile> columns = sampling::sampleColumns(
            sampler, through, up, eLo - kernel.support(), eHi + kernel.support(),
            settings.resolution * kernel.dp(), reference);

        const fs::path outDir = o.caseDir / "postProcessing" / settings.name / t.name;
        fs::create_directories(outDir);
        std::size_t c = 0;
        for (const SampleSet& s : settings.sets)
        {
            std::string raw, csv;
            for (const std::string& a : axisNames(s.axis))
            {
                csv += a + ",";
            }
            csv += fields[0] + "," + fields[1] + "," + fields[2] + "\n";
            std::size_t dry = 0;
            for (std::size_t k = 0; k < s.points.size(); ++k, ++c)
            {
                const sampling::ColumnLevels l = sampling::columnLevels(
                    columns[c], settings.integral ? sampling::HeightMethod::integral
                                                  : sampling::HeightMethod::crossing);
                if (!l.wet)
                {
                    ++dry;
                    continue;
                }
                std::vector<double> row = axisCoordinates(s, k);
                row.insert(row.end(), {l.bed, l.surface - l.bed, l.surface});
                for (std::size_t i = 0; i < row.size(); ++i)
                {
                    const std::string v = fmt(row[i], precision);
                    raw += (i ? " \t" : "") + v;
                    csv += (i ? "," : "") + v;
                }
                raw += "\n";
                csv += "\n";
            }
            writeFileAtomically(outDir / (s.name + suffix + ".xy"), raw);
            writeFileAtomically(outDir / (s.name + suffix + ".csv"), csv);
            log << "    " << s.name << ": " << s.points.size() - dry << " of " << s.points.size()
                << " points wet -> " << (outDir / (s.name + suffix + ".xy")).string() << "\n";
        }
        ++done;
    }
    return done;
}

} // namespace scour::bedProfile
