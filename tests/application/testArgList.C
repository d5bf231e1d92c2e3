// OpenFOAM-style command line: -case, -help, declared options, and OpenFOAM's errors for bad ones.
#include "ArgList.H"
#include "StopSignals.H"
#include "errors/FatalError.H"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

using namespace scour;
namespace fs = std::filesystem;

namespace
{
ArgList solverArgs()
{
    ArgList args("scourSphFoam", "Weakly compressible SPH solver");
    args.addOption("device", "cpu|cuda", "Compute backend");
    args.addOption("threads", "N", "Number of CPU threads");
    args.addBoolOption("noFunctionObjects", "Do not execute function objects");
    return args;
}
} // namespace

TEST(ArgList, CaseAndOptions)
{
    const fs::path dir = fs::temp_directory_path();
    ArgList args = solverArgs();
    const char* argv[] = {"scourSphFoam", "-case",    dir.c_str(), "-device",
                          "cpu",          "-threads", "2",         "-noFunctionObjects"};
    ASSERT_TRUE(args.parse(8, argv));
    EXPECT_EQ(args.casePath(), fs::absolute(dir).lexically_normal());
    EXPECT_EQ(args.value("device").value(), "cpu");
    EXPECT_EQ(args.intValue("threads").value(), 2);
    EXPECT_TRUE(args.found("noFunctionObjects"));
    EXPECT_FALSE(args.found("parallel"));
}

TEST(ArgList, DefaultCaseIsTheWorkingDirectory)
{
    ArgList args = solverArgs();
    const char* argv[] = {"scourSphFoam"};
    ASSERT_TRUE(args.parse(1, argv));
    EXPECT_EQ(args.casePath(), fs::current_path());
}

TEST(ArgList, HelpListsEveryOption)
{
    ArgList args = solverArgs();
    const std::string usage = args.usage();
    for (const char* name :
         {"-case <dir>", "-device <cpu|cuda>", "-threads <N>", "-noFunctionObjects", "-help"})
    {
        EXPECT_NE(usage.find(name), std::string::npos) << name;
    }
    const char* argv[] = {"scourSphFoam", "-help"};
    testing::internal::CaptureStdout();
    EXPECT_FALSE(args.parse(2, argv));
    EXPECT_NE(testing::internal::GetCapturedStdout().find("Usage: scourSphFoam"),
              std::string::npos);
}

TEST(ArgList, WrongOptionIsOpenFoamsError)
{
    ArgList args = solverArgs();
    const char* argv[] = {"scourSphFoam", "-devic", "cpu"};
    try
    {
        args.parse(3, argv);
        FAIL() << "accepted an unknown option";
    }
    catch (const FatalError& e)
    {
        EXPECT_EQ(e.message().rfind("Wrong option: -devic", 0), 0u);
    }
}

TEST(ArgList, MissingValueAndBadInteger)
{
    {
        ArgList args = solverArgs();
        const char* argv[] = {"scourSphFoam", "-device"};
        EXPECT_THROW(args.parse(2, argv), FatalError);
    }
    {
        ArgList args = solverArgs();
        const char* argv[] = {"scourSphFoam", "-threads", "two"};
        ASSERT_TRUE(args.parse(3, argv));
        EXPECT_THROW(args.intValue("threads"), FatalError);
    }
    {
        ArgList args = solverArgs();
        const char* argv[] = {"scourSphFoam", "-case", "/nonexistent/case"};
        EXPECT_THROW(args.parse(3, argv), FatalError);
    }
}

TEST(StopSignals, TermIsRecordedNotFatal)
{
    installStopSignalHandlers();
    clearStopSignal();
    EXPECT_EQ(stopSignalReceived(), 0);
    std::raise(SIGTERM);
    EXPECT_EQ(stopSignalReceived(), SIGTERM); // the process is still alive to write its state
    clearStopSignal();
}
