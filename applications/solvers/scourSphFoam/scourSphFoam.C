// scourSphFoam: weakly compressible SPH solver for free-surface flows (single phase) on an
// OpenFOAM case folder: system/controlDict (time control, functions), system/sphDict,
// constant/sphProperties, constant/g and the start time's SPH cloud (sphCreateParticles);
// writes OpenFOAM time directories with the lagrangian cloud (foamToVTK, ParaView's OpenFOAM
// reader) and VTK/<cloud>_<index>.vtp with VTK/<cloud>.vtp.series.

#include "ParallelRun.H"
#include "SphRun.H"
#include "errors/FatalError.H"

#include <ArgList.H>
#include <Banner.H>

#include <iostream>

int main(int argc, char* argv[])
{
    using namespace scour;
    return runGuarded(
        [&]
        {
            ArgList args("scourSphFoam",
                         "Weakly compressible SPH solver for free-surface flows (single phase)");
            args.addOption("device", "cpu|cuda",
                           "Compute backend (default: device in system/sphDict, else cpu)");
            args.addOption("gpu", "N", "GPU to use with -device cuda (default 0)");
            args.addOption("threads", "N",
                           "OpenMP threads of the cpu backend (default: OMP_NUM_THREADS or all "
                           "cores)");
            args.addBoolOption("parallel",
                               "Run in parallel with MPI: mpirun -np N scourSphFoam -parallel "
                               "(system/decomposeParDict; -device cuda: one GPU per rank)");
            args.addBoolOption("noFunctionObjects",
                               "Do not execute the function objects of system/controlDict");
            args.addNote("SIGINT and SIGTERM write the next time step and stop cleanly.");
            args.addNote("Every entry of system/sphDict and constant/sphProperties is documented "
                         "in etc/caseDicts/annotated/.");
            if (!args.parse(argc, argv))
            {
                return 0;
            }
            SphRunOptions options;
            options.device = args.value("device");
            options.gpu = args.intValue("gpu");
            options.threads = args.intValue("threads");
            options.functionObjects = !args.found("noFunctionObjects");
            if (args.found("parallel"))
            {
                return runParallel(args, options, argc, argv);
            }
            printBanner(std::cout, args);
            SphRun run(args.casePath(), options, std::cout);
            const int rc = run.run();
            std::cout.flush();
            return rc;
        });
}
