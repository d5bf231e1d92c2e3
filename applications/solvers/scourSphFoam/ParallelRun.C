#include "ParallelRun.H"

#include "errors/FatalError.H"

#if defined(SCOUR_HAVE_MPI)
#include "Communicator.H"
#include "Decomposition.H"
#include "DistributedEngine.H"
#include "backends/BackendFactory.H"
#include "dictionary/Dictionary.H"

#include <Banner.H>
#include <StopSignals.H>

#include <omp.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#endif

namespace scour
{

#if !defined(SCOUR_HAVE_MPI)

int runParallel(const ArgList&, SphRunOptions, int&, char**&)
{
    throw FatalError("-parallel: this scourSphFoam was built without MPI (install libopenmpi-dev "
                     "and openmpi-bin, then run ./Allwmake again)");
}

#else

namespace
{

enum class Command : int
{
    Init = 1,
    Step = 2,
    Gather = 3,
    Statistics = 4,
    Finish = 5,
    Abort = 6
};

struct Message
{
    Command command = Command::Finish;
    parallel::StepArguments step;
};

void send(parallel::Communicator& comm, Command c, const parallel::StepArguments& a = {})
{
    Message m;
    m.command = c;
    m.step = a;
    comm.broadcastValue(m);
}

// Rank 0's engine: each call tells the other ranks to join in, then takes its own part.
class ParallelSphEngine final : public SphEngine
{
public:
    ParallelSphEngine(parallel::Communicator& comm, bool& inCollective,
                      const parallel::EngineSetup& setup)
        : comm_(comm), inCollective_(inCollective)
    {
        send(comm_, Command::Init);
        engine_ = parallel::makeDistributedEngine(comm_, &setup);
    }

    double step(double time, double dtMax, double stopIn, std::uint64_t stepIndex,
                bool firstStep) override
    {
        parallel::StepArguments a;
        a.time = time;
        a.dtMax = dtMax;
        a.stopIn = stopIn;
        a.stepIndex = stepIndex;
        a.firstStep = firstStep ? 1 : 0;
        send(comm_, Command::Step, a);
        inCollective_ = true;
        const double dt = engine_->step(a);
        inCollective_ = false;
        return dt;
    }
    StepDiagnostics lastStepDiagnostics() const override
    {
        const std::array<double, 4> c = engine_->lastCriteria();
        return {c[0], c[1], c[2], c[3]};
    }
    std::vector<sph::ExcludedParticle> takeExcluded() override { return engine_->takeExcluded(); }
    sph::ParticleSet particles() const override
    {
        send(comm_, Command::Gather);
        inCollective_ = true;
        sph::ParticleSet ps = engine_->gather();
        inCollective_ = false;
        return ps;
    }
    unsigned particleCount() const override { return unsigned(engine_->particleCount()); }
    std::string backendName() const override { return engine_->backendName(); }
    bool doublePrecision() const override { return engine_->doublePrecision(); }
    const sph::Parameters<double>& parameters() const override { return engine_->parameters(); }

