#pragma once
// One run of scourSphFoam on a case: everything is read and checked first (controlDict,
// sphDict, sphProperties, g, the start time's cloud, the mesh, the functions), so that a bad
// case stops before anything is written; then the time loop, the write times and the summary.

#include "CellLocatorHandle.H"
#include "FunctionObject.H"
#include "SphCase.H"
#include "SphCloud.H"
#include "SphEngine.H"
#include "VtpSeries.H"
#include "diagnostics/FaultReport.H"
#include "diagnostics/WallEnclosure.H"
#include "output/UniformTimeWriter.H"
#include "time/RunTime.H"

#include <RunClocks.H>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace scour
{

struct SphRunOptions
{
    std::optional<std::string> device; // -device
    std::optional<long> gpu;           // -gpu
    std::optional<long> threads;       // -threads
    bool functionObjects = true;       // not -noFunctionObjects
    // -parallel (ParallelRun.H): builds the engine instead of makeSphEngine (same arguments, and
    // the case axes to read system/decomposeParDict in case coordinates).
    std::function<std::unique_ptr<SphEngine>(
        const std::string& backend, bool doublePrecision, const sph::Parameters<double>& params,
        const sph::ParticleSet& particles, const sphCase::CaseAxes& axes)>
        makeEngine;
};

class SphRun
{
public:
    SphRun(const std::filesystem::path& caseDir, const SphRunOptions& options, std::ostream& log);
    ~SphRun();

    // The time loop; returns the exit code.
    int run();

    // The particles fetched from the engine for the function objects (region downloads where
    // they declare regions, SampledRegion.H) and the time the functions took, for the summary.
    struct FetchStatistics
    {
        std::uint64_t fetches = 0;
        double fetched = 0;              // particles, summed over the fetches
        double of = 0;                   // the engine's particles at those fetches, summed
        std::size_t maxFetched = 0;      // the most in one fetch
        std::uint64_t functionSteps = 0; // steps at which a function ran
        double functionSeconds = 0;      // their wall time, the fetches included
        void add(std::size_t n, std::size_t total)
        {
            ++fetches;
            fetched += double(n);
            of += double(total);
            maxFetched = n > maxFetched ? n : maxFetched;
        }
    };

private:
    // Writes the current time directory (and VTK); returns the particles written.
    sphCase::SphCloudData writeCurrentTime();
    // The restart state of the current time.
    sphCase::RunState currentRunState() const;
    // The owner cells of the cloud's positions (empty without a mesh).
    std::vector<std::int32_t> ownerCells(const sphCase::SphCloudData& cloud) const;

    // Fault handling (docs/reliability.md).  checkStep looks at the step just taken (not yet
    // counted: time_ and steps_ are still those before it): values not finite, exclusions under
    // limits { action stop; }, the time step against dtFloor, particles escaped through the
    // walls; a fault writes the last good state and throws the report.  rememberGoodState
    // keeps the state after a good step (every lastGoodEvery steps, or more: lastGoodAdaptive_).
    // parallel: a copy of the particles is a gather to rank 0 (-parallel).
    void setUpFaultChecks(const sph::ParticleSet& initial, const std::string& device,
                          bool parallel);
    void checkStep(const std::vector<sph::ExcludedParticle>& excluded, double dt, double endOfStep);
    void rememberGoodState();
    [[noreturn]] void stopOnFault(sph::FaultKind kind, int reason,
                                  const std::vector<sph::ExcludedParticle>& involved, double dt,
                                  double endOfStep);
    // Writes the last good state unless its time directory already holds it; returns the
    // directory and sets "written".
    std::filesystem::path writeLastGoodState(bool& written);
    void writeVtk(const sphCase::SphCloudData& cloud, double time, std::int64_t index);
    void reportExcluded(const std::vector<sph::ExcludedParticle>& excluded, double time);
    void applyWriteAlignment();
    // The time to the next stop (end time or, under adjustableRunTime, write time); atWriteTime:
    // the stop is a write time.
    double nextStopIn(bool& atWriteTime) const;
    void summary();
    // RunTime::running(), re-reading controlDict when modified (a bad re-read is a warning).
    bool keepRunning();

    std::filesystem::path caseDir_;
    std::ostream& log_;
    RunClocks clocks_;
    std::unique_ptr<RunTime> runTime_;
    sphCase::SphCase case_;
    std::unique_ptr<CellLocatorHandle> mesh_;
    std::unique_ptr<SphEngine> engine_;
    functionObjects::FunctionObjectList functions_;
    std::unique_ptr<vtkIO::VtpSeries> series_;

    double time_ = 0;         // the engine time, exact
    std::uint64_t steps_ = 0; // total steps since time 0
    std::uint64_t runSteps_ = 0;
    double lastDeltaT_ = 0;
    double writeOrigin_ = 0;
    bool alignWrites_ = false; // adjustableRunTime: steps shortened to land on write times
    double alignInterval_ = 0;
    double maxDeltaT_ = 1e30;
    double startTime_ = 0;
    std::uint64_t excludedTotal_ = 0;
    double particleSteps_ = 0;
    FetchStatistics fetches_;

    // Fault handling.
    bool stopOnLimits_ = false; // sphDict limits { action stop; }
    double dtFloor_ = 0;        // 0: no floor (dtFixed)
    std::uint64_t lastGoodEvery_ = 1;
    // Without limits { lastGoodEvery N; } on a GPU or parallel run: the copies are spaced so
    // that they take at most lastGoodShare of the run's time (a full download: about 0.55 s at
    // 3.5 M particles on an H100's host, 5.5 ms a step at every 100; docs/performance.md).
    bool lastGoodAdaptive_ = false;
    static constexpr double lastGoodShare = 0.01;
    std::uint64_t nextLastGoodStep_ = 1; // the step count (steps_ + 1) of the next copy
    std::uint64_t lastCopyStep_ = 0;     // ... and of the last one
    std::chrono::steady_clock::time_point lastCopyEnd_{};
    std::uint64_t startSteps_ = 0; // steps_ at the start of this run
    std::unique_ptr<sph::WallEnclosure> enclosure_;
    std::set<std::uint32_t> escapeReported_;  // under action exclude: warned once per particle
    sph::StepFacts facts_;                    // the constant part
    std::optional<sph::ParticleSet> current_; // downloaded in checkStep for this step
    sph::ParticleSet lastGood_;
    sphCase::RunState lastGoodState_;
    UniformTime lastGoodTime_;
};

} // namespace scour
