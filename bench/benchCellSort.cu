// benchCellSort: the CUDA backend's cell sort alone (radix sort of the cell keys on the bits they
// need, and a gather of a 48-byte particle record into the sorted order), for the
// grid of the SPHERIC #2 dam break at cell = h (h = 2 dp).  Prints one BENCH line per size.
// Usage: benchCellSort [-reps N]

#include "backends/cuda/CellSort.H"
#include "backends/cuda/Gather.H"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <random>
#include <stdexcept>
#include <vector>

namespace
{

using namespace scour::sph::gpu;

struct Record // what the backend gathers per particle: position, velocity, density, pressure, ...
{
    float4 a, b, c;
};

void benchOne(double dp, int reps)
{
    // Tank 3.22 x 1 x 1 m, cell = h = 2 dp; the particles fill about a fifth of the tank (water
    // column, walls) but their keys spread over its cells: drawn uniformly in the water column.
    const double cell = 2.0 * dp;
    const auto nx = static_cast<std::uint32_t>(3.22 / cell) + 1;
    const auto ny = static_cast<std::uint32_t>(1.0 / cell) + 1;
    const auto nz = static_cast<std::uint32_t>(1.0 / cell) + 1;
    const std::uint32_t numCells = nx * ny * nz;
    const auto n = static_cast<std::uint32_t>(1.228 * 1.0 * 0.55 / (dp * dp * dp));
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> ux(3.22 - 1.228, 3.22), uy(0.0, 1.0), uz(0.0, 0.55);
    std::vector<std::uint32_t> keys(n);
    for (auto& k : keys)
    {
        const auto cx = static_cast<std::uint32_t>(ux(random) / cell);
        const auto cy = static_cast<std::uint32_t>(uy(random) / cell);
        const auto cz = static_cast<std::uint32_t>(uz(random) / cell);
        k = (cz * ny + cy) * nx + cx;
    }
    // A real step sorts nearly sorted keys (particles move less than a cell): sort them once.
    std::sort(keys.begin(), keys.end());
    for (std::uint32_t i = 0; i + 1 < n; i += 97)
    {
        std::swap(keys[i], keys[i + 1]);
    }

    DeviceBuffer<std::uint32_t> dKeys("bench keys");
    dKeys.upload(keys.data(), n);
    DeviceBuffer<Record> records("bench records", n), sorted("bench sorted records", n);
    records.fillBytes(1);
    CellSort sorter;
    cudaStream_t stream = nullptr;
    cudaEvent_t e0, e1, e2;
    SCOUR_CUDA_CHECK(cudaEventCreate(&e0), "cudaEventCreate");
    SCOUR_CUDA_CHECK(cudaEventCreate(&e1), "cudaEventCreate");
    SCOUR_CUDA_CHECK(cudaEventCreate(&e2), "cudaEventCreate");
    std::vector<float> sortMs, gatherMs;
    for (int r = 0; r < reps + 3; ++r)
    {
        SCOUR_CUDA_CHECK(cudaEventRecord(e0, stream), "cudaEventRecord");
        sorter.sort(dKeys.data(), n, numCells, stream);
        SCOUR_CUDA_CHECK(cudaEventRecord(e1, stream), "cudaEventRecord");
        gather(records.data(), sorted.data(), sorter.permutation(), n, stream);
        SCOUR_CUDA_CHECK(cudaEventRecord(e2, stream), "cudaEventRecord");
        SCOUR_CUDA_CHECK(cudaEventSynchronize(e2), "benchCellSort");
        float a = 0, b = 0;
        cudaEventElapsedTime(&a, e0, e1);
        cudaEventElapsedTime(&b, e1, e2);
        if (r >= 3) // warm-up: first allocations and CUB's first launches
        {
            sortMs.push_back(a);
            gatherMs.push_back(b);
        }
    }
    std::sort(sortMs.begin(), sortMs.end());
    std::sort(gatherMs.begin(), gatherMs.end());
    const double s = sortMs[sortMs.size() / 2];
    const double g = gatherMs[gatherMs.size() / 2];
    // Gather moves 48 bytes read + 48 written + 4 index per particle.
    const double gatherGBs = 100.0 * n / (g * 1e-3) / 1e9;
    std::printf("BENCH cellSort  particles %9u  cells %9u  keyBits %2d  sort %.3f ms "
                "(%.2f ns/particle)  gather48B %.3f ms (%.0f GB/s)\n",
                n, numCells, CellSort::keyBits(numCells), s, s * 1e6 / n, g, gatherGBs);
    cudaEventDestroy(e0);
    cudaEventDestroy(e1);
    cudaEventDestroy(e2);
}

} // namespace

int main(int argc, char** argv)
{
    try
    {
        int reps = 50;
        for (int i = 1; i + 1 < argc; ++i)
        {
            if (std::strcmp(argv[i], "-reps") == 0)
            {
                reps = std::max(1, std::atoi(argv[i + 1]));
            }
        }
        for (double dp : {0.02, 0.01, 0.0063})
        {
            benchOne(dp, reps);
        }
        return 0;
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "\n--> FOAM FATAL ERROR: %s\n\nFOAM exiting\n", e.what());
        return 1;
    }
}
