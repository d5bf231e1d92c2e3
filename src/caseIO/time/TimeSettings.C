#include "time/TimeSettings.H"

namespace scour
{

std::optional<StartFrom> startFromFromName(std::string_view name)
{
    if (name == "firstTime")
    {
        return StartFrom::firstTime;
    }
    if (name == "startTime")
    {
        return StartFrom::startTime;
    }
    if (name == "latestTime")
    {
        return StartFrom::latestTime;
    }
    return std::nullopt;
}

std::optional<StopAt> stopAtFromName(std::string_view name)
{
    if (name == "endTime")
    {
        return StopAt::endTime;
    }
    if (name == "writeNow")
    {
        return StopAt::writeNow;
    }
    if (name == "noWriteNow")
    {
        return StopAt::noWriteNow;
    }
    if (name == "nextWrite")
    {
        return StopAt::nextWrite;
    }
    return std::nullopt;
}

std::optional<WriteControl> writeControlFromName(std::string_view name)
{
    if (name == "timeStep")
    {
        return WriteControl::timeStep;
    }
    if (name == "runTime")
    {
        return WriteControl::runTime;
    }
    if (name == "adjustableRunTime" || name == "adjustable")
    {
        return WriteControl::adjustableRunTime;
    }
    if (name == "clockTime")
    {
        return WriteControl::clockTime;
    }
    if (name == "cpuTime")
    {
        return WriteControl::cpuTime;
    }
    return std::nullopt;
}

const char* writeControlName(WriteControl control)
{
    switch (control)
    {
    case WriteControl::timeStep:
        return "timeStep";
    case WriteControl::runTime:
        return "runTime";
    case WriteControl::adjustableRunTime:
        return "adjustableRunTime";
    case WriteControl::clockTime:
        return "clockTime";
    case WriteControl::cpuTime:
        return "cpuTime";
    }
    return "timeStep";
}

const char* stopAtName(StopAt stopAt)
{
    switch (stopAt)
    {
    case StopAt::endTime:
        return "endTime";
    case StopAt::writeNow:
        return "writeNow";
    case StopAt::noWriteNow:
        return "noWriteNow";
    case StopAt::nextWrite:
        return "nextWrite";
    }
    return "endTime";
}

} // namespace scour
