// TimeControl against OpenFOAM v1912 itself: the time directories (names, uniform/time index
// and deltaT) that interFoam writes for the damBreak tutorial under adjustableRunTime, timeStep
// and runTime, with general, fixed and scientific time formats, must be exactly the ones
// TimeControl predicts.
//
// interFoam's time-step choice is made deterministic with maxCo = maxAlphaCo = 1e6: its
// setDeltaT.H then always requests min(1.2*deltaT, maxDeltaT) (deltaTFact = min(maxCo/Co,
// 1 + 0.1*maxCo/Co, 1.2) = 1.2 while Co < 5e5), which the prediction requests too.
#include "../output/FoamTestCase.H"

#include "time/RunTime.H"
#include "time/TimeControl.H"
#include "time/TimeList.H"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

using namespace scour;
using namespace scour::test;

namespace
{

const fs::path damBreakTutorial =
    "/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/damBreak/damBreak";

struct WriteRecord
{
    std::string name;
    long index = 0;
    double deltaT = 0;
};

struct SolverRun
{
    TimeSettings settings;
    double maxDeltaT = 1;
};

std::string controlDictFor(const SolverRun& run)
{
    const TimeSettings& s = run.settings;
    std::ostringstream d;
    d.precision(17);
    const char* startFrom = s.startFrom == StartFrom::latestTime  ? "latestTime"
                            : s.startFrom == StartFrom::firstTime ? "firstTime"
                                                                  : "startTime";
    d << dictHeader("controlDict") << "application interFoam;\nstartFrom " << startFrom << ";\n"
      << "startTime " << s.startTime << ";\nstopAt endTime;\nendTime " << s.endTime << ";\n"
      << "deltaT " << s.deltaT << ";\nwriteControl " << writeControlName(s.writeControl)
      << ";\nwriteInterval " << s.writeInterval << ";\npurgeWrite 0;\nwriteFormat ascii;\n"
      << "writePrecision 6;\nwriteCompression off;\ntimeFormat " << timeFormatName(s.timeFormat)
      << ";\ntimePrecision " << s.timePrecision << ";\nrunTimeModifiable no;\n"
      << "adjustTimeStep " << (s.adjustTimeStep ? "yes" : "no") << ";\n"
      << "maxCo 1e6;\nmaxAlphaCo 1e6;\nmaxDeltaT " << run.maxDeltaT << ";\n";
    return d.str();
}

// The write times interFoam's loop produces by TimeControl's rules.
std::vector<WriteRecord> predict(const SolverRun& run, const std::vector<TimeInstant>& times)
{
    TimeControl time(run.settings, TimeControl::systemClocks(), [](const std::string&) {});
    time.start(times);
    std::vector<WriteRecord> writes;
    while (time.running())
    {
        if (run.settings.adjustTimeStep)
        {
            time.advance(std::min(1.2 * time.deltaT(), run.maxDeltaT));
        }
        else
        {
            time.advance();
        }
        if (time.writeTime())
        {
            writes.push_back({time.timeName(), static_cast<long>(time.timeIndex()), time.deltaT()});
        }
    }
    return writes;
}

double entryValue(const std::string& text, const std::string& keyword)
{
    std::smatch m;
    const std::regex re("\n" + keyword + "\\s+([^;]+);");
    if (!std::regex_search(text, m, re))
    {
        ADD_FAILURE() << "no " << keyword << " in uniform/time";
        return std::nan("");
    }
    return std::stod(m[1].str());
}

// The time directories interFoam wrote after time "after".
std::vector<WriteRecord> written(const fs::path& caseDir, double after = 0)
{
    std::vector<WriteRecord> writes;
    for (const TimeInstant& t : listTimes(caseDir))
    {
        if (t.value <= after)
        {
            continue;
        }
        const std::string dict = readText(caseDir / t.name / "uniform/time");
        writes.push_back(
            {t.name, static_cast<long>(entryValue(dict, "index")), entryValue(dict, "deltaT")});
    }
    return writes;
}

class TimeAgainstInterFoam : public ::testing::Test
{
protected:
    void SetUp() override
    {
        caseDir_ = freshDir("interFoamTimes");
        fs::copy(damBreakTutorial, caseDir_, fs::copy_options::recursive);
        // The tutorial's sampling function object is not needed and costs time.
        fs::remove(caseDir_ / "system/sampling");
        ASSERT_EQ(runInCase(caseDir_, "blockMesh"), 0) << logOf(caseDir_, "blockMesh");
        ASSERT_EQ(runInCase(caseDir_, "setFields"), 0) << logOf(caseDir_, "setFields");
    }
    void TearDown() override { fs::remove_all(caseDir_); }

