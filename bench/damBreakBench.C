// damBreakBench: throughput of the engine on the SPHERIC #2 3-D dam break (SphericDamBreak.H),
// the case of the DualSPHysics v5.4 figures in anchors.md (5.77 ms/step, 5.17 ns per
// particle-step at 1.1 M particles on one H100).  Runs warm-up steps, then N timed steps of the
// full time loop (Simulation::step: two force evaluations, Symplectic), and prints particles,
// ms/step (median and mean), ns per particle-step, steps/s, pair interactions per second, peak
// device memory and bytes per particle, and the split neighbour search / interaction / update;
// last one line starting with BENCH for bench/deviceCheck's table.  On the CPU also the process
// CPU time per step (all threads: under a loaded machine, half of it for 2 threads is what the
// step would take on 2 free cores) and the DualSPHysics v5.4 CPU figures of anchors.md
// (2 OpenMP threads, dp = 0.02 m: 0.594 s/step, 2.99 us per particle-step, 0.070 G/s).
//
// -sediment 1: the same tank with a 0.1 m saturated sediment bed under the water and the
// multiphase model on (SphericDamBreak.H, makeSphericSedimentDamBreak).  On the GPU also the
// device memory in use as cudaMemGetInfo sees it (the whole context: the backend's buffers, CUB,
// the CUDA runtime), after the set-up and after the timed steps, and how many particles the
// card's memory would hold at the measured bytes per particle.
//
// Usage: damBreakBench [-device cuda|cpu] [-dp 0.01] [-steps 200] [-warmup 10]
//                      [-real float|double] [-cell h|2h] [-variant 0|1|2|3 (default 2)]
//                      [-prune 1|0] [-sediment 0|1] [-endTime T] [-startTime T]
//                      [-largest F [-probeDp 0.006]] [-coefh 2]
// -coefh C: the smoothing length h = C dp instead of the 2 dp (the tutorials' cases use
// 1.5: the cell size's choice at their h; the particles are the same).
// -endTime T: after the warm-up, step until the physical time reaches T s (the runs: 2 s at
// dp 0.01, the first 0.5 s at dp 0.006) instead of -steps N; the figures are then those of the
// whole run (medians over its steps), and its wall time is printed.
// -startTime T: the warm-up goes on (untimed) until the physical time reaches T s, so that the
// timed steps are those of a late state of the same run (the water spread and splashing, not the
// column at rest); on the GPU the timed steps lie between cudaProfilerStart and cudaProfilerStop,
// so that `ncu --profile-from-start off` profiles the late kernels only (bench/profileInteraction
// -late T).
// -largest F (CUDA; issue 7's "show the largest case that runs"): instead of -dp, the finest dp
// whose predicted device memory fits F of the card's free memory (and the host's): a probe run at
// -probeDp (2 steps) measures the device bytes a particle and a cell (LargestCase.H), the dp is
// picked from the lattice and grid counts, then the case runs as usual (-steps, -warmup).  Lines
// starting with LARGEST give the probe, the pick and the result (particles, B/p, peak GiB,
// ms/step, the set-up's seconds, the host's peak RSS).  The host's memory is where a large case
// starts: every run prints the host's peak RSS after the set-up, and the case's host particle
// arrays are released once the backend holds them.

#include "LargestCase.H"
#include "SphericDamBreak.H"
#include "backends/cpu/CpuBackend.H"
#include "core/FinaliseParameters.H"
#include "interaction/ComputeInteraction.H"
#include "solver/Simulation.H"

#if defined(SCOUR_HAVE_CUDA)
#include "backends/cuda/CudaBackend.H"

#include <cuda_profiler_api.h>
#endif

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

using namespace scour::sph;

struct Options
{
    std::string device = "cuda";
    double dp = 0.01;
    int steps = 200;
    int warmup = 10;
    bool doublePrecision = false;
    CellSizeMode cell = CellSizeMode::H;
    int variant = 2; // the CUDA backend's default
    bool prune = true;
    bool sediment = false;
    double endTime = 0;   // > 0: step to this physical time instead of `steps` steps
    double startTime = 0; // > 0: warm up (untimed) to this physical time
    double largest = 0;   // > 0: the finest dp that fits this fraction of the card (-largest)
    double probeDp = 0.006;
    double coefh = 0; // > 0: h = coefh dp instead of the case's 2 dp
};

