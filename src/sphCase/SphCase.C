#include "SphCase.H"

#include "core/FinaliseParameters.H"
#include "core/ParticleType.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "physics/MuIRheology.H"
#include "physics/SaturatedSediment.H"

#include <algorithm>
#include <cmath>
#include <sstream>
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

int CaseSettings::phaseIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < phases.size(); ++i)
    {
        if (phases[i].name == name)
        {
            return int(i);
        }
    }
    return -1;
}

namespace
{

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
        d.failAt(key, "keyword " + key + " must be a sub-dictionary { ... }");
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
                     "bodyForce",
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
        d.failAt("plane", "keyword plane is only meaningful with dimension 2");
    }
    c.axes = CaseAxes(s.dimension, s.plane);

    p.dp = d.getCheckOrDefault<double>("dp", 0.01, positive(), "> 0");
    const std::string kernel = word(d, "kernel", "WendlandC2", {"WendlandC2", "cubicSpline"});
    p.kernel = kernel == "cubicSpline" ? sph::KernelType::CubicSpline : sph::KernelType::WendlandC2;
    // h/dp: below ~1 a particle has too few neighbours, above ~3 the cost explodes.
    p.coefh = d.getCheckOrDefault<double>("coefh", 1.5, between(0.9, 3.0), "[0.9, 3]");
    const std::string cell = word(d, "cellSize", "auto", {"auto", "twoH", "h"});
    s.cellSizeAuto = cell == "auto";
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
        vd.checkKeywords({"model", "alpha", "boundaryFactor", "Cs", "CI", "sedimentPairs"});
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
        p.sedimentPairs = word(vd, "sedimentPairs", "harmonic", {"harmonic", "series"}) == "series"
                              ? sph::SedimentViscousPairs::Series
                              : sph::SedimentViscousPairs::Harmonic;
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
        wd.checkKeywords({"model", "noSlip", "ghostSystem"});
        const std::string m = word(wd, "model", "DBC", {"DBC", "mDBC"});
        p.boundary = m == "mDBC" ? sph::BoundaryModel::Mdbc : sph::BoundaryModel::Dbc;
        p.mdbcNoSlip = wd.getOrDefault<bool>("noSlip", false) ? 1 : 0;
        p.mdbcScaledSystem =
            word(wd, "ghostSystem", "dimensional", {"dimensional", "scaled"}) == "scaled" ? 1 : 0;
    }
    {
        const Dictionary& ld = subDictOrEmpty(d, "limits", empty);
        ld.checkKeywords(
            {"rhoMinFactor", "rhoMaxFactor", "speedMax", "action", "dtFloor", "lastGoodEvery"});
        p.rhoMinFactor = ld.getCheckOrDefault<double>("rhoMinFactor", 0.7, between(0, 1), "[0, 1]");
        p.rhoMaxFactor = ld.getCheckOrDefault<double>(
            "rhoMaxFactor", 1.3, [](double v) { return v >= 1; }, ">= 1");
        p.speedMax = ld.getCheckOrDefault<double>("speedMax", 1e30, positive(), "> 0");
        s.onLimit = word(ld, "action", "exclude", {"exclude", "stop"});
        s.dtFloor = ld.getCheckOrDefault<double>("dtFloor", -1.0, positive(), "> 0 s");
        s.lastGoodEvery = ld.getCheckOrDefault<int>("lastGoodEvery", 0, positive(), ">= 1 steps");
    }
    {
        const Dictionary& dd = subDictOrEmpty(d, "domain", empty);
        dd.checkKeywords({"min", "max", "margin", "periodic"});
        s.domainLine = dd.empty() ? 0 : dd.startLine();
        if (dd.found("min") != dd.found("max"))
        {
            dd.failAt(dd.found("min") ? "min" : "max",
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
                    dd.failAt("max", "domain max must exceed min along every axis of motion");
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
                dd.failAt("periodic", "periodic must list 3 switches, e.g. (no no no)");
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
                    dd.failAt("periodic", "periodic axes need the domain min and max");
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
                md.failAt(name, "motion " + name + " must be a sub-dictionary");
            }
            if (k >= sph::maxPrescribedMotions)
            {
                md.failAt(name,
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
                m.failAt("tEnd", "tEnd must exceed tStart");
            }
            s.motionNames.push_back(name);
            ++k;
        }
        p.numMotions = k;
    }
    {
        // A constant acceleration of the fluid beside gravity (the engine's bodyForce): the
        // pressure gradient -dp/dx / rho that drives a periodic channel (Morris et al. 1997),
        // which gravity cannot stand for without a hydrostatic initial state along the period.
        const Eigen::Vector3d f = d.getOrDefault<Eigen::Vector3d>("bodyForce", {0, 0, 0});
        if (!f.allFinite())
        {
            d.failAt("bodyForce", "bodyForce must be finite");
        }
        const int n = c.axes.normalAxis();
        if (n >= 0 && f[n] != 0)
        {
            d.failAt("bodyForce", "bodyForce has a component normal to the plane of motion " +
                                      std::string(planeName(s.plane)) + " of the 2-D case");
        }
        p.bodyForce = c.axes.vectorToEngine({f.x(), f.y(), f.z()});
    }
    s.cloudName = d.getOrDefault<std::string>("cloud", "sph");
    if (!isValidFoamWord(s.cloudName))
    {
        d.failAt("cloud", "cloud name '" + s.cloudName + "' is not a valid word");
    }
    applyDevice(c, word(d, "device", "cpu", {"cpu", "cuda"}));
    s.doublePrecision = word(d, "precision", "single", {"single", "double"}) == "double";
    s.writeVTK = d.getOrDefault<bool>("writeVTK", true);
}

