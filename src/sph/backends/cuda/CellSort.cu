#include "backends/cuda/CellSort.H"

#include <cub/device/device_radix_sort.cuh>

namespace scour::sph::gpu
{

namespace
{

constexpr int blockSize = 256;

unsigned blocksFor(std::uint32_t n)
{
    return (n + blockSize - 1) / blockSize;
}

__global__ void copyKeysAndIota(const std::uint32_t* __restrict__ keys,
                                std::uint32_t* __restrict__ keysOut,
                                std::uint32_t* __restrict__ indices, std::uint32_t n)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        keysOut[i] = keys[i];
        indices[i] = i;
    }
}

// One pass over the sorted keys: the first particle of a run of equal keys opens its cell, the last
// closes it.  Cells that hold no particle keep the begin == end == 0 set by the memset.
__global__ void markCellRanges(const std::uint32_t* __restrict__ sortedKeys, std::uint32_t n,
                               std::uint32_t numCells, std::uint32_t* __restrict__ cellBegin,
                               std::uint32_t* __restrict__ cellEnd,
                               std::uint32_t* __restrict__ insideCount)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n)
    {
        return;
    }
    const std::uint32_t key = sortedKeys[i];
    if (key >= numCells)
    {
        return;
    }
    // The last particle inside the grid: out-of-grid particles carry the largest key, sort last.
    if (i + 1 == n || sortedKeys[i + 1] >= numCells)
    {
        *insideCount = i + 1;
    }
    if (i == 0 || sortedKeys[i - 1] != key)
    {
        cellBegin[key] = i;
    }
    if (i + 1 == n || sortedKeys[i + 1] != key)
    {
        cellEnd[key] = i + 1;
    }
}

} // namespace

CellSort::CellSort()
    : keysA_("cell keys"), keysB_("cell keys (sorted)"), valuesA_("sort indices"),
      valuesB_("sort indices (sorted)"), temp_("radix sort temporary storage"),
      cellBegin_("cell begin table"), cellEnd_("cell end table"),
      insideCount_("count of particles inside the grid", 1)
{
}

int CellSort::keyBits(std::uint32_t maxKey)
{
    int bits = 1;
    while (bits < 32 && (maxKey >> bits) != 0u)
    {
        ++bits;
    }
    return bits;
}

void CellSort::sort(const std::uint32_t* keys, std::uint32_t n, std::uint32_t numCells,
                    cudaStream_t stream)
{
    n_ = n;
    numCells_ = numCells;
    keysA_.resize(n);
    keysB_.resize(n);
    valuesA_.resize(n);
    valuesB_.resize(n);
    cellBegin_.resize(numCells);
    cellEnd_.resize(numCells);
    cellBegin_.fillBytes(0, stream);
    cellEnd_.fillBytes(0, stream);
    insideCount_.fillBytes(0, stream);
    if (n == 0)
    {
        sortedKeys_ = keysA_.data();
        permutation_ = valuesA_.data();
        return;
    }

    copyKeysAndIota<<<blocksFor(n), blockSize, 0, stream>>>(keys, keysA_.data(), valuesA_.data(),
                                                            n);
    SCOUR_CUDA_LAUNCHED("copyKeysAndIota");

    // Only the bits that keys 0..numCells (the out-of-grid marker included) can set are sorted:
    // 20 to 24 bits for typical grids instead of 32, i.e. 3 digit passes instead of 4.
    const int endBit = keyBits(numCells);
    cub::DoubleBuffer<std::uint32_t> keyBuffers(keysA_.data(), keysB_.data());
    cub::DoubleBuffer<std::uint32_t> valueBuffers(valuesA_.data(), valuesB_.data());
    std::size_t tempBytes = 0;
    SCOUR_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, tempBytes, keyBuffers, valueBuffers,
                                                     n, 0, endBit, stream),
                     "cub::DeviceRadixSort::SortPairs (size query)");
    temp_.resize(tempBytes);
    SCOUR_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(temp_.data(), tempBytes, keyBuffers,
                                                     valueBuffers, n, 0, endBit, stream),
                     "cub::DeviceRadixSort::SortPairs");
    sortedKeys_ = keyBuffers.Current();
    permutation_ = valueBuffers.Current();

    markCellRanges<<<blocksFor(n), blockSize, 0, stream>>>(
        sortedKeys_, n, numCells, cellBegin_.data(), cellEnd_.data(), insideCount_.data());
    SCOUR_CUDA_LAUNCHED("markCellRanges");
}

std::uint32_t CellSort::insideCount(cudaStream_t stream) const
{
    std::uint32_t count = 0;
    SCOUR_CUDA_CHECK(
        cudaMemcpyAsync(&count, insideCount_.data(), sizeof count, cudaMemcpyDeviceToHost, stream),
        "read back of the count of particles inside the grid");
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream),
                     "read back of the count of particles inside the grid");
    return count;
}

std::size_t CellSort::bytesHeld() const
{
    return keysA_.capacityBytes() + keysB_.capacityBytes() + valuesA_.capacityBytes() +
           valuesB_.capacityBytes() + temp_.capacityBytes() + cellBegin_.capacityBytes() +
           cellEnd_.capacityBytes();
}

} // namespace scour::sph::gpu