Options parse(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (i + 1 >= argc)
        {
            throw std::invalid_argument("damBreakBench: option " + a + " needs a value");
        }
        const std::string v = argv[++i];
        if (a == "-device")
        {
            o.device = v;
        }
        else if (a == "-dp")
        {
            o.dp = std::atof(v.c_str());
        }
        else if (a == "-steps")
        {
            o.steps = std::max(1, std::atoi(v.c_str()));
        }
        else if (a == "-warmup")
        {
            o.warmup = std::max(0, std::atoi(v.c_str()));
        }
        else if (a == "-real")
        {
            o.doublePrecision = v == "double";
        }
        else if (a == "-coefh")
        {
            o.coefh = std::atof(v.c_str());
        }
        else if (a == "-cell")
        {
            o.cell = v == "2h" ? CellSizeMode::TwoH : CellSizeMode::H;
        }
        else if (a == "-variant")
        {
            o.variant = std::atoi(v.c_str());
        }
        else if (a == "-prune")
        {
            o.prune = std::atoi(v.c_str()) != 0;
        }
        else if (a == "-sediment")
        {
            o.sediment = std::atoi(v.c_str()) != 0;
        }
        else if (a == "-endTime")
        {
            o.endTime = std::atof(v.c_str());
            if (!(o.endTime > 0 && o.endTime <= 10))
            {
                throw std::invalid_argument("damBreakBench: -endTime must lie in (0, 10] s");
            }
        }
        else if (a == "-startTime")
        {
            o.startTime = std::atof(v.c_str());
            if (!(o.startTime >= 0 && o.startTime <= 10))
            {
                throw std::invalid_argument("damBreakBench: -startTime must lie in [0, 10] s");
            }
        }
        else if (a == "-largest")
        {
            o.largest = std::atof(v.c_str());
            if (!(o.largest > 0 && o.largest <= 0.98))
            {
                throw std::invalid_argument("damBreakBench: -largest must lie in (0, 0.98]");
            }
        }
        else if (a == "-probeDp")
        {
            o.probeDp = std::atof(v.c_str());
        }
        else
        {
            throw std::invalid_argument("damBreakBench: unknown option " + a);
        }
    }
    // Below 0.0008 m the grid's cells (about 0.8 G) near the 32-bit keys' limit of makeCellGrid.
    if (!(o.dp > 0.0008 && o.dp < 0.2) || !(o.probeDp > 0.0008 && o.probeDp < 0.2))
    {
        throw std::invalid_argument("damBreakBench: -dp and -probeDp must lie in (0.0008, 0.2) m");
    }
    return o;
}

// CPU time of the process (all threads), seconds.
double processCpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

#if defined(SCOUR_HAVE_CUDA)
// Device memory in use and total, as the driver reports it.
std::string memGetInfoText()
{
    std::size_t freeBytes = 0, totalBytes = 0;
    if (cudaMemGetInfo(&freeBytes, &totalBytes) != cudaSuccess)
    {
        return "unavailable";
    }
    char text[128];
    std::snprintf(text, sizeof text, "%.2f GiB in use of %.2f GiB",
                  double(totalBytes - freeBytes) / 1073741824.0, double(totalBytes) / 1073741824.0);
    return text;
}
#endif

// The process's peak resident set so far, GiB.
double peakRssGiB()
{
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    return double(r.ru_maxrss) / (1024.0 * 1024.0); // ru_maxrss: KiB
}

// MemAvailable of /proc/meminfo, bytes (0 when unknown).
double hostAvailableBytes()
{
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    double kib = 0;
    std::string unit;
    while (meminfo >> key >> kib >> unit)
    {
        if (key == "MemAvailable:")
        {
            return kib * 1024.0;
        }
    }
    return 0;
}

// Host bytes a particle at the peak of a CUDA set-up (docs/performance.md, session 12): the
// case's ParticleSet (96: position, velocity and ghost offset in double, density, mass, type,
// id), the upload's full-size staging (20: cell keys, offsets and masses; the rest goes in
// chunks) and the walls' ghost offsets and positions kept by id (48 B a wall: 3-7 B a particle).
// Measured here 124-128 B at 13-51 M particles (a larger share of walls than at 600 M).
constexpr double hostBytesPerParticleCuda = 125;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

