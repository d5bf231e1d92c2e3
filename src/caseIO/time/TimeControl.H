#pragma once
// The time loop of an OpenFOAM solver with controlDict's semantics (OpenFOAM v1912 Time:
// setControls, readDict, setDeltaT/adjustDeltaT, operator++, run, writeObject), driven by plain
// settings so that it can be tested without files; RunTime (time/RunTime.H) binds it to a case.
//
//   TimeControl time(settings);
//   time.start(listTimes(caseDir));
//   while (time.running())
//   {
//       const double dt = time.advance(wantedDt); // adjusted under adjustableRunTime
//       ... one SPH step of dt ...
//       if (time.writeTime()) { ... write time.timeName() ...; purge(time.recordWrite()); }
//   }
//
// The rules, as OpenFOAM applies them:
// * The loop runs while t < endTime - deltaT/2.
// * advance(dt) sets deltaT; under adjustableRunTime it is first adjusted so that the next write
//   time is hit exactly: n = max(1, round(timeToNextWrite/dt)) steps of timeToNextWrite/n, kept
//   within [dt/5, 2 dt].  Then t += deltaT and the time index increases by one.
// * Write times: timeStep: index % writeInterval == 0; runTime and adjustableRunTime: when
//   label((t - startTime + deltaT/2)/writeInterval) exceeds the last written interval index;
//   clockTime/cpuTime: when label(seconds/writeInterval) increases.
// * stopAt writeNow / noWriteNow stop after the next step (writing it or not); nextWrite stops
//   at the next write time.  A write request (requestWriteNow, e.g. from a signal handler)
//   makes the next step a write time.
// * At a write time whose name, read back as a number, is further than
//   max(min(10^-precision, deltaT/10), 1e-15) from the time, timePrecision is increased until
//   the name is exact enough (OpenFOAM warns "Increased the timePrecision from 6 to 7 ...").
// * purgeWrite N keeps the last N time directories written by this run.
// * On a re-read controlDict (runTimeModifiable): endTime, stopAt, writeControl,
//   writeInterval (the interval index is rescaled), purgeWrite, timeFormat and timePrecision
//   take effect at once; deltaT only while advance(dt) has never set it.

#include "output/UniformTimeWriter.H"
#include "time/TimeList.H"
#include "time/TimeSettings.H"

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace scour
{

// What <startTime>/uniform/time holds (entries absent from the file are left empty).
struct StoredTimeState
{
    std::optional<double> value;
    std::optional<std::string> name;
    std::optional<std::int64_t> index;
    std::optional<double> deltaT;
    std::optional<double> deltaT0;
};

class TimeControl
{
public:
    using label = std::int64_t;

    // Seconds since an arbitrary origin, wall clock and CPU (replaceable for tests).
    struct Clocks
    {
        std::function<double()> wallSeconds;
        std::function<double()> cpuSeconds;
    };
    static Clocks systemClocks();

    // Receives OpenFOAM's warnings (time precision increased, inconsistent uniform/time, ...);
    // the default prints them on stderr as "--> FOAM Warning : ...".
    using WarningHandler = std::function<void(const std::string&)>;

    // FatalError for invalid settings (deltaT <= 0, writeInterval < 1 under timeStep, ...).
    explicit TimeControl(const TimeSettings& settings, Clocks clocks = systemClocks(),
                         WarningHandler warn = {});
    TimeControl(const TimeControl&) = delete;
    TimeControl& operator=(const TimeControl&) = delete;

    // The start time startFrom selects from the case's time directories (firstTime: the first,
    // latestTime: the last, 0 when there is none; startTime: settings.startTime).
    static double selectStartTime(const TimeSettings& settings,
                                  const std::vector<TimeInstant>& times);

    // Sets the time to the start time.  When the start time's name (at timePrecision) is not
    // among "times", higher precisions are tried and the one matching a directory is kept.
    // "readStored" (optional) returns the start directory's uniform/time, whose index (and
    // deltaT0, and deltaT under adjustTimeStep) the run continues from.
    void
    start(const std::vector<TimeInstant>& times,
          const std::function<std::optional<StoredTimeState>(const std::string&)>& readStored = {});

    // True while t < endTime - deltaT/2.
    bool running() const;
    // True once t > endTime + deltaT/2.
    bool end() const;

    // Sets deltaT to "deltaT" (adjusted under adjustableRunTime), advances one step and returns
    // the deltaT used.  FatalError unless deltaT > 0 and finite.
    double advance(double deltaT);
    // Advances one step with the current deltaT, unadjusted (OpenFOAM's runTime++).
    double advance();

    bool writeTime() const { return writeTime_; }
    double value() const { return value_; }
    const std::string& timeName() const { return name_; }
    label timeIndex() const { return index_; }
    label startTimeIndex() const { return startTimeIndex_; }
    double startTime() const { return startTime_; }
    double endTime() const { return endTime_; }
    double deltaT() const { return deltaT_; }
    double deltaT0() const { return deltaT0_; }
    int timePrecision() const { return precision_; }
    TimeFormat timeFormat() const { return format_; }
    StopAt stopAt() const { return stopAt_; }
    WriteControl writeControl() const { return writeControl_; }
    double writeInterval() const { return writeInterval_; }
    const WriteOptions& writeOptions() const { return writeOptions_; }
    bool runTimeModifiable() const { return runTimeModifiable_; }
    const TimeSettings& settings() const { return settings_; }

    // The name of time "t" with the current format and precision.
    std::string timeName(double t) const { return formatTime(t, format_, precision_); }

    // Makes the next step a write time (OpenFOAM's writeNow signal); the run goes on.
    // Async-signal-safe: it only sets a lock-free atomic flag.
    void requestWriteNow() noexcept { writeNowRequested_.store(true); }
    // Makes the next step a write time and the last one (stopAt writeNow; for SIGTERM).
    // Async-signal-safe.
    void requestStopAtWriteNow() noexcept { stopAtWriteNowRequested_.store(true); }

    // Applies re-read settings (runTimeModifiable) with OpenFOAM's readDict semantics.
    void updateSettings(const TimeSettings& settings);

    // To be called once the current write time's directory has been written: returns the time
    // directories to delete so that only the last purgeWrite written by this run remain.
    std::vector<std::string> recordWrite();

    // The uniform/time entries of the current time.
    UniformTime uniformTime() const;

private:
    void applySettings(const TimeSettings& settings);
    void setTime(double t, label index);
    void adjustDeltaT();
    void increment();
    void warn(const std::string& message) const;

    TimeSettings settings_;
    Clocks clocks_;
    WarningHandler warn_;
    double wallStart_ = 0;
    double cpuStart_ = 0;

    double value_ = 0;
    std::string name_;
    label index_ = 0;
    label startTimeIndex_ = 0;
    double startTime_ = 0;
    double endTime_ = 0;
    double deltaT_ = 0;
    double deltaT0_ = 0;
    double deltaTSave_ = 0;
    bool deltaTchanged_ = false;

    StopAt stopAt_ = StopAt::endTime;
    WriteControl writeControl_ = WriteControl::timeStep;
    double writeInterval_;
    label writeTimeIndex_ = 0;
    int purgeWrite_ = 0;
    TimeFormat format_ = TimeFormat::general;
    int precision_ = 6;
    WriteOptions writeOptions_;
    bool runTimeModifiable_ = false;

    bool writeTime_ = false;
    bool writeOnce_ = false;
    std::deque<std::string> previousWriteTimes_;

    std::atomic<bool> writeNowRequested_{false};
    std::atomic<bool> stopAtWriteNowRequested_{false};
};

} // namespace scour