    parallel::DistributedEngine& engine() { return *engine_; }

private:
    parallel::Communicator& comm_;
    bool& inCollective_;
    std::unique_ptr<parallel::DistributedEngine> engine_;
};

// The entries ScourSPH adds to decomposeParDict (OpenFOAM's tools ignore them):
//   loadBalancing   { every 100; tolerance 0.2; }   // every: steps between rebalances, 0: off
//   overlapExchange yes;   // the halo exchange travels while the rank does its local share
//   overlapInterior yes;   // ... and while it evaluates and corrects its interior (Symplectic);
//                          // default yes on CPU ranks, no on GPU ranks: there the split is two
//                          // kernel launches over all the particles (the masked ones return),
//                          // measured slower (docs/parallel.md, "GPU ranks")
void readScourEntries(const std::filesystem::path& caseDir, const std::string& backend,
                      parallel::EngineSetup& s)
{
    const Dictionary d = Dictionary::read(caseDir / "system" / "decomposeParDict");
    s.balanceEvery = 100;
    s.balanceTolerance = 0.2;
    if (const Dictionary* lb = d.findDict("loadBalancing"))
    {
        lb->checkKeywords({"every", "tolerance"});
        s.balanceEvery = lb->getCheckOrDefault<int>(
            "every", s.balanceEvery, [](int v) { return v >= 0; }, ">= 0");
        s.balanceTolerance = lb->getCheckOrDefault<double>(
            "tolerance", s.balanceTolerance, [](double v) { return v > 0; }, "> 0");
    }
    s.overlapExchange = d.getOrDefault<bool>("overlapExchange", true);
    s.overlapInterior = d.getOrDefault<bool>("overlapInterior", backend != "cuda");
}

void printStatistics(std::ostream& log, const std::vector<parallel::RankStatistics>& all)
{
    log << "Parallel summary (" << all.size() << " ranks; per step: compute, MPI calls "
        << "including the wait for the slowest rank, owned and ghost particles)\n";
    double comm = 0, compute = 0;
    for (std::size_t r = 0; r < all.size(); ++r)
    {
        const parallel::RankStatistics& s = all[r];
        const double steps = s.steps > 0 ? double(s.steps) : 1.0;
        log << "    rank " << r << ": compute " << std::setprecision(4)
            << 1e3 * s.computeSeconds / steps << " ms (" << 1e3 * s.windowWorkSeconds / steps
            << " of it in the exchange window, " << 1e3 * s.interiorSeconds / steps
            << " interior forces), communication " << 1e3 * s.commSeconds / steps << " ms (dt "
            << 1e3 * s.reduceSeconds / steps << ", exchange " << 1e3 * s.exchangeSeconds / steps
            << "), owned " << std::setprecision(6) << std::lround(s.ownedSum / steps) << ", ghosts "
            << std::lround(s.ghostSum / steps) << ", interior "
            << std::lround(s.interiorSum / steps) << ", migrated in " << s.migratedIn
            << ", rebalances " << s.rebalances << "\n"
            << "        exchange host work: download " << std::setprecision(4)
            << 1e3 * s.downloadSeconds / steps << " ms, tags " << 1e3 * s.tagSeconds / steps
            << ", pack " << 1e3 * s.packSeconds / steps << ", unpack "
            << 1e3 * s.unpackSeconds / steps << ", upload " << 1e3 * s.uploadSeconds / steps << "\n"
            << std::setprecision(6);
        comm += s.commSeconds / steps;
        compute += s.computeSeconds / steps;
    }
    log << "    mean communication per step = " << std::setprecision(4)
        << 1e3 * comm / double(all.size()) << " ms ("
        << 100 * comm / std::max(1e-30, comm + compute) << " % of the step)\n\n"
        << std::setprecision(6);
}

int runMaster(parallel::Communicator& comm, const ArgList& args, SphRunOptions options)
{
    bool inCollective = false;
    ParallelSphEngine* engine = nullptr;
    const std::filesystem::path caseDir = args.casePath();
    options.makeEngine = [&](const std::string& backend, bool doublePrecision,
                             const sph::Parameters<double>& params,
                             const sph::ParticleSet& particles,
                             const sphCase::CaseAxes& axes) -> std::unique_ptr<SphEngine>
    {
        const std::vector<std::string> available = sph::availableBackends();
        if (std::find(available.begin(), available.end(), backend) == available.end())
        {
            throw FatalError("-device " + backend +
                             " with -parallel: this scourSphFoam was built without that "
                             "backend (CUDA is built when nvcc is found)");
        }
        parallel::EngineSetup setup;
        setup.decomposition = parallel::readDecomposeParDict(caseDir, axes);
        if (setup.decomposition.subdomains != comm.size())
        {
            throw FatalError("system/decomposeParDict: numberOfSubdomains " +
                             std::to_string(setup.decomposition.subdomains) +
                             " is not the number of MPI ranks, " + std::to_string(comm.size()) +
                             " (mpirun -np " + std::to_string(setup.decomposition.subdomains) +
                             ")");
        }
        readScourEntries(caseDir, backend, setup);
        setup.backend = backend;
        setup.doublePrecision = doublePrecision;
        setup.params = params;
        setup.particles = particles;
        auto e = std::make_unique<ParallelSphEngine>(comm, inCollective, setup);
        engine = e.get();
        std::cout << "Parallel: " << comm.size() << " MPI ranks, "
                  << engine->engine().decomposition().describe() << "; load balancing "
                  << (setup.balanceEvery > 0
                          ? "every " + std::to_string(setup.balanceEvery) + " steps"
                          : std::string("off"))
                  << "; exchange "
                  << (!setup.overlapExchange ? "not overlapped"
                      : setup.overlapInterior &&
                              setup.params.integrator == sph::TimeIntegrator::Symplectic &&
                              comm.size() > 1
                          ? "overlapped with the interior corrector"
                          : "overlapped")
                  << "\n";
        for (const std::string& line : engine->engine().placement())
        {
            std::cout << "    " << line << "\n";
        }
        return e;
    };
    try
    {
        if (options.gpu)
        {
            throw FatalError("-gpu with -parallel: each rank takes GPU (local rank modulo the "
                             "number of GPUs); restrict them with CUDA_VISIBLE_DEVICES");
        }
        printBanner(std::cout, args, comm.size());
        int rc = 0;
        {
            SphRun run(caseDir, options, std::cout);
            rc = run.run();
            if (engine != nullptr)
            {
                send(comm, Command::Statistics);
                inCollective = true;
                printStatistics(std::cout, engine->engine().statistics());
                inCollective = false;
            }
        }
        send(comm, Command::Finish);
        std::cout.flush();
        return rc;
    }
    catch (const std::exception& e)
    {
        // Printed first: once the other ranks have stopped, mpirun may end this one.
        printFatal(e);
        if (inCollective)
        {
            // The other ranks are inside the same collective step: they cannot be told.
            comm.abort(1);
        }
        send(comm, Command::Abort);
        return 1;
    }
}

int runWorker(parallel::Communicator& comm)
{
    installStopSignalHandlers(); // rank 0 decides when to stop; the others must not die first
    std::unique_ptr<parallel::DistributedEngine> engine;
    try
    {
        for (;;)
        {
            Message m;
            comm.broadcastValue(m);
            switch (m.command)
            {
            case Command::Init:
                engine = parallel::makeDistributedEngine(comm, nullptr);
                break;
            case Command::Step:
                engine->step(m.step);
                break;
            case Command::Gather:
                engine->gather();
                break;
            case Command::Statistics:
                engine->statistics();
                break;
            case Command::Finish:
                return 0;
            case Command::Abort:
                return 0; // rank 0 has reported the error and exits 1
            }
        }
    }
    catch (const std::exception& e)
    {
        std::cerr << "MPI rank " << comm.rank() << ":\n";
        printFatal(e);
        comm.abort(1);
    }
}

} // namespace

int runParallel(const ArgList& args, SphRunOptions options, int& argc, char**& argv)
{
    parallel::MpiSession mpi(argc, argv);
    parallel::Communicator comm;
    // One OpenMP thread per rank unless -threads says otherwise (ranks share the cores).
    omp_set_num_threads(options.threads ? int(std::max(1L, *options.threads)) : 1);
    if (!options.threads)
    {
        options.threads = 1;
    }
    return comm.master() ? runMaster(comm, args, options) : runWorker(comm);
}

#endif

} // namespace scour
