// sphBedProfile: the sediment bed elevation, the water surface and the water depth of the SPH
// cloud along sample lines, in OpenFOAM's raw sets layout and as CSV.  See BedProfile.H and
// README.md.

#include "BedProfile.H"

#include "ArgList.H"
#include "Banner.H"
#include "errors/FatalError.H"

#include <iostream>

int main(int argc, char* argv[])
{
    return scour::runGuarded(
        [&]
        {
            scour::ArgList args("sphBedProfile",
                                "Sediment bed elevation, water surface and water depth of the SPH "
                                "cloud along sample lines (system/sphBedProfileDict), written to "
                                "postProcessing/<name>/<time>/ as raw .xy and .csv");
            scour::sampling::addTimeSelectionOptions(args);
            args.addOption("dict", "file",
                           "Read this dictionary instead of system/sphBedProfileDict");
            args.addNote("Reads system/sphDict, constant/sphProperties, constant/g, "
                         "system/controlDict (writePrecision) and the SPH cloud of each time.");
            if (!args.parse(argc, argv))
            {
                return 0;
            }
            scour::printBanner(std::cout, args);
            scour::bedProfile::Options o;
            o.caseDir = args.casePath();
            if (const auto d = args.value("dict"))
            {
                o.dictFile = std::filesystem::absolute(*d);
            }
            o.times = scour::sampling::timeSelection(args);
            scour::bedProfile::run(o, std::cout);
            std::cout << "\nEnd\n";
            return 0;
        });
}
