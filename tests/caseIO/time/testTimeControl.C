// Unit tests of TimeControl: OpenFOAM v1912's time-loop rules (Time::setControls, readDict,
// adjustDeltaT, operator++) worked through by hand for small cases.  The same rules are checked
// against interFoam's own time directories in testTimeOpenFOAM.
#include "../output/FoamTestCase.H"

#include "errors/FatalError.H"
#include "time/TimeControl.H"
#include "time/TimeList.H"
#include "time/TimeName.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace scour;

namespace
{
TimeSettings basic(double deltaT, double endTime, WriteControl control, double writeInterval)
{
    TimeSettings s;
    s.startFrom = StartFrom::startTime;
    s.deltaT = deltaT;
    s.endTime = endTime;
    s.writeControl = control;
    s.writeInterval = writeInterval;
    return s;
}

// Runs the loop with a fixed requested time step (0: unadjusted steps) and returns the names
// of the write times.
std::vector<std::string> writeTimes(TimeControl& time, double requested = 0)
{
    std::vector<std::string> names;
    while (time.running())
    {
        if (requested > 0)
        {
            time.advance(requested);
        }
        else
        {
            time.advance();
        }
        if (time.writeTime())
        {
            names.push_back(time.timeName());
        }
    }
    return names;
}

using Names = std::vector<std::string>;
} // namespace

TEST(TimeName, FormatsAsOpenFOAMsOstream)
{
    EXPECT_EQ(formatTime(0.1, TimeFormat::general, 6), "0.1");
    EXPECT_EQ(formatTime(0.1 + 0.2, TimeFormat::general, 6), "0.3");
    EXPECT_EQ(formatTime(1e-5, TimeFormat::general, 6), "1e-05");
    EXPECT_EQ(formatTime(1234567, TimeFormat::general, 6), "1.23457e+06");
    EXPECT_EQ(formatTime(100, TimeFormat::general, 6), "100");
    EXPECT_EQ(formatTime(0.1, TimeFormat::fixed, 4), "0.1000");
    EXPECT_EQ(formatTime(2, TimeFormat::fixed, 0), "2");
    EXPECT_EQ(formatTime(0.0125, TimeFormat::scientific, 3), "1.250e-02");
    EXPECT_EQ(formatTime(0.0125, TimeFormat::general, 2), "0.013");
    // uniform/time "value" (interFoam wrote exactly this for t = 0.01).
    EXPECT_EQ(formatTime(0.01, TimeFormat::general, maxTimePrecision), "0.0100000000000000002");
}

TEST(TimeName, OnlyWholeNumbersAreTimes)
{
    EXPECT_EQ(readTimeName("0.5"), 0.5);
    EXPECT_EQ(readTimeName("1e-3"), 1e-3);
    EXPECT_EQ(readTimeName("100"), 100.0);
    EXPECT_FALSE(readTimeName("constant"));
    EXPECT_FALSE(readTimeName(".0.5.writing"));
    EXPECT_FALSE(readTimeName("0.5.orig"));
    EXPECT_FALSE(readTimeName("inf"));
    EXPECT_FALSE(readTimeName("nan"));
    EXPECT_FALSE(readTimeName(" 1"));
    EXPECT_FALSE(readTimeName(""));
}

TEST(TimeList, ListsNumericDirectoriesByValue)
{
    const auto caseDir = test::freshDir("listTimes");
    for (const char* d : {"0", "0.5", "1e-1", "10", "2", "constant", "system", ".0.5.writing"})
    {
        std::filesystem::create_directory(caseDir / d);
    }
    test::writeText(caseDir / "3", "a file, not a time");
    const auto times = listTimes(caseDir);
    std::vector<std::string> names;
    for (const auto& t : times)
    {
        names.push_back(t.name);
    }
    EXPECT_EQ(names, (Names{"0", "1e-1", "0.5", "2", "10"}));
    EXPECT_DOUBLE_EQ(times[1].value, 0.1);
    EXPECT_THROW(listTimes(caseDir / "missing"), FatalError);
    std::filesystem::remove_all(caseDir);
}