std::string number(double v)
{
    std::ostringstream os;
    os << v;
    return os.str();
}

// An open interval check (lo, hi) for getCheckOrDefault.
auto openInterval(double lo, double hi)
{
    return [lo, hi](double v) { return v > lo && v < hi; };
}

// The speed of sound of a phase: c0, or coefSound with referenceDepth; a sediment phase with
// neither follows the liquid's c0.
void readSoundSpeed(const Dictionary& pd, PhaseProperties& ph)
{
    if (pd.found("c0") && pd.found("coefSound"))
    {
        pd.failAt("coefSound", "give either c0 or coefSound, not both");
    }
    ph.c0 = pd.getCheckOrDefault<double>("c0", 0.0, positive(), "> 0");
    ph.coefSound = pd.getCheckOrDefault<double>("coefSound", 10.0, positive(), "> 0");
    ph.referenceDepth = pd.getCheckOrDefault<double>("referenceDepth", 0.0, nonNegative(), ">= 0");
    ph.followLiquidC0 = ph.type == "sediment" && !pd.found("c0") && !pd.found("coefSound");
    if (ph.followLiquidC0 && pd.found("referenceDepth"))
    {
        pd.failAt("referenceDepth",
                  "referenceDepth of a sediment phase needs coefSound (without c0 or coefSound the "
                  "sediment takes the speed of sound of the liquid)");
    }
}

