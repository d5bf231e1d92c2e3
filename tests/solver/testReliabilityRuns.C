// Reliability (issue 9, docs/reliability.md), in runs of scourSphFoam on TinyTank.H (about 160
// particles, no OpenFOAM tool): instabilities stopped within one step with the last good state
// written and a restart from it; SIGKILL at random moments while writing leaves every earlier
// time directory whole and startFrom latestTime restarts from the last; a file-size limit gives
// a clear error and no half-written time directory.  Each run takes about a second on one core.

#include "RunState.H"
#include "SphCloud.H"
#include "TinyTank.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fcntl.h>
#include <iostream>
#include <random>
#include <regex>
#include <set>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace scour;
using namespace scour::sphCase;
using scour::test::slurp;
namespace fs = std::filesystem;

namespace
{

fs::path scratch(const std::string& name)
{
    return fs::temp_directory_path() /
           ("scourReliabilityRuns_" + std::to_string(getpid()) + "_" + name);
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

// ---- Instabilities in a run -----------------------------------------------------------------

TEST(Instability, BlowUpStopsWithTheLastGoodStateWrittenAndRestartsFromIt)
{
    // dtFixed ten times the stable step (CFL h/c0 = 0.2 x 0.03 / 9.9 = 6e-4 s): the water
    // column's pressure overshoots and particles go beyond the limits within a few steps.
    const fs::path d = scratch("blowUp");
    test::TinyTank t;
    t.waterWidth = 0.1;
    t.controlDict = "endTime 1;\n";
    t.sphDict = "dtFixed 6e-3;\nlimits { action stop; }\n";
    test::writeTinyTank(d, t);
    const std::size_t n = readSphCloud(d / "0", "sph").size();
    EXPECT_EQ(test::runSolver(d), 1);
    const std::string log = slurp(d / "log.scourSphFoam");
    EXPECT_TRUE(contains(log, "--> FOAM FATAL ERROR: scourSphFoam stopped: ")) << log;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(at t = [0-9.e-]+ s \(step (\d+), )")))
        << log;
    const std::uint64_t failingStep = std::stoull(m[1].str());
    EXPECT_TRUE(std::regex_search(
        log, std::regex(R"(\n    particle \d+ at \([-0-9.e]+ 0 [-0-9.e]+\), velocity)")))
        << log;
    EXPECT_TRUE(contains(log, "Likely cause: ")) << log;
    ASSERT_TRUE(std::regex_search(
        log, m,
        std::regex(R"(The last good state, time ([0-9.e-]+) \(step (\d+)\), is written to)")))
        << log;
    const std::string good = m[1].str();
    EXPECT_EQ(std::stoull(m[2].str()), failingStep - 1);
    // The last good state is whole: every particle, its restart state one step before the fault.
    const auto state = readRunState(d / good);
    ASSERT_TRUE(state);
    EXPECT_EQ(state->steps, failingStep - 1);
    EXPECT_NEAR(state->time, 6e-3 * double(failingStep - 1), 1e-9);
    EXPECT_EQ(readSphCloud(d / good, "sph").size(), n);
    EXPECT_TRUE(fs::exists(d / good / "uniform" / "time"));

    // Fixed (the criteria's time step), it restarts from there with startFrom latestTime.
    writeFileAtomically(
        d / "system" / "sphDict",
        slurp(d / "system" / "sphDict")
            .replace(slurp(d / "system" / "sphDict").find("dtFixed 6e-3;"), 13, ""));
    writeFileAtomically(d / "system" / "controlDict",
                        slurp(d / "system" / "controlDict") + "endTime " +
                            std::to_string(state->time + 0.005) + ";\n");
    EXPECT_EQ(test::runSolver(d, "log.restart"), 0) << slurp(d / "log.restart");
    EXPECT_TRUE(contains(slurp(d / "log.restart"), "Starting from time " + good));
    fs::remove_all(d);
}

TEST(Instability, InfiniteValuesStopTheRunEvenWhenParticlesAreOnlyExcluded)
{
    // Gravity of 1e300 m/s^2 is finite in double but infinite in the engine's float: the first
    // step makes every fluid velocity and position infinite.  With the default action exclude
    // this still stops the run (a value that is not finite spreads to every neighbour).
    const fs::path d = scratch("infinite");
    test::TinyTank t;
    t.gravity = "(0 0 -1e300)";
    t.sphProperties = "liquid { rho0 1000; c0 10; }\n";
    t.sphDict = "dtFixed 1e-4;\n";
    test::writeTinyTank(d, t);
    EXPECT_EQ(test::runSolver(d), 1);
    const std::string log = slurp(d / "log.scourSphFoam");
    // (t and deltaT: 1e-4 in float, 9.99999975e-05.)
    EXPECT_TRUE(contains(log, "scourSphFoam stopped: numerical instability: values not finite at "
                              "t = 9.99999975e-05 s (step 1, "))
        << log;
    EXPECT_TRUE(contains(log, "velocity (0 0 -inf)")) << log;
    EXPECT_TRUE(contains(log, "50 particles:")) << log; // every fluid particle
    EXPECT_TRUE(contains(log, ": position, velocity or density not finite")) << log;
    EXPECT_TRUE(contains(log, "Likely cause: the fixed time step dtFixed = 0.0001 s")) << log;
    EXPECT_TRUE(contains(log, "The last good state, time 0 (step 0), is in")) << log;
    EXPECT_FALSE(contains(log, "excluded at t =")) << log; // a fault, not an exclusion
    fs::remove_all(d);
}

TEST(Instability, TimeStepBelowTheFloorStopsAtOnceAndLeavesTheStartTimeAlone)
{
    const fs::path d = scratch("dtFloor");
    test::TinyTank t;
    t.sphDict = "limits { dtFloor 1; }\n"; // far above any stable step
    test::writeTinyTank(d, t);
    const std::string before =
        slurp(d / "0" / "uniform" / "lagrangian" / "sph" / "sphParticles" / "positions");
    EXPECT_EQ(test::runSolver(d), 1);
    const std::string log = slurp(d / "log.scourSphFoam");
    EXPECT_TRUE(contains(log, "the time step collapsed at t = ")) << log;
    EXPECT_TRUE(contains(log, "(step 1, ")) << log;
    EXPECT_TRUE(contains(log, "5 particles (the fastest)")) << log;
    EXPECT_TRUE(contains(log, "below the floor 1 s (limits dtFloor")) << log;
    EXPECT_TRUE(contains(log, "The last good state, time 0 (step 0), is in")) << log;
    EXPECT_EQ(test::timeDirectories(d), std::vector<std::string>{"0"});
    EXPECT_EQ(slurp(d / "0" / "uniform" / "lagrangian" / "sph" / "sphParticles" / "positions"),
              before);
    fs::remove_all(d);
}

namespace
{
// The fluid particle next to the left wall, thrown at it at 300 m/s.  The time step follows the
// viscous criterion (about 8e-6 s, 2.4 mm a step), so it is pushed through the three wall
// layers over some 40 steps, as a leak through DBC walls happens.
void throwAtTheLeftWall(sph::ParticleSet& ps)
{
    ps.velocity[0] = {-300, 0, 0};
}

test::TinyTank throwingTank(const std::string& action)
{
    test::TinyTank t;
    t.edit = throwAtTheLeftWall;
    t.controlDict = "endTime 0.002;\n";
    // A large domain (the particle is caught as escaped, not as out of the domain) and no
    // density floor (it expands among the wall particles).
    t.sphDict = "domain { min (-2 0 -2); max (2 0 2); }\nlimits { rhoMinFactor 0; action " +
                action + "; }\n";
    return t;
}
} // namespace

TEST(Instability, ParticleThroughAWallIsCaughtWithinOneStep)
{
    const fs::path d = scratch("escape");
    test::writeTinyTank(d, throwingTank("stop"));
    EXPECT_EQ(test::runSolver(d), 1);
    const std::string log = slurp(d / "log.scourSphFoam");
    EXPECT_TRUE(contains(log, "wall escape check on (the fluid's space is open towards +z)"))
        << log;
    EXPECT_TRUE(contains(log, "particles escaped through the walls at t = ")) << log;
    EXPECT_TRUE(contains(log, "the wall leaked")) << log;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(deltaT ([0-9.e-]+) s\), 1 particle:)")))
        << log;
    const double dt = std::stod(m[1].str());
    ASSERT_TRUE(std::regex_search(
        log, m,
        std::regex(R"(\n    particle 0 at \(([-0-9.e]+) 0 [-0-9.e]+\), velocity \(([-0-9.e]+) )")))
        << log;
    // The walls' reach ends at x = -0.08 (outer layer at -0.05, one voxel dp beyond it and the
    // half voxel of the box): the particle is caught within the step that took it past (its
    // displacement |u_x| dt, 1 % for the change of speed within the step).
    const double x = std::stod(m[1].str());
    const double step = std::fabs(std::stod(m[2].str())) * dt;
    EXPECT_LT(x, -0.08);
    EXPECT_GT(x, -0.08 - 1.01 * step) << "step " << step;
    // In the last good state, one step earlier, it is still within the walls' reach.
    ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(The last good state, time ([0-9.e-]+) )")))
        << log;
    const SphCloudData good = readSphCloud(d / m[1].str(), "sph");
    for (std::size_t i = 0; i < good.size(); ++i)
    {
        if (good.origId[i] == 0)
        {
            EXPECT_GE(good.position[i][0], -0.08);
        }
    }

    // With action exclude the run goes on and warns once.
    test::writeTinyTank(d, throwingTank("exclude"));
    EXPECT_EQ(test::runSolver(d), 0) << slurp(d / "log.scourSphFoam");
    const std::string warned = slurp(d / "log.scourSphFoam");
    const std::regex line(R"(--> ScourSPH Warning : particle 0 escaped through the walls)");
    EXPECT_EQ(std::distance(std::sregex_iterator(warned.begin(), warned.end(), line),
                            std::sregex_iterator()),
              1)
        << warned;
    fs::remove_all(d);
}

// ---- Faults of the machine ------------------------------------------------------------------

namespace
{

pid_t startSolver(const fs::path& d, const std::string& log, rlim_t fileSizeLimit = 0,
                  long killAtFile = 0)
{
    const pid_t pid = fork();
    if (pid == 0)
    {
        if (killAtFile > 0)
        {
            setenv("SCOUR_KILL_AT_FILE", std::to_string(killAtFile).c_str(), 1);
        }
        if (chdir(d.c_str()) != 0)
        {
            _exit(127);
        }
        const int out =
            open(fileSizeLimit > 0 ? "/dev/null" : log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open((log + ".stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out < 0 || err < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0)
        {
            _exit(127);
        }
        if (fileSizeLimit > 0)
        {
            // SIGXFSZ ignored (it stays ignored across exec): the write fails with EFBIG.
            std::signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{fileSizeLimit, fileSizeLimit};
            if (setrlimit(RLIMIT_FSIZE, &limit) != 0)
            {
                _exit(127);
            }
        }
        setenv("OMP_NUM_THREADS", "1", 1);
        execl(SCOUR_SOLVER, SCOUR_SOLVER, "-threads", "1", static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

std::size_t countOf(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    {
        ++n;
    }
    return n;
}

// Every time directory is whole: the cloud of n particles reads, with its restart state and
// uniform/time.
void expectWholeTimes(const fs::path& d, std::size_t n)
{
    for (const std::string& t : test::timeDirectories(d))
    {
        SCOPED_TRACE("time " + t);
        EXPECT_EQ(readSphCloud(d / t, "sph").size(), n);
        EXPECT_TRUE(readRunState(d / t) || t == "0");
        EXPECT_TRUE(fs::exists(d / t / "uniform" / "time") || t == "0");
    }
}

// The hidden directories TimeDirectoryWriter writes a time into before it renames it.
std::set<std::string> stagingDirectories(const fs::path& d)
{
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(d))
    {
        const std::string name = e.path().filename().string();
        if (name.size() > 8 && name.front() == '.' &&
            name.compare(name.size() - 8, 8, ".writing") == 0)
        {
            out.insert(name);
        }
    }
    return out;
}

long filesIn(const fs::path& dir)
{
    long n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir))
    {
        n += e.is_regular_file() ? 1 : 0;
    }
    return n;
}

} // namespace

TEST(MachineFaults, SigkillWhileWritingLeavesEveryEarlierTimeWholeAndLatestTimeRestarts)
{
    // A write every step.  The first try is killed for certain in the middle of a file of its
    // third time directory (SCOUR_KILL_AT_FILE, TimeDirectoryWriter.C: half the file written,
    // then SIGKILL); the others at random moments after their third write, inside or between
    // writes.  Each try restarts from the latest time the one before left.
    const fs::path d = scratch("sigkill");
    test::TinyTank t;
    t.controlDict = "endTime 100;\nwriteInterval 1;\n";
    test::writeTinyTank(d, t);
    const std::size_t n = readSphCloud(d / "0", "sph").size();
    std::mt19937 random(20261213);
    int killedMidWrite = 0;
    const int tries = 6;
    std::string previousLatest = "0";
    for (int k = 0; k < tries; ++k)
    {
        SCOPED_TRACE("try " + std::to_string(k));
        fs::remove(d / "log.kill"); // the last try's log must not be taken for this one's
        const std::set<std::string> stagedBefore = stagingDirectories(d);
        // A written time holds the files of 0/ (the cloud) and uniform/time and sphState: the
        // kill lands half-way through the third.
        const long perTime = filesIn(d / "0") + 2;
        const pid_t pid = startSolver(d, "log.kill", 0, k == 0 ? 2 * perTime + perTime / 2 : 0);
        ASSERT_GT(pid, 0);
        if (k > 0)
        {
            for (int w = 0; w < 400 && countOf(slurp(d / "log.kill"), "Writing time") < 3; ++w)
            {
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
            std::this_thread::sleep_for(
                std::chrono::microseconds(std::uniform_int_distribution<int>(0, 5000)(random)));
            ASSERT_EQ(kill(pid, SIGKILL), 0);
        }
        int status = 0;
        ASSERT_EQ(waitpid(pid, &status, 0), pid);
        ASSERT_TRUE(WIFSIGNALED(status));
        EXPECT_EQ(WTERMSIG(status), SIGKILL);
        // A staging directory that was not there before (the run removes those left before).
        bool midWrite = false;
        for (const std::string& s : stagingDirectories(d))
        {
            midWrite = midWrite || stagedBefore.count(s) == 0;
        }
        if (k > 0 && !stagedBefore.empty())
        {
            EXPECT_TRUE(contains(slurp(d / "log.kill"), "Removed " + *stagedBefore.begin()));
        }
        killedMidWrite += midWrite ? 1 : 0;
        if (k == 0)
        {
            EXPECT_TRUE(midWrite); // the third time's half-written staging directory is left
            EXPECT_EQ(countOf(slurp(d / "log.kill"), "Writing time"), 2u);
        }
        expectWholeTimes(d, n);
        const std::vector<std::string> times = test::timeDirectories(d);
        ASSERT_GE(times.size(), 2u);
        // This try started from the latest whole time the last one left (startFrom latestTime).
        EXPECT_TRUE(contains(slurp(d / "log.kill"), "Starting from time " + previousLatest + "\n"))
            << previousLatest;
        previousLatest = times.back();
    }
    std::cout << "SIGKILL inside a write in " << killedMidWrite << " of " << tries
              << " tries (the first by design)\n";
    // A last run from the latest time to a near end time: it completes.
    const auto state = readRunState(d / previousLatest);
    ASSERT_TRUE(state);
    writeFileAtomically(d / "system" / "controlDict",
                        slurp(d / "system" / "controlDict") + "endTime " +
                            std::to_string(state->time + 0.003) + ";\nwriteInterval 1000000;\n");
    EXPECT_EQ(test::runSolver(d, "log.final"), 0) << slurp(d / "log.final");
    EXPECT_TRUE(contains(slurp(d / "log.final"), "Starting from time " + previousLatest));
    fs::remove_all(d);
}

TEST(MachineFaults, FileSizeLimitGivesAClearErrorAndNoHalfWrittenTimeDirectory)
{
    const fs::path d = scratch("fsize");
    test::TinyTank t;
    t.controlDict = "endTime 1;\nwriteInterval 5;\n";
    test::writeTinyTank(d, t);
    // 4 KiB: more than every file but the ascii positions, U and rho of ~150 particles.
    const pid_t pid = startSolver(d, "log.fsize", 4096);
    ASSERT_GT(pid, 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    const std::string err = slurp(d / "log.fsize.stderr");
    ASSERT_TRUE(WIFEXITED(status)) << err;
    EXPECT_EQ(WEXITSTATUS(status), 1) << err;
    EXPECT_TRUE(contains(err, "--> FOAM FATAL ERROR: cannot write file")) << err;
    EXPECT_TRUE(contains(err, "File too large")) << err;
    EXPECT_TRUE(contains(err, "file-size limit of this process (ulimit -f")) << err;
    EXPECT_TRUE(contains(err, "was not written (no part of it is left in the case)")) << err;
    EXPECT_EQ(test::timeDirectories(d), std::vector<std::string>{"0"});
    for (const auto& e : fs::directory_iterator(d))
    {
        EXPECT_FALSE(e.path().filename().string().front() == '.') << e.path();
    }
    fs::remove_all(d);
}

TEST(MachineFaults, ControlDictThatDoesNotReadWhileRunningIsAWarningAndTheRunGoesOn)
{
    const fs::path d = scratch("badControlDict");
    test::TinyTank t;
    t.controlDict = "endTime 1000;\nrunTimeModifiable yes;\n";
    test::writeTinyTank(d, t);
    const fs::path controlDict = d / "system" / "controlDict";
    const std::string good = slurp(controlDict);
    const pid_t pid = startSolver(d, "log.modify");
    ASSERT_GT(pid, 0);
    const auto waitFor = [&](const std::string& what)
    {
        for (int w = 0; w < 1000 && !contains(slurp(d / "log.modify"), what); ++w)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return contains(slurp(d / "log.modify"), what);
    };
    EXPECT_TRUE(waitFor("step = 20 "));
    // Half an edit: a value that is not a number.
    writeFileAtomically(controlDict, good + "endTime soon;\n");
    EXPECT_TRUE(waitFor("system/controlDict changed but cannot be read; keeping the previous "
                        "settings"));
    // The edit completed: stop now, writing the current time.
    writeFileAtomically(controlDict, good + "stopAt writeNow;\n");
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    const std::string log = slurp(d / "log.modify");
    ASSERT_TRUE(WIFEXITED(status)) << log;
    EXPECT_EQ(WEXITSTATUS(status), 0) << log;
    EXPECT_TRUE(contains(log, "expected a scalar") || contains(log, "soon")) << log;
    const std::vector<std::string> times = test::timeDirectories(d);
    ASSERT_EQ(times.size(), 2u) << log;
    EXPECT_TRUE(readRunState(d / times.back()));
    fs::remove_all(d);
}
