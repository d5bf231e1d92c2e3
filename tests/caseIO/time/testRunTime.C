// Unit tests of RunTime and readTimeSettings: controlDict read with OpenFOAM's keywords,
// defaults and errors; restarts from <latestTime>/uniform/time; runTimeModifiable re-reads;
// purgeWrite deleting time directories; whole time directories written with uniform/time.
#include "../output/FoamTestCase.H"

#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "time/ControlDict.H"
#include "time/RunTime.H"
#include "time/TimeList.H"

#include <gtest/gtest.h>

#include <chrono>

using namespace scour;
using namespace scour::test;

namespace
{
std::string controlDict(const std::string& entries)
{
    return dictHeader("controlDict") + entries;
}

// Rewrites controlDict and moves its modification time forward, as an edit during a run does
// (a later mtime even on file systems with coarse timestamps).
void editControlDict(const fs::path& caseDir, const std::string& entries, int secondsLater)
{
    const fs::path file = caseDir / "system/controlDict";
    const auto before = fs::last_write_time(file);
    writeText(file, controlDict(entries));
    fs::last_write_time(file, before + std::chrono::seconds(secondsLater));
}

std::vector<std::string> timeNames(const fs::path& caseDir)
{
    std::vector<std::string> names;
    for (const auto& t : listTimes(caseDir))
    {
        names.push_back(t.name);
    }
    return names;
}

using Names = std::vector<std::string>;
} // namespace

TEST(ControlDict, ReadsEveryTimeEntry)
{
    const Dictionary d = Dictionary::parse(
        "startFrom startTime; startTime 0.5; stopAt nextWrite; endTime 3; deltaT 0.002;\n"
        "writeControl adjustable; writeInterval 0.1; purgeWrite 4; timeFormat scientific;\n"
        "timePrecision 3; writeFormat binary; writePrecision 9; writeCompression on;\n"
        "runTimeModifiable yes; adjustTimeStep on; maxCo 0.5;\n",
        "/case/system/controlDict");
    const TimeSettings s = readTimeSettings(d);
    EXPECT_EQ(s.startFrom, StartFrom::startTime);
    EXPECT_EQ(s.startTime, 0.5);
    EXPECT_EQ(s.stopAt, StopAt::nextWrite);
    EXPECT_EQ(s.endTime, 3.0);
    EXPECT_EQ(s.deltaT, 0.002);
    EXPECT_EQ(s.writeControl, WriteControl::adjustableRunTime);
    EXPECT_EQ(s.writeInterval, 0.1);
    EXPECT_EQ(s.purgeWrite, 4);
    EXPECT_EQ(s.timeFormat, TimeFormat::scientific);
    EXPECT_EQ(s.timePrecision, 3);
    EXPECT_EQ(s.write.format, StreamFormat::binary);
    EXPECT_EQ(s.write.precision, 9);
    EXPECT_TRUE(s.write.compress);
    EXPECT_TRUE(s.runTimeModifiable);
    EXPECT_TRUE(s.adjustTimeStep);
}

TEST(ControlDict, DefaultsAreOpenFOAMs)
{
    const TimeSettings s = readTimeSettings(
        Dictionary::parse("deltaT 0.1; writeInterval 5;", "/case/system/controlDict"));
    EXPECT_EQ(s.startFrom, StartFrom::latestTime);
    EXPECT_EQ(s.stopAt, StopAt::endTime);
    EXPECT_EQ(s.endTime, 0.0); // no endTime: the run ends at once, as OpenFOAM's
    EXPECT_EQ(s.writeControl, WriteControl::timeStep);
    EXPECT_EQ(s.purgeWrite, 0);
    EXPECT_EQ(s.timeFormat, TimeFormat::general);
    EXPECT_EQ(s.timePrecision, 6);
    EXPECT_EQ(s.write.format, StreamFormat::ascii);
    EXPECT_EQ(s.write.precision, 6);
    EXPECT_FALSE(s.write.compress);
    EXPECT_FALSE(s.runTimeModifiable);
    const TimeSettings old = readTimeSettings(Dictionary::parse(
        "deltaT 0.1; writeFrequency 2; writeCompression uncompressed;", "/c/system/controlDict"));
    EXPECT_EQ(old.writeInterval, 2.0); // OpenFOAM's old keyword
}

