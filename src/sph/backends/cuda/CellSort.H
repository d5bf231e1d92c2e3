#pragma once
// The sorting half of the GPU neighbour search (no neighbour lists, as DualSPHysics): the
// (cell key, particle index) pairs are radix-sorted with cub::DeviceRadixSort on only the bits the
// keys need (keys 0..numCells: 20 to 24 bits for typical grids, three 8-bit digit passes instead of
// four).  The radix sort is stable, so equal keys keep their order, as the CPU backend's counting
// sort does: both backends hold the particles in the same order.  The backend then permutes the
// particle arrays with permutation() (copyParticle) and builds the cell table (markCellRange).
// The key/index double buffers and CUB's temporary storage are kept across steps; or the caller
// lends the four buffers (the CUDA backend: from its evaluation pool, dead during the sort).

#include "backends/cuda/DeviceMemory.H"

#include <cstdint>

namespace scour::sph::gpu
{

class CellSort
{
public:
    CellSort();

    // Sorts n particles by keys[i] <= numCells (numCells marks a particle outside the grid or
    // excluded: it sorts after all others).  keys is a device array of n entries, not modified.
    // After the call, on the stream: sortedKeys(), permutation() (sorted position -> previous
    // position) and, on the device, the count of keys < numCells (insideCount()).
    void sort(const std::uint32_t* keys, std::uint32_t n, std::uint32_t numCells,
              cudaStream_t stream);

    // The same with the caller's buffers (n entries each): keys (the keys; overwritten),
    // keysAlt, indices and indicesAlt; the results lie in one of each pair (sortedKeys(),
    // permutation()).  Only CUB's temporary storage is held here.
    void sort(std::uint32_t* keys, std::uint32_t* keysAlt, std::uint32_t* indices,
              std::uint32_t* indicesAlt, std::uint32_t n, std::uint32_t numCells,
              cudaStream_t stream);

    const std::uint32_t* sortedKeys() const { return sortedKeys_; }
    const std::uint32_t* permutation() const { return permutation_; }

    // Number of keys < numCells in the last sort (they are the first of the sorted order).
    // Reads one word back: synchronises the stream.
    std::uint32_t insideCount(cudaStream_t stream) const;

    // Bits of a key able to hold the values 0..maxKey.
    static int keyBits(std::uint32_t maxKey);

    std::size_t bytesHeld() const;
    std::size_t tempBytes() const { return temp_.capacityBytes(); }

private:
    DeviceBuffer<std::uint32_t> keysA_, keysB_, valuesA_, valuesB_, insideCount_;
    DeviceBuffer<std::uint8_t> temp_;
    const std::uint32_t* sortedKeys_ = nullptr;
    const std::uint32_t* permutation_ = nullptr;
};

} // namespace scour::sph::gpu