TEST(TimeControl, StartFromSelectsAmongTheTimeDirectories)
{
    const std::vector<TimeInstant> times{{0, "0"}, {0.5, "0.5"}, {2, "2"}};
    TimeSettings s = basic(0.1, 3, WriteControl::timeStep, 1);
    s.startTime = 0.7;
    s.startFrom = StartFrom::latestTime;
    EXPECT_EQ(TimeControl::selectStartTime(s, times), 2.0);
    s.startFrom = StartFrom::firstTime;
    EXPECT_EQ(TimeControl::selectStartTime(s, times), 0.0);
    s.startFrom = StartFrom::startTime;
    EXPECT_EQ(TimeControl::selectStartTime(s, times), 0.7);
    s.startFrom = StartFrom::latestTime;
    EXPECT_EQ(TimeControl::selectStartTime(s, {}), 0.0); // no time directory: 0

    s.startFrom = StartFrom::latestTime;
    TimeControl time(s);
    time.start(times);
    EXPECT_EQ(time.timeName(), "2");
    EXPECT_EQ(time.value(), 2.0);
    EXPECT_EQ(time.timeIndex(), 0);
    EXPECT_TRUE(time.running());
}

TEST(TimeControl, LatestTimeWrittenAtHigherPrecisionIsFound)
{
    // "0.0123456789" is "0.0123457" at timePrecision 6.  OpenFOAM scans the precisions down
    // from 18 and keeps the lowest one that names an existing directory before two precisions
    // give the same name: %.17g and %.16g both print "0.0123456789", so 17 (checkMesh v1912
    // printed "Increasing the timePrecision from 6 to 17" for this directory).
    TimeSettings s = basic(1e-4, 1, WriteControl::timeStep, 1);
    s.startFrom = StartFrom::latestTime;
    std::vector<std::string> warnings;
    TimeControl time(s, TimeControl::systemClocks(),
                     [&warnings](const std::string& w) { warnings.push_back(w); });
    time.start({{0, "0"}, {0.0123456789, "0.0123456789"}});
    EXPECT_EQ(time.timeName(), "0.0123456789");
    EXPECT_EQ(time.timePrecision(), 17);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("from 6 to 17"), std::string::npos) << warnings[0];
}

TEST(TimeControl, RestartContinuesTheStoredIndex)
{
    TimeSettings s = basic(0.001, 1, WriteControl::timeStep, 10);
    s.startFrom = StartFrom::latestTime;
    StoredTimeState stored;
    stored.name = "0.5";
    stored.value = 0.5;
    stored.index = 500;
    stored.deltaT = 0.002;
    stored.deltaT0 = 0.0015;
    auto read = [&stored](const std::string& name) -> std::optional<StoredTimeState>
    {
        EXPECT_EQ(name, "0.5");
        return stored;
    };
    {
        TimeControl time(s);
        time.start({{0.5, "0.5"}}, read);
        EXPECT_EQ(time.timeIndex(), 500);
        EXPECT_EQ(time.startTimeIndex(), 500);
        EXPECT_EQ(time.deltaT(), 0.001);   // controlDict's deltaT: adjustTimeStep is off
        EXPECT_EQ(time.deltaT0(), 0.0015); // deltaT0 is always restored
        time.advance();
        EXPECT_EQ(time.timeIndex(), 501);
    }
    s.adjustTimeStep = true;
    TimeControl adjusting(s);
    adjusting.start({{0.5, "0.5"}}, read);
    EXPECT_EQ(adjusting.deltaT(), 0.002); // the stored deltaT under adjustTimeStep
    // timeStep writes count the absolute index: 510 is the first multiple of 10.
    int steps = 0;
    while (!adjusting.writeTime())
    {
        adjusting.advance();
        ++steps;
    }
    EXPECT_EQ(steps, 10);
    EXPECT_EQ(adjusting.timeIndex(), 510);
}

TEST(TimeControl, TimeStepWritesEveryNSteps)
{
    TimeControl time(basic(0.1, 1, WriteControl::timeStep, 3));
    time.start({});
    EXPECT_EQ(writeTimes(time), (Names{"0.3", "0.6", "0.9"}));
    // Ten steps of 0.1 sum to 0.9999999999999999, named "1"; the loop ends there because
    // t >= endTime - deltaT/2.
    EXPECT_EQ(time.timeIndex(), 10);
    EXPECT_EQ(time.timeName(), "1");
}

