#include "CreateParticles.H"

#include "Hydrostatics.H"
#include "ParticleGenerator.H"
#include "ParticlesSpec.H"

#include "DerivedNumbers.H"
#include "SphCase.H"
#include "SphCloud.H"
#include "core/ParticleType.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "mesh/CellLocator.H"
#include "output/TimeDirectoryWriter.H"
#include "output/UniformTimeWriter.H"
#include "streams/FileContents.H"
#include "surface/PatchSurface.H"

#include <cmath>
#include <fstream>
#include <memory>
#include <ostream>
#include <sstream>

namespace scour::particles
{

namespace fs = std::filesystem;

namespace
{

std::string boxText(const BoundBox& b)
{
    std::ostringstream s;
    s << "(" << b.min.transpose() << ") (" << b.max.transpose() << ")";
    return s.str();
}

WriteOptions writeOptions(const fs::path& caseDir)
{
    WriteOptions o;
    const fs::path controlDict = caseDir / "system" / "controlDict";
    if (fileOrGzExists(controlDict))
    {
        const Dictionary cd = Dictionary::read(controlDict);
        o.format = cd.getOrDefault<std::string>("writeFormat", "ascii") == "binary"
                       ? StreamFormat::binary
                       : StreamFormat::ascii;
        // At least 10 digits: the positions must land in the cells the locator found.
        o.precision = std::max(10, cd.getOrDefault<int>("writePrecision", 6));
        o.compress = cd.getOrDefault<bool>("writeCompression", false);
    }
    else
    {
        o.precision = 10;
    }
    return o;
}

// Copies every file of an existing <case>/0 into the staging directory, except the cloud's
// own folders, so that interFoam's fields of the same case survive the swap.
void keepExistingTimeFiles(TimeDirectoryWriter& dir, const fs::path& caseDir,
                           const std::string& cloud)
{
    const fs::path zero = caseDir / "0";
    if (!fs::is_directory(zero))
    {
        return;
    }
    const fs::path skip1 = fs::path("lagrangian") / cloud;
    const fs::path skip2 = fs::path("uniform") / "lagrangian" / cloud;
    for (auto it = fs::recursive_directory_iterator(zero); it != fs::recursive_directory_iterator();
         ++it)
    {
        const fs::path rel = fs::relative(it->path(), zero);
        const std::string relText = rel.generic_string();
        if (relText == skip1.generic_string() || relText == skip2.generic_string())
        {
            it.disable_recursion_pending();
            continue;
        }
        if (it->is_regular_file())
        {
            std::string bytes;
            {
                std::ifstream in(it->path(), std::ios::binary);
                std::ostringstream ss;
                ss << in.rdbuf();
                if (!in.good() && !in.eof())
                {
                    throw FatalError("cannot read \"" + it->path().string() + "\"");
                }
                bytes = ss.str();
            }
            dir.writeFile(rel, bytes);
        }
    }
}

// The line of entry "key" of dictionary file "file" (its first entry's line when absent), for
// errors about values sphCase has already read.
int entryLine(const fs::path& file, const std::string& key)
{
    const Dictionary d = Dictionary::read(file);
    const Entry* e = d.findEntry(key);
    return e ? e->line() : d.startLine();
}

} // namespace

CreateSummary createParticles(const fs::path& caseDirIn, std::ostream& log, bool dryRun)
{
    const fs::path caseDir = fs::absolute(caseDirIn);
    sphCase::SphCase c = sphCase::readSphCase(caseDir);
    const int dim = c.settings.dimension;
    ParticlesSpec spec = readParticlesSpec(caseDir, c);

    // Mesh (optional).
    std::unique_ptr<PolyMesh> mesh;
    std::unique_ptr<CellLocator> locator;
    const fs::path meshDir = PolyMesh::polyMeshDir(caseDir);
    if (fileOrGzExists(meshDir / "faces"))
    {
        mesh = std::make_unique<PolyMesh>(meshDir);
        locator = std::make_unique<CellLocator>(*mesh);
        log << "Mesh " << meshDir.string() << ": " << mesh->nCells() << " cells, bounds "
            << boxText(mesh->bounds()) << "\n";
    }

    // The 2-D plane and its coordinate.
    int normalAxis = -1;
    double planeCoordinate = 0;
    if (dim == 2)
    {
        normalAxis = c.axes.normalAxis();
        if (mesh)
        {
            const int meshAxis = geometry::emptyNormalAxis(*mesh);
            if (meshAxis >= 0 && meshAxis != normalAxis)
            {
                throw FatalIOError(
                    std::string("sphDict plane ") + sphCase::planeName(c.settings.plane) +
                        " does not match the 2-D mesh, whose empty patches are normal to " +
                        geometry::axisName(meshAxis),
                    c.settings.sphDictFile.string(), entryLine(c.settings.sphDictFile, "plane"),
                    "plane");
            }
            planeCoordinate =
                0.5 * (mesh->bounds().min[normalAxis] + mesh->bounds().max[normalAxis]);
        }
    }

    // The domain the lattice covers.
    BoundBox domain;
    if (spec.domainGiven)
    {
        domain = spec.domain;
    }
    else if (mesh)
    {
        domain = mesh->bounds();
    }
    else if (c.settings.domainGiven)
    {
        domain.min = c.settings.domainMin;
        domain.max = c.settings.domainMax;
    }
    else
    {
        throw FatalIOError("keyword domain is undefined in dictionary \"" + spec.file.string() +
                               "\" (needed when there is no constant/polyMesh and system/sphDict "
                               "gives no domain)",
                           spec.file.string(), spec.line, "domain");
    }
    if (dim == 2 && !mesh)
    {
        planeCoordinate = 0.5 * (domain.min[normalAxis] + domain.max[normalAxis]);
    }
    if (mesh && spec.domainGiven)
    {
        const BoundBox& mb = mesh->bounds();
        const double tol = 1e-9 * (mb.max - mb.min).norm();
        for (int a = 0; a < 3; ++a)
        {
            if (a != normalAxis &&
                (domain.min[a] < mb.min[a] - tol || domain.max[a] > mb.max[a] + tol))
            {
                log << "Note: the particlesDict domain " << boxText(domain)
                    << " extends beyond the mesh " << boxText(mb)
                    << "; lattice points outside the mesh get no fluid\n";
                break;
            }
        }
    }
    const geometry::Lattice lattice = [&]
    {
        try
        {
            return geometry::Lattice(domain, spec.dp, dim, normalAxis, planeCoordinate);
        }
        catch (const FatalIOError&)
        {
            throw;
        }
        catch (const FatalError& e)
        {
            throw FatalIOError(e.message(), spec.file.string(),
                               spec.domainLine > 0 ? spec.domainLine : spec.line, "domain");
        }
    }();
    log << "Lattice: dp " << spec.dp << ", " << lattice.counts()[0] << " x " << lattice.counts()[1]
        << " x " << lattice.counts()[2] << " points over the domain " << boxText(domain);
    if (dim == 2)
    {
        log << ", plane " << sphCase::planeName(c.settings.plane) << " at "
            << geometry::axisName(normalAxis) << " = " << planeCoordinate;
    }
    log << "\n" << spec.log;

    // A fluid particle reaches the walls within its support 2h; it may come up to about dp
    // closer to them than the lattice's open points (the wall layers' spacing), hence + dp.
    // (Not with a periodic axis: the lattice scan does not wrap, and a wall's only open
    // neighbours may lie across the periodic boundary.)
    const bool periodic =
        c.settings.periodic[0] || c.settings.periodic[1] || c.settings.periodic[2];
    const double wallReach = periodic ? 0.0 : 2 * c.parameters.coefh * spec.dp + spec.dp;
    const GeneratedParticles g =
        generateParticles(spec, lattice, domain, mesh.get(), locator.get(), wallReach);

    // Every phase of sphProperties must have particles, except the first liquid when a sediment
    // phase has some: it is then only the pore water and the walls' equation of state of the
    // sediment (a viscoplastic fluid alone in a channel, tutorials/binghamPoiseuille).
    std::vector<std::size_t> perPhase(c.settings.phases.size(), 0);
    for (std::size_t i = 0; i < g.size(); ++i)
    {
        if (sph::isFluid(g.type[i]))
        {
            ++perPhase[std::size_t(g.phase[i])];
        }
    }
    bool sedimentFilled = false;
    std::size_t firstLiquid = perPhase.size();
    for (std::size_t p = 0; p < perPhase.size(); ++p)
    {
        const bool liquid = c.settings.phases[p].type == "liquid";
        sedimentFilled = sedimentFilled || (!liquid && perPhase[p] > 0);
        if (liquid && firstLiquid == perPhase.size())
        {
            firstLiquid = p;
        }
    }
    for (std::size_t p = 0; p < perPhase.size(); ++p)
    {
        if (perPhase[p] == 0 && p == firstLiquid && sedimentFilled)
        {
            log << "    phase " << c.settings.phases[p].name
                << ": no particle (the pore water and the walls' equation of state of the "
                   "sediment phases only)\n";
        }
        else if (perPhase[p] == 0)
        {
            throw FatalIOError("phase " + c.settings.phases[p].name +
                                   " of constant/sphProperties has no particle: no region of "
                                   "system/particlesDict (or setFieldsDict) fills it",
                               c.settings.sphPropertiesFile.string(),
                               entryLine(c.settings.sphPropertiesFile, c.settings.phases[p].name),
                               c.settings.phases[p].name);
        }
    }

    // Case cloud with rest density, to complete the engine parameters (c0 from the depth).
    sphCase::SphCloudData cloud;
    const std::size_t n = g.size();
    const double volume = std::pow(spec.dp, dim); // dp^d: per unit depth in 2-D
    for (std::size_t i = 0; i < n; ++i)
    {
        const double rho0 = c.settings.phases[std::size_t(g.phase[i])].rho0;
        cloud.position.push_back({g.position[i].x(), g.position[i].y(), g.position[i].z()});
        cloud.velocity.push_back({g.velocity[i].x(), g.velocity[i].y(), g.velocity[i].z()});
        cloud.ghostOffset.push_back(
            {g.ghostOffset[i].x(), g.ghostOffset[i].y(), g.ghostOffset[i].z()});
        cloud.phase.push_back(g.phase[i]);
        cloud.type.push_back(std::int32_t(g.type[i]));
        cloud.origId.push_back(std::int32_t(i));
        cloud.density.push_back(rho0);
        cloud.pressure.push_back(0);
        cloud.mass.push_back(rho0 * volume);
    }
    {
        sphCase::CaseAxes axes = c.axes;
        const sph::ParticleSet engine = sphCase::toEngine(cloud, axes);
        c.axes = axes;
        sphCase::completeParameters(c, engine);
    }
    const sph::Parameters<double>& p = c.parameters;

    std::vector<PhaseEos> eos;
    for (int k = 0; k < p.numPhases; ++k)
    {
        eos.push_back({p.phase[k].rho0, p.phase[k].gamma, p.phase[k].B});
    }
    const HydrostaticState hs = hydrostaticState(g, lattice, c.settings.gravity, eos);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (sph::isFluid(g.type[i]))
        {
            cloud.density[i] = hs.density[i];
            cloud.pressure[i] = hs.pressure[i];
            // Mass from the density of the particle's phase (SPHCASE_API mass convention), so
            // that the SPH density sum of the lattice reproduces the hydrostatic density.
            cloud.mass[i] = hs.density[i] * volume;
        }
    }