// The sediment entries (etc/caseDicts/annotated/sphProperties), rho0 left to the caller (it
// needs the pore water's density).
void readSediment(const Dictionary& pd, PhaseProperties& ph, const Dictionary& empty)
{
    // The porosity of a granular bed: 0 (no pores) and 1 (no grains) are not sediments.
    ph.porosity = pd.getCheckOrDefault<double>("porosity", 0.4, openInterval(0, 1), "(0, 1)");
    // Drucker-Prager with phi in degrees: tan(phi) is unbounded at 90; phi = 0 is a purely
    // cohesive (Bingham) material whose yield stress is the cohesion (k_c = c).
    ph.frictionAngle = pd.getCheckOrDefault<double>(
        "frictionAngle", 30.0, [](double v) { return v >= 0 && v < 90; }, "[0, 90) degrees");
    ph.cohesion = pd.getCheckOrDefault<double>("cohesion", 0.0, nonNegative(), ">= 0 Pa");
    // The match of the Drucker-Prager cone to Mohr-Coulomb (physics/DruckerPragerYield.H).
    ph.yieldMatch = word(pd, "yieldMatch", "shearPlane", {"shearPlane", "planeStrain"});
    // Unyielded sediment keeps its position (a bed on a fixed bottom), or moves as a rigid plug
    // (a viscoplastic fluid in a channel): PhaseParameters::holdUnyielded.
    ph.holdUnyielded = pd.getOrDefault<bool>("holdUnyielded", true);
    // Coulomb friction of cohesionless sediment on the base (physics/WallFriction.H).
    ph.wallFriction = word(pd, "wallFriction", "viscous", {"viscous", "coulomb", "staticCoulomb"});
    // The artificial viscosity coefficient of the pairs with this sediment's particles
    // (physics/SedimentArtificialViscosity.H); not given: sphDict's alpha.
    ph.artificialViscosity =
        pd.getCheckOrDefault<double>("artificialViscosity", -1.0, nonNegative(), ">= 0");
    ph.wallArtificialViscosity =
        pd.getCheckOrDefault<double>("wallArtificialViscosity", -1.0, nonNegative(), ">= 0");
    // On a Coulomb base, the wall pairs' artificial viscosity along the base's normal only (the
    // impact damping; physics/BaseImpactDamping.H).
    ph.baseImpactDamping = pd.getOrDefault<bool>("baseImpactDamping", false);
    ph.permeability = pd.getCheckOrDefault<double>("permeability", 0.0, nonNegative(), ">= 0 m/s");
    {
        const Dictionary& rd = subDictOrEmpty(pd, "rheology", empty);
        const std::string m =
            word(rd, "model", "HBP", {"HBP", "HerschelBulkleyPapanastasiou", "Bingham", "muI"});
        ph.rheology = m == "Bingham" || m == "muI" ? m : "HBP";
        // The keywords of the other laws are refused rather than ignored (SedimentRheology.H:
        // Bingham has no power index nor regularisation; MuIRheology.H: mu(I) has no
        // consistency, only its friction law and the cap).
        const std::vector<std::string> hbpOnly{"m", "n"},
            muIOnly{"muS", "mu2", "I0", "grainDiameter", "grainDensity"};
        std::vector<std::string> unused = ph.rheology == "HBP" ? muIOnly : hbpOnly;
        if (ph.rheology == "Bingham")
        {
            unused.insert(unused.end(), muIOnly.begin(), muIOnly.end());
        }
        if (ph.rheology == "muI")
        {
            unused.push_back("mu");
        }
        for (const std::string& key : unused)
        {
            if (rd.found(key))
            {
                rd.failAt(key,
                          "keyword " + key + " is not used by the " + ph.rheology + " rheology");
            }
        }
        rd.checkKeywords({"model", "m", "n", "mu", "muMax", "muS", "mu2", "I0", "grainDiameter",
                          "grainDensity"});
        ph.papanastasiouM = rd.getCheckOrDefault<double>("m", 100.0, positive(), "> 0 s");
        ph.powerIndex = rd.getCheckOrDefault<double>("n", 1.0, positive(), "> 0");
        ph.consistency = rd.getCheckOrDefault<double>("mu", 0.0, nonNegative(), ">= 0 Pa s^n");
        if (ph.rheology == "muI")
        {
            // mu(I) is the friction of the plane of shear: the cone of the shearPlane match.
            if (ph.yieldMatch != "shearPlane")
            {
                pd.failAt("yieldMatch", "the muI rheology needs yieldMatch shearPlane (mu_s is the "
                                        "friction coefficient of the plane of shear)");
            }
            // The defaults: Jop, Forterre & Pouliquen (2006), glass beads (MuIRheology.H); mu_s
            // from the friction angle, mu_2 with their increment tan(32.76) - tan(20.9).
            const double staticDefault = std::tan(ph.frictionAngle * std::acos(-1.0) / 180);
            ph.muS = rd.getCheckOrDefault<double>("muS", staticDefault, positive(), "> 0");
            ph.mu2 = rd.getCheckOrDefault<double>(
                "mu2", ph.muS + sph::muIDefaultFrictionIncrement(),
                [&](double v) { return v >= ph.muS; }, ">= muS (" + number(ph.muS) + ")");
            ph.muI0 = rd.getCheckOrDefault<double>("I0", 0.279, positive(), "> 0");
            ph.grainDiameter =
                rd.getCheckOrDefault<double>("grainDiameter", 0.5e-3, positive(), "> 0 m");
            ph.muIGrainDensity =
                rd.getCheckOrDefault<double>("grainDensity", 0.0, positive(), "> 0 kg/m^3");
        }
        ph.muMax = rd.getCheckOrDefault<double>("muMax", 1000.0, positive(), "> 0 Pa s");
    }
    {
        const Dictionary& sd = subDictOrEmpty(pd, "suspension", empty);
        sd.checkKeywords({"model", "cvMax"});
        ph.suspension = word(sd, "model", "none", {"none", "Vand"});
        // Vand's law holds for dilute suspensions; c_v = 1 is the packed bed itself.
        ph.cvMax = sd.getCheckOrDefault<double>("cvMax", 0.3, openInterval(0, 1), "(0, 1)");
    }
}

