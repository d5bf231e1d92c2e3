#pragma once
// A controlDict function run during the run, as OpenFOAM's function objects are:
//
//   functions
//   {
//       minMax
//       {
//           type            sphFieldMinMax;
//           libs            ("libscourFunctionObjects.so"); // accepted, not needed
//           enabled         yes;
//           writeControl    timeStep;   // timeStep | writeTime (outputTime) | runTime |
//                                       // adjustableRunTime | clockTime | cpuTime | none
//           writeInterval   1;          // steps, write times or seconds
//           timeStart       0;          // active in [timeStart, timeEnd]
//           timeEnd         1e30;
//           ...the type's own entries...
//       }
//   }
//
// The controls follow OpenFOAM v1912's timeControl: timeStep: every writeInterval-th step
// (index % interval == 0); writeTime: every writeInterval-th write time of the solver; runTime
// and adjustableRunTime: when label((t - startTime + deltaT/2)/writeInterval) increases;
// clockTime/cpuTime: when label(seconds/writeInterval) increases; none: never.  executeControl
// and executeInterval are accepted for compatibility: the functions here compute when they write.
// Output goes to postProcessing/<name>/<startTime>/ (the run's start time, as OpenFOAM does).
// A function may declare the part of the domain it reads (region(), SampledRegion.H): the run
// then fetches only the particles there (a GPU run: a few cells instead of every particle).

#include "SampledRegion.H"
#include "SphCloud.H"

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace scour
{
class Dictionary;
}

namespace scour::functionObjects
{

// The state of the run after a step.
struct StepInfo
{
    double time = 0;
    double deltaT = 0;
    std::string timeName;
    std::int64_t timeIndex = 0;
    bool writeTime = false; // the solver writes this time
    double wallSeconds = 0;
    double cpuSeconds = 0;
};

// The particles of the current time in case coordinates; fetched from the engine only when a
// function asks (a GPU download).
class CloudAccess
{
public:
    virtual ~CloudAccess() = default;
    // The particles, at least those within the region of the last restrictTo (all of them when
    // there was none).
    virtual const sphCase::SphCloudData& cloud() = 0;
    // FunctionObjectList::afterStep tells, before the functions due at a step run, the union of
    // their regions: cloud() may then hold only the particles near it.  Default: ignored (the
    // whole cloud).
    virtual void restrictTo(const SampledRegion& /*region*/) {}
};

// What every function gets at construction.
struct RunContext
{
    std::filesystem::path caseDir;
    std::string startTimeName; // the run's start time (postProcessing/<name>/<startTime>/)
    double startTime = 0;
    int writePrecision = 6;
};

class FunctionObject
{
public:
    // Reads the common entries (FatalIOError for a bad control); "ownKeywords" are the type's.
    FunctionObject(std::string name, const Dictionary& dict, const RunContext& context,
                   const std::vector<std::string>& ownKeywords);
    virtual ~FunctionObject() = default;

    const std::string& name() const { return name_; }
    virtual std::string type() const = 0;

    // After every step (FunctionObjectList::afterStep): whether write() is due after "step"
    // (active and the write control says so; it advances the control's counters: once a step),
    // then write() itself for those due.
    bool dueAfter(const StepInfo& step);
    void execute(const StepInfo& step, CloudAccess& cloud, std::ostream& log)
    {
        write(step, cloud, log);
    }

    // The part of the domain write() reads (SampledRegion.H); default everything.
    virtual SampledRegion region() const { return SampledRegion::everything(); }

    // The common entries every type accepts.
    static const std::vector<std::string>& commonKeywords();

protected:
    virtual void write(const StepInfo& step, CloudAccess& cloud, std::ostream& log) = 0;

    // postProcessing/<name>/<startTime>/
    std::filesystem::path outputDir() const;
    const RunContext& context() const { return context_; }

private:
    enum class Control
    {
        timeStep,
        writeTime,
        runTime,
        clockTime,
        cpuTime,
        none
    };
    bool due(const StepInfo& step);

    std::string name_;
    RunContext context_;
    Control control_ = Control::timeStep;
    double interval_ = 1;
    double timeStart_ = -1e300;
    double timeEnd_ = 1e300;
    std::int64_t lastIndex_ = 0;
    std::int64_t writeTimes_ = 0;
};

// The functions of controlDict (none when it has no `functions`, or with -noFunctionObjects).
class FunctionObjectList
{
public:
    FunctionObjectList() = default;
    // FatalIOError for an unknown type (listing the valid ones) or a bad entry.
    FunctionObjectList(const Dictionary& controlDict, const RunContext& context);

    std::size_t size() const { return functions_.size(); }
    const FunctionObject& operator[](std::size_t i) const { return *functions_[i]; }
    // Runs every function due after the step; the union of their regions is given to
    // cloud.restrictTo first, so that one fetch serves them all.  Returns how many ran.
    std::size_t afterStep(const StepInfo& step, CloudAccess& cloud, std::ostream& log);

private:
    std::vector<std::unique_ptr<FunctionObject>> functions_;
};

} // namespace scour::functionObjects
