// The GPU cell sort (backends/cuda/CellSort) against a stable sort on the host: the same sorted
// keys, the same permutation (the radix sort is stable, so both backends keep one particle order)
// and the count of particles inside the grid.  Exact integer comparisons.

#include "backends/cuda/CellSort.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace
{

using scour::sph::gpu::CellSort;
using scour::sph::gpu::DeviceBuffer;

struct SortResult
{
    std::vector<std::uint32_t> sortedKeys, permutation;
    std::uint32_t inside = 0;
};

SortResult sortOnDevice(CellSort& sorter, const std::vector<std::uint32_t>& keys,
                        std::uint32_t numCells)
{
    const auto n = static_cast<std::uint32_t>(keys.size());
    DeviceBuffer<std::uint32_t> dKeys("test keys");
    dKeys.upload(keys.data(), n);
    sorter.sort(dKeys.data(), n, numCells, nullptr);
    SortResult r;
    r.sortedKeys.resize(n);
    r.permutation.resize(n);
    auto download = [](const std::uint32_t* d, std::vector<std::uint32_t>& h)
    {
        ASSERT_EQ(cudaMemcpy(h.data(), d, h.size() * sizeof(std::uint32_t), cudaMemcpyDeviceToHost),
                  cudaSuccess);
    };
    download(sorter.sortedKeys(), r.sortedKeys);
    download(sorter.permutation(), r.permutation);
    r.inside = sorter.insideCount(nullptr);
    return r;
}

void expectMatchesHost(const std::vector<std::uint32_t>& keys, std::uint32_t numCells,
                       const SortResult& r)
{
    const auto n = static_cast<std::uint32_t>(keys.size());
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    ASSERT_EQ(r.permutation, order);
    for (std::uint32_t i = 0; i < n; ++i)
    {
        ASSERT_EQ(r.sortedKeys[i], keys[order[i]]) << "at " << i;
    }
    const auto outside =
        std::count_if(keys.begin(), keys.end(), [&](std::uint32_t k) { return k >= numCells; });
    EXPECT_EQ(r.inside, n - std::uint32_t(outside));
}

std::vector<std::uint32_t> randomKeys(std::uint32_t n, std::uint32_t numCells, double outside,
                                      unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_int_distribution<std::uint32_t> cell(0, numCells - 1);
    std::bernoulli_distribution out(outside);
    std::vector<std::uint32_t> keys(n);
    for (auto& k : keys)
    {
        k = out(random) ? numCells : cell(random);
    }
    return keys;
}

TEST(CudaCellSort, SmallRandomKeysMatchAStableHostSort)
{
    CellSort sorter;
    const auto keys = randomKeys(5000, 700, 0.02, 1);
    expectMatchesHost(keys, 700, sortOnDevice(sorter, keys, 700));
}

TEST(CudaCellSort, LargeGridUsesAllKeyBitsAndReusesStorage)
{
    // 2^22 + 5 cells: the keys need 23 bits; then a smaller sort with the same sorter (storage
    // kept from the first, nothing of the first may leak into the second).
    CellSort sorter;
    const std::uint32_t bigCells = (1u << 22) + 5u;
    const auto big = randomKeys(300000, bigCells, 0.01, 2);
    expectMatchesHost(big, bigCells, sortOnDevice(sorter, big, bigCells));
    const auto small = randomKeys(1000, 64, 0.0, 3);
    expectMatchesHost(small, 64, sortOnDevice(sorter, small, 64));
}

TEST(CudaCellSort, SmallEdgeCasesOneParticleOneCellAllOutside)
{
    CellSort sorter;
    const std::vector<std::uint32_t> one{3};
    expectMatchesHost(one, 4, sortOnDevice(sorter, one, 4));
    const std::vector<std::uint32_t> sameCell(777, 5u);
    expectMatchesHost(sameCell, 9, sortOnDevice(sorter, sameCell, 9));
    const std::vector<std::uint32_t> allOutside(100, 10u);
    expectMatchesHost(allOutside, 10, sortOnDevice(sorter, allOutside, 10));
}

TEST(CudaCellSort, KeyBitsCoverTheLargestKey)
{
    EXPECT_EQ(CellSort::keyBits(0), 1);
    EXPECT_EQ(CellSort::keyBits(1), 1);
    EXPECT_EQ(CellSort::keyBits(2), 2);
    EXPECT_EQ(CellSort::keyBits(255), 8);
    EXPECT_EQ(CellSort::keyBits(256), 9);
    EXPECT_EQ(CellSort::keyBits(0xffffffffu), 32);
}

} // namespace