void readPhases(const Dictionary& d, SphCase& c)
{
    std::vector<std::string> names{"liquid"};
    d.readIfPresent("phases", names);
    if (const Entry* e = d.findEntry("phases"))
    {
        c.settings.phasesLine = e->line();
    }
    if (names.empty())
    {
        d.failAt("phases", "phases must name at least one phase");
    }
    if (names.size() > std::size_t(sph::maxPhases))
    {
        d.failAt("phases", "phases names " + std::to_string(names.size()) + " phases: at most " +
                               std::to_string(sph::maxPhases) + " (the engine's maxPhases)");
    }
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        if (names[i] == "phases" || names[i] == "porePressure")
        {
            d.failAt("phases", "phase name " + names[i] + " is a keyword of sphProperties");
        }
        for (std::size_t j = 0; j < i; ++j)
        {
            if (names[i] == names[j])
            {
                d.failAt("phases", "phase " + names[i] + " is listed twice");
            }
        }
    }
    std::vector<std::string> allowed = names;
    allowed.push_back("phases");
    allowed.push_back("porePressure");
    d.checkKeywords(allowed);
    CaseSettings& s = c.settings;
    s.porePressure = word(d, "porePressure", "hydrostatic", {"hydrostatic", "equationOfState"});
    s.phases.clear();
    const Dictionary empty = Dictionary::parse("", d.name() + ".<none>");
    const std::vector<std::string> liquidKeys{"type",      "rho0",           "gamma", "c0",
                                              "coefSound", "referenceDepth", "nu"};
    const std::vector<std::string> sedimentKeys{"type",
                                                "rho0",
                                                "grainDensity",
                                                "porosity",
                                                "gamma",
                                                "c0",
                                                "coefSound",
                                                "referenceDepth",
                                                "frictionAngle",
                                                "cohesion",
                                                "rheology",
                                                "permeability",
                                                "suspension",
                                                "yieldMatch",
                                                "holdUnyielded",
                                                "wallFriction",
                                                "artificialViscosity",
                                                "wallArtificialViscosity",
                                                "baseImpactDamping"};
    std::vector<const Dictionary*> dicts;
    for (const std::string& name : names)
    {
        PhaseProperties ph;
        ph.name = name;
        const Dictionary& pd = subDictOrEmpty(d, name, empty);
        dicts.push_back(&pd);
        ph.type = word(pd, "type", "liquid", {"liquid", "sediment"});
        pd.checkKeywords(ph.type == "liquid" ? liquidKeys : sedimentKeys);
        ph.gamma = pd.getCheckOrDefault<double>("gamma", 7.0, positive(), "> 0");
        readSoundSpeed(pd, ph);
        if (ph.type == "liquid")
        {
            ph.rho0 = pd.getCheckOrDefault<double>("rho0", 1000.0, positive(), "> 0");
            ph.nu = pd.getCheckOrDefault<double>("nu", 1e-6, nonNegative(), ">= 0");
        }
        else
        {
            readSediment(pd, ph, empty);
        }
        s.phases.push_back(ph);
    }
    // Phase 0 is the reference of the wall particles (core/Parameters.H: walls use the equation
    // of state of phase 0), and a wall at the sediment's density would push the water away.
    if (s.phases.front().type != "liquid")
    {
        d.failAt("phases",
                 "the first phase (" + names.front() +
                     ") must be of type liquid: the wall particles take the equation of state of "
                     "the first phase");
    }
    const PhaseProperties& water = s.liquid();
    for (std::size_t k = 0; k < s.phases.size(); ++k)
    {
        PhaseProperties& ph = s.phases[k];
        if (ph.type != "sediment")
        {
            continue;
        }
        const Dictionary& pd = *dicts[k];
        // rho0 or grainDensity, not both: a given rho0 is the saturated density, and a second
        // way to state it could only agree by accident of rounding.
        if (pd.found("rho0") && pd.found("grainDensity"))
        {
            pd.failAt("grainDensity",
                      "give either rho0 (the saturated density) or grainDensity (with porosity), "
                      "not both");
        }
        // The sediment must be heavier than its pore water, or it would float (negative
        // skeleton pressure everywhere).
        const std::string heavier =
            "> " + number(water.rho0) + " (the rho0 of " + water.name + ", the pore water)";
        if (pd.found("rho0"))
        {
            ph.rho0 = pd.getCheck<double>(
                "rho0", [&](double v) { return v > water.rho0; }, heavier);
            ph.grainDensity = 0;
        }
        else
        {
            ph.grainDensity = pd.getCheckOrDefault<double>(
                "grainDensity", 2650.0, [&](double v) { return v > water.rho0; }, heavier);
            ph.rho0 = sph::saturatedDensity(ph.porosity, water.rho0, ph.grainDensity);
        }
        // The inertial number of mu(I) needs the grain density: the phase's, or the rheology's
        // own where the phase gives rho0.
        if (ph.rheology == "muI" && ph.muIGrainDensity == 0)
        {
            if (ph.grainDensity == 0)
            {
                subDictOrEmpty(pd, "rheology", empty)
                    .failAt("model", "the muI rheology needs the grain density rho_s of its "
                                     "inertial number: give grainDensity in rheology (the phase "
                                     "gives rho0, not grainDensity)");
            }
            ph.muIGrainDensity = ph.grainDensity;
        }
    }

    sph::Parameters<double>& p = c.parameters;
    p.rho0 = s.phases.front().rho0;
    p.gamma = s.phases.front().gamma;
    p.nu = water.nu;
    p.porePressure = s.porePressure == "equationOfState" ? sph::PorePressureModel::EquationOfState
                                                         : sph::PorePressureModel::Hydrostatic;
    p.numPhases = int(s.phases.size());
    const double degree = std::acos(-1.0) / 180;
    for (std::size_t k = 0; k < s.phases.size(); ++k)
    {
        const PhaseProperties& ph = s.phases[k];
        sph::PhaseParameters<double>& e = p.phase[k];
        e = sph::PhaseParameters<double>{};
        e.rho0 = ph.rho0;
        e.gamma = ph.gamma;
        e.c0 = 0; // completeParameters
        if (ph.type == "liquid")
        {
            e.kind = sph::PhaseKind::Liquid;
            e.nu = ph.nu;
            continue;
        }
        e.kind = sph::PhaseKind::Sediment;
        e.nu = water.nu;
        e.porosity = ph.porosity;
        e.grainDensity = ph.grainDensity;
        e.frictionAngle = ph.frictionAngle * degree;
        e.cohesion = ph.cohesion;
        e.holdUnyielded = ph.holdUnyielded ? 1 : 0;
        e.artificialAlpha = ph.artificialViscosity;
        e.wallArtificialAlpha = ph.wallArtificialViscosity;
        e.baseImpactDamping = ph.baseImpactDamping ? 1 : 0;
        e.yieldMatch = ph.yieldMatch == "planeStrain" ? sph::YieldMatch::PlaneStrain
                                                      : sph::YieldMatch::ShearPlane;
        e.wallFriction = ph.wallFriction == "coulomb" ? sph::WallFrictionModel::Coulomb
                         : ph.wallFriction == "staticCoulomb"
                             ? sph::WallFrictionModel::StaticCoulomb
                             : sph::WallFrictionModel::Viscous;
        e.rheology = ph.rheology == "Bingham" ? sph::RheologyModel::Bingham
                     : ph.rheology == "muI"   ? sph::RheologyModel::MuI
                                              : sph::RheologyModel::HerschelBulkleyPapanastasiou;
        e.muS = ph.muS;
        e.mu2 = ph.mu2;
        e.muI0 = ph.muI0;
        e.muIGrainDiameter = ph.grainDiameter;
        e.muIGrainDensity = ph.muIGrainDensity;
        e.consistency = ph.consistency;
        e.powerIndex = ph.powerIndex;
        e.papanastasiouM = ph.papanastasiouM;
        e.muMax = ph.muMax;
        e.permeability = ph.permeability;
        e.suspension =
            ph.suspension == "Vand" ? sph::SuspensionModel::Vand : sph::SuspensionModel::None;
        e.cvMax = ph.cvMax;
    }
}

