// sphToFoam: maps the SPH particles of each time directory onto the case's polyMesh (or another
// case's) as OpenFOAM volume fields: alpha.water, alpha.sediment, U.sph, p.sph and the particle
// fields asked for.  See SphToFoam.H and README.md.

#include "SphToFoam.H"

#include "ArgList.H"
#include "Banner.H"
#include "errors/FatalError.H"

#include <iostream>

int main(int argc, char* argv[])
{
    return scour::runGuarded(
        [&]
        {
            scour::ArgList args("sphToFoam",
                                "Map the SPH particles onto the polyMesh as volume fields "
                                "(alpha.water, alpha.sediment, U.sph, p.sph) by Shepard-normalised "
                                "kernel interpolation at the cell centres");
            scour::sampling::addTimeSelectionOptions(args);
            args.addOption("targetCase", "dir",
                           "Map onto the mesh of this case and write into its time directories");
            args.addOption("fields", "wordList",
                           "Particle fields to map besides U and p, e.g. '(rho mass)'; written "
                           "as <field>.sph");
            args.addOption("suffix", "word",
                           "Append to the alpha field names (e.g. .sph: alpha.water.sph)");
            args.addBoolOption(
                "overwrite",
                "Replace existing alpha fields that sphToFoam did not write (interFoam's)");
            args.addNote("Reads system/sphDict, constant/sphProperties, constant/g and the SPH "
                         "cloud of each time; the target's constant/polyMesh and system/"
                         "controlDict (writeFormat, writePrecision, writeCompression).");
            if (!args.parse(argc, argv))
            {
                return 0;
            }
            scour::printBanner(std::cout, args);
            scour::sphToFoam::Options o;
            o.caseDir = args.casePath();
            o.targetDir = o.caseDir;
            if (const auto target = args.value("targetCase"))
            {
                o.targetDir = std::filesystem::absolute(*target).lexically_normal();
                if (!std::filesystem::is_directory(o.targetDir))
                {
                    throw scour::FatalError("-targetCase: case directory \"" +
                                            o.targetDir.string() + "\" does not exist");
                }
            }
            o.times = scour::sampling::timeSelection(args);
            if (const auto f = args.value("fields"))
            {
                o.fields = scour::sphToFoam::parseFieldList(*f);
            }
            o.alphaSuffix = args.value("suffix").value_or("");
            o.overwrite = args.found("overwrite");
            scour::sphToFoam::run(o, std::cout);
            std::cout << "\nEnd\n";
            return 0;
        });
}
