#pragma once
// GPU cell sort, the neighbour search of the CUDA backend (no neighbour lists, as DualSPHysics):
// every step each particle gets the key of its cell, the (key, index) pairs are radix-sorted with
// cub::DeviceRadixSort on only the bits the keys need, and a begin/end table per cell is built in
// one pass over the sorted keys.  The interaction kernels then walk the particles of the
// neighbouring cells as contiguous ranges of the sorted arrays.  The backend gathers every particle
// array through permutation() so that the particle data lie in cell order (coalesced loads).
// Temporary storage (CUB's and the key/index double buffers) is kept across steps.

#include "backends/cuda/DeviceMemory.H"

#include <cstdint>

namespace scour::sph::gpu
{

class CellSort
{
public:
    CellSort();

    // Sorts n particles by keys[i] < numCells (a key == numCells marks a particle outside the grid,
    // it sorts after all others and belongs to no cell).  keys is a device array of n entries; it
    // is not modified.  After the call: sortedKeys(), permutation() (sorted position -> previous
    // position), and cellBegin()/cellEnd() of numCells entries (empty cells have begin == end).
    void sort(const std::uint32_t* keys, std::uint32_t n, std::uint32_t numCells,
              cudaStream_t stream);

    const std::uint32_t* sortedKeys() const { return sortedKeys_; }
    const std::uint32_t* permutation() const { return permutation_; }
    const std::uint32_t* cellBegin() const { return cellBegin_.data(); }
    const std::uint32_t* cellEnd() const { return cellEnd_.data(); }
    // Number of particles inside the grid (key < numCells) after the last sort: they are the first
    // ones of the sorted order.  Reads one word back (synchronises the stream).
    std::uint32_t insideCount(cudaStream_t stream) const;

    // Bits of a key able to hold values 0..maxKey.
    static int keyBits(std::uint32_t maxKey);

    std::size_t bytesHeld() const;

private:
    DeviceBuffer<std::uint32_t> keysA_, keysB_, valuesA_, valuesB_;
    DeviceBuffer<std::uint8_t> temp_;
    DeviceBuffer<std::uint32_t> cellBegin_, cellEnd_, insideCount_;
    const std::uint32_t* sortedKeys_ = nullptr;
    const std::uint32_t* permutation_ = nullptr;
    std::uint32_t n_ = 0;
    std::uint32_t numCells_ = 0;
};

} // namespace scour::sph::gpu