void readGravity(const Dictionary& g, SphCase& c)
{
    g.checkKeywords({"dimensions", "value"});
    c.settings.gravity = g.getOrDefault<Eigen::Vector3d>("value", {0, -9.81, 0});
    if (!c.settings.gravity.allFinite())
    {
        g.failAt("value", "gravity must be finite");
    }
    const int n = c.axes.normalAxis();
    if (n >= 0 && c.settings.gravity[n] != 0)
    {
        g.failAt("value", "gravity has a component normal to the plane of motion " +
                              std::string(planeName(c.settings.plane)) + " of the 2-D case");
    }
    const Eigen::Vector3d& v = c.settings.gravity;
    c.parameters.gravity = c.axes.vectorToEngine({v.x(), v.y(), v.z()});
}

// The kernel support 2h against the domain: along every axis of motion the domain must be
// longer than one support, and a periodic axis at least three neighbour cells long (the cell
// grid's minimum image, neighbours/CellGrid.C).  Named in case axes, at the domain entry.
void checkSupportFitsDomain(const SphCase& c)
{
    const sph::Parameters<double>& p = c.parameters;
    const CaseSettings& s = c.settings;
    const int range = p.cellSizeMode == sph::CellSizeMode::H ? 2 : 1;
    for (int k = 0; k < 3; ++k)
    {
        if (p.dimension == 2 && k == 1)
        {
            continue;
        }
        const double lo = k == 0 ? p.domainMin.x : k == 1 ? p.domainMin.y : p.domainMin.z;
        const double hi = k == 0 ? p.domainMax.x : k == 1 ? p.domainMax.y : p.domainMax.z;
        const sph::Vec3<double> e{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
        const std::array<double, 3> a = c.axes.vectorToCase(e);
        const char axis = a[0] != 0 ? 'x' : a[1] != 0 ? 'y' : 'z';
        const double length = hi - lo;
        const double needed = p.periodic[k] ? double(2 * range + 1) * p.support / range : p.support;
        if (!(length >= needed))
        {
            std::ostringstream os;
            os << "the kernel support 2h = " << p.support << " m (2 coefh dp, coefh " << p.coefh
               << ", dp " << p.dp << ") does not fit the domain: it is " << length
               << " m long along " << axis << ", and "
               << (p.periodic[k] ? "a periodic axis needs at least " + number(needed) +
                                       " m (the neighbour search wraps over whole cells)"
                                 : "the support must not exceed it")
               << "; lower dp or coefh, or enlarge the domain";
            throw FatalIOError(os.str(), s.sphDictFile.string(), s.domainLine, "domain");
        }
    }
}

// Verlet's velocity update v(n+1) = v(n-1) + 2 dt a(n) is the leapfrog scheme, which amplifies a
// viscous (diffusive) acceleration at every step whatever dt (its roots for dv/dt = -lambda v have
// |z| > 1 for lambda > 0); the Euler step every verletEulerEvery steps resets it often enough for
// water's artificial viscosity, not for a sediment's apparent viscosity near muMax. Measured on
// tutorials/erodibleDamBreak2D: Verlet's time step falls to a third within 150 steps and sand
// particles are excluded from 0.014 s on (dp 2 cm; 820 excluded by 1 s at 1 cm), symplectic none.
void refuseVerletWithSediment(const Dictionary& sphDict, const SphCase& c)
{
    if (c.parameters.integrator != sph::TimeIntegrator::Verlet)
    {
        return;
    }
    for (const PhaseProperties& ph : c.settings.phases)
    {
        if (ph.type == "sediment")
        {
            sphDict.failAt("timeScheme",
                           "timeScheme verlet with the sediment phase " + ph.name +
                               ": Verlet's leapfrog velocity update amplifies the sediment's "
                               "viscous stress at every step (the run loses particles within "
                               "tens of steps); use timeScheme symplectic");
        }
    }
}

} // namespace