    // Summary.
    CreateSummary sum;
    std::vector<std::string> names;
    for (const auto& ph : c.settings.phases)
    {
        names.push_back(ph.name);
    }
    const sphCase::DerivedNumbers dn =
        sphCase::derivedNumbers(p, c.settings.doublePrecision, names);
    log << "\nParticles\n";
    for (std::size_t ph = 0; ph < perPhase.size(); ++ph)
    {
        sum.phaseNames.push_back(c.settings.phases[ph].name);
        sum.phaseCount.push_back(perPhase[ph]);
        sum.phaseC0.push_back(p.phase[ph].c0);
        sum.phaseRho0.push_back(p.phase[ph].rho0);
        log << "    phase " << c.settings.phases[ph].name << ": " << perPhase[ph] << "\n";
    }
    for (std::size_t r = 0; r < spec.regions.size(); ++r)
    {
        log << "        region " << spec.regions[r].name << ": " << g.regionCount[r];
        if (g.regionOnWalls[r] + g.regionInSolids[r] > 0)
        {
            log << " (fluid overlapping walls: " << g.regionOnWalls[r]
                << " of its lattice points are wall particles, " << g.regionInSolids[r]
                << " inside wall solids; left to the walls)";
        }
        if (g.regionOutsideMesh[r] > 0)
        {
            log << " (" << g.regionOutsideMesh[r] << " lattice points outside the mesh)";
        }
        log << "\n";
    }
    for (std::size_t w = 0; w < spec.walls.size(); ++w)
    {
        sum.wallNames.push_back(spec.walls[w].name);
        sum.wallCount.push_back(g.wallCount[w]);
        log << "    wall " << spec.walls[w].name << " (" << spec.walls[w].type << ", "
            << spec.walls[w].layers << " layers): " << g.wallCount[w];
        if (g.wallUnreachable[w] > 0)
        {
            log << " (" << g.wallUnreachable[w] << " more left out: no fluid can come within "
                << wallReach << " m, 2h + dp, of them)";
        }
        log << "\n";
    }
    for (std::size_t r = 0; r < hs.surface.size(); ++r)
    {
        log << "    connected fluid region " << r << ": free surface at elevation " << hs.surface[r]
            << " m\n";
    }
    log << "    initial pressure: the weight of the fluid above each particle, "
        << (hs.columns ? "integrated down the lattice columns through the phases"
                       : "rho0 |g| (H - elevation) of its own phase (gravity not along a lattice "
                         "axis)")
        << "; density from each phase's Tait equation\n";
    log << "    total: " << n << "\n\n" << sphCase::describe(dn, n) << "\n";
    sum.total = n;
    sum.h = dn.h;
    sum.c0 = dn.c0;
    sum.dtEstimate = dn.dtEstimate;
    sum.bytes = dn.bytesPerParticle * n;

