// sphCompare: an SPH case's water levels, probes and profiles against an Eulerian case's and
// measured data: common times, RMS and maximum differences per probe, PNG plots.  See
// SeriesComparison.H and README.md.

#include "SeriesComparison.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <ArgList.H>
#include <Banner.H>

#include <cstdlib>
#include <iomanip>
#include <iostream>

int main(int argc, char* argv[])
{
    using namespace scour;
    namespace fs = std::filesystem;
    return runGuarded(
        [&]
        {
            ArgList args("sphCompare",
                         "Compare time series and profiles of an SPH case, an Eulerian case and "
                         "measurements: RMS and max differences per probe, PNG plots");
            args.addOption("dict", "file", "The dictionary (default system/sphCompare)");
            args.addBoolOption("noPlots", "Write the differences only, no PNG");
            args.addOption("python", "exe",
                           "The Python with matplotlib that draws the plots (default "
                           "/usr/bin/python3, Debian's python3-matplotlib)");
            args.addNote("Output: postProcessing/<dictionary name>/differences.dat, <name>.png and "
                         "the <name>.py that drew it.");
            if (!args.parse(argc, argv))
            {
                return 0;
            }
            printBanner(std::cout, args);
            const fs::path caseDir = args.casePath();
            fs::path dictFile = caseDir / "system" / "sphCompare";
            if (const auto d = args.value("dict"))
            {
                dictFile = fs::path(*d).is_absolute() ? fs::path(*d) : caseDir / *d;
            }
            if (!fileOrGzExists(dictFile))
            {
                throw FatalError("cannot find the dictionary \"" + dictFile.string() + "\"");
            }
            const compare::Comparison c = compare::readComparison(dictFile, caseDir);
            const std::string name = dictFile.filename().string();
            const fs::path out = caseDir / "postProcessing" / name;
            const std::vector<compare::TableRow> rows = compare::differences(c);
            compare::writeDifferences(out / "differences.dat", rows);

            std::cout << std::left << std::setw(12) << "group" << std::setw(10) << "probe"
                      << std::setw(14) << "series" << std::setw(14) << "reference" << std::setw(9)
                      << "samples" << std::setw(14) << "rms" << std::setw(14) << "max"
                      << "at\n";
            for (const auto& r : rows)
            {
                std::cout << std::setw(12) << r.group << std::setw(10) << r.curve << std::setw(14)
                          << r.source << std::setw(14) << r.reference << std::setw(9) << r.d.samples
                          << std::setw(14) << r.d.rms << std::setw(14) << r.d.max << r.d.xMax
                          << '\n';
            }
            std::cout << "\nWrote " << (out / "differences.dat").string() << '\n';

            if (c.plots && !args.found("noPlots"))
            {
                const fs::path png = out / (name + ".png");
                const fs::path script = out / (name + ".py");
                writeFileAtomically(script, compare::plotScript(c, png));
                const std::string python = args.value("python").value_or("/usr/bin/python3");
                const std::string cmd = "MPLBACKEND=Agg '" + python + "' '" + script.string() +
                                        "' > '" + (out / "log.plot").string() + "' 2>&1";
                if (std::system(cmd.c_str()) != 0 || !fs::exists(png))
                {
                    throw FatalError("the plot script \"" + script.string() + "\" failed with " +
                                     python + " (see " + (out / "log.plot").string() +
                                     "); matplotlib is Debian's python3-matplotlib; -noPlots "
                                     "skips the plots");
                }
                std::cout << "Wrote " << png.string() << '\n';
            }
            std::cout << "\nEnd\n";
            return 0;
        });
}
