// sphProbes: probes (p, U, rho, phase fractions) and water levels of an SPH case's written
// times, by kernel interpolation of the particles, in the layouts of OpenFOAM's probes and
// interfaceHeight (postProcessing/<name>/<first time>/p, U, height.dat, position.dat).  The same
// dictionary runs as the function object `sphProbes` inside scourSphFoam.  See
// src/functionObjects/SphProbes.H and README.md.

#include "SphCase.H"
#include "SphCloud.H"
#include "SphProbes.H"
#include "TimeSelector.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <ArgList.H>
#include <Banner.H>

#include <iostream>

namespace
{

// The pressure of every particle from its density, as scourSphFoam writes it: the Tait equation
// of the particle's phase with the run's parameters (the speed of sound of the time's
// uniform/sphState, or derived from the particles as at the start of a run when the time has
// none: sphCreateParticles' 0/).
void setPressure(scour::sphCase::SphCloudData& cloud, const std::filesystem::path& caseDir,
                 const std::filesystem::path& timeDir)
{
    using namespace scour;
    sphCase::SphCase c = sphCase::readSphCase(caseDir);
    const sph::ParticleSet particles = sphCase::toEngine(cloud, c.axes);
    const std::optional<sphCase::RunState> restart = sphCase::readRunState(timeDir);
    sphCase::completeParameters(c, particles, restart ? &*restart : nullptr);
    // fromEngine keeps the particle order of toEngine.
    cloud.pressure = sphCase::fromEngine(particles, c.axes, c.parameters).pressure;
}

} // namespace

int main(int argc, char* argv[])
{
    using namespace scour;
    namespace fs = std::filesystem;
    return runGuarded(
        [&]
        {
            ArgList args("sphProbes",
                         "Probes and water levels (interface heights) of the SPH particles at "
                         "the written times");
            args.addOption("dict", "file", "The dictionary (default system/sphProbes)");
            sampling::addTimeSelectionOptions(args);
            args.addNote("The dictionary's entries are those of the sphProbes function object; "
                         "its file name names the output postProcessing/<name>/<first time>/.");
            if (!args.parse(argc, argv))
            {
                return 0;
            }
            printBanner(std::cout, args);
            const fs::path caseDir = args.casePath();
            fs::path dictFile = caseDir / "system" / "sphProbes";
            if (const auto d = args.value("dict"))
            {
                dictFile = fs::path(*d).is_absolute() ? fs::path(*d) : caseDir / *d;
            }
            if (!fileOrGzExists(dictFile))
            {
                throw FatalError("cannot find the dictionary \"" + dictFile.string() + "\"");
            }
            const Dictionary dict = Dictionary::read(dictFile);
            const std::vector<TimeInstant> times =
                sampling::selectTimes(listTimes(caseDir), sampling::timeSelection(args));
            if (times.empty())
            {
                throw FatalError("no time selected in \"" + caseDir.string() + "\"");
            }
            functionObjects::RunContext context;
            context.caseDir = caseDir;
            context.startTimeName = times.front().name;
            context.startTime = times.front().value;
            const fs::path controlDict = caseDir / "system" / "controlDict";
            if (fileOrGzExists(controlDict))
            {
                context.writePrecision =
                    Dictionary::read(controlDict).getOrDefault<int>("writePrecision", 6);
            }
            const std::string name = dictFile.filename().string();
            functionObjects::SphProbes probes(name, dict, context);
            const std::string cloudName = sampling::readSamplingCase(caseDir).cloudName;
            for (const TimeInstant& t : times)
            {
                std::cout << "Time = " << t.name << '\n';
                const fs::path timeDir = caseDir / t.name;
                sphCase::SphCloudData cloud = sphCase::readSphCloud(timeDir, cloudName);
                setPressure(cloud, caseDir, timeDir);
                probes.sample(t.value, t.name, cloud, std::cout);
            }
            std::cout << "\nWrote "
                      << (caseDir / "postProcessing" / name / times.front().name).string()
                      << "\n\nEnd\n";
            return 0;
        });
}