    void compareWithInterFoam(const SolverRun& run, std::size_t expectedWrites)
    {
        writeText(caseDir_ / "system/controlDict", controlDictFor(run));
        const std::vector<WriteRecord> expected = predict(run, listTimes(caseDir_));
        ASSERT_EQ(runInCase(caseDir_, "interFoam"), 0) << logOf(caseDir_, "interFoam");
        const std::vector<WriteRecord> actual = written(caseDir_);
        ASSERT_EQ(expected.size(), expectedWrites);
        ASSERT_EQ(actual.size(), expected.size()) << logOf(caseDir_, "interFoam");
        for (std::size_t i = 0; i < expected.size(); ++i)
        {
            EXPECT_EQ(actual[i].name, expected[i].name);
            EXPECT_EQ(actual[i].index, expected[i].index) << expected[i].name;
            // uniform/time holds deltaT at writePrecision 6: 5e-6 relative rounding at most.
            EXPECT_NEAR(actual[i].deltaT, expected[i].deltaT, 5e-6 * expected[i].deltaT)
                << expected[i].name;
        }
    }

    fs::path caseDir_;
};

} // namespace

TEST_F(TimeAgainstInterFoam, AdjustableRunTimeGeneralFormat)
{
    // Requested steps grow by 1.2 up to 0.003 and are adjusted to land on multiples of 0.01
    // (the first becomes 0.01/8 = 0.00125, later ones 0.01/3 > maxDeltaT).
    SolverRun run;
    run.settings.startFrom = StartFrom::startTime;
    run.settings.endTime = 0.1;
    run.settings.deltaT = 0.001;
    run.settings.writeControl = WriteControl::adjustableRunTime;
    run.settings.writeInterval = 0.01;
    run.settings.adjustTimeStep = true;
    run.maxDeltaT = 0.003;
    compareWithInterFoam(run, 10);
}

TEST_F(TimeAgainstInterFoam, TimeStepWithFixedFormatGrowingPrecision)
{
    // fixed, timePrecision 2, deltaT 0.0013: 0.0091 would be "0.01", so OpenFOAM raises the
    // precision at the write times ("0.009", then "0.0182", ...).
    SolverRun run;
    run.settings.startFrom = StartFrom::startTime;
    run.settings.endTime = 0.05;
    run.settings.deltaT = 0.0013;
    run.settings.writeControl = WriteControl::timeStep;
    run.settings.writeInterval = 7;
    run.settings.timeFormat = TimeFormat::fixed;
    run.settings.timePrecision = 2;
    compareWithInterFoam(run, 5);
}

TEST_F(TimeAgainstInterFoam, RunTimeWithScientificFormat)
{
    // runTime every 0.0125 with deltaT 0.001: written at the step within half a step of each
    // multiple (0.012, 0.025, 0.037, 0.05), names like "1.2000e-02".
    SolverRun run;
    run.settings.startFrom = StartFrom::startTime;
    run.settings.endTime = 0.05;
    run.settings.deltaT = 0.001;
    run.settings.writeControl = WriteControl::runTime;
    run.settings.writeInterval = 0.0125;
    run.settings.timeFormat = TimeFormat::scientific;
    run.settings.timePrecision = 4;
    compareWithInterFoam(run, 4);
}