TEST(TimeControl, RunTimeWritesAtTheStepNearestEachMultiple)
{
    // Write when label((t + deltaT/2)/writeInterval) increases: the step within half a step of
    // each multiple of 0.33 (0.3 for 0.33, 0.7 for 0.66, 1 for 0.99), not the first one past it.
    TimeControl time(basic(0.1, 1, WriteControl::runTime, 0.33));
    time.start({});
    EXPECT_EQ(writeTimes(time), (Names{"0.3", "0.7", "1"}));
}

TEST(TimeControl, AdjustableRunTimeHitsTheWriteTimesExactly)
{
    TimeControl time(basic(0.03, 0.3, WriteControl::adjustableRunTime, 0.1));
    time.start({});
    // 0.1/0.03 = 3.33 steps: rounded to 3 steps of 0.1/3.
    EXPECT_DOUBLE_EQ(time.advance(0.03), 0.1 / 3);
    EXPECT_FALSE(time.writeTime());
    time.advance(0.03);
    time.advance(0.03);
    EXPECT_TRUE(time.writeTime());
    EXPECT_EQ(time.timeName(), "0.1");
    EXPECT_NEAR(time.value(), 0.1, 1e-15);
    // Less than a step to go: one step of exactly the remaining time, at most twice the request.
    EXPECT_DOUBLE_EQ(time.advance(0.07), 0.1);
    EXPECT_TRUE(time.writeTime());
    EXPECT_EQ(time.timeName(), "0.2");
    // A tiny request is never enlarged beyond 2x nor shrunk below 1/5 of itself.
    EXPECT_DOUBLE_EQ(time.advance(0.001), 0.001);
    EXPECT_EQ(writeTimes(time, 0.04), (Names{"0.3"}));
    // advance() without a request does not adjust (OpenFOAM's runTime++).
    TimeControl fixed(basic(0.03, 0.3, WriteControl::adjustableRunTime, 0.1));
    fixed.start({});
    EXPECT_EQ(fixed.advance(), 0.03);
}

TEST(TimeControl, StopAtWriteNowAndNoWriteNowEndAfterOneStep)
{
    TimeSettings s = basic(0.1, 10, WriteControl::timeStep, 100);
    s.stopAt = StopAt::writeNow;
    TimeControl writeNow(s);
    writeNow.start({});
    ASSERT_TRUE(writeNow.running());
    writeNow.advance();
    EXPECT_TRUE(writeNow.writeTime());
    EXPECT_FALSE(writeNow.running());

    s.stopAt = StopAt::noWriteNow;
    TimeControl noWriteNow(s);
    noWriteNow.start({});
    noWriteNow.advance();
    EXPECT_FALSE(noWriteNow.writeTime());
    EXPECT_FALSE(noWriteNow.running());
}

TEST(TimeControl, StopAtNextWriteEndsAtTheNextWriteTime)
{
    TimeSettings s = basic(0.1, 10, WriteControl::timeStep, 4);
    s.stopAt = StopAt::nextWrite;
    TimeControl time(s);
    time.start({});
    EXPECT_EQ(writeTimes(time), (Names{"0.4"}));
    EXPECT_EQ(time.timeIndex(), 4);
}

TEST(TimeControl, WriteRequestsActOnTheNextStep)
{
    TimeControl time(basic(0.1, 10, WriteControl::timeStep, 1000));
    time.start({});
    time.advance();
    EXPECT_FALSE(time.writeTime());
    time.requestWriteNow();
    time.advance();
    EXPECT_TRUE(time.writeTime());
    time.advance();
    EXPECT_FALSE(time.writeTime()); // one-shot
    EXPECT_TRUE(time.running());
    time.requestStopAtWriteNow();
    time.advance();
    EXPECT_TRUE(time.writeTime());
    EXPECT_FALSE(time.running());
    EXPECT_EQ(time.timeIndex(), 4);
}

TEST(TimeControl, PurgeWriteKeepsTheLastNWrites)
{
    TimeSettings s = basic(1, 5, WriteControl::timeStep, 1);
    s.purgeWrite = 2;
    TimeControl time(s);
    time.start({{0, "0"}});
    std::vector<Names> purged;
    while (time.running())
    {
        time.advance();
        purged.push_back(time.recordWrite());
    }
    // "0" was not written by this run and is never purged.
    EXPECT_EQ(purged, (std::vector<Names>{{}, {}, {"1"}, {"2"}, {"3"}}));
}

