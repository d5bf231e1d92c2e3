// The soak run of issue 9 (docs/reliability.md): 200 000 steps of a small 2-D case (TinyTank.H,
// water at rest in a tank, 158 particles) on the CPU on one thread, with a time directory
// written every 1000 steps.  The resident memory of scourSphFoam is read from
// /proc/<pid>/status after its first write and just before it ends: it must stay flat; the total
// mass and the particle count of the last time must equal those of the start, with no particle
// excluded.

#include "RunState.H"
#include "SphCloud.H"
#include "TinyTank.H"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace scour;
using namespace scour::sphCase;
namespace fs = std::filesystem;

namespace
{

constexpr long soakSteps = 200000;
constexpr long writeEvery = 1000;

// A kB entry of /proc/<pid>/status (VmRSS, VmHWM), -1 when the process is gone.
long statusKiB(pid_t pid, const std::string& key)
{
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line))
    {
        if (line.compare(0, key.size() + 1, key + ":") == 0)
        {
            return std::stol(line.substr(key.size() + 1));
        }
    }
    return -1;
}

double totalMass(const SphCloudData& c)
{
    return std::accumulate(c.mass.begin(), c.mass.end(), 0.0);
}

// The volume of the fluid, sum of m/rho over the fluid particles.
double fluidVolume(const SphCloudData& c)
{
    double v = 0;
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        v += c.type[i] == 0 ? c.mass[i] / c.density[i] : 0.0;
    }
    return v;
}

} // namespace

TEST(Soak, TwoHundredThousandStepsWithFlatMemoryAndNoMassDrift)
{
    const fs::path d = fs::temp_directory_path() / ("scourSoak_" + std::to_string(getpid()));
    test::TinyTank t;
    // dtFixed below the step at rest (CFL h/c0 = 6.06e-4 s) so that the run is exactly
    // soakSteps steps long: endTime = soakSteps dtFixed.
    const double dt = 5e-4;
    t.controlDict = "endTime " + std::to_string(double(soakSteps) * dt) + ";\nwriteInterval " +
                    std::to_string(writeEvery) + ";\n";
    t.sphDict = "dtFixed 5e-4;\n";
    test::writeTinyTank(d, t);
    const SphCloudData start = readSphCloud(d / "0", "sph");

    const auto began = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
        const int out = open((d / "log.soak").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (chdir(d.c_str()) != 0 || out < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0)
        {
            _exit(127);
        }
        setenv("OMP_NUM_THREADS", "1", 1);
        execl(SCOUR_SOLVER, SCOUR_SOLVER, "-threads", "1", "-noFunctionObjects",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    // The first sample once the second time (step 2000) appears: the time directory is made
    // before its files are written, so a sample taken as soon as step 1000's directory appeared
    // could precede the first write's buffers (a CI run under load saw +1088 KiB of RSS and peak
    // from exactly that); by step 2000 one write has completed and its buffers are in the peak.
    // Then every 50 ms, keeping the last sample the process answered.
    long firstRss = -1, firstPeak = -1, lastRss = -1, lastPeak = -1;
    int status = 0;
    for (;;)
    {
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid)
        {
            break;
        }
        if (firstRss < 0 && test::timeDirectories(d).size() >= 3)
        {
            firstRss = statusKiB(pid, "VmRSS");
            firstPeak = statusKiB(pid, "VmHWM");
        }
        else if (firstRss >= 0)
        {
            const long rss = statusKiB(pid, "VmRSS");
            const long peak = statusKiB(pid, "VmHWM");
            if (rss > 0 && peak > 0)
            {
                lastRss = rss;
                lastPeak = peak;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 0);
    ASSERT_GT(firstRss, 0);
    ASSERT_GT(lastRss, 0);

    const std::vector<std::string> times = test::timeDirectories(d);
    ASSERT_FALSE(times.empty());
    const auto state = readRunState(d / times.back());
    ASSERT_TRUE(state);
    const SphCloudData end = readSphCloud(d / times.back(), "sph");
    ASSERT_GE(times.size(), 3u);
    const SphCloudData first = readSphCloud(d / times[1], "sph"); // step 1000
    std::cout << "soak: " << state->steps << " steps in " << seconds << " s; RSS after step "
              << 2 * writeEvery << " " << firstRss << " KiB (peak " << firstPeak
              << " KiB), at the end " << lastRss << " KiB (peak " << lastPeak
              << " KiB); total mass " << totalMass(start) << " -> " << totalMass(end)
              << " kg/m; fluid volume " << fluidVolume(start) << " at the start, "
              << fluidVolume(first) << " at step " << writeEvery << ", " << fluidVolume(end)
              << " m^2 at the end\n";
    RecordProperty("peakRssStartKiB", std::to_string(firstPeak));
    RecordProperty("peakRssEndKiB", std::to_string(lastPeak));

    // Exactly the steps asked for (the last one or two shortened to land on endTime).
    EXPECT_GE(state->steps, std::uint64_t(soakSteps));
    EXPECT_LE(state->steps, std::uint64_t(soakSteps) + 1);
    // Memory flat: 1 MiB over 199 000 steps is 5 bytes a step; a leak of one small allocation
    // per step (or per write: 199 writes of a cloud of 158 particles are 4 MiB of text) shows.
    EXPECT_LT(lastRss - firstRss, 1024) << "KiB";
    EXPECT_LT(lastPeak - firstPeak, 1024) << "KiB";
    // No particle lost and the masses unchanged: the total mass to round-off of the sum.
    EXPECT_EQ(state->excluded, 0u);
    EXPECT_EQ(end.size(), start.size());
    // The engine keeps the masses in its Real (float): the start's masses rounded to float.
    double startMass = 0;
    for (double m : start.mass)
    {
        startMass += double(float(m));
    }
    EXPECT_NEAR(totalMass(end), startMass, 1e-12 * startMass);
    EXPECT_EQ(totalMass(end), totalMass(first));
    // The water at rest keeps its volume sum m/rho: coefSound 10 holds the density within about
    // 1 % of rho0 (Mach 0.1), so a mean drift of half of that is an error of the hydrostatic
    // state, not compressibility (measured: -0.18 % from step 1000 to 200 000, the settling
    // of the uniform initial density to hydrostatic happens before step 1000).
    EXPECT_NEAR(fluidVolume(end), fluidVolume(first), 0.005 * fluidVolume(first));
    fs::remove_all(d);
}