TEST_F(TimeAgainstInterFoam, RestartFromLatestTimeThroughRunTime)
{
    // interFoam runs to 0.03, then restarts from latestTime with another writeInterval and
    // endTime.  The prediction is RunTime's, reading the case itself: the real controlDict,
    // the time directories and 0.03/uniform/time (whose index interFoam continues and whose
    // deltaT, rounded to writePrecision 6, it restarts with under adjustTimeStep).  Write times
    // count from the start time: 0.03 + k*0.0125.
    SolverRun first;
    first.settings.startFrom = StartFrom::startTime;
    first.settings.endTime = 0.03;
    first.settings.deltaT = 0.001;
    first.settings.writeControl = WriteControl::adjustableRunTime;
    first.settings.writeInterval = 0.01;
    first.settings.adjustTimeStep = true;
    first.maxDeltaT = 0.003;
    compareWithInterFoam(first, 3);

    SolverRun restart = first;
    restart.settings.startFrom = StartFrom::latestTime;
    restart.settings.endTime = 0.08;
    restart.settings.writeInterval = 0.0125;
    writeText(caseDir_ / "system/controlDict", controlDictFor(restart));
    RunTime time(caseDir_, TimeControl::systemClocks(), [](const std::string&) {});
    time.start();
    ASSERT_EQ(time.timeName(), "0.03");
    std::vector<WriteRecord> expected;
    while (time.running())
    {
        time.advance(std::min(1.2 * time.deltaT(), restart.maxDeltaT));
        if (time.writeTime())
        {
            expected.push_back(
                {time.timeName(), static_cast<long>(time.timeIndex()), time.deltaT()});
        }
    }
    ASSERT_EQ(runInCase(caseDir_, "interFoam"), 0) << logOf(caseDir_, "interFoam");
    const std::vector<WriteRecord> actual = written(caseDir_, 0.03);
    ASSERT_EQ(expected.size(), 4u);
    ASSERT_EQ(actual.size(), expected.size()) << logOf(caseDir_, "interFoam");
    for (std::size_t i = 0; i < expected.size(); ++i)
    {
        EXPECT_EQ(actual[i].name, expected[i].name);
        EXPECT_EQ(actual[i].index, expected[i].index) << expected[i].name;
        EXPECT_NEAR(actual[i].deltaT, expected[i].deltaT, 5e-6 * expected[i].deltaT)
            << expected[i].name;
    }
}

TEST(TimeAgainstCheckMesh, StartTimePrecisionSearch)
{
    // OpenFOAM's own choice of precision for a latestTime directory written with more digits
    // than timePrecision (checkMesh prints "Increasing the timePrecision from 6 to N").
    const fs::path caseDir = freshDir("checkMeshPrecision");
    writeMinimalSystem(caseDir, "startFrom latestTime;\n");
    writeBoxBlockMeshDict(caseDir, {0, 0, 0}, {1, 1, 1}, {2, 2, 2},
                          {"w wall", "w wall", "w wall", "w wall", "w wall", "w wall"});
    ASSERT_EQ(runInCase(caseDir, "blockMesh"), 0) << logOf(caseDir, "blockMesh");
    for (const char* name : {"0", "0.0123456789", "0.00123456789012"})
    {
        fs::create_directory(caseDir / name);
    }
    // Both directories are named beyond 6 digits; latestTime is 0.0123456789.
    ASSERT_EQ(runInCase(caseDir, "checkMesh"), 0) << logOf(caseDir, "checkMesh");
    std::smatch m;
    const std::string log = logOf(caseDir, "checkMesh");
    ASSERT_TRUE(std::regex_search(
        log, m,
        std::regex("timePrecision from 6 to ([0-9]+) to support the formatting of the current "
                   "time directory (\\S+)")))
        << log;

    TimeSettings s;
    s.deltaT = 0.001;
    s.writeInterval = 1;
    TimeControl time(s, TimeControl::systemClocks(), [](const std::string&) {});
    time.start(listTimes(caseDir));
    EXPECT_EQ(time.timeName(), m[2].str());
    EXPECT_EQ(time.timeName(), "0.0123456789");
    EXPECT_EQ(time.timePrecision(), std::stoi(m[1].str()));
    fs::remove_all(caseDir);
}
