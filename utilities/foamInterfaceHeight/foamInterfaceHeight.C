// foamInterfaceHeight: the water level of an Eulerian (interFoam) case at given locations, in
// the layout of OpenFOAM's interfaceHeight function object (postProcessing/<name>/<t>/height.dat
// and position.dat), which Debian's v1912 does not have.  See FoamInterfaceHeight.H and
// README.md.

#include "FoamInterfaceHeight.H"
#include "TimeSelector.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <ArgList.H>
#include <Banner.H>

#include <iostream>

int main(int argc, char* argv[])
{
    using namespace scour;
    return runGuarded(
        [&]
        {
            ArgList args("foamInterfaceHeight",
                         "Interface height (water level) above the bed along gravity at given "
                         "locations, from the alpha field of an Eulerian case");
            args.addOption("dict", "file", "The dictionary (default system/foamInterfaceHeight)");
            sampling::addTimeSelectionOptions(args);
            args.addBoolOption("writeSets",
                               "Write system/<name>Sets, the sets function of the lines, for "
                               "postProcess -func <name>Sets (source sets), and stop");
            args.addNote("The name of the dictionary names the output: "
                         "postProcessing/<name>/<first time>/height.dat and position.dat.");
            if (!args.parse(argc, argv))
            {
                return 0;
            }
            printBanner(std::cout, args);
            const std::filesystem::path caseDir = args.casePath();
            std::filesystem::path dictFile = caseDir / "system" / "foamInterfaceHeight";
            if (const auto d = args.value("dict"))
            {
                dictFile = std::filesystem::path(*d).is_absolute() ? std::filesystem::path(*d)
                                                                   : caseDir / *d;
            }
            if (!fileOrGzExists(dictFile))
            {
                throw FatalError("cannot find the dictionary \"" + dictFile.string() + "\"");
            }
            const interfaceHeight::Spec spec = interfaceHeight::readSpec(dictFile, caseDir);

            if (args.found("writeSets"))
            {
                const PolyMesh mesh(PolyMesh::polyMeshDir(caseDir));
                const auto file = caseDir / "system" / (spec.name + "Sets");
                writeFileAtomically(file, interfaceHeight::setsDictionary(spec, mesh));
                std::cout << "Wrote " << file.string() << "\nRun: postProcess -func " << spec.name
                          << "Sets, then foamInterfaceHeight with source sets\n\nEnd\n";
                return 0;
            }

            interfaceHeight::RunOptions options;
            for (const TimeInstant& t :
                 sampling::selectTimes(listTimes(caseDir), sampling::timeSelection(args)))
            {
                options.times.push_back(t.name);
            }
            if (options.times.empty())
            {
                throw FatalError("no time selected in \"" + caseDir.string() + "\"");
            }
            const auto controlDict = caseDir / "system" / "controlDict";
            if (fileOrGzExists(controlDict))
            {
                options.precision =
                    Dictionary::read(controlDict).getOrDefault<int>("writePrecision", 6);
            }
            std::cout << "Interface height of " << spec.alpha << " at " << spec.locations.size()
                      << " locations (source " << spec.source << ")\n";
            const std::size_t n =
                interfaceHeight::writeInterfaceHeights(caseDir, spec, options, std::cout);
            if (n == 0)
            {
                throw FatalError(
                    "no selected time has " +
                    (spec.source == "mesh" ? spec.alpha : "postProcessing/" + spec.name + "Sets") +
                    " in \"" + caseDir.string() + "\"");
            }
            std::cout << "\nEnd\n";
            return 0;
        });
}