#if defined(SCOUR_HAVE_CUDA)
// -largest: a probe run at o.probeDp measures the device bytes a particle and a cell; the budget
// is o.largest of the free memory then (and 0.85 of the host's available memory).
template <class Real> bench::LargestCaseBudget probeLargest(const Options& o)
{
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t probeParticles = 0, probePeak = 0, probeCellBytes = 0;
    std::uint32_t probeCells = 0;
    {
        bench::SphericDamBreak c = o.sediment
                                       ? bench::makeSphericSedimentDamBreak(o.probeDp, o.cell)
                                       : bench::makeSphericDamBreak(o.probeDp, o.cell);
        probeParticles = c.particles.size();
        gpu::resetDeviceMemoryPeak();
        Simulation<Real> sim("cuda", convertParameters<Real>(c.params), c.particles);
        auto* cuda = dynamic_cast<gpu::CudaBackend<Real>*>(&sim.backend());
        cuda->setInteractionVariant(o.variant);
        cuda->setWallPruning(o.prune);
        sim.step();
        sim.step();
        probePeak = gpu::deviceMemoryStats().peak;
        // The cell tables alone: a backend given the grid and no particles.
        const CellGridView<Real> grid = makeCellGrid(sim.parametersReal());
        gpu::CudaBackend<Real> cells;
        cells.setParameters(sim.parametersReal(), grid);
        probeCells = grid.numCells;
        probeCellBytes = cells.deviceBytes();
    }
    std::size_t freeBytes = 0, totalBytes = 0;
    if (cudaMemGetInfo(&freeBytes, &totalBytes) != cudaSuccess)
    {
        throw std::runtime_error("damBreakBench -largest: cudaMemGetInfo failed");
    }
    bench::LargestCaseBudget b;
    b.bytesPerCell = double(probeCellBytes) / double(probeCells);
    b.bytesPerParticle = (double(probePeak) - double(probeCellBytes)) / double(probeParticles);
    b.deviceBytes = o.largest * double(freeBytes);
    b.hostBytesPerParticle = hostBytesPerParticleCuda;
    const double available = hostAvailableBytes();
    b.hostBytes = available > 0 ? 0.85 * available : 1e300;
    const double probeS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double GiB = 1073741824.0;
    std::printf("LARGEST probe: dp %.4f m, %zu particles, %u cells: peak %.1f MiB on the card, "
                "%.1f B a particle + %.2f B a cell (%.1f s)\n",
                o.probeDp, probeParticles, probeCells, double(probePeak) / 1048576.0,
                b.bytesPerParticle, b.bytesPerCell, probeS);
    std::printf("LARGEST budget: %.2f of %.2f GiB free (of %.2f GiB) on the card = %.2f GiB; "
                "host %.1f GiB available, 0.85 of it at %.0f B a particle\n",
                o.largest, double(freeBytes) / GiB, double(totalBytes) / GiB, b.deviceBytes / GiB,
                available / GiB, b.hostBytesPerParticle);
    return b;
}

// The finest dp whose prediction fits the budget.
bench::LargestCaseChoice pickLargest(const bench::LargestCaseBudget& b, const Options& o)
{
    const bench::LargestCaseChoice pick =
        bench::largestSphericDamBreak(b, o.sediment, o.cell, o.probeDp);
    const double GiB = 1073741824.0;
    if (pick.dp == 0)
    {
        throw std::runtime_error("damBreakBench -largest: not even dp = -probeDp fits");
    }
    std::printf("LARGEST pick: dp %.5f m, %zu particles, %u cells: predicted %.2f GiB on the card "
                "(%.1f B a particle), %.1f GiB on the host\n",
                pick.dp, pick.particles, pick.cells, pick.deviceBytes / GiB,
                pick.deviceBytes / double(pick.particles), pick.hostBytes / GiB);
    std::fflush(stdout);
    return pick;
}
#endif

