#include "FunctionObject.H"

#include "FunctionObjectTable.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <cmath>
#include <limits>
#include <ostream>

namespace scour::functionObjects
{

namespace
{
std::int64_t toLabel(double x)
{
    if (!(std::fabs(x) < 9.0e18))
    {
        return x < 0 ? std::numeric_limits<std::int64_t>::min()
                     : std::numeric_limits<std::int64_t>::max();
    }
    return static_cast<std::int64_t>(x);
}
} // namespace

const std::vector<std::string>& FunctionObject::commonKeywords()
{
    static const std::vector<std::string> k{
        "type",         "libs",          "enabled",        "log",
        "writeControl", "writeInterval", "executeControl", "executeInterval",
        "timeStart",    "timeEnd",       "region"};
    return k;
}

FunctionObject::FunctionObject(std::string name, const Dictionary& dict, const RunContext& context,
                               const std::vector<std::string>& ownKeywords)
    : name_(std::move(name)), context_(context)
{
    std::vector<std::string> allowed = commonKeywords();
    allowed.insert(allowed.end(), ownKeywords.begin(), ownKeywords.end());
    dict.checkKeywords(allowed);
    const std::string control = dict.getCheckOrDefault<std::string>(
        "writeControl", "timeStep",
        oneOf({"timeStep", "writeTime", "outputTime", "runTime", "adjustableRunTime", "adjustable",
               "clockTime", "cpuTime", "none"}),
        "timeStep, writeTime, outputTime, runTime, adjustableRunTime, clockTime, cpuTime or none");
    if (control == "timeStep")
    {
        control_ = Control::timeStep;
    }
    else if (control == "writeTime" || control == "outputTime")
    {
        control_ = Control::writeTime;
    }
    else if (control == "runTime" || control == "adjustableRunTime" || control == "adjustable")
    {
        control_ = Control::runTime;
    }
    else if (control == "clockTime")
    {
        control_ = Control::clockTime;
    }
    else if (control == "cpuTime")
    {
        control_ = Control::cpuTime;
    }
    else
    {
        control_ = Control::none;
    }
    interval_ = dict.getCheckOrDefault<double>("writeInterval", 1.0, positive(), "> 0");
    if ((control_ == Control::timeStep || control_ == Control::writeTime) && toLabel(interval_) < 1)
    {
        dict.getCheck<double>(
            "writeInterval", [](double v) { return v >= 1; }, ">= 1 for writeControl " + control);
    }
    timeStart_ = dict.getOrDefault<double>("timeStart", -1e300);
    timeEnd_ = dict.getOrDefault<double>("timeEnd", 1e300);
}

std::filesystem::path FunctionObject::outputDir() const
{
    return context_.caseDir / "postProcessing" / name_ / context_.startTimeName;
}

bool FunctionObject::due(const StepInfo& s)
{
    switch (control_)
    {
    case Control::timeStep:
        return s.timeIndex % toLabel(interval_) == 0;
    case Control::writeTime:
        if (!s.writeTime)
        {
            return false;
        }
        ++writeTimes_;
        return writeTimes_ % toLabel(interval_) == 0;
    case Control::runTime:
    {
        const std::int64_t i =
            toLabel(((s.time - context_.startTime) + 0.5 * s.deltaT) / interval_);
        if (i > lastIndex_)
        {
            lastIndex_ = i;
            return true;
        }
        return false;
    }
    case Control::clockTime:
    case Control::cpuTime:
    {
        const double secs = control_ == Control::clockTime ? s.wallSeconds : s.cpuSeconds;
        const std::int64_t i = toLabel(secs / interval_);
        if (i > lastIndex_)
        {
            lastIndex_ = i;
            return true;
        }
        return false;
    }
    case Control::none:
        return false;
    }
    return false;
}

bool FunctionObject::dueAfter(const StepInfo& step)
{
    // The interval counters advance only while active (OpenFOAM's timeControl::execute).
    if (step.time < timeStart_ || step.time > timeEnd_)
    {
        return false;
    }
    return due(step);
}

FunctionObjectList::FunctionObjectList(const Dictionary& controlDict, const RunContext& context)
{
    const Dictionary* functions = controlDict.findDict("functions");
    if (!functions)
    {
        if (controlDict.found("functions"))
        {
            const Entry& e = controlDict.lookupEntry("functions");
            throw FatalIOError("functions must be a dictionary { name { type ...; } }", e.file(),
                               e.line(), "functions");
        }
        return;
    }
    for (const std::string& name : functions->keys(false))
    {
        if (!functions->isDict(name))
        {
            const Entry& e = functions->lookupEntry(name);
            throw FatalIOError("function " + name + " must be a dictionary { type ...; }", e.file(),
                               e.line(), name);
        }
        const Dictionary& d = functions->subDict(name);
        if (!d.getOrDefault<bool>("enabled", true))
        {
            continue;
        }
        functions_.push_back(FunctionObjectTable::create(name, d, context));
    }
}

std::size_t FunctionObjectList::afterStep(const StepInfo& step, CloudAccess& cloud,
                                          std::ostream& log)
{
    std::vector<FunctionObject*> due;
    SampledRegion region;
    for (auto& f : functions_)
    {
        if (f->dueAfter(step))
        {
            due.push_back(f.get());
            region.add(f->region());
        }
    }
    if (!due.empty())
    {
        cloud.restrictTo(region);
    }
    for (FunctionObject* f : due)
    {
        f->execute(step, cloud, log);
    }
    return due.size();
}

} // namespace scour::functionObjects
