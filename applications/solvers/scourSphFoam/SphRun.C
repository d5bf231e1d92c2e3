#include "SphRun.H"

#include "DerivedNumbers.H"
#include "InitialParticles.H"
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
#include <chrono>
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

// The particles of the current step for the function objects, downloaded on first use: only
// those near the region that the functions due at this step read (SampledRegion.H,
// SphEngine::particlesNear), or all of them when one of them reads everything.
class StepCloud final : public functionObjects::CloudAccess
{
public:
    StepCloud(SphEngine& engine, const sphCase::CaseAxes& axes, SphRun::FetchStatistics& stats)
        : engine_(engine), axes_(axes), stats_(stats)
    {
    }
    void restrictTo(const functionObjects::SampledRegion& region) override
    {
        if (cloud_ && !whole_)
        {
            cloud_.reset(); // fetched for another region
        }
        region_ = region;
    }
    const sphCase::SphCloudData& cloud() override
    {
        if (!cloud_)
        {
            sph::ParticleSet ps;
            if (region_.isEverything())
            {
                ps = engine_.particles();
            }
            else
            {
                std::vector<EngineBox> boxes;
                for (const functionObjects::RegionBox& b : region_.boxes())
                {
                    // The case axes map to engine axes without a change of sign (CaseAxes.H).
                    boxes.push_back({axes_.vectorToEngine(b.min), axes_.vectorToEngine(b.max)});
                }
                ps = engine_.particlesNear(boxes);
            }
            stats_.add(ps.size(), engine_.particleCount());
            whole_ = region_.isEverything();
            cloud_ = sphCase::fromEngine(ps, axes_, engine_.parameters());
        }
        return *cloud_;
    }
    // The whole cloud of this step (a write time's).
    void set(sphCase::SphCloudData c)
    {
        cloud_ = std::move(c);
        whole_ = true;
    }
    void reset()
    {
        cloud_.reset();
        region_ = functionObjects::SampledRegion::everything();
    }

private:
    SphEngine& engine_;
    const sphCase::CaseAxes& axes_;
    SphRun::FetchStatistics& stats_;
    functionObjects::SampledRegion region_ = functionObjects::SampledRegion::everything();
    std::optional<sphCase::SphCloudData> cloud_;
    bool whole_ = false;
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
    sphCase::applyDevice(case_, device);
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
    for (const std::string& stale : removeStaleStagingDirectories(caseDir_))
    {
        log_ << "Removed " << stale << ": the unfinished write of a run that was killed\n";
    }
    startTime_ = runTime_->value();
    const std::string startName = runTime_->timeName();
    const fs::path timeDir = caseDir_ / startName;
    log_ << "Starting from time " << startName << "\n";

    const std::optional<sphCase::RunState> restart = sphCase::readRunState(timeDir);
    log_ << "Reading the SPH cloud " << case_.settings.cloudName << " of time " << startName
         << "\n";
    const sphCase::SphCloudData initial = sphCase::readSphCloud(timeDir, case_.settings.cloudName);
    const sph::ParticleSet particles = [&]
    {
        try
        {
            return sphCase::toEngine(initial, case_.axes);
        }
        catch (const FatalError& e)
        {
            throw FatalError(e.message() + " (the SPH cloud of time " + startName + " in \"" +
                             timeDir.string() + "\")");
        }
    }();
    sphCase::completeParameters(case_, particles, restart ? &*restart : nullptr);
    if (!restart)
    {
        // Geometry faults (phases without particles, overlaps, walls across a periodic axis):
        // before any time step.  A restart continues a state that already ran.
        sphCase::checkInitialParticles(case_, particles);
    }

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
         << (case_.settings.doublePrecision ? "double" : "single") << " precision, cells of "
         << (p.cellSizeMode == sph::CellSizeMode::H ? "h" : "2h")
         << (case_.settings.cellSizeAuto ? " (cellSize auto)" : "");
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
    setUpFaultChecks(particles, device, bool(options.makeEngine));