// One case at o.dp (pick: -largest's prediction for it, else empty).
template <class Real> int runCase(const Options& o, const bench::LargestCaseChoice& pick)
{
    const auto s0 = std::chrono::steady_clock::now();
    bench::SphericDamBreak c = o.sediment ? bench::makeSphericSedimentDamBreak(o.dp, o.cell)
                                          : bench::makeSphericDamBreak(o.dp, o.cell);
    if (o.coefh > 0)
    {
        c.params.coefh = o.coefh; // the tank's margin of 4 dp holds supports up to 2 x 2 dp
    }
    const std::size_t particles = c.particles.size();
    const double buildS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    std::printf("damBreakBench: SPHERIC #2 3-D dam break%s, dp %.4f m: %zu particles (%zu fluid, "
                "%zu wall; built in %.1f s), %s, %s, h = %.2f dp, cell %s, %d threads on the "
                "host\n",
                o.sediment ? " over a 0.1 m saturated sediment bed (multiphase)" : "", o.dp,
                particles, c.fluid, c.walls, buildS, o.device.c_str(),
                sizeof(Real) == 4 ? "float" : "double", c.params.coefh,
                o.cell == CellSizeMode::H ? "h" : "2h", omp_get_max_threads());
    std::fflush(stdout);

    const auto t0 = std::chrono::steady_clock::now();
    Simulation<Real> sim(o.device, convertParameters<Real>(c.params), c.particles);
    const double setupS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The backend holds the particles now: the host copy goes (hundreds of GiB-scale cases).
    const double setupRssGiB = peakRssGiB();
    c.particles = ParticleSet{};
    std::printf("  host: peak RSS %.2f GiB after the set-up (%.1f B a particle); build %.1f s + "
                "engine set-up %.1f s\n",
                setupRssGiB, setupRssGiB * 1073741824.0 / double(particles), buildS, setupS);
    std::fflush(stdout); // a run cut by its time limit still says how far the set-up came

    // The lean interaction path (ComputeInteraction.H): the CPU backend takes it whenever it
    // applies, the CUDA backend too unless SCOUR_CUDA_LEAN=0.
    bool lean = leanPathApplies(sim.parametersReal());
#if defined(SCOUR_HAVE_CUDA)
    auto* cuda = dynamic_cast<gpu::CudaBackend<Real>*>(&sim.backend());
    if (cuda != nullptr)
    {
        lean = cuda->lean();
        cuda->setInteractionVariant(o.variant);
        cuda->setWallPruning(o.prune);
        cuda->enableProfiling(true);
        // (The kernel report comes after the timed steps: before the first sort the backend does
        // not know yet that the walk by kind, and with it the per-particle EOS, applies.)
        std::printf("  cudaMemGetInfo after the set-up: %s\n", memGetInfoText().c_str());
    }
#endif
    auto* cpu = dynamic_cast<CpuBackend<Real>*>(&sim.backend());
    if (cpu != nullptr)
    {
        cpu->setWallPruning(o.prune);
        cpu->enableProfiling(true);
    }

    const auto warmStart = std::chrono::steady_clock::now();
    for (int s = 0; s < o.warmup || sim.time() < o.startTime; ++s)
    {
        sim.step();
    }
    const int warmSteps = int(sim.stepCount());
    if (o.startTime > 0)
    {
        std::printf(
            "  warm-up to t = %.4f s: %llu steps, %.1f s of wall time\n", sim.time(),
            static_cast<unsigned long long>(sim.stepCount()),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - warmStart).count());
        std::fflush(stdout);
    }
    if (cpu != nullptr)
    {
        cpu->resetProfile();
    }
#if defined(SCOUR_HAVE_CUDA)
    if (cuda != nullptr)
    {
        cuda->resetProfile();
        cudaProfilerStart(); // ncu --profile-from-start off: the timed steps only
    }
#endif
    // Each step ends synchronised (the exclusion count is read back), so host clocks time it.
    std::vector<double> ms;
    ms.reserve(std::size_t(o.steps));
    const double cpuStart = processCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    auto last = start;
    const double t0Physical = sim.time();
    for (int s = 0; o.endTime > 0 ? sim.time() < o.endTime : s < o.steps; ++s)
    {
        sim.step();
        const auto now = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(now - last).count());
        last = now;
        if (o.endTime > 0 && ms.size() % 2000 == 0)
        {
            // A long run cut by a time limit still says how far it came.
            const double wallS = std::chrono::duration<double>(now - start).count();
            std::printf("  progress: t = %.4f s after %zu steps, %.1f s of wall time (mean %.3f "
                        "ms/step)\n",
                        sim.time(), ms.size(), wallS, wallS * 1e3 / double(ms.size()));
            std::fflush(stdout);
        }
    }
#if defined(SCOUR_HAVE_CUDA)
    if (cuda != nullptr)
    {
        cudaProfilerStop();
    }