TEST(ControlDict, ErrorsNameFileLineAndKeyword)
{
    const std::string file = "/case/system/controlDict";
    try
    {
        readTimeSettings(Dictionary::parse("endTime 1;\nwriteInterval 1;\n", file));
        FAIL() << "a controlDict without deltaT was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "deltaT");
        EXPECT_EQ(e.file(), file);
        EXPECT_NE(std::string(e.what()).find("keyword deltaT is undefined"), std::string::npos)
            << e.what();
    }
    try
    {
        readTimeSettings(Dictionary::parse("deltaT 0.1;\nendTime 1;\nwriteInterval 0.5;\n", file));
        FAIL() << "writeInterval 0.5 under timeStep was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 3);
        EXPECT_NE(e.message().find("writeInterval < 1 for writeControl timeStep"),
                  std::string::npos);
    }
    try
    {
        readTimeSettings(
            Dictionary::parse("deltaT 0.1;\nstartFrom latest;\nwriteInterval 1;", file));
        FAIL() << "startFrom latest was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.keyword(), "startFrom");
        EXPECT_NE(e.message().find("found 'latest'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(readTimeSettings(Dictionary::parse("deltaT -1; writeInterval 1;", file)),
                 FatalIOError);
    EXPECT_THROW(readTimeSettings(
                     Dictionary::parse("deltaT 1; writeInterval 1; timeFormat exponential;", file)),
                 FatalIOError);
    EXPECT_THROW(readTimeSettings(Dictionary::parse("deltaT 1; writeInterval 1; stopAt endTime;",
                                                    file)), // endTime required
                 FatalIOError);
}

TEST(RunTime, RestartsFromLatestTimeAndItsStoredIndex)
{
    const fs::path caseDir = freshDir("runTimeRestart");
    writeText(caseDir / "system/controlDict",
              controlDict("startFrom latestTime; endTime 1; deltaT 0.01;\n"
                          "writeControl timeStep; writeInterval 10;\n"));
    fs::create_directories(caseDir / "0");
    writeText(caseDir / "0.3/uniform/time", dictHeader("time") +
                                                "value 0.3; name \"0.3\"; index 30; deltaT 0.01;\n"
                                                "deltaT0 0.01;\n");
    RunTime time(caseDir);
    time.start();
    EXPECT_EQ(time.timeName(), "0.3");
    EXPECT_EQ(time.timeIndex(), 30);
    Names written;
    while (time.running())
    {
        time.advance();
        if (time.writeTime())
        {
            written.push_back(time.timeName());
            time.writeTimeDirectory({});
        }
    }
    EXPECT_EQ(written, (Names{"0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"}));
    // The written uniform/time continues the index and reads back as the same state.
    const auto stored = time.readStoredTime("0.4");
    ASSERT_TRUE(stored);
    EXPECT_EQ(stored->index, 40);
    EXPECT_EQ(stored->name, "0.4");
    EXPECT_NEAR(*stored->value, 0.4, 1e-15);
    EXPECT_EQ(stored->deltaT, 0.01);
    fs::remove_all(caseDir);
}

TEST(RunTime, PurgeWriteDeletesAllButTheLastWrites)
{
    const fs::path caseDir = freshDir("runTimePurge");
    writeText(caseDir / "system/controlDict",
              controlDict("startFrom startTime; startTime 0; endTime 6; deltaT 1;\n"
                          "writeControl timeStep; writeInterval 1; purgeWrite 2;\n"));
    fs::create_directories(caseDir / "0");
    RunTime time(caseDir);
    time.start();
    while (time.running())
    {
        time.advance();
        if (time.writeTime())
        {
            time.writeTimeDirectory([](TimeDirectoryWriter& dir) { dir.writeFile("marker", "x"); });
        }
    }
    // "0" was not written by this run and stays.
    EXPECT_EQ(timeNames(caseDir), (Names{"0", "5", "6"}));
    EXPECT_TRUE(fs::exists(caseDir / "6/marker"));
    EXPECT_TRUE(fs::exists(caseDir / "6/uniform/time"));
    fs::remove_all(caseDir);
}

TEST(RunTime, RunTimeModifiablePicksUpEndTimeAndWriteInterval)
{
    const fs::path caseDir = freshDir("runTimeModifiable");
    const std::string base = "startFrom startTime; startTime 0; deltaT 0.1;\n"
                             "writeControl runTime; runTimeModifiable yes;\n";
    writeText(caseDir / "system/controlDict", controlDict(base + "endTime 1; writeInterval 0.5;"));
    RunTime time(caseDir);
    time.start();
    Names written;
    int steps = 0;
    while (time.running())
    {
        time.advance();
        ++steps;
        if (time.writeTime())
        {
            written.push_back(time.timeName());
        }
        if (steps == 3)
        {
            // At t = 0.3: write every 0.2 and stop at 1.4 instead.
            editControlDict(caseDir, base + "endTime 1.4; writeInterval 0.2;", 2);
        }
    }
    // Before the edit nothing was due (0.5); after it, writes every 0.2 from 0.4 on.
    EXPECT_EQ(written, (Names{"0.4", "0.6", "0.8", "1", "1.2", "1.4"}));
    EXPECT_EQ(time.timeIndex(), 14);

    // With runTimeModifiable off the same edit is ignored.
    const std::string fixed = "startFrom startTime; startTime 0; deltaT 0.1;\n"
                              "writeControl runTime; runTimeModifiable no;\n";
    writeText(caseDir / "system/controlDict", controlDict(fixed + "endTime 1; writeInterval 0.5;"));
    RunTime unmodifiable(caseDir);
    unmodifiable.start();
    steps = 0;
    while (unmodifiable.running())
    {
        unmodifiable.advance();
        if (++steps == 3)
        {
            editControlDict(caseDir, fixed + "endTime 1.4; writeInterval 0.2;", 4);
        }
    }
    EXPECT_EQ(unmodifiable.timeIndex(), 10);
    fs::remove_all(caseDir);
}

TEST(RunTime, StopAtWriteNowEditedDuringTheRunStopsAfterOneWrittenStep)
{
    const fs::path caseDir = freshDir("runTimeWriteNow");
    const std::string base = "startFrom startTime; startTime 0; deltaT 0.1; endTime 100;\n"
                             "writeControl timeStep; writeInterval 1000; runTimeModifiable on;\n";
    writeText(caseDir / "system/controlDict", controlDict(base));
    RunTime time(caseDir);
    time.start();
    Names written;
    while (time.running())
    {
        time.advance();
        if (time.writeTime())
        {
            written.push_back(time.timeName());
        }
        if (time.timeIndex() == 5)
        {
            editControlDict(caseDir, base + "stopAt writeNow;", 2);
        }
    }
    EXPECT_EQ(written, (Names{"0.6"}));
    EXPECT_EQ(time.timeIndex(), 6);
    fs::remove_all(caseDir);
}
