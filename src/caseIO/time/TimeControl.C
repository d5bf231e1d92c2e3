#include "time/TimeControl.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <limits>

namespace scour
{

namespace
{
// OpenFOAM's double-precision GREAT and SMALL (Scalar.H): endTime is GREAT when stopAt is not
// endTime; SMALL bounds the time-name tolerance and the snap to zero.
constexpr double great = 1.0e+15;
constexpr double small = 1.0e-15;
// OpenFOAM's labelMax for 32-bit labels: adjustDeltaT leaves deltaT alone beyond it.
constexpr double labelMax = 2147483647.0;

TimeControl::label toLabel(double x)
{
    // Truncation toward zero, as OpenFOAM's label(x); clamped where its int32 would overflow.
    if (!(std::fabs(x) < 9.0e18))
    {
        return x < 0 ? std::numeric_limits<TimeControl::label>::min()
                     : std::numeric_limits<TimeControl::label>::max();
    }
    return static_cast<TimeControl::label>(x);
}

std::string text(double x)
{
    return formatTime(x, TimeFormat::general, 6);
}
} // namespace

TimeControl::Clocks TimeControl::systemClocks()
{
    return Clocks{[]
                  {
                      using namespace std::chrono;
                      return duration<double>(steady_clock::now().time_since_epoch()).count();
                  },
                  [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }};
}

TimeControl::TimeControl(const TimeSettings& settings, Clocks clocks, WarningHandler warn)
    : settings_(settings), clocks_(std::move(clocks)), warn_(std::move(warn)), writeInterval_(great)
{
    if (!clocks_.wallSeconds || !clocks_.cpuSeconds)
    {
        clocks_ = systemClocks();
    }
    applySettings(settings);
    setTime(0, 0);
    deltaTSave_ = deltaT_;
    deltaT0_ = deltaT_;
    wallStart_ = clocks_.wallSeconds();
    cpuStart_ = clocks_.cpuSeconds();
}

void TimeControl::warn(const std::string& message) const
{
    if (warn_)
    {
        warn_(message);
    }
    else
    {
        std::cerr << "--> FOAM Warning : " << message << std::endl;
    }
}

void TimeControl::applySettings(const TimeSettings& s)
{
    // Validate everything first so that a bad re-read changes nothing.
    if (!deltaTchanged_ && !(s.deltaT > 0 && std::isfinite(s.deltaT)))
    {
        throw FatalError("deltaT " + text(s.deltaT) + " is not a positive number");
    }
    if (!(s.writeInterval > 0 && std::isfinite(s.writeInterval)))
    {
        throw FatalError("writeInterval " + text(s.writeInterval) + " is not a positive number");
    }
    if (s.writeControl == WriteControl::timeStep && toLabel(s.writeInterval) < 1)
    {
        throw FatalError("writeInterval < 1 for writeControl timeStep");
    }
    if (s.timePrecision < 0 || s.timePrecision > 30)
    {
        throw FatalError("timePrecision " + std::to_string(s.timePrecision) +
                         " is outside [0, 30]");
    }
    if (s.stopAt == StopAt::endTime && !std::isfinite(s.endTime))
    {
        throw FatalError("endTime is not a finite number");
    }

    settings_ = s;
    if (!deltaTchanged_)
    {
        deltaT_ = s.deltaT;
    }
    writeControl_ = s.writeControl;
    const double oldWriteInterval = writeInterval_;
    writeInterval_ = s.writeInterval;
    if (oldWriteInterval != writeInterval_ && (writeControl_ == WriteControl::runTime ||
                                               writeControl_ == WriteControl::adjustableRunTime))
    {
        // Keep the index of the last written interval in units of the new interval.
        writeTimeIndex_ =
            toLabel(static_cast<double>(writeTimeIndex_) * oldWriteInterval / writeInterval_);
    }
    purgeWrite_ = s.purgeWrite;
    if (purgeWrite_ < 0)
    {
        warn("invalid value for purgeWrite " + std::to_string(purgeWrite_) +
             ", should be >= 0, setting to 0");
        purgeWrite_ = 0;
    }
    format_ = s.timeFormat;
    precision_ = s.timePrecision;
    stopAt_ = s.stopAt;
    endTime_ = stopAt_ == StopAt::endTime ? s.endTime : great;
    name_ = timeName(value_);
    writeOptions_ = s.write;
    runTimeModifiable_ = s.runTimeModifiable;
}

void TimeControl::updateSettings(const TimeSettings& settings)
{
    applySettings(settings);
}

void TimeControl::setTime(double t, label index)
{
    value_ = t;
    name_ = timeName(t);
    index_ = index;
}

double TimeControl::selectStartTime(const TimeSettings& settings,
                                    const std::vector<TimeInstant>& times)
{
    switch (settings.startFrom)
    {
    case StartFrom::startTime:
        return settings.startTime;
    case StartFrom::firstTime:
        return times.empty() ? 0.0 : times.front().value;
    case StartFrom::latestTime:
        return times.empty() ? 0.0 : times.back().value;
    }
    return settings.startTime;
}

void TimeControl::start(
    const std::vector<TimeInstant>& times,
    const std::function<std::optional<StoredTimeState>(const std::string&)>& readStored)
{
    startTime_ = selectStartTime(settings_, times);
    if (!std::isfinite(startTime_))
    {
        throw FatalError("startTime is not a finite number");
    }
    setTime(startTime_, 0);
    deltaTSave_ = deltaT_;
    deltaT0_ = deltaT_;
    writeTimeIndex_ = 0;
    writeTime_ = false;
    previousWriteTimes_.clear();

    auto exists = [&times](const std::string& name)
    {
        return std::any_of(times.begin(), times.end(),
                           [&name](const TimeInstant& t) { return t.name == name; });
    };

    // A start directory written at a higher precision than timePrecision ("0.0123456789" with
    // precision 6): find the precision whose name matches, scanning down from the maximum and
    // stopping where more digits no longer change the name.
    if (!exists(name_))
    {
        const int oldPrecision = precision_;
        int requiredPrecision = -1;
        std::string oldName = name_;
        for (int p = maxTimePrecision; p > oldPrecision; --p)
        {
            const std::string newName = formatTime(startTime_, format_, p);
            if (newName == oldName)
            {
                break;
            }
            oldName = newName;
            if (exists(newName))
            {
                requiredPrecision = p;
            }
        }
        if (requiredPrecision > 0)
        {
            precision_ = requiredPrecision;
            setTime(startTime_, 0);
            warn("Increasing the timePrecision from " + std::to_string(oldPrecision) + " to " +
                 std::to_string(precision_) +
                 " to support the formatting of the current time directory " + name_);
        }
        else
        {
            precision_ = oldPrecision;
            setTime(startTime_, 0);
        }
    }

    const std::optional<StoredTimeState> stored =
        readStored ? readStored(name_) : std::optional<StoredTimeState>();
    if (stored)
    {
        // deltaT is taken from the file only when the solver adjusts its time step; otherwise
        // controlDict's deltaT holds.
        if (settings_.adjustTimeStep && stored->deltaT)
        {
            deltaT_ = *stored->deltaT;
            deltaTSave_ = deltaT_;
            deltaT0_ = deltaT_;
        }
        if (stored->deltaT0)
        {
            deltaT0_ = *stored->deltaT0;
        }
        if (stored->index)
        {
            startTimeIndex_ = *stored->index;
            index_ = startTimeIndex_;
        }
        const bool sameName = stored->name && *stored->name == name_;
        if (!sameName && stored->value && timeName(*stored->value) != name_)
        {
            warn("Time read from time dictionary " + timeName(*stored->value) +
                 " differs from actual time " + name_ +
                 ". This may cause unexpected database behaviour.");
        }
    }
    else
    {
        startTimeIndex_ = 0;
    }
    wallStart_ = clocks_.wallSeconds();
    cpuStart_ = clocks_.cpuSeconds();
}

bool TimeControl::running() const
{
    return value_ < (endTime_ - 0.5 * deltaT_);
}

bool TimeControl::end() const
{
    return value_ > (endTime_ + 0.5 * deltaT_);
}

void TimeControl::adjustDeltaT()
{
    if (writeControl_ != WriteControl::adjustableRunTime)
    {
        return;
    }
    const double timeToNextWrite = std::max(
        0.0, static_cast<double>(writeTimeIndex_ + 1) * writeInterval_ - (value_ - startTime_));
    const double nSteps = timeToNextWrite / deltaT_;
    if (nSteps < labelMax)
    {
        // Round to the nearest whole number of steps (at least one) and split the remaining
        // time evenly, changing deltaT by no more than a factor 2 up or 5 down.
        const double nStepsToNextWrite = std::max(1.0, std::round(nSteps));
        const double newDeltaT = timeToNextWrite / nStepsToNextWrite;
        if (newDeltaT >= deltaT_)
        {
            deltaT_ = std::min(newDeltaT, 2.0 * deltaT_);
        }
        else
        {
            deltaT_ = std::max(newDeltaT, 0.2 * deltaT_);
        }
    }
}

double TimeControl::advance(double deltaT)
{
    if (!(deltaT > 0 && std::isfinite(deltaT)))
    {
        throw FatalError("time step " + text(deltaT) + " at time " + name_ +
                         " is not a positive number");
    }
    deltaT_ = deltaT;
    deltaTchanged_ = true;
    adjustDeltaT();
    increment();
    return deltaT_;
}

double TimeControl::advance()
{
    increment();
    return deltaT_;
}

void TimeControl::increment()
{
    deltaT0_ = deltaTSave_;
    deltaTSave_ = deltaT_;

    const double oldTimeValue = value_;
    const std::string oldTimeName = name_;

    setTime(value_ + deltaT_, index_ + 1);

    // A time within round-off of zero is zero (a run starting at a negative time).
    if (std::fabs(value_) < 10 * small * deltaT_)
    {
        setTime(0.0, index_);
    }

    if (stopAtWriteNowRequested_.exchange(false))
    {
        stopAt_ = StopAt::writeNow;
    }
    if (writeNowRequested_.exchange(false))
    {
        writeOnce_ = true;
    }

    writeTime_ = false;
    switch (writeControl_)
    {
    case WriteControl::timeStep:
        writeTime_ = (index_ % toLabel(writeInterval_)) == 0;
        break;
    case WriteControl::runTime:
    case WriteControl::adjustableRunTime:
    {
        const label writeIndex = toLabel(((value_ - startTime_) + 0.5 * deltaT_) / writeInterval_);
        if (writeIndex > writeTimeIndex_)
        {
            writeTime_ = true;
            writeTimeIndex_ = writeIndex;
        }
        break;
    }
    case WriteControl::cpuTime:
    {
        const label writeIndex = toLabel((clocks_.cpuSeconds() - cpuStart_) / writeInterval_);
        if (writeIndex > writeTimeIndex_)
        {
            writeTime_ = true;
            writeTimeIndex_ = writeIndex;
        }
        break;
    }
    case WriteControl::clockTime:
    {
        // Whole seconds, as OpenFOAM's clockTime counts them.
        const double seconds = static_cast<double>(toLabel(clocks_.wallSeconds() - wallStart_));
        const label writeIndex = toLabel(seconds / writeInterval_);
        if (writeIndex > writeTimeIndex_)
        {
            writeTime_ = true;
            writeTimeIndex_ = writeIndex;
        }
        break;
    }
    }

    // stopAt other than endTime: make this step the last one.
    if (!end())
    {
        if (stopAt_ == StopAt::noWriteNow)
        {
            endTime_ = value_;
        }
        else if (stopAt_ == StopAt::writeNow)
        {
            endTime_ = value_;
            writeTime_ = true;
        }
        else if (stopAt_ == StopAt::nextWrite && writeTime_)
        {
            endTime_ = value_;
        }
    }

    if (writeOnce_)
    {
        writeTime_ = true;
        writeOnce_ = false;
    }

    if (writeTime_)
    {
        // The name of a write time must read back as (close to) the time itself, or
        // successive writes could land in the same directory.
        const double timeTol =
            std::max(std::min(std::pow(10.0, -precision_), 0.1 * deltaT_), small);
        std::optional<double> nameValue = readTimeName(name_);
        if (nameValue && std::fabs(*nameValue - oldTimeValue - deltaT_) > timeTol)
        {
            const int oldPrecision = precision_;
            while (precision_ < maxTimePrecision && nameValue &&
                   std::fabs(*nameValue - oldTimeValue - deltaT_) > timeTol)
            {
                ++precision_;
                setTime(value_, index_);
                nameValue = readTimeName(name_);
            }
            if (precision_ != oldPrecision)
            {
                warn("Increased the timePrecision from " + std::to_string(oldPrecision) + " to " +
                     std::to_string(precision_) + " to distinguish between timeNames at time " +
                     name_);
                if (precision_ == maxTimePrecision)
                {
                    warn("Current time name " + name_ +
                         ": the maximum time precision has been reached, which might result "
                         "in overwriting previous results.");
                }
                const std::optional<double> oldNameValue = readTimeName(oldTimeName);
                if (nameValue && oldNameValue &&
                    ((*nameValue - *oldNameValue >= 0) != (deltaT_ >= 0)))
                {
                    warn("Current time name " + name_ +
                         " is set to an instance prior to the previous one " + oldTimeName +
                         ". This might result in temporal discontinuities.");
                }
            }
        }
    }
}

std::vector<std::string> TimeControl::recordWrite()
{
    std::vector<std::string> purge;
    if (writeTime_ && purgeWrite_ > 0)
    {
        if (previousWriteTimes_.empty() || previousWriteTimes_.back() != name_)
        {
            previousWriteTimes_.push_back(name_);
        }
        while (previousWriteTimes_.size() > static_cast<std::size_t>(purgeWrite_))
        {
            purge.push_back(previousWriteTimes_.front());
            previousWriteTimes_.pop_front();
        }
    }
    return purge;
}

UniformTime TimeControl::uniformTime() const
{
    UniformTime t;
    t.value = formatTime(value_, format_, maxTimePrecision);
    t.name = name_;
    t.index = index_;
    t.deltaT = deltaT_;
    t.deltaT0 = deltaT0_;
    return t;
}

} // namespace scour