sph::CellSizeMode autoCellSize(const std::string& device)
{
    // The same pairs either way; which walk is faster differs.  The CPU's walk skips the cells
    // beyond the support and filters candidates in SIMD batches, so 27 cells of 2h beat 125 of
    // h there (106.5 against 116.8 ms a step, docs/performance.md, session 15); a GPU warp pays
    // for every candidate of its lanes' union, about 420 of them with cells of h against 730
    // with cells of 2h at coefh 1.5 (modelled -9% single phase, -15% with the sediment,
    // bench/warpIssueModel, session 15; cells of h are also what the GPU benchmarks measured
    // at coefh 2).  Not yet measured on a GPU at coefh 1.5 (docs/performance.md, session 16).
    return device == "cuda" ? sph::CellSizeMode::H : sph::CellSizeMode::TwoH;
}

void applyDevice(SphCase& c, const std::string& device)
{
    c.settings.device = device;
    if (c.settings.cellSizeAuto)
    {
        c.parameters.cellSizeMode = autoCellSize(device);
    }
}

SphCase parseSphCase(const Dictionary& sphDict, const Dictionary& sphProperties,
                     const Dictionary& gravity)
{
    SphCase c;
    readSphDict(sphDict, c);
    readPhases(sphProperties, c);
    readGravity(gravity, c);
    refuseVerletWithSediment(sphDict, c);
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

    // The speed of sound of every phase (sphProperties: c0, or coefSound sqrt(|g| H) with H the
    // phase's referenceDepth or the depth of the fluid, or, for a sediment without either, the
    // c0 of the liquid).  A restart keeps phase 0's c0 (RunState); the fluid depth H is then
    // recovered from it when phase 0 used it, so that the other phases get theirs back (to
    // round-off); otherwise a phase that needs H takes it from the restart's particles.
    const auto needsFluidDepth = [](const PhaseProperties& ph)
    { return !ph.followLiquidC0 && ph.c0 <= 0 && ph.referenceDepth <= 0; };
    double fluidDepth = -1;
    const PhaseProperties& first = s.phases.front();
    if (restart && needsFluidDepth(first) && g > 0)
    {
        const double r = restart->c0 / first.coefSound;
        fluidDepth = r * r / g;
    }
    const auto depthOf = [&](const PhaseProperties& ph)
    {
        if (ph.referenceDepth > 0)
        {
            return ph.referenceDepth;
        }
        if (fluidDepth < 0)
        {
            if (fluidHi < fluidLo)
            {
                throw FatalError("constant/sphProperties: the speed of sound of phase " + ph.name +
                                 " needs c0 or referenceDepth: there is no fluid particle");
            }
            // The column of particle centres plus half a spacing at each end.
            fluidDepth = fluidHi - fluidLo + p.dp;
        }
        return fluidDepth;
    };
    std::vector<double> c0(s.phases.size(), 0.0);
    for (std::size_t k = 0; k < s.phases.size(); ++k)
    {
        const PhaseProperties& ph = s.phases[k];
        if (ph.followLiquidC0)
        {
            continue;
        }
        if (k == 0 && restart)
        {
            c0[k] = restart->c0;
        }
        else if (ph.c0 > 0)
        {
            c0[k] = ph.c0;
        }
        else
        {
            if (!(g > 0))
            {
                throw FatalError(
                    "constant/sphProperties: coefSound needs gravity (constant/g is zero); "
                    "give c0 for phase " +
                    ph.name);
            }
            c0[k] = ph.coefSound * std::sqrt(g * depthOf(ph));
        }
    }
    const int liquidIndex = s.phaseIndex(liquid.name);
    for (std::size_t k = 0; k < s.phases.size(); ++k)
    {
        if (s.phases[k].followLiquidC0)
        {
            c0[k] = c0[std::size_t(liquidIndex)];
        }
        p.phase[k].c0 = c0[k];
    }
    p.c0 = c0[0];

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
                const std::array<double, 3> xc = c.axes.pointToCase(x);
                std::ostringstream os;
                os << "particle " << particles.id[i] << " at (" << xc[0] << ' ' << xc[1] << ' '
                   << xc[2] << ") lies outside the domain given in dictionary \""
                   << s.sphDictFile.string() << "\" (min (" << s.domainMin.transpose() << "), max ("
                   << s.domainMax.transpose()
                   << ")): the region or wall that made it is not inside the domain";
                throw FatalIOError(os.str(), s.sphDictFile.string(), s.domainLine, "domain");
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
    if (s.domainGiven && !restart)
    {
        // (The default domain is the particles' box grown by at least one support.)
        checkSupportFitsDomain(c);
    }
    c.completed = true;
}

} // namespace scour::sphCase
