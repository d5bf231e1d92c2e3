#include "backends/cuda/CellSort.H"

#include <cub/device/device_radix_sort.cuh>

namespace scour::sph::gpu
{

namespace
{

constexpr unsigned blockSize = 256;

unsigned blocksFor(std::uint32_t n)
{
    return (n + blockSize - 1) / blockSize;
}

__global__ void iota(std::uint32_t* __restrict__ indices, std::uint32_t n)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        indices[i] = i;
    }
}

// The last key < numCells marks the end of the particles inside the grid (the others sort last).
// Nobody writes when all keys are numCells: the count stays at the 0 set before.
__global__ void countInside(const std::uint32_t* __restrict__ sortedKeys, std::uint32_t n,
                            std::uint32_t numCells, std::uint32_t* __restrict__ count)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n && sortedKeys[i] < numCells && (i + 1 == n || sortedKeys[i + 1] >= numCells))
    {
        *count = i + 1;
    }
}

} // namespace

CellSort::CellSort()
    : keysA_("cell keys"), keysB_("cell keys (sorted)"), valuesA_("sort indices"),
      valuesB_("sort indices (sorted)"), insideCount_("count of particles inside the grid", 1),
      temp_("radix sort temporary storage")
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
    keysA_.resize(n);
    keysB_.resize(n);
    valuesA_.resize(n);
    valuesB_.resize(n);
    if (n > 0)
    {
        SCOUR_CUDA_CHECK(cudaMemcpyAsync(keysA_.data(), keys, n * sizeof(std::uint32_t),
                                         cudaMemcpyDeviceToDevice, stream),
                         "copy of the cell keys");
    }
    sort(keysA_.data(), keysB_.data(), valuesA_.data(), valuesB_.data(), n, numCells, stream);
}

void CellSort::sort(std::uint32_t* keys, std::uint32_t* keysAlt, std::uint32_t* indices,
                    std::uint32_t* indicesAlt, std::uint32_t n, std::uint32_t numCells,
                    cudaStream_t stream)
{
    insideCount_.fillBytes(0, stream);
    sortedKeys_ = keys;
    permutation_ = indices;
    if (n == 0)
    {
        return;
    }
    iota<<<blocksFor(n), blockSize, 0, stream>>>(indices, n);
    SCOUR_CUDA_LAUNCHED("iota (sort indices)");

    const int endBit = keyBits(numCells);
    cub::DoubleBuffer<std::uint32_t> keyBuffers(keys, keysAlt);
    cub::DoubleBuffer<std::uint32_t> valueBuffers(indices, indicesAlt);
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

    countInside<<<blocksFor(n), blockSize, 0, stream>>>(sortedKeys_, n, numCells,
                                                        insideCount_.data());
    SCOUR_CUDA_LAUNCHED("countInside");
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
           valuesB_.capacityBytes() + insideCount_.capacityBytes() + temp_.capacityBytes();
}

} // namespace scour::sph::gpu