    if (case_.settings.writeVTK && !vtkIO::vtpWriterBuilt())
    {
        // A build without VTK (a bare GPU machine: bench/deviceTutorial) still writes the
        // OpenFOAM time directories, from which foamToVTK makes the VTK files elsewhere.
        log_ << "--> ScourSPH Warning : writeVTK (system/sphDict) is on, but this scourSphFoam "
                "was built without VTK: no VTK/*.vtp is written; the time directories hold the "
                "particles (foamToVTK -lagrangian converts them; writeVTK off silences this)\n";
    }
    else if (case_.settings.writeVTK)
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

std::vector<std::int32_t> SphRun::ownerCells(const sphCase::SphCloudData& c) const
{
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
    return cells;
}

sphCase::RunState SphRun::currentRunState() const
{
    const sph::Parameters<double>& p = engine_->parameters();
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
    return state;
}

sphCase::SphCloudData SphRun::writeCurrentTime()
{
    const sph::Parameters<double>& p = engine_->parameters();
    const sphCase::SphCloudData c =
        sphCase::fromEngine(current_ ? *current_ : engine_->particles(), case_.axes, p);
    const std::vector<std::int32_t> cells = ownerCells(c);
    const sphCase::RunState state = currentRunState();

    std::size_t leftOut = 0;
    try
    {
        runTime_->writeTimeDirectory(
            [&](TimeDirectoryWriter& dir)
            {
                leftOut = sphCase::writeSphCloud(dir, case_.settings.cloudName, c, cells,
                                                 runTime_->writeOptions());
                sphCase::writeRunState(dir, state);
            });
    }
    catch (const FatalError& e)
    {
        // TimeDirectoryWriter removed its temporary directory: nothing half-written is left.
        throw FatalError(e.message() + "\n    Time " + runTime_->timeName() +
                         " was not written (no part of it is left in the case); the time "
                         "directories written before are intact, and startFrom latestTime "
                         "restarts from the last of them");
    }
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
    StepCloud stepCloud(*engine_, case_.axes, fetches_);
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
        const std::vector<sph::ExcludedParticle> excluded = engine_->takeExcluded();
        checkStep(excluded, dt, endOfStep);
        reportExcluded(excluded, endOfStep);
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
        rememberGoodState();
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
            const auto start = std::chrono::steady_clock::now();
            if (functions_.afterStep(info, stepCloud, log_) > 0)
            {
                ++fetches_.functionSteps;
                fetches_.functionSeconds +=
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }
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

void SphRun::setUpFaultChecks(const sph::ParticleSet& initial, const std::string& device,
                              bool parallel)
{
    const sphCase::CaseSettings& s = case_.settings;
    const sph::Parameters<double>& p = engine_->parameters();
    stopOnLimits_ = s.onLimit == "stop";
    const sphCase::DerivedNumbers dn = sphCase::derivedNumbers(p, s.doublePrecision);
    // A step a thousand times shorter than at rest means accelerations a million times larger
    // (sqrt(h/|a|)) or a speed of sound a thousand times higher: a blow-up, not a flow.
    dtFloor_ = p.dtFixed > 0 ? 0.0 : s.dtFloor > 0 ? s.dtFloor : 1e-3 * dn.dtEstimate;
    // A copy of the particles every step costs about as much as one pass over them on the CPU,
    // but a transfer over PCIe on the GPU, or a gather of all ranks' particles to rank 0 in a
    // parallel run, which are then made every 100 steps.
    lastGoodEvery_ = std::uint64_t(s.lastGoodEvery > 0            ? s.lastGoodEvery
                                   : device == "cuda" || parallel ? 100
                                                                  : 1);
    lastGoodAdaptive_ = s.lastGoodEvery == 0 && (device == "cuda" || parallel);
    nextLastGoodStep_ = steps_ + lastGoodEvery_;
    lastCopyStep_ = steps_;
    lastCopyEnd_ = std::chrono::steady_clock::now();
    startSteps_ = steps_;
    enclosure_ = std::make_unique<sph::WallEnclosure>(initial, p);
    facts_.dtAtRest = dn.dtEstimate;
    facts_.dtFloor = dtFloor_;
    facts_.dtFixed = p.dtFixed;
    facts_.cfl = p.cfl;
    facts_.h = p.h;
    facts_.dp = p.dp;
    facts_.c0 = p.c0;
    facts_.rhoMinFactor = p.rhoMinFactor;
    facts_.rhoMaxFactor = p.rhoMaxFactor;
    facts_.speedMax = p.speedMax;
    lastGood_ = initial;
    lastGoodState_ = currentRunState();
    lastGoodTime_ = runTime_->control().uniformTime();

    log_ << "Fault checks: particles beyond the limits or out of the domain "
         << (stopOnLimits_ ? "stop the run" : "are excluded") << " (limits action " << s.onLimit
         << "); time step floor ";
    if (dtFloor_ > 0)
    {
        log_ << dtFloor_ << " s";
    }
    else
    {
        log_ << "off (dtFixed)";
    }
    log_ << "; last good state kept every " << lastGoodEvery_ << " steps"
         << (lastGoodAdaptive_ ? " or more (its copies at most 1% of the run's time)" : "")
         << "; wall escape check ";
    if (enclosure_->active())
    {
        log_ << "on";
        std::string open;
        const char* faces[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};
        for (int f = 0; f < 6; ++f)
        {
            if (enclosure_->openFace(f))
            {
                // Engine faces in case axes: report the case direction.
                const int k = f / 2;
                const sph::Vec3<double> e{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0,
                                          k == 2 ? 1.0 : 0.0};
                const std::array<double, 3> a = case_.axes.vectorToCase(e);
                const int c = a[0] != 0 ? 0 : a[1] != 0 ? 1 : 2;
                open += std::string(open.empty() ? "" : " ") + faces[2 * c + f % 2];
            }
        }
        log_ << (open.empty() ? " (the walls enclose the fluid)"
                              : " (the fluid's space is open towards " + open + ")");
    }
    else
    {
        log_ << "off (" << enclosure_->inactiveReason() << ")";
    }
    log_ << "\n";
}

void SphRun::checkStep(const std::vector<sph::ExcludedParticle>& excluded, double dt,
                       double endOfStep)
{
    current_.reset();
    const auto withReason = [&](int reason)
    {
        std::vector<sph::ExcludedParticle> out;
        for (const sph::ExcludedParticle& e : excluded)
        {
            if (e.reason == reason)
            {
                out.push_back(e);
                out.back().time = endOfStep;
            }
        }
        return out;
    };
    // A value that is not finite spreads to every neighbour in the next step: always a fault.
    const std::vector<sph::ExcludedParticle> nonFinite = withReason(sph::exclusionNotFinite);
    if (!nonFinite.empty())
    {
        stopOnFault(sph::FaultKind::notFinite, sph::exclusionNotFinite, nonFinite, dt, endOfStep);
    }
    if (stopOnLimits_ && !excluded.empty())
    {
        const int reason = excluded.front().reason;
        stopOnFault(sph::faultOfExclusion(reason), reason, withReason(reason), dt, endOfStep);
    }
    const auto asReported = [&](const sph::ParticleSet& ps, std::size_t i)
    {
        sph::ExcludedParticle e;
        e.id = ps.id[i];
        e.time = endOfStep;
        e.position = ps.position[i];
        e.velocity = ps.velocity[i];
        e.density = ps.density[i];
        return e;
    };
    const StepDiagnostics d = engine_->lastStepDiagnostics();
    if ((dtFloor_ > 0 && !(d.dtCriteria >= dtFloor_)) || !(dt > 0) || !std::isfinite(dt))
    {
        // The fastest particles are the likely seat of the blow-up.
        current_ = engine_->particles();
        std::vector<std::size_t> order(current_->size());
        for (std::size_t i = 0; i < order.size(); ++i)
        {
            order[i] = i;
        }
        const auto speed2 = [&](std::size_t i)
        {
            const sph::Vec3<double>& u = current_->velocity[i];
            const double s2 = u.x * u.x + u.y * u.y + u.z * u.z;
            return std::isfinite(s2) ? s2 : 1e300;
        };
        const std::size_t n = std::min<std::size_t>(5, order.size());
        std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(n), order.end(),
                          [&](std::size_t a, std::size_t b) { return speed2(a) > speed2(b); });
        std::vector<sph::ExcludedParticle> fastest;
        for (std::size_t k = 0; k < n; ++k)
        {
            fastest.push_back(asReported(*current_, order[k]));
        }
        stopOnFault(sph::FaultKind::dtCollapse, 0, fastest, dt, endOfStep);
    }
    if (steps_ + 1 >= nextLastGoodStep_)
    {
        const auto start = std::chrono::steady_clock::now();
        current_ = engine_->particles();
        const auto end = std::chrono::steady_clock::now();
        std::uint64_t every = lastGoodEvery_;
        if (lastGoodAdaptive_)
        {
            // The steps' own time since the last copy (or the set-up), against this copy's.
            const double copy = std::chrono::duration<double>(end - start).count();
            const double stepping = std::chrono::duration<double>(start - lastCopyEnd_).count() /
                                    double(steps_ + 1 - lastCopyStep_);
            if (stepping > 0)
            {
                every =
                    std::max(every, std::uint64_t(std::ceil(copy / (lastGoodShare * stepping))));
            }
        }
        lastCopyStep_ = steps_ + 1;
        lastCopyEnd_ = end;
        nextLastGoodStep_ = steps_ + 1 + every;
    }
    if (current_ && enclosure_->active())
    {
        std::vector<sph::ExcludedParticle> escaped;
        for (std::size_t i : enclosure_->escaped(*current_))
        {
            escaped.push_back(asReported(*current_, i));
        }
        if (!escaped.empty() && stopOnLimits_)
        {
            stopOnFault(sph::FaultKind::escapedWall, 0, escaped, dt, endOfStep);
        }
        for (const sph::ExcludedParticle& e : escaped)
        {
            if (escapeReported_.insert(e.id).second)
            {
                log_ << "--> ScourSPH Warning : particle " << e.id
                     << " escaped through the walls at t = " << endOfStep << " s; position "
                     << vec(case_.axes.pointToCase(e.position)) << ", velocity "
                     << vec(case_.axes.vectorToCase(e.velocity))
                     << " (limits { action stop; } stops the run on it)\n";
            }
        }
    }
}

void SphRun::rememberGoodState()
{
    if (!current_)
    {
        return;
    }
    lastGood_ = std::move(*current_);
    current_.reset();
    lastGoodState_ = currentRunState();
    lastGoodTime_ = runTime_->control().uniformTime();
}

fs::path SphRun::writeLastGoodState(bool& written)
{
    written = false;
    const fs::path dir = caseDir_ / lastGoodTime_.name;
    if (fs::is_directory(dir))
    {
        // A write time or the start time that is the last good state already: left as it is
        // (the start time may hold more than the cloud).
        std::optional<sphCase::RunState> there;
        try
        {
            there = sphCase::readRunState(dir);
        }
        catch (const std::exception&)
        {
        }
        if ((there && there->steps == lastGoodState_.steps) ||
            (!there && lastGoodState_.steps == startSteps_))
        {
            return dir;
        }
    }
    const sphCase::SphCloudData c =
        sphCase::fromEngine(lastGood_, case_.axes, engine_->parameters());
    TimeDirectoryWriter w(caseDir_, lastGoodTime_.name);
    writeUniformTime(w, lastGoodTime_, runTime_->writeOptions());
    sphCase::writeSphCloud(w, case_.settings.cloudName, c, ownerCells(c), runTime_->writeOptions());
    sphCase::writeRunState(w, lastGoodState_);
    w.commit();
    written = true;
    return dir;
}

void SphRun::stopOnFault(sph::FaultKind kind, int reason,
                         const std::vector<sph::ExcludedParticle>& involved, double dt,
                         double endOfStep)
{
    std::ostringstream os;
    os << std::setprecision(9) << "scourSphFoam stopped: " << sph::faultName(kind)
       << " at t = " << endOfStep << " s (step " << steps_ + 1 << ", deltaT " << dt << " s)";
    if (!involved.empty())
    {
        os << ", " << involved.size() << (involved.size() == 1 ? " particle" : " particles")
           << (kind == sph::FaultKind::dtCollapse ? " (the fastest)" : "") << ":";
    }
    const std::size_t shown = std::min<std::size_t>(10, involved.size());
    for (std::size_t k = 0; k < shown; ++k)
    {
        const sph::ExcludedParticle& e = involved[k];
        os << "\n    particle " << e.id << " at " << vec(case_.axes.pointToCase(e.position))
           << ", velocity " << vec(case_.axes.vectorToCase(e.velocity)) << ", density "
           << e.density;
        if (e.reason != sph::exclusionNone)
        {
            os << ": " << sph::exclusionReasonName(e.reason);
        }
    }
    if (involved.size() > shown)
    {
        os << "\n    ... and " << involved.size() - shown << " more";
    }
    sph::StepFacts f = facts_;
    const StepDiagnostics d = engine_->lastStepDiagnostics();
    f.dt = dt;
    f.dtCriteria = d.dtCriteria;
    f.maxSpeed = d.maxSpeed;
    f.maxAcceleration = d.maxAcceleration;
    f.maxSoundSpeed = d.maxSoundSpeed;
    os << "\n    Likely cause: " << sph::likelyCause(kind, reason, f, involved);
    try
    {
        bool written = false;
        const fs::path dir = writeLastGoodState(written);
        os << "\n    The last good state, time " << lastGoodTime_.name << " (step "
           << lastGoodState_.steps << "), " << (written ? "is written to" : "is in") << " \""
           << dir.string()
           << "\": fix the case and restart from it (startFrom latestTime restarts from it)";
    }
    catch (const std::exception& e)
    {
        os << "\n    The last good state (time " << lastGoodTime_.name
           << ") could not be written: " << e.what();
    }
    log_ << std::endl;
    throw FatalError(os.str());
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
    if (fetches_.functionSteps > 0)
    {
        log_ << "    function objects       = " << fetches_.functionSteps << " steps, "
             << 1e3 * fetches_.functionSeconds / double(fetches_.functionSteps)
             << " ms per step (their particle fetches included)\n";
    }
    if (fetches_.fetches > 0)
    {
        const double n = double(fetches_.fetches);
        log_ << "    particles fetched      = " << fetches_.maxFetched << " per fetch at most, "
             << fetches_.fetched / n << " on average, of " << fetches_.of / n << " ("
             << 100 * fetches_.fetched / fetches_.of << " %); " << fetches_.fetches
             << " fetches for the function objects\n";
    }
    log_ << "    particles excluded     = " << excludedTotal_ << "\n";
    std::istringstream report(engine_->backendReport());
    for (std::string line; std::getline(report, line);)
    {
        log_ << "    backend report         = " << line << "\n";
    }
    log_ << "\n";
}

} // namespace scour