    std::vector<std::int32_t> cells;
    if (mesh)
    {
        cells = g.cell;
    }
    for (std::int32_t cell : g.cell)
    {
        sum.inCloud += (!mesh || cell >= 0) ? 1 : 0;
    }
    if (dryRun)
    {
        log << "Dry run: nothing written\n";
        return sum;
    }

    const WriteOptions options = writeOptions(caseDir);
    TimeDirectoryWriter dir(caseDir, "0");
    keepExistingTimeFiles(dir, caseDir, c.settings.cloudName);
    // uniform/time only in a new 0/: OpenFOAM solvers take deltaT from it at their start time,
    // so an existing case (interFoam's 0/ of the same folder) is left as it was.
    if (!fs::exists(caseDir / "0"))
    {
        writeUniformTime(dir, UniformTime{"0", "0", 0, dn.dtEstimate, dn.dtEstimate}, options);
    }
    const std::size_t leftOut =
        sphCase::writeSphCloud(dir, c.settings.cloudName, cloud, cells, options);
    dir.commit();
    log << "Wrote " << (caseDir / "0").string() << ": cloud " << c.settings.cloudName << " with "
        << n << " particles (" << n - leftOut << " in lagrangian/" << c.settings.cloudName
        << ", all in uniform/lagrangian/" << c.settings.cloudName << "/sphParticles)\n";
    return sum;
}

} // namespace scour::particles
