#pragma once
// The time-control entries of system/controlDict, as plain values.  Defaults are what OpenFOAM
// v1912 uses when an entry is absent (Time::setControls and Time::readDict): startFrom
// latestTime, stopAt endTime, endTime 0, writeControl timeStep, purgeWrite 0, timeFormat
// general, timePrecision 6, writePrecision 6, ascii, uncompressed, runTimeModifiable false (the
// tutorials set it to yes), adjustTimeStep false.  deltaT and writeInterval have no default.

#include "output/WriteOptions.H"
#include "time/TimeName.H"

#include <optional>
#include <string_view>

namespace scour
{

enum class StartFrom
{
    firstTime,
    startTime,
    latestTime
};

enum class StopAt
{
    endTime,
    writeNow,
    noWriteNow,
    nextWrite
};

enum class WriteControl
{
    timeStep,          // every writeInterval time steps
    runTime,           // at the first step past each multiple of writeInterval (see TimeControl)
    adjustableRunTime, // as runTime, with deltaT adjusted so that the multiples are hit exactly
    clockTime,         // every writeInterval seconds of wall-clock time
    cpuTime            // every writeInterval seconds of CPU time
};

struct TimeSettings
{
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    StopAt stopAt = StopAt::endTime;
    double endTime = 0;
    double deltaT = 0;
    WriteControl writeControl = WriteControl::timeStep;
    double writeInterval = 0;
    int purgeWrite = 0;
    TimeFormat timeFormat = TimeFormat::general;
    int timePrecision = 6;
    bool runTimeModifiable = false;
    // Only decides whether a restart takes deltaT from <startTime>/uniform/time (OpenFOAM reads
    // it there only when the solver adjusts its time step).
    bool adjustTimeStep = false;
    WriteOptions write; // writeFormat, writePrecision, writeCompression
};

std::optional<StartFrom> startFromFromName(std::string_view name);
std::optional<StopAt> stopAtFromName(std::string_view name);
// Also accepts "adjustable", the alias OpenFOAM v1912 and its damBreak tutorial use.
std::optional<WriteControl> writeControlFromName(std::string_view name);
const char* writeControlName(WriteControl control);
const char* stopAtName(StopAt stopAt);

} // namespace scour