#endif
    const int timedSteps = std::max<int>(1, int(ms.size()));
    const double totalMs = std::chrono::duration<double, std::milli>(last - start).count();
    const double cpuMsPerStep = (processCpuSeconds() - cpuStart) * 1e3 / timedSteps;
    const double med = median(ms);
    const double mean = totalMs / timedSteps;
    if (o.endTime > 0)
    {
        std::printf("  run to t = %.4f s: %d steps from t = %.4f s in %.1f s of wall time (mean "
                    "%.3f ms/step)\n",
                    sim.time(), timedSteps, t0Physical, totalMs * 1e-3, mean);
    }
    const double active = double(sim.backend().particleCount());
    const double nsPerParticleStep = med * 1e6 / active;

    std::printf("  setup %.2f s; %d warm-up + %d timed steps, t = %.4f s, last dt %.3e s, "
                "%zu excluded\n",
                setupS, warmSteps, timedSteps, sim.time(), sim.lastTimeStep(),
                sim.excluded().size());
    std::printf("  ms/step: median %.3f, mean %.3f, min %.3f, max %.3f; steps/s %.1f; "
                "ns per particle-step %.3f (DualSPHysics v5.4 on an H100: 5.17)\n",
                med, mean, *std::min_element(ms.begin(), ms.end()),
                *std::max_element(ms.begin(), ms.end()), 1000.0 / med, nsPerParticleStep);

    double gips = 0, peakMiB = 0, bytesPerParticle = 0;
    double splitN = 0, splitI = 0, splitU = 0;
#if defined(SCOUR_HAVE_CUDA)
    if (cuda != nullptr)
    {
        const gpu::CudaProfile p = cuda->profile();
        const double steps = double(timedSteps);
        splitN = p.neighbourMs / steps;
        splitI = p.interactionMs / steps;
        splitU = p.updateMs / steps;
        const double pairs = double(cuda->countPairs());
        const double pairsPerParticle = pairs / active;
        // Two force evaluations a step, each evaluating every pair (from both sides).
        gips = 2.0 * pairs / (med * 1e-3) / 1e9;
        std::printf("  cudaMemGetInfo after the timed steps: %s\n", memGetInfoText().c_str());
        std::printf("  %s\n", cuda->kernelReport().c_str());
        const gpu::DeviceMemoryStats mem = gpu::deviceMemoryStats();
        peakMiB = double(mem.peak) / (1024.0 * 1024.0);
        bytesPerParticle = double(mem.peak) / double(particles);
        std::printf(
            "  device time per step: neighbour search %.3f ms (%.0f%%), interaction %.3f ms "
            "(%.0f%%), update %.3f ms (%.0f%%); host-side rest %.3f ms\n",
            splitN, 100 * splitN / med, splitI, 100 * splitI / med, splitU, 100 * splitU / med,
            med - splitN - splitI - splitU);
        std::printf("  pairs per particle per force evaluation %.1f; %.2f G pair interactions/s "
                    "(DualSPHysics: 59.7); %.1f ps per interaction\n",
                    pairsPerParticle, gips, med * 1e9 / (2.0 * pairs));
        std::printf("  device memory: peak %.1f MiB held by the backend, %.1f bytes per particle "
                    "(DualSPHysics: 192); now %.1f MiB\n",
                    peakMiB, bytesPerParticle, double(cuda->deviceBytes()) / (1024.0 * 1024.0));
        std::size_t freeBytes = 0, totalBytes = 0;
        if (cudaMemGetInfo(&freeBytes, &totalBytes) == cudaSuccess && bytesPerParticle > 0)
        {
            // What is free now plus what the backend holds, at the measured bytes a particle.
            const double fit = (double(freeBytes) + double(mem.inUse)) / bytesPerParticle;
            std::printf("  the card would hold about %.0f M particles of this case at %.1f B each "
                        "(%.1f GiB free + %.1f GiB held)\n",
                        fit * 1e-6, bytesPerParticle, double(freeBytes) / 1073741824.0,
                        double(mem.inUse) / 1073741824.0);
        }
        if (cuda->nonFiniteSeen())
        {
            std::printf("  WARNING: non-finite accelerations or speeds were met\n");
        }
    }
