// sphCreateParticles: fills a case folder's regions with fluid particles and its walls with
// boundary particle layers at spacing dp, and writes the initial SPH state into 0/.
// See CreateParticles.H and etc/caseDicts/annotated/particlesDict.

#include "CreateParticles.H"

#include "ArgList.H"
#include "Banner.H"
#include "errors/FatalError.H"

#include <iostream>

int main(int argc, char* argv[])
{
    return scour::runGuarded(
        [&]
        {
            scour::ArgList args("sphCreateParticles",
                                "Fill the case's regions with SPH particles and its walls with "
                                "boundary layers (system/particlesDict), write the initial state "
                                "into 0/");
            args.addBoolOption("dryRun",
                               "Place the particles and print the summary, write nothing");
            args.addNote("Reads system/sphDict, constant/sphProperties, constant/g, "
                         "system/particlesDict, system/setFieldsDict (setFields yes) and "
                         "constant/polyMesh when present.");
            if (!args.parse(argc, argv))
            {
                return 0;
            }
            scour::printBanner(std::cout, args);
            scour::particles::createParticles(args.casePath(), std::cout, args.found("dryRun"));
            std::cout << "\nEnd\n";
            return 0;
        });
}
