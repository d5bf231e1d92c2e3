#pragma once
// Device memory of the CUDA backend: every allocation goes through deviceAllocate/deviceFree, which
// check for failure (naming the buffer and the bytes, see CudaCheck.H) and keep the bytes in use
// and their peak, so that runs and benchmarks report peak device memory and bytes per particle.
// DeviceBuffer<T> is the RAII owner used everywhere.

#include "backends/cuda/CudaCheck.H"

#include <cuda_runtime.h>

#include <cstddef>
#include <utility>

namespace scour::sph::gpu
{

void* deviceAllocate(std::size_t bytes, const char* what);
void deviceFree(void* pointer, std::size_t bytes);

struct DeviceMemoryStats
{
    std::size_t inUse = 0; // bytes held by DeviceBuffers now
    std::size_t peak = 0;  // largest inUse since the last resetDeviceMemoryPeak()
};

DeviceMemoryStats deviceMemoryStats();
void resetDeviceMemoryPeak();

// An owned, typed array in device memory.  Growing discards the contents (the backend always
// refills what it grows); shrinking keeps the allocation, so per-step scratch arrays allocate once.
template <class T> class DeviceBuffer
{
public:
    explicit DeviceBuffer(const char* name = "device buffer") : name_(name) {}
    DeviceBuffer(const char* name, std::size_t n) : name_(name) { resize(n); }
    ~DeviceBuffer() { release(); }

    DeviceBuffer(const DeviceBuffer&) = delete;
    DeviceBuffer& operator=(const DeviceBuffer&) = delete;
    DeviceBuffer(DeviceBuffer&& other) noexcept { swap(other); }
    DeviceBuffer& operator=(DeviceBuffer&& other) noexcept
    {
        if (this != &other)
        {
            release();
            swap(other);
        }
        return *this;
    }

    void swap(DeviceBuffer& other) noexcept
    {
        std::swap(data_, other.data_);
        std::swap(size_, other.size_);
        std::swap(capacity_, other.capacity_);
        std::swap(name_, other.name_);
    }

    // Exchanges the allocations (contents, sizes) but keeps each buffer's name: the sort's
    // permutation gathers an array into a spare buffer of its type and swaps the two.
    void swapStorage(DeviceBuffer& other) noexcept
    {
        std::swap(data_, other.data_);
        std::swap(size_, other.size_);
        std::swap(capacity_, other.capacity_);
    }

    // Makes room for n elements; the contents are undefined after a growth.
    void resize(std::size_t n)
    {
        if (n > capacity_)
        {
            release();
            data_ = static_cast<T*>(deviceAllocate(n * sizeof(T), name_));
            capacity_ = n;
        }
        size_ = n;
    }

    void release() noexcept
    {
        if (data_ != nullptr)
        {
            deviceFree(data_, capacity_ * sizeof(T));
        }
        data_ = nullptr;
        size_ = 0;
        capacity_ = 0;
    }

    void upload(const T* host, std::size_t n, cudaStream_t stream = nullptr)
    {
        resize(n);
        if (n > 0)
        {
            SCOUR_CUDA_CHECK(
                cudaMemcpyAsync(data_, host, n * sizeof(T), cudaMemcpyHostToDevice, stream), name_);
        }
    }

    // Copies the first n elements to the host and waits for them.
    void download(T* host, std::size_t n, cudaStream_t stream = nullptr) const
    {
        if (n > 0)
        {
            SCOUR_CUDA_CHECK(
                cudaMemcpyAsync(host, data_, n * sizeof(T), cudaMemcpyDeviceToHost, stream), name_);
            SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream), name_);
        }
    }

    void fillBytes(int byte, cudaStream_t stream = nullptr)
    {
        if (size_ > 0)
        {
            SCOUR_CUDA_CHECK(cudaMemsetAsync(data_, byte, size_ * sizeof(T), stream), name_);
        }
    }

    T* data() { return data_; }
    const T* data() const { return data_; }
    std::size_t size() const { return size_; }
    std::size_t capacityBytes() const { return capacity_ * sizeof(T); }
    const char* name() const { return name_; }

private:
    T* data_ = nullptr;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
    const char* name_ = "device buffer";
};

} // namespace scour::sph::gpu
