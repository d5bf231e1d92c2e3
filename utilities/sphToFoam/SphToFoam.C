#include "SphToFoam.H"

#include "CloudFields.H"
#include "ParticleSampler.H"
#include "PhaseFraction.H"
#include "SamplingCase.H"
#include "SphCloud.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "mesh/PolyMesh.H"
#include "output/FoamFileHeader.H"
#include "output/VolFieldWriter.H"
#include "streams/FileContents.H"
#include "time/ControlDict.H"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <memory>
#include <ostream>
#include <set>

namespace scour::sphToFoam
{

namespace fs = std::filesystem;

namespace
{

// SI exponents [kg m s K mol A cd] of the fields ScourSPH's cloud carries; others are
// written dimensionless.
std::array<double, 7> dimensionsOf(const std::string& field)
{
    if (field == "U")
    {
        return {0, 1, -1, 0, 0, 0, 0};
    }
    if (field == "p")
    {
        return {1, -1, -2, 0, 0, 0, 0};
    }
    if (field == "rho")
    {
        return {1, -3, 0, 0, 0, 0, 0};
    }
    if (field == "mass")
    {
        return {1, 0, 0, 0, 0, 0, 0};
    }
    if (field == "ghostOffset")
    {
        return {0, 1, 0, 0, 0, 0, 0};
    }
    return {};
}

std::vector<PatchInfo> patchesOf(const PolyMesh& mesh)
{
    std::vector<PatchInfo> patches;
    for (const PolyPatch& p : mesh.patches())
    {
        // Constraint types VolFieldWriter cannot give a consistent patch field.
        if (p.type == "cyclicAMI" || p.type == "cyclicACMI" || p.type == "cyclicSlip")
        {
            throw FatalError("patch " + p.name + " of " + mesh.name() + " is of type " + p.type +
                             ", which sphToFoam does not support");
        }
        patches.push_back({p.name, p.type});
    }
    return patches;
}

// The FoamFile header note that marks the files sphToFoam writes.
const char* const headerNote = "note        \"written by sphToFoam\";";

bool writtenBySphToFoam(const fs::path& file)
{
    const std::string bytes = readFileContents(file).bytes;
    const std::size_t end = bytes.find('}');
    return bytes.substr(0, end).find(headerNote) != std::string::npos;
}

// The header of a field file with the note added as its last entry.
std::string withNote(const std::string& text)
{
    const std::size_t header = text.find("FoamFile");
    const std::size_t close = text.find("\n}", header);
    if (header == std::string::npos || close == std::string::npos)
    {
        throw FatalError("sphToFoam: unexpected field file layout");
    }
    return text.substr(0, close + 1) + "    " + headerNote + text.substr(close);
}

double seconds(std::chrono::steady_clock::time_point since)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

std::vector<std::string> parseFieldList(const std::string& text)
{
    std::string value = text;
    if (value.find('(') == std::string::npos)
    {
        value = "(" + value + ")";
    }
    const Dictionary d = Dictionary::parse("fields " + value + ";\n", "-fields");
    return d.get<std::vector<std::string>>("fields");
}

int run(const Options& o, std::ostream& log)
{
    const sampling::SamplingCase sc = sampling::readSamplingCase(o.caseDir);
    const sampling::SamplingKernel kernel = sc.kernel();
    const double reference = sampling::referenceKernelSum(kernel);
    const WriteOptions write = readTimeSettings(o.targetDir).write;

    std::vector<std::string> fields{"U", "p"};
    const bool pRequested = std::find(o.fields.begin(), o.fields.end(), "p") != o.fields.end();
    for (const std::string& f : o.fields)
    {
        if (std::find(fields.begin(), fields.end(), f) == fields.end())
        {
            fields.push_back(f);
        }
    }
    const std::string alphaWater = "alpha.water" + o.alphaSuffix;
    const std::string alphaSediment = "alpha.sediment" + o.alphaSuffix;
    for (const std::string& name : {alphaWater, alphaSediment})
    {
        if (!isValidFoamWord(name))
        {
            throw FatalError("-suffix: the field name " + name + " is not a valid word");
        }
    }

    const std::vector<TimeInstant> times = sampling::selectTimes(listTimes(o.caseDir), o.times);
    if (times.empty())
    {
        throw FatalError("no time directory of case \"" + o.caseDir.string() +
                         "\" matches the time selection");
    }
    // Never replace an alpha field sphToFoam did not write (an interFoam case's alpha.water, in
    // -targetCase or in the SPH case's own 0/) behind the user's back; checked for every time
    // before anything is written.
    if (!o.overwrite)
    {
        for (const TimeInstant& t : times)
        {
            for (const std::string& name : {alphaWater, alphaSediment})
            {
                const fs::path f = o.targetDir / t.name / name;
                if (fileOrGzExists(f) && !writtenBySphToFoam(f))
                {
                    throw FatalError("\"" + f.string() +
                                     "\" exists and was not written by sphToFoam: use -suffix "
                                     "to write the SPH fields beside it (e.g. -suffix .sph) or "
                                     "-overwrite to replace it");
                }
            }
        }
    }

    log << "Kernel "
        << (kernel.type() == sph::KernelType::WendlandC2 ? "WendlandC2" : "cubicSpline") << ", "
        << sc.dimension << "-D, dp " << kernel.dp() << ", h " << kernel.h()
        << ", kernel sum of the bulk " << reference << "\n";

    std::unique_ptr<PolyMesh> mesh;
    fs::path meshDir;
    std::vector<PatchInfo> patches;
    int written = 0;
    for (const TimeInstant& t : times)
    {
        const auto start = std::chrono::steady_clock::now();
        log << "\nTime = " << t.name << "\n";
        const fs::path timeDir = o.caseDir / t.name;
        const sphCase::SphCloudData cloud = sphCase::readSphCloud(timeDir, sc.cloudName);

        double tRead = seconds(start), tMesh = 0;
        const fs::path dir = PolyMesh::polyMeshDir(o.targetDir, t.name);
        if (!mesh || dir != meshDir)
        {
            mesh = std::make_unique<PolyMesh>(dir);
            meshDir = dir;
            patches = patchesOf(*mesh);
            log << "    Mesh " << dir.string() << ": " << mesh->nCells() << " cells, "
                << patches.size() << " patches\n";
            tMesh = seconds(start) - tRead;
        }

        const std::vector<int> groups = sampling::particleGroups(cloud, sc);
        std::size_t count[sampling::nPhaseGroups] = {0, 0, 0};
        for (int g : groups)
        {
            ++count[g];
        }
        log << "    Cloud " << sc.cloudName << ": " << cloud.size() << " particles ("
            << count[sampling::waterGroup] << " water, " << count[sampling::sedimentGroup]
            << " sediment, " << count[sampling::boundaryGroup] << " boundary)\n";

        // p is written by the solver and sphCreateParticles, but a hand-made cloud may lack it:
        // then p.sph is not written (a warning); a field asked for with -fields must exist.
        std::vector<std::string> mapped;
        for (const std::string& f : fields)
        {
            if (f == "p" && !pRequested && !sampling::particleFieldExists(timeDir, sc.cloudName, f))
            {
                log << "--> FOAM Warning : the cloud of time " << t.name
                    << " has no particle field p: p.sph is not written\n";
                continue;
            }
            mapped.push_back(f);
        }
        std::vector<sampling::ParticleField> values;
        values.reserve(mapped.size());
        for (const std::string& f : mapped)
        {
            values.push_back(sampling::readParticleField(timeDir, sc.cloudName, cloud, f));
        }
        tRead = seconds(start) - tMesh;
        const double tSample0 = seconds(start);
        std::vector<const sampling::ParticleField*> pointers;
        for (const sampling::ParticleField& f : values)
        {
            pointers.push_back(&f);
        }
        const sampling::ParticleSampler sampler(cloud.position, sampling::particleVolumes(cloud),
                                                kernel, groups, sampling::nPhaseGroups);
        const sampling::Interpolation r =
            sampler.interpolate(mesh->cellCentres(), pointers, sampling::fluidGroupsMask);

        const std::size_t nCells = std::size_t(mesh->nCells());
        std::vector<double> aw(nCells), as(nCells);
        for (std::size_t c = 0; c < nCells; ++c)
        {
            const double sw = r.kernelSum(c, sampling::waterGroup);
            const double ss = r.kernelSum(c, sampling::sedimentGroup);
            const double sb = r.kernelSum(c, sampling::boundaryGroup);
            aw[c] = sampling::phaseFraction(sw, sw + ss, sb, reference);
            as[c] = sampling::phaseFraction(ss, sw + ss, sb, reference);
        }

        const double tSample = seconds(start) - tSample0;
        const double tWrite0 = seconds(start);
        const fs::path target = o.targetDir / t.name;
        fs::create_directories(target);
        // A time directory made in the target gets the source's uniform/time: foamToVTK numbers
        // its files by the time index found there (openfoam-interop.md section 2).
        const fs::path uniformTime = fs::path("uniform") / "time";
        if (!fs::exists(target / uniformTime) && fs::exists(timeDir / uniformTime))
        {
            fs::create_directories(target / "uniform");
            writeFileAtomically(target / uniformTime,
                                readFileContents(timeDir / uniformTime).bytes);
        }
        VolFieldOptions vo;
        vo.write = write;
        vo.nCells = nCells;
        const auto writeField = [&](const std::string& name, int nComp, const double* data)
        {
            const std::string text =
                withNote(volFieldText(name, t.name, nComp, patches, data, nCells, false, vo));
            writeFileAtomically(target / name, text, write.compress);
        };
        writeField(alphaWater, 1, aw.data());
        writeField(alphaSediment, 1, as.data());
        log << "    Writing " << alphaWater << " " << alphaSediment;
        for (std::size_t f = 0; f < mapped.size(); ++f)
        {
            vo.dimensions = dimensionsOf(mapped[f]);
            writeField(mapped[f] + ".sph", r.nComponents[f], r.fields[f].data());
            log << " " << mapped[f] << ".sph";
        }
        vo.dimensions = {};
        log << "\n    " << std::fixed << std::setprecision(2) << seconds(start) << " s (cloud "
            << tRead << " s, mesh " << tMesh << " s, interpolation " << tSample << " s, writing "
            << seconds(start) - tWrite0 << " s)\n"
            << std::defaultfloat << std::setprecision(6);
        ++written;
    }
    return written;
}

} // namespace scour::sphToFoam