#endif
    if (cpu != nullptr)
    {
        const CpuProfile p = cpu->profile();
        const double steps = double(timedSteps);
        splitN = p.neighbourMs / steps;
        splitI = p.interactionMs / steps;
        splitU = p.updateMs / steps;
        // The pair count walks the same cells and candidates as computeInteraction with no
        // physics: its time is what the neighbour walk alone costs a force evaluation.
        const auto walk0 = std::chrono::steady_clock::now();
        const double pairs = double(cpu->countPairs());
        const double walkMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - walk0)
                .count();
        gips = 2.0 * pairs / (med * 1e-3) / 1e9;
        std::printf("  time per step: neighbour search %.1f ms (%.0f%%), interaction %.1f ms "
                    "(%.0f%%), update %.1f ms (%.0f%%); rest %.1f ms\n",
                    splitN, 100 * splitN / med, splitI, 100 * splitI / med, splitU,
                    100 * splitU / med, med - splitN - splitI - splitU);
        std::printf("  neighbour walk alone (pair count, no physics): %.1f ms per force "
                    "evaluation\n",
                    walkMs);
        std::printf("  process CPU time %.1f ms/step (all threads; / %d threads: %.1f ms)\n",
                    cpuMsPerStep, omp_get_max_threads(), cpuMsPerStep / omp_get_max_threads());
        std::printf("  pairs per particle per force evaluation %.1f; %.3f G pair interactions/s; "
                    "%.3f us per particle-step (DualSPHysics v5.4, 2 threads, dp 0.02: "
                    "594 ms/step, 2.99 us, 0.070 G/s)\n",
                    pairs / active, gips, nsPerParticleStep * 1e-3);
    }
    std::string runText;
    if (o.endTime > 0)
    {
        char text[96];
        std::snprintf(text, sizeof text, "  run to t=%.3f s: %d steps, %.1f s", sim.time(),
                      timedSteps, totalMs * 1e-3);
        runText = text;
    }
    std::printf("BENCH damBreak %-4s %-6s dp %.4f  particles %9.0f  ms/step %8.3f  ns/p-step "
                "%7.3f  steps/s %7.1f  Gint/s %6.2f  peak MiB %8.1f  B/p %6.1f  split(ms) "
                "%.3f/%.3f/%.3f  variant %d prune %d%s%s%s\n",
                o.device.c_str(), sizeof(Real) == 4 ? "float" : "double", o.dp, active, med,
                nsPerParticleStep, 1000.0 / med, gips, peakMiB, bytesPerParticle, splitN, splitI,
                splitU, o.variant, o.prune ? 1 : 0, lean ? "  lean" : "",
                o.sediment ? "  sediment" : "", runText.c_str());
    if (o.largest > 0)
    {
        std::printf("LARGEST result: dp %.5f m, %.0f particles: peak %.2f GiB on the card "
                    "(predicted %.2f), %.1f B a particle; %.1f ms/step (median of %d), %.3f ns a "
                    "particle-step; set-up %.1f s (build %.1f + engine %.1f), host peak RSS %.1f "
                    "GiB%s\n",
                    o.dp, active, peakMiB / 1024.0, pick.deviceBytes / 1073741824.0,
                    bytesPerParticle, med, timedSteps, nsPerParticleStep, buildS + setupS, buildS,
                    setupS, peakRssGiB(), lean ? ", lean" : "");
    }
    return 0;
}

template <class Real> int run(Options o)
{
    if (o.largest <= 0)
    {
        return runCase<Real>(o, {});
    }
#if defined(SCOUR_HAVE_CUDA)
    if (o.device != "cuda")
    {
        throw std::invalid_argument("damBreakBench: -largest needs -device cuda");
    }
    bench::LargestCaseBudget b = probeLargest<Real>(o);
    for (int attempt = 1;; ++attempt)
    {
        const bench::LargestCaseChoice pick = pickLargest(b, o);
        o.dp = pick.dp;
        gpu::resetDeviceMemoryPeak();
        try
        {
            return runCase<Real>(o, pick);
        }
        catch (const std::runtime_error& e)
        {
            // The card ran out after all (a buffer that grows faster than the probe's): the
            // device call is one shot, so twice more at a budget 10% smaller each time (the
            // failed case's buffers are freed by now; a failed cudaMalloc leaves the context
            // usable).
            if (attempt == 3 || std::string(e.what()).find("out of memory") == std::string::npos)
            {
                throw;
            }
            std::printf("LARGEST retry: %s\n", e.what());
            b.deviceBytes *= 0.9;
        }
    }
#else
    throw std::invalid_argument("damBreakBench: -largest needs the CUDA backend");
#endif
}

} // namespace

int main(int argc, char** argv)
{
    try
    {
        const Options o = parse(argc, argv);
        return o.doublePrecision ? run<double>(o) : run<float>(o);
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "\n--> FOAM FATAL ERROR: %s\n\nFOAM exiting\n", e.what());
        return 1;
    }
}
