#include "backends/cuda/DeviceMemory.H"

#include <atomic>

namespace scour::sph::gpu
{

namespace
{
std::atomic<std::size_t> bytesInUse{0};
std::atomic<std::size_t> bytesPeak{0};
} // namespace

void* deviceAllocate(std::size_t bytes, const char* what)
{
    if (bytes == 0)
    {
        return nullptr;
    }
    void* pointer = nullptr;
    const cudaError_t error = cudaMalloc(&pointer, bytes);
    if (error == cudaErrorMemoryAllocation)
    {
        throwOutOfMemory(what, bytes);
    }
    check(error, what, __FILE__, __LINE__);
    const std::size_t now = bytesInUse.fetch_add(bytes) + bytes;
    std::size_t peak = bytesPeak.load();
    while (now > peak && !bytesPeak.compare_exchange_weak(peak, now))
    {
    }
    return pointer;
}

void deviceFree(void* pointer, std::size_t bytes)
{
    // cudaFree can only fail here on a context already broken by an earlier error, which was
    // reported then; a destructor must not throw.
    cudaFree(pointer);
    bytesInUse.fetch_sub(bytes);
}

DeviceMemoryStats deviceMemoryStats()
{
    return {bytesInUse.load(), bytesPeak.load()};
}

void resetDeviceMemoryPeak()
{
    bytesPeak.store(bytesInUse.load());
}

} // namespace scour::sph::gpu
