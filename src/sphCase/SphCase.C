#include "SphCase.H"

#include "core/FinaliseParameters.H"
#include "core/ParticleType.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace scour::sphCase
{

namespace fs = std::filesystem;

const PhaseProperties& CaseSettings::liquid() const
{
    for (const PhaseProperties& p : phases)
    {
        if (p.type == "liquid")
        {
            return p;
        }
    }
    throw FatalError("constant/sphProperties defines no phase of type liquid");
}

namespace
{

[[noreturn]] void failAt(const Dictionary& d, const std::string& key, const std::string& message)
{
    const Entry* e = d.findEntry(key);
    throw FatalIOError(message + " in dictionary \"" + d.name() + "\"", e ? e->file() : d.file(),
                       e ? e->line() : d.startLine(), key);
}

// A word entry among "valid" (FatalIOError listing them), or the default.
std::string word(const Dictionary& d, const std::string& key, const std::string& deflt,
                 const std::vector<std::string>& valid)
{
    std::string list;
    for (const std::string& v : valid)
    {
        list += (list.empty() ? "" : " ") + v;
    }
    return d.getCheckOrDefault<std::string>(key, deflt, oneOf(valid), "one of (" + list + ")");
}

const Dictionary& subDictOrEmpty(const Dictionary& d, const std::string& key,
                                 const Dictionary& empty)
{
    if (!d.found(key))
    {
        return empty;
    }
    if (!d.isDict(key))
    {
        failAt(d, key, "keyword " + key + " must be a sub-dictionary { ... }");
    }
    return d.subDict(key);
}

void readSphDict(const Dictionary& d, SphCase& c)
{
    d.checkKeywords({"dimension",
                     "plane",
                     "dp",
                     "kernel",
                     "coefh",
                     "cellSize",
                     "pressureGradient",
                     "timeScheme",
                     "verletEulerEvery",
                     "CFL",
                     "dtMin",
                     "dtFixed",
                     "densityDiffusion",
                     "viscosity",
                     "shifting",
                     "wallTreatment",
                     "limits",
                     "domain",
                     "motions",
                     "cloud",
                     "device",
                     "precision",
                     "writeVTK"});
    sph::Parameters<double>& p = c.parameters;
    CaseSettings& s = c.settings;
    const Dictionary empty = Dictionary::parse("", d.name() + ".<none>");

    s.dimension = d.getCheckOrDefault<int>(
        "dimension", 2, [](double v) { return v == 2 || v == 3; }, "2 or 3");
    p.dimension = s.dimension;
    const std::string plane = word(d, "plane", "xy", {"xy", "xz", "yz"});
    s.plane = plane == "xz" ? Plane::xz : plane == "yz" ? Plane::yz : Plane::xy;
    if (s.dimension == 3 && d.found("plane"))
    {
        failAt(d, "plane", "keyword plane is only meaningful with dimension 2");
    }
    c.axes = CaseAxes(s.dimension, s.plane);

    p.dp = d.getCheckOrDefault<double>("dp", 0.01, positive(), "> 0");
    const std::string kernel = word(d, "kernel", "WendlandC2", {"WendlandC2", "cubicSpline"});
    p.kernel = kernel == "cubicSpline" ? sph::KernelType::CubicSpline : sph::KernelType::WendlandC2;
    // h/dp: below ~1 a particle has too few neighbours, above ~3 the cost explodes.
    p.coefh = d.getCheckOrDefault<double>("coefh", 1.5, between(0.9, 3.0), "[0.9, 3]");
    const std::string cell = word(d, "cellSize", "twoH", {"twoH", "h"});
    p.cellSizeMode = cell == "h" ? sph::CellSizeMode::H : sph::CellSizeMode::TwoH;
    const std::string grad =
        word(d, "pressureGradient", "sumOverProduct", {"sumOverProduct", "monaghan"});
    p.pressureGradient = grad == "monaghan" ? sph::PressureGradientForm::Monaghan
                                            : sph::PressureGradientForm::SumOverProduct;

    const std::string scheme = word(d, "timeScheme", "symplectic", {"symplectic", "verlet"});
    p.integrator =
        scheme == "verlet" ? sph::TimeIntegrator::Verlet : sph::TimeIntegrator::Symplectic;
    p.verletEulerEvery = d.getCheckOrDefault<int>("verletEulerEvery", 40, positive(), "> 0");
    // CFL > 1 is outside the stability bound of the explicit schemes (Monaghan 1992).
    p.cfl = d.getCheckOrDefault<double>(
        "CFL", 0.2, [](double v) { return v > 0 && v <= 1; }, "(0, 1]");
    p.dtMin = d.getCheckOrDefault<double>("dtMin", 0.0, nonNegative(), ">= 0");
    p.dtFixed = d.getCheckOrDefault<double>("dtFixed", 0.0, nonNegative(), ">= 0");

    {
        const Dictionary& dd = subDictOrEmpty(d, "densityDiffusion", empty);
        dd.checkKeywords({"model", "delta"});
        const std::string m =
            word(dd, "model", "Fourtakas", {"none", "MolteniColagrossi", "Fourtakas"});
        p.diffusion = m == "none"                ? sph::DensityDiffusionModel::None
                      : m == "MolteniColagrossi" ? sph::DensityDiffusionModel::MolteniColagrossi
                                                 : sph::DensityDiffusionModel::Fourtakas;
        p.delta = dd.getCheckOrDefault<double>("delta", 0.1, between(0, 1), "[0, 1]");
    }
    {
        const Dictionary& vd = subDictOrEmpty(d, "viscosity", empty);
        vd.checkKeywords({"model", "alpha", "boundaryFactor", "Cs", "CI"});
        const std::string m =
            word(vd, "model", "artificial", {"artificial", "laminar", "laminarSPS"});
        p.viscosity = m == "laminar"      ? sph::ViscosityModel::Laminar
                      : m == "laminarSPS" ? sph::ViscosityModel::LaminarSps
                                          : sph::ViscosityModel::Artificial;
        p.alpha = vd.getCheckOrDefault<double>("alpha", 0.01, between(0, 1), "[0, 1]");
        p.viscosityBoundaryFactor =
            vd.getCheckOrDefault<double>("boundaryFactor", 1.0, nonNegative(), ">= 0");
        p.smagorinsky = vd.getCheckOrDefault<double>("Cs", 0.12, nonNegative(), ">= 0");
        p.blin = vd.getCheckOrDefault<double>("CI", 0.0066, nonNegative(), ">= 0");
    }
    {
        const Dictionary& sd = subDictOrEmpty(d, "shifting", empty);
        sd.checkKeywords(
            {"model", "A", "maxFraction", "tensileR", "tensileN", "freeSurfaceThreshold"});
        const std::string m = word(sd, "model", "none", {"none", "Lind"});
        p.shifting = m == "Lind" ? sph::ShiftingModel::Lind : sph::ShiftingModel::None;
        p.shiftingA = sd.getCheckOrDefault<double>("A", 2.0, nonNegative(), ">= 0");
        p.shiftingMaxFraction =
            sd.getCheckOrDefault<double>("maxFraction", 0.1, between(0, 1), "[0, 1]");
        p.shiftingTensileR = sd.getCheckOrDefault<double>("tensileR", 0.2, nonNegative(), ">= 0");
        p.shiftingTensileN = sd.getCheckOrDefault<double>("tensileN", 4.0, positive(), "> 0");
        p.freeSurfaceThreshold =
            sd.getCheckOrDefault<double>("freeSurfaceThreshold", 0.0, nonNegative(), ">= 0");
    }
    {
        const Dictionary& wd = subDictOrEmpty(d, "wallTreatment", empty);
        wd.checkKeywords({"model", "noSlip"});
        const std::string m = word(wd, "model", "DBC", {"DBC", "mDBC"});
        p.boundary = m == "mDBC" ? sph::BoundaryModel::Mdbc : sph::BoundaryModel::Dbc;
        p.mdbcNoSlip = wd.getOrDefault<bool>("noSlip", false) ? 1 : 0;
    }
    {
        const Dictionary& ld = subDictOrEmpty(d, "limits", empty);
        ld.checkKeywords({"rhoMinFactor", "rhoMaxFactor", "speedMax"});
        p.rhoMinFactor = ld.getCheckOrDefault<double>("rhoMinFactor", 0.7, between(0, 1), "[0, 1]");
        p.rhoMaxFactor = ld.getCheckOrDefault<double>(
            "rhoMaxFactor", 1.3, [](double v) { return v >= 1; }, ">= 1");
        p.speedMax = ld.getCheckOrDefault<double>("speedMax", 1e30, positive(), "> 0");
    }
    {
        const Dictionary& dd = subDictOrEmpty(d, "domain", empty);
        dd.checkKeywords({"min", "max", "margin", "periodic"});
        if (dd.found("min") != dd.found("max"))
        {
            failAt(dd, dd.found("min") ? "min" : "max",
                   "domain needs both min and max (or neither: the particles' bounding box)");
        }
        if (dd.found("min"))
        {
            s.domainGiven = true;
            s.domainMin = dd.get<Eigen::Vector3d>("min");
            s.domainMax = dd.get<Eigen::Vector3d>("max");
            for (int k = 0; k < 3; ++k)
            {
                const bool inPlane = c.axes.normalAxis() != k;
                if (inPlane && !(s.domainMax[k] > s.domainMin[k]))
                {
                    failAt(dd, "max", "domain max must exceed min along every axis of motion");
                }
            }
        }
        s.domainMargin = dd.getCheckOrDefault<double>("margin", 0.1, nonNegative(), ">= 0");
        const std::vector<bool> none{false, false, false};
        std::vector<std::string> per;
        if (dd.readIfPresent("periodic", per))
        {
            if (per.size() != 3)
            {
                failAt(dd, "periodic", "periodic must list 3 switches, e.g. (no no no)");
            }
            for (std::size_t k = 0; k < 3; ++k)
            {
                const Dictionary one = Dictionary::parse("v " + per[k] + ";", dd.file());
                s.periodic[k] = one.get<bool>("v");
            }
            if (s.periodic[0] || s.periodic[1] || s.periodic[2])
            {
                if (!s.domainGiven)
                {
                    failAt(dd, "periodic", "periodic axes need the domain min and max");
                }
            }
        }
    }
    {
        const Dictionary& md = subDictOrEmpty(d, "motions", empty);
        int k = 0;
        for (const std::string& name : md.keys())
        {
            if (!md.isDict(name))
            {
                failAt(md, name, "motion " + name + " must be a sub-dictionary");
            }
            if (k >= sph::maxPrescribedMotions)
            {
                failAt(md, name,
                       "at most " + std::to_string(sph::maxPrescribedMotions) + " motions");
            }
            const Dictionary& m = md.subDict(name);
            m.checkKeywords({"velocity", "tStart", "tEnd"});
            const Eigen::Vector3d u = m.getOrDefault<Eigen::Vector3d>("velocity", {0, 0, 0});
            p.motion[k].velocity = c.axes.vectorToEngine({u.x(), u.y(), u.z()});
            p.motion[k].tStart = m.getOrDefault<double>("tStart", 0.0);
            p.motion[k].tEnd = m.getOrDefault<double>("tEnd", 1e30);
            if (!(p.motion[k].tEnd > p.motion[k].tStart))
            {
                failAt(m, "tEnd", "tEnd must exceed tStart");
            }
            s.motionNames.push_back(name);
            ++k;
        }
        p.numMotions = k;
    }
    s.cloudName = d.getOrDefault<std::string>("cloud", "sph");
    if (!isValidFoamWord(s.cloudName))
    {
        failAt(d, "cloud", "cloud name '" + s.cloudName + "' is not a valid word");
    }
    s.device = word(d, "device", "cpu", {"cpu", "cuda"});
    s.doublePrecision = word(d, "precision", "single", {"single", "double"}) == "double";
    s.writeVTK = d.getOrDefault<bool>("writeVTK", true);
}

void readPhases(const Dictionary& d, SphCase& c)
{
    std::vector<std::string> names{"liquid"};
    d.readIfPresent("phases", names);
    if (names.empty())
    {
        failAt(d, "phases", "phases must name at least one phase");
    }
    std::vector<std::string> allowed = names;
    allowed.push_back("phases");
    d.checkKeywords(allowed);
    c.settings.phases.clear();
    const Dictionary empty = Dictionary::parse("", d.name() + ".<none>");
    for (const std::string& name : names)
    {
        PhaseProperties ph;
        ph.name = name;
        const Dictionary& pd = subDictOrEmpty(d, name, empty);
        pd.checkKeywords({"type", "rho0", "gamma", "c0", "coefSound", "referenceDepth", "nu"});
        // Only the liquid for now; the sediment phase of the multiphase engine adds its type here.
        ph.type = word(pd, "type", "liquid", {"liquid"});
        ph.rho0 = pd.getCheckOrDefault<double>("rho0", 1000.0, positive(), "> 0");
        ph.gamma = pd.getCheckOrDefault<double>("gamma", 7.0, positive(), "> 0");
        if (pd.found("c0") && pd.found("coefSound"))
        {
            failAt(pd, "coefSound", "give either c0 or coefSound, not both");
        }
        ph.c0 = pd.getCheckOrDefault<double>("c0", 0.0, positive(), "> 0");
        ph.coefSound = pd.getCheckOrDefault<double>("coefSound", 10.0, positive(), "> 0");
        ph.referenceDepth =
            pd.getCheckOrDefault<double>("referenceDepth", 0.0, nonNegative(), ">= 0");
        ph.nu = pd.getCheckOrDefault<double>("nu", 1e-6, nonNegative(), ">= 0");
        c.settings.phases.push_back(ph);
    }
    if (c.settings.phases.size() > 1)
    {
        failAt(d, "phases", "only one phase (the liquid) is available in this version");
    }
    const PhaseProperties& l = c.settings.liquid();
    c.parameters.rho0 = l.rho0;
    c.parameters.gamma = l.gamma;
    c.parameters.nu = l.nu;
}

void readGravity(const Dictionary& g, SphCase& c)
{
    g.checkKeywords({"dimensions", "value"});
    c.settings.gravity = g.getOrDefault<Eigen::Vector3d>("value", {0, -9.81, 0});
    if (!c.settings.gravity.allFinite())
    {
        failAt(g, "value", "gravity must be finite");
    }
    const int n = c.axes.normalAxis();
    if (n >= 0 && c.settings.gravity[n] != 0)
    {
        failAt(g, "value",
               "gravity has a component normal to the plane of motion " +
                   std::string(planeName(c.settings.plane)) + " of the 2-D case");
    }
    const Eigen::Vector3d& v = c.settings.gravity;
    c.parameters.gravity = c.axes.vectorToEngine({v.x(), v.y(), v.z()});
}

} // namespace

SphCase parseSphCase(const Dictionary& sphDict, const Dictionary& sphProperties,
                     const Dictionary& gravity)
{
    SphCase c;
    readSphDict(sphDict, c);
    readPhases(sphProperties, c);
    readGravity(gravity, c);
    return c;
}

SphCase readSphCase(const fs::path& caseDir)
{
    const fs::path files[3] = {caseDir / "system" / "sphDict",
                               caseDir / "constant" / "sphProperties", caseDir / "constant" / "g"};
    for (const fs::path& f : files)
    {
        if (!fs::exists(f) && !fs::exists(fs::path(f.string() + ".gz")))
        {
            throw FatalError("cannot find file \"" + f.string() +
                             "\" (see etc/caseDicts/annotated/ for every entry and its default)");
        }
    }
    SphCase c = parseSphCase(Dictionary::read(files[0]), Dictionary::read(files[1]),
                             Dictionary::read(files[2]));
    c.settings.caseDir = caseDir;
    c.settings.sphDictFile = files[0];
    c.settings.sphPropertiesFile = files[1];
    c.settings.gravityFile = files[2];
    return c;
}

void completeParameters(SphCase& c, const sph::ParticleSet& particles, const RunState* restart)
{
    sph::Parameters<double>& p = c.parameters;
    const CaseSettings& s = c.settings;
    const PhaseProperties& liquid = s.liquid();
    const double g = std::sqrt(p.gravity.x * p.gravity.x + p.gravity.y * p.gravity.y +
                               p.gravity.z * p.gravity.z);

    // Bounding boxes (engine coordinates) of all particles and of the fluid.
    sph::Vec3<double> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    double fluidLo = 1e300, fluidHi = -1e300;
    const sph::Vec3<double> down =
        g > 0 ? sph::Vec3<double>{p.gravity.x / g, p.gravity.y / g, p.gravity.z / g}
              : sph::Vec3<double>{0, 0, -1};
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const sph::Vec3<double>& x = particles.position[i];
        lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
        hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
        if (sph::isFluid(particles.type[i]))
        {
            const double d = -(x.x * down.x + x.y * down.y + x.z * down.z);
            fluidLo = std::min(fluidLo, d);
            fluidHi = std::max(fluidHi, d);
        }
    }

    if (restart)
    {
        p.c0 = restart->c0;
    }
    else if (liquid.c0 > 0)
    {
        p.c0 = liquid.c0;
    }
    else
    {
        double depth = liquid.referenceDepth;
        if (depth <= 0)
        {
            if (fluidHi < fluidLo)
            {
                throw FatalError("constant/sphProperties: the speed of sound of phase " +
                                 liquid.name +
                                 " needs c0 or referenceDepth: there is no fluid particle");
            }
            // The column of particle centres plus half a spacing at each end.
            depth = fluidHi - fluidLo + p.dp;
        }
        if (!(g > 0))
        {
            throw FatalError(
                "constant/sphProperties: coefSound needs gravity (constant/g is zero); "
                "give c0 for phase " +
                liquid.name);
        }
        p.c0 = liquid.coefSound * std::sqrt(g * depth);
    }

    const double support = 2 * p.coefh * p.dp;
    if (restart)
    {
        p.domainMin = {restart->domainMin[0], restart->domainMin[1], restart->domainMin[2]};
        p.domainMax = {restart->domainMax[0], restart->domainMax[1], restart->domainMax[2]};
    }
    else if (s.domainGiven)
    {
        p.domainMin = c.axes.pointToEngine({s.domainMin.x(), s.domainMin.y(), s.domainMin.z()});
        p.domainMax = c.axes.pointToEngine({s.domainMax.x(), s.domainMax.y(), s.domainMax.z()});
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const sph::Vec3<double>& x = particles.position[i];
            const bool in2 = x.x >= p.domainMin.x && x.x <= p.domainMax.x && x.z >= p.domainMin.z &&
                             x.z <= p.domainMax.z;
            const bool in =
                p.dimension == 2 ? in2 : in2 && x.y >= p.domainMin.y && x.y <= p.domainMax.y;
            if (!in)
            {
                throw FatalIOError("particle " + std::to_string(particles.id[i]) +
                                       " lies outside the domain given in system/sphDict",
                                   s.sphDictFile.string(), 0, "domain");
            }
        }
    }
    else if (particles.size() > 0)
    {
        const sph::Vec3<double> ext{hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
        const auto grow = [&](double e) { return std::max(s.domainMargin * e, support); };
        p.domainMin = {lo.x - grow(ext.x), lo.y - grow(ext.y), lo.z - grow(ext.z)};
        p.domainMax = {hi.x + grow(ext.x), hi.y + grow(ext.y), hi.z + grow(ext.z)};
    }
    if (p.dimension == 2)
    {
        p.domainMin.y = 0;
        p.domainMax.y = 0;
    }
    for (int k = 0; k < 3; ++k)
    {
        p.periodic[k] = 0;
    }
    for (int k = 0; k < 3; ++k)
    {
        if (s.periodic[std::size_t(k)])
        {
            std::array<double, 3> e{0, 0, 0};
            e[std::size_t(k)] = 1;
            const sph::Vec3<double> a = c.axes.vectorToEngine(e);
            p.periodic[a.x != 0 ? 0 : a.y != 0 ? 1 : 2] = 1;
        }
    }
    try
    {
        sph::finaliseParameters(p);
    }
    catch (const std::invalid_argument& e)
    {
        throw FatalError(std::string("system/sphDict: ") + e.what());
    }
    c.completed = true;
}

} // namespace scour::sphCase