TEST(TimeControl, ClockAndCpuTimeWriteEveryIntervalOfSeconds)
{
    double wall = 100, cpu = 5;
    TimeControl::Clocks clocks{[&wall] { return wall; }, [&cpu] { return cpu; }};
    TimeControl byClock(basic(0.1, 10, WriteControl::clockTime, 2), clocks);
    byClock.start({});
    wall += 1.5;
    byClock.advance();
    EXPECT_FALSE(byClock.writeTime()); // 1 whole second
    wall += 0.6;
    byClock.advance();
    EXPECT_TRUE(byClock.writeTime()); // 2.1 s: first interval of 2 s
    wall += 1.0;
    byClock.advance();
    EXPECT_FALSE(byClock.writeTime());

    TimeControl byCpu(basic(0.1, 10, WriteControl::cpuTime, 0.5), clocks);
    byCpu.start({});
    cpu += 0.4;
    byCpu.advance();
    EXPECT_FALSE(byCpu.writeTime());
    cpu += 0.2;
    byCpu.advance();
    EXPECT_TRUE(byCpu.writeTime());
}

TEST(TimeControl, PrecisionGrowsWhenAWriteTimeNameIsNotExact)
{
    // timePrecision 2, deltaT 0.0011: 0.0121 is named "0.012", 1e-4 away, within deltaT/10;
    // 0.0132 would be "0.013", 2e-4 away, more than deltaT/10: OpenFOAM raises the precision
    // to 3 ("Increased the timePrecision from 2 to 3").
    TimeSettings s = basic(0.0011, 1, WriteControl::timeStep, 1);
    s.timePrecision = 2;
    std::vector<std::string> warnings;
    TimeControl time(s, TimeControl::systemClocks(),
                     [&warnings](const std::string& w) { warnings.push_back(w); });
    time.start({});
    for (int i = 0; i < 11; ++i)
    {
        time.advance();
    }
    EXPECT_EQ(time.timeName(), "0.012");
    EXPECT_EQ(time.timePrecision(), 2);
    time.advance();
    EXPECT_EQ(time.timeName(), "0.0132");
    EXPECT_EQ(time.timePrecision(), 3);
    time.advance();
    EXPECT_EQ(time.timeName(), "0.0143");
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("Increased the timePrecision from 2 to 3"), std::string::npos);
}

TEST(TimeControl, ReReadSettingsTakeEffect)
{
    TimeSettings s = basic(0.01, 1, WriteControl::runTime, 0.1);
    TimeControl time(s);
    time.start({});
    Names names;
    for (int i = 0; i < 25; ++i)
    {
        time.advance();
        if (time.writeTime())
        {
            names.push_back(time.timeName());
        }
    }
    EXPECT_EQ(names, (Names{"0.1", "0.2"}));
    // runTimeModifiable: writeInterval 0.05 and endTime 0.4.  The last written interval index
    // (2 of 0.1) becomes 4 of 0.05, so the interval [0.25, 0.3) already crossed is written at
    // once (0.26), then 0.3, 0.35 and the new end 0.4.
    s.writeInterval = 0.05;
    s.endTime = 0.4;
    s.timeFormat = TimeFormat::fixed;
    s.timePrecision = 3;
    time.updateSettings(s);
    EXPECT_EQ(time.timeName(), "0.250");
    EXPECT_EQ(writeTimes(time), (Names{"0.260", "0.300", "0.350", "0.400"}));
    EXPECT_EQ(time.timeIndex(), 40);
}

TEST(TimeControl, RefusesInvalidSettings)
{
    EXPECT_THROW(TimeControl(basic(0, 1, WriteControl::timeStep, 1)), FatalError);
    EXPECT_THROW(TimeControl(basic(0.1, 1, WriteControl::timeStep, 0.5)), FatalError);
    EXPECT_THROW(TimeControl(basic(0.1, 1, WriteControl::runTime, -1)), FatalError);
    TimeControl time(basic(0.1, 1, WriteControl::timeStep, 1));
    time.start({});
    EXPECT_THROW(time.advance(-0.1), FatalError);
    EXPECT_THROW(time.advance(std::nan("")), FatalError);
}
