#include "ParticlesSpec.H"

#include "DictionaryList.H"
#include "ShapeFactory.H"

#include "SphCase.H"
#include "core/ParticleType.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "shapes/BoxShape.H"
#include "shapes/CylinderShape.H"
#include "shapes/SphereShape.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace scour::particles
{

namespace
{

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

[[noreturn]] void failAt(const Dictionary& d, const std::string& key, const std::string& message)
{
    const Entry* e = d.findEntry(key);
    throw FatalIOError(message, e ? e->file() : d.file(), e ? e->line() : d.startLine(), key);
}

std::string phaseList(const sphCase::SphCase& c)
{
    std::string s;
    for (const auto& p : c.settings.phases)
    {
        s += (s.empty() ? "" : " ") + p.name;
    }
    return s;
}

int phaseIndex(const sphCase::SphCase& c, const std::string& name)
{
    return c.settings.phaseIndex(name);
}

// The first phase of the given type, -1 when there is none.
int firstPhaseOfType(const sphCase::SphCase& c, const std::string& type)
{
    for (std::size_t i = 0; i < c.settings.phases.size(); ++i)
    {
        if (c.settings.phases[i].type == type)
        {
            return int(i);
        }
    }
    return -1;
}

std::uint32_t wallTypeCode(const Dictionary& d, const sphCase::SphCase& c)
{
    std::string motion;
    if (!d.readIfPresent("motion", motion))
    {
        return sph::kindFixedBoundary;
    }
    const auto& names = c.settings.motionNames;
    const auto it = std::find(names.begin(), names.end(), motion);
    if (it == names.end())
    {
        std::string valid;
        for (const auto& n : names)
        {
            valid += (valid.empty() ? "" : " ") + n;
        }
        failAt(d, "motion",
               "motion " + motion + " is not defined in the motions of system/sphDict (defined: (" +
                   valid + "))");
    }
    return sph::movingBoundaryCode(std::uint32_t(it - names.begin()));
}

RegionSpec readRegion(const NamedDictionary& item, const std::filesystem::path& caseDir,
                      const sphCase::SphCase& c, std::string& log)
{
    const Dictionary& d = item.dict;
    const std::string type = shapeType(d);
    d.checkKeywords(joined({"type", "phase", "velocity"}, shapeKeywords(type)));
    RegionSpec r;
    r.name = item.name;
    r.file = d.file();
    r.line = d.startLine();
    r.shape = makeShape(d, caseDir, log);
    // Default: the first liquid phase (sphCase makes it the first phase).
    const std::string phase = d.getOrDefault<std::string>(
        "phase", c.settings.phases[std::size_t(firstPhaseOfType(c, "liquid"))].name);
    r.phase = phaseIndex(c, phase);
    if (r.phase < 0)
    {
        failAt(d, "phase",
               "phase " + phase + " is not one of the phases (" + phaseList(c) +
                   ") of constant/sphProperties");
    }
    r.velocity = d.getOrDefault<Eigen::Vector3d>("velocity", Eigen::Vector3d::Zero());
    return r;
}

WallSpec readWall(const NamedDictionary& item, const std::filesystem::path& caseDir,
                  const sphCase::SphCase& c, int defaultLayers, std::string& log)
{
    const Dictionary& d = item.dict;
    WallSpec w;
    w.name = item.name;
    w.file = d.file();
    w.line = d.startLine();
    w.type = d.get<std::string>("type");
    w.layers = d.getCheckOrDefault<int>(
        "layers", defaultLayers, [](int n) { return n >= 1 && n <= 100; }, "1 to 100");
    if (w.type == "polyMeshPatches")
    {
        d.checkKeywords({"type", "patches", "layers", "motion"});
        w.patches = d.getOrDefault<std::vector<std::string>>("patches", {});
    }
    else
    {
        const std::vector<std::string>& types = shapeTypes();
        if (std::find(types.begin(), types.end(), w.type) == types.end())
        {
            failAt(d, "type",
                   "wall type " + w.type +
                       " is not polyMeshPatches, box, cylinder, sphere, halfSpace, "
                       "extrudedPolygon, stl or obj");
        }
        d.checkKeywords(joined({"type", "layers", "motion", "fluidSide"}, shapeKeywords(w.type)));
        const std::string side = d.getCheckOrDefault<std::string>(
            "fluidSide", "outside", oneOf({"inside", "outside"}), "inside or outside");
        w.fluidInside = side == "inside";
        w.shape = makeShape(d, caseDir, log);
    }
    w.typeCode = wallTypeCode(d, c);
    return w;
}

// setFields' topoSet sources that select by position (boxToCell, cylinderToCell,
// sphereToCell), with the phase from "alpha.<phase> 1" and the velocity from "U (...)".
void readSetFields(const std::filesystem::path& caseDir, const Dictionary& particlesDict,
                   const sphCase::SphCase& c, ParticlesSpec& spec)
{
    const Dictionary sf = Dictionary::read(caseDir / "system" / "setFieldsDict");
    const Dictionary* phaseMap = particlesDict.findDict("setFieldsPhases");
    // The phase a phase-fraction field fills: setFieldsPhases { <field> <phase>; } first; else
    // alpha.<name> fills the phase called <name>; else interFoam's alpha.water fills the first
    // liquid phase and alpha.sediment the first sediment phase (whatever their names).  Other
    // fields (U, p_rgh, T...) fill nothing.
    auto phaseOfField = [&](const std::string& field, const Token& at) -> int
    {
        std::string phase;
        int index = -1;
        if (phaseMap && phaseMap->readIfPresent(field, phase))
        {
            index = phaseIndex(c, phase);
        }
        else if (field.rfind("alpha.", 0) == 0)
        {
            phase = field.substr(6);
            index = phaseIndex(c, phase);
            if (index < 0 && (phase == "water" || phase == "sediment"))
            {
                index = firstPhaseOfType(c, phase == "water" ? "liquid" : "sediment");
            }
        }
        else
        {
            return -1;
        }
        if (index < 0)
        {
            throw FatalIOError("field " + field + " of setFieldsDict maps to phase " + phase +
                                   ", which is not one of the phases (" + phaseList(c) +
                                   ") of constant/sphProperties; map it with setFieldsPhases { " +
                                   field + " <phase>; } in system/particlesDict",
                               at.file(), at.line(), field);
        }
        return index;
    };

    const std::vector<NamedDictionary> regions = readDictionaryList(sf, "regions");
    for (std::size_t k = 0; k < regions.size(); ++k)
    {
        const NamedDictionary& item = regions[k];
        const Dictionary& d = item.dict;
        RegionSpec r;
        r.name = "setFieldsDict " + item.name + " " + std::to_string(k);
        r.file = d.file();
        r.line = d.startLine();
        const auto guardShape = [&](const std::string& key, auto make)
        {
            try
            {
                r.shape = make();
            }
            catch (const FatalIOError&)
            {
                throw;
            }
            catch (const FatalError& e)
            {
                failAt(d, key, e.message());
            }
        };
        if (item.name == "boxToCell")
        {
            d.checkKeywords({"box", "fieldValues"});
            const std::vector<Token>& t = d.tokens("box");
            // "box (x y z) (x y z)": two vectors.
            std::vector<double> v;
            for (const Token& tok : t)
            {
                if (tok.isNumber())
                {
                    v.push_back(tok.number());
                }
            }
            if (v.size() != 6)
            {
                failAt(d, "box", "box needs two points (min) (max)");
            }
            guardShape("box",
                       [&]
                       {
                           return std::make_unique<geometry::BoxShape>(
                               geometry::Point(v[0], v[1], v[2]),
                               geometry::Point(v[3], v[4], v[5]));
                       });
        }
        else if (item.name == "cylinderToCell")
        {
            d.checkKeywords({"p1", "p2", "radius", "fieldValues"});
            const Eigen::Vector3d p1 = d.get<Eigen::Vector3d>("p1");
            const Eigen::Vector3d p2 = d.get<Eigen::Vector3d>("p2");
            const double radius = d.getCheck<double>("radius", positive(), "> 0");
            guardShape("p2",
                       [&] { return std::make_unique<geometry::CylinderShape>(p1, p2, radius); });
        }
        else if (item.name == "sphereToCell")
        {
            // v1912 names the centre "origin"; older versions "centre".
            d.checkKeywords({"origin", "centre", "radius", "fieldValues"});
            const Eigen::Vector3d centre = d.found("origin") ? d.get<Eigen::Vector3d>("origin")
                                                             : d.get<Eigen::Vector3d>("centre");
            const double radius = d.getCheck<double>("radius", positive(), "> 0");
            guardShape("radius",
                       [&] { return std::make_unique<geometry::SphereShape>(centre, radius); });
        }
        else
        {
            throw FatalIOError("setFieldsDict region " + item.name +
                                   " is not supported by sphCreateParticles (boxToCell, "
                                   "cylinderToCell and sphereToCell are)",
                               d.file(), d.startLine(), item.name);
        }
        // fieldValues ( volScalarFieldValue alpha.water 1  volVectorFieldValue U (0 0 0) ... )
        const std::vector<Token>& fv = d.tokens("fieldValues");
        r.phase = -1;
        for (std::size_t i = 0; i + 2 < fv.size(); ++i)
        {
            if (fv[i].isWord() && fv[i].text() == "volScalarFieldValue" && fv[i + 2].isNumber())
            {
                const int ph = phaseOfField(fv[i + 1].text(), fv[i + 1]);
                const double alpha = fv[i + 2].number();
                if (ph < 0)
                {
                    continue;
                }
                if (alpha != 0 && alpha != 1)
                {
                    throw FatalIOError("field " + fv[i + 1].text() + " is set to " +
                                           fv[i + 2].toString() +
                                           ": particles need a phase fraction of 0 or 1",
                                       fv[i + 2].file(), fv[i + 2].line(), fv[i + 1].text());
                }
                if (alpha == 1)
                {
                    if (r.phase >= 0 && r.phase != ph)
                    {
                        throw FatalIOError("setFieldsDict region " + item.name +
                                               " sets the fractions of two phases (" +
                                               c.settings.phases[std::size_t(r.phase)].name + ", " +
                                               c.settings.phases[std::size_t(ph)].name +
                                               ") to 1: a particle has one phase",
                                           fv[i + 1].file(), fv[i + 1].line(), fv[i + 1].text());
                    }
                    r.phase = ph;
                }
            }
            else if (fv[i].isWord() && fv[i].text() == "volVectorFieldValue" &&
                     fv[i + 1].text() == "U" && i + 5 < fv.size() && fv[i + 2].isPunctuation('('))
            {
                r.velocity = {fv[i + 3].number(), fv[i + 4].number(), fv[i + 5].number()};
            }
        }
        if (r.phase < 0)
        {
            spec.log += "    setFieldsDict " + item.name + " (line " +
                        std::to_string(d.startLine()) +
                        ") sets no phase fraction to 1: no particles from it\n";
            continue;
        }
        spec.regions.push_back(std::move(r));
    }
}

} // namespace

ParticlesSpec readParticlesSpec(const std::filesystem::path& caseDir, const sphCase::SphCase& c)
{
    ParticlesSpec spec;
    spec.file = caseDir / "system" / "particlesDict";
    const Dictionary d = Dictionary::read(spec.file);
    spec.line = d.startLine();
    d.checkKeywords({"dp", "layers", "domain", "regions", "walls", "setFields", "setFieldsPhases"});

    spec.dp = c.parameters.dp;
    if (d.found("dp"))
    {
        const double dp = d.getCheck<double>("dp", positive(), "> 0");
        if (std::abs(dp - spec.dp) > 1e-12 * spec.dp)
        {
            std::ostringstream m;
            m << "dp " << dp << " differs from the engine's dp " << spec.dp
              << " (system/sphDict dp, default 0.01): give dp in system/sphDict only";
            failAt(d, "dp", m.str());
        }
    }
    spec.layers = d.getCheckOrDefault<int>(
        "layers", 3, [](int n) { return n >= 1 && n <= 100; }, "1 to 100");

    if (const Dictionary* dom = d.findDict("domain"))
    {
        dom->checkKeywords({"min", "max"});
        spec.domainGiven = true;
        spec.domain.min = dom->get<Eigen::Vector3d>("min");
        spec.domain.max = dom->get<Eigen::Vector3d>("max");
        spec.domainLine = dom->startLine();
        for (int a = 0; a < 3; ++a)
        {
            const bool normal = c.settings.dimension == 2 && a == c.axes.normalAxis();
            if (normal ? spec.domain.min[a] > spec.domain.max[a]
                       : !(spec.domain.min[a] < spec.domain.max[a]))
            {
                failAt(*dom, "max", "domain max is not above min along " + geometry::axisName(a));
            }
        }
    }
    else if (d.found("domain"))
    {
        failAt(d, "domain", "domain must be a dictionary { min (x y z); max (x y z); }");
    }

    if (d.found("walls"))
    {
        for (const NamedDictionary& item : readDictionaryList(d, "walls"))
        {
            spec.walls.push_back(readWall(item, caseDir, c, spec.layers, spec.log));
        }
    }
    if (d.getOrDefault<bool>("setFields", false))
    {
        readSetFields(caseDir, d, c, spec);
    }
    if (d.found("regions"))
    {
        for (const NamedDictionary& item : readDictionaryList(d, "regions"))
        {
            spec.regions.push_back(readRegion(item, caseDir, c, spec.log));
        }
    }
    if (spec.regions.empty())
    {
        throw FatalIOError("no fluid region: give regions ( name { type ...; phase ...; } ) or "
                           "setFields yes (with system/setFieldsDict) in dictionary \"" +
                               d.name() + "\"",
                           d.file(), d.startLine(), "regions");
    }
    return spec;
}

} // namespace scour::particles
