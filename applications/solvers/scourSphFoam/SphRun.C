#include "SphRun.H"

#include "DerivedNumbers.H"
#include "PointCloudVtp.H"
#include "RunState.H"
#include "SphCloud.H"
#include "SphCloudVtp.H"
#include "core/ParticleType.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <StopSignals.H>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace scour
{

namespace fs = std::filesystem;

namespace
{

// The particles of the current step for the function objects, downloaded on first use.
class StepCloud final : public functionObjects::CloudAccess
{
public:
    StepCloud(SphEngine& engine, const sphCase::CaseAxes& axes) : engine_(engine), axes_(axes) {}
    const sphCase::SphCloudData& cloud() override
    {
        if (!cloud_)
        {
            const sph::Parameters<double>& p = engine_.parameters();
            cloud_ = sphCase::fromEngine(engine_.particles(), axes_, p);
        }
        return *cloud_;
    }
    void set(sphCase::SphCloudData c) { cloud_ = std::move(c); }
    void reset() { cloud_.reset(); }

private:
    SphEngine& engine_;
    const sphCase::CaseAxes& axes_;
    std::optional<sphCase::SphCloudData> cloud_;
};

std::string vec(const std::array<double, 3>& v)
{
    std::ostringstream os;
    os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
    return os.str();
}

std::string hms(double seconds)
{
    if (!(seconds >= 0) || seconds > 1e9)
    {
        return "--:--:--";
    }
    const long s = std::lround(seconds);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

// A write-time interval index that never triggers (the writes are requested explicitly).
constexpr double neverInterval = 9.0e18;

} // namespace

SphRun::SphRun(const fs::path& caseDir, const SphRunOptions& options, std::ostream& log)
    : caseDir_(caseDir), log_(log)
{
    if (options.threads)
    {
        if (*options.threads < 1)
        {
            throw FatalError("-threads " + std::to_string(*options.threads) + ": must be >= 1");
        }
        omp_set_num_threads(int(*options.threads));
    }

    log_ << "Create time\n\n";
    runTime_ = std::make_unique<RunTime>(caseDir_);
    const Dictionary controlDict = Dictionary::read(caseDir_ / "system" / "controlDict");
    // OpenFOAM's maxDeltaT: an upper bound on the time step chosen by the criteria.
    maxDeltaT_ = controlDict.getCheckOrDefault<double>("maxDeltaT", 1e30, positive(), "> 0");

    log_ << "Reading system/sphDict, constant/sphProperties and constant/g\n";
    case_ = sphCase::readSphCase(caseDir_);
    const std::string device = options.device ? *options.device : case_.settings.device;
    if (device != "cpu" && device != "cuda")
    {
        throw FatalError("-device " + device + ": the devices are cpu and cuda");
    }
    if (options.gpu)
    {
        if (*options.gpu < 0)
        {
            throw FatalError("-gpu " + std::to_string(*options.gpu) + ": must be >= 0");
        }
        if (device != "cuda")
        {
            log_ << "--> ScourSPH Warning : -gpu is ignored with -device " << device << "\n";
        }
        else
        {
            // Before the first CUDA call: the backend then sees GPU N as device 0.
            setenv("CUDA_VISIBLE_DEVICES", std::to_string(*options.gpu).c_str(), 1);
        }
    }

    runTime_->start();
    startTime_ = runTime_->value();
    const std::string startName = runTime_->timeName();
    const fs::path timeDir = caseDir_ / startName;
    log_ << "Starting from time " << startName << "\n";

    const std::optional<sphCase::RunState> restart = sphCase::readRunState(timeDir);
    log_ << "Reading the SPH cloud " << case_.settings.cloudName << " of time " << startName
         << "\n";
    const sphCase::SphCloudData initial = sphCase::readSphCloud(timeDir, case_.settings.cloudName);
    const sph::ParticleSet particles = sphCase::toEngine(initial, case_.axes);
    sphCase::completeParameters(case_, particles, restart ? &*restart : nullptr);

    const fs::path polyMesh = PolyMesh::polyMeshDir(caseDir_);
    if (fileOrGzExists(polyMesh / "faces"))
    {
        mesh_ = std::make_unique<CellLocatorHandle>(polyMesh);
        log_ << "Mesh " << polyMesh.string() << ": " << mesh_->mesh.nCells()
             << " cells (owner cells of the lagrangian positions)\n";
    }
    else
    {
        log_ << "No constant/polyMesh: the lagrangian positions are written with cell -1 "
                "(foamToVTK needs a mesh; run blockMesh first)\n";
    }

    if (options.functionObjects)
    {
        functionObjects::RunContext context{caseDir_, startName, startTime_,
                                            runTime_->writeOptions().precision};
        functions_ = functionObjects::FunctionObjectList(controlDict, context);
        if (functions_.size() > 0)
        {
            log_ << "Function objects:";
            for (std::size_t i = 0; i < functions_.size(); ++i)
            {
                log_ << ' ' << functions_[i].name() << " (" << functions_[i].type() << ')';
            }
            log_ << "\n";
        }
    }
    else
    {
        log_ << "Function objects disabled (-noFunctionObjects)\n";
    }

    if (restart)
    {
        time_ = restart->time;
        steps_ = restart->steps;
        lastDeltaT_ = restart->lastDeltaT;
        writeOrigin_ = restart->writeOrigin;
        excludedTotal_ = restart->excluded;
        log_ << "Restart from uniform/sphState: time " << std::setprecision(17) << time_
             << std::setprecision(6) << ", step " << steps_ << "\n";
        if (restart->backend != device ||
            restart->doublePrecision != case_.settings.doublePrecision)
        {
            log_ << "--> ScourSPH Warning : time " << startName << " was computed with "
                 << restart->backend << " in " << (restart->doublePrecision ? "double" : "single")
                 << " precision; this run continues with " << device << " in "
                 << (case_.settings.doublePrecision ? "double" : "single") << "\n";
        }
        // uniform/lagrangian/<cloud>/sphParticles carries the whole engine state (SphCloud.H):
        // the restart is exact unless it was written without it.
        if (case_.parameters.integrator == sph::TimeIntegrator::Verlet &&
            initial.previousVelocity.empty())
        {
            log_ << "--> ScourSPH Warning : timeScheme verlet: time " << startName
                 << " has no previousU/previousRho; the run restarts with an Euler step\n";
        }
        if (case_.parameters.viscosity == sph::ViscosityModel::LaminarSps && initial.stress.empty())
        {
            log_ << "--> ScourSPH Warning : laminarSPS: time " << startName
                 << " has no stress; the run restarts with zero SPS stress\n";
        }
    }
    else
    {
        time_ = startTime_;
        writeOrigin_ = startTime_;
    }

    const sph::Parameters<double>& p = case_.parameters;
    std::size_t fluid = 0;
    for (std::uint32_t t : particles.type)
    {
        fluid += sph::isFluid(t) ? 1 : 0;
    }
    log_ << "\nSPH: " << particles.size() << " particles (" << fluid << " fluid, "
         << particles.size() - fluid << " boundary), " << p.dimension << "-D";
    if (p.dimension == 2)
    {
        log_ << " in the case plane " << sphCase::planeName(case_.settings.plane) << " at "
             << "xyz"[case_.axes.normalAxis()] << " = " << case_.axes.normalCoordinate();
    }
    log_ << ", dp = " << p.dp << " m, " << device << " backend, "
         << (case_.settings.doublePrecision ? "double" : "single") << " precision";
    if (device == "cpu")
    {
        log_ << ", " << omp_get_max_threads() << " threads";
    }
    log_ << "\n"
         << sphCase::describe(sphCase::derivedNumbers(p, case_.settings.doublePrecision),
                              particles.size());

    engine_ =
        options.makeEngine
            ? options.makeEngine(device, case_.settings.doublePrecision, p, particles, case_.axes)
            : makeSphEngine(device, case_.settings.doublePrecision, p, particles);

    if (case_.settings.writeVTK)
    {
        const std::string& name = case_.settings.cloudName;
        series_ = std::make_unique<vtkIO::VtpSeries>(caseDir_ / "VTK" / (name + ".vtp.series"));
        const double t0 = std::stod(startName);
        const double tol = 1e-9 * std::max(1.0, std::fabs(t0));
        series_->truncateAfter(t0 + tol);
        const bool have = std::any_of(series_->items().begin(), series_->items().end(),
                                      [&](const vtkIO::VtpSeries::Item& i)
                                      { return std::fabs(i.time - t0) <= tol; });
        if (!have)
        {
            writeVtk(sphCase::fromEngine(particles, case_.axes, p), std::stod(startName),
                     runTime_->timeIndex());
        }
        else
        {
            series_->write();
        }
    }
}

SphRun::~SphRun() = default;

void SphRun::applyWriteAlignment()
{
    TimeControl& tc = runTime_->control();
    TimeSettings s = tc.settings();
    if (s.writeControl == WriteControl::adjustableRunTime)
    {
        // The SPH time step comes from the stability criteria and may only be shortened: the
        // step before a write time is cut to land on it (SphEngine::step), instead of
        // OpenFOAM's stretching of deltaT by up to 2x.  The write times are writeOrigin + k
        // writeInterval, from the start of the first run, also after a restart.
        alignWrites_ = true;
        alignInterval_ = s.writeInterval;
        s.writeControl = WriteControl::timeStep;
        s.writeInterval = neverInterval;
        tc.updateSettings(s);
    }
    else if (!(s.writeControl == WriteControl::timeStep && s.writeInterval == neverInterval))
    {
        alignWrites_ = false; // re-read with another writeControl
    }
}

double SphRun::nextStopIn(bool& atWriteTime) const
{
    double stop = runTime_->control().endTime() - time_;
    atWriteTime = false;
    if (alignWrites_)
    {
        const double wi = alignInterval_;
        double w = writeOrigin_ + (std::floor((time_ - writeOrigin_) / wi) + 1) * wi;
        if (w - time_ <= 1e-9 * wi)
        {
            w += wi;
        }
        // The end time is also a write time when it falls on one.
        atWriteTime = w - time_ <= stop + 1e-9 * wi;
        stop = std::min(stop, w - time_);
    }
    return stop > 0 ? stop : 1e30;
}

void SphRun::reportExcluded(const std::vector<sph::ExcludedParticle>& excluded, double time)
{
    for (const sph::ExcludedParticle& e : excluded)
    {
        ++excludedTotal_;
        log_ << "--> ScourSPH Warning : particle " << e.id << " excluded at t = " << time
             << " s: " << sph::exclusionReasonName(e.reason) << "; position "
             << vec(case_.axes.pointToCase(e.position)) << ", velocity "
             << vec(case_.axes.vectorToCase(e.velocity)) << ", density " << e.density << "\n";
    }
}

void SphRun::writeVtk(const sphCase::SphCloudData& c, double time, std::int64_t index)
{
    const std::string& name = case_.settings.cloudName;
    const vtkIO::PointCloud pc = vtkIO::sphCloudPoints(c, time);
    const std::string file = name + "_" + std::to_string(index) + ".vtp";
    vtkIO::writeVtp(caseDir_ / "VTK" / file, pc);
    series_->add(file, time);
    series_->write();
}

sphCase::SphCloudData SphRun::writeCurrentTime()
{
    const sph::Parameters<double>& p = engine_->parameters();
    const sphCase::SphCloudData c = sphCase::fromEngine(engine_->particles(), case_.axes, p);
    std::vector<std::int32_t> cells;
    if (mesh_)
    {
        std::vector<PolyMesh::Point> points(c.size());
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            points[i] = {c.position[i][0], c.position[i][1], c.position[i][2]};
        }
        cells = mesh_->locator.findCells(points);
    }
    sphCase::RunState state;
    state.time = time_;
    state.steps = steps_;
    state.lastDeltaT = lastDeltaT_;
    state.writeOrigin = writeOrigin_;
    state.normalCoordinate = case_.axes.normalCoordinate();
    state.excluded = excludedTotal_;
    state.c0 = p.c0;
    state.domainMin = {p.domainMin.x, p.domainMin.y, p.domainMin.z};
    state.domainMax = {p.domainMax.x, p.domainMax.y, p.domainMax.z};
    state.backend = engine_->backendName();
    state.doublePrecision = engine_->doublePrecision();

    std::size_t leftOut = 0;
    runTime_->writeTimeDirectory(
        [&](TimeDirectoryWriter& dir)
        {
            leftOut = sphCase::writeSphCloud(dir, case_.settings.cloudName, c, cells,
                                             runTime_->writeOptions());
            sphCase::writeRunState(dir, state);
        });
    std::size_t fluid = 0;
    for (std::int32_t t : c.type)
    {
        fluid += t == 0 ? 1 : 0;
    }
    log_ << "Writing time " << runTime_->timeName() << ": " << c.size() << " particles (" << fluid
         << " fluid, " << c.size() - fluid << " boundary)\n";
    if (leftOut > 0)
    {
        log_ << "    " << leftOut << " particles outside constant/polyMesh are left out of "
             << "lagrangian/" << case_.settings.cloudName
             << " (foamToVTK aborts on them); all particles are in uniform/lagrangian/"
             << case_.settings.cloudName << "/sphParticles" << (series_ ? " and VTK/" : "") << "\n";
    }
    if (series_)
    {
        // The time of the time directory (its name), as foamToVTK and the OpenFOAM reader give
        // it, rather than the engine's sum of (float) time steps 1e-12 away from it.
        writeVtk(c, std::stod(runTime_->timeName()), runTime_->timeIndex());
    }
    return c;
}

int SphRun::run()
{
    installStopSignalHandlers();
    applyWriteAlignment();
    log_ << "\nStarting time loop\n\n";
    bool first = true;
    int signalSeen = 0;
    StepCloud stepCloud(*engine_, case_.axes);
    while (keepRunning())
    {
        applyWriteAlignment();
        const int sig = stopSignalReceived();
        if (sig != 0 && signalSeen == 0)
        {
            signalSeen = sig;
            runTime_->requestStopAtWriteNow();
            log_ << "Signal "
                 << (sig == SIGINT    ? "SIGINT"
                     : sig == SIGTERM ? "SIGTERM"
                                      : "?")
                 << " received: writing the next time step and stopping (stopAt writeNow)\n\n";
        }
        bool writeStop = false;
        const double stopIn = nextStopIn(writeStop);
        const double dt = engine_->step(time_, maxDeltaT_, stopIn, steps_, first);
        first = false;
        const double endOfStep = time_ + dt;
        reportExcluded(engine_->takeExcluded(), endOfStep);
        time_ = endOfStep;
        ++steps_;
        ++runSteps_;
        lastDeltaT_ = dt;
        const unsigned count = engine_->particleCount();
        particleSteps_ += double(count);
        // The engine's dt is rounded to its Real (float by default): a step "lands" on the
        // write time when it ends within 1e-9 write intervals of it.
        if (writeStop && std::fabs(dt - stopIn) <= 1e-9 * alignInterval_)
        {
            runTime_->requestWriteNow();
        }
        runTime_->advance(dt);

        log_ << "Time = " << runTime_->timeName() << "\n\n";
        log_ << "deltaT = " << dt << "  step = " << steps_ << "  particles = " << count << "\n";
        stepCloud.reset();
        if (runTime_->writeTime())
        {
            stepCloud.set(writeCurrentTime()); // the functions use the particles just written
        }
        if (functions_.size() > 0)
        {
            functionObjects::StepInfo info;
            info.time = time_;
            info.deltaT = dt;
            info.timeName = runTime_->timeName();
            info.timeIndex = runTime_->timeIndex();
            info.writeTime = runTime_->writeTime();
            info.wallSeconds = clocks_.clockTime();
            info.cpuSeconds = clocks_.executionTime();
            functions_.afterStep(info, stepCloud, log_);
        }
        const double wall = clocks_.clockTime();
        const double done = time_ - startTime_;
        const double left = runTime_->control().endTime() - time_;
        log_ << "ExecutionTime = " << clocks_.executionTime()
             << " s  ClockTime = " << std::lround(wall)
             << " s  ETA = " << hms(done > 0 ? left * wall / done : -1) << "\n"
             << std::endl; // flushed every step, as OpenFOAM's Info << endl: a log being followed
                           // (tail -f, a test) sees each Time block when it is complete
    }
    summary();
    return 0;
}

bool SphRun::keepRunning()
{
    try
    {
        return runTime_->running();
    }
    catch (const FatalIOError& e)
    {
        // A controlDict edited while running that does not read (half saved, or a typo): the
        // run goes on with the settings it has; the file is read again when it changes.
        log_ << "--> ScourSPH Warning : system/controlDict changed but cannot be read; keeping "
                "the previous settings:\n"
             << e.what() << "\n\n";
        return runTime_->control().running();
    }
}

void SphRun::summary()
{
    const double wall = clocks_.clockTime();
    log_ << "End\n\n";
    log_ << "Run summary\n";
    log_ << "    wall time              = " << wall << " s (ExecutionTime "
         << clocks_.executionTime() << " s)\n";
    log_ << "    time steps             = " << runSteps_ << " in this run, " << steps_
         << " since the start\n";
    if (runSteps_ > 0)
    {
        log_ << "    time per step          = " << 1e3 * wall / double(runSteps_) << " ms\n";
        log_ << "    particle-steps per sec = " << (wall > 0 ? particleSteps_ / wall : 0) << "\n";
    }
    log_ << "    peak memory (RSS)      = " << double(RunClocks::peakResidentBytes()) / 1048576.0
         << " MiB\n";
    log_ << "    particles excluded     = " << excludedTotal_ << "\n\n";
}

} // namespace scour
