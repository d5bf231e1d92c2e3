#pragma once
// CUDA error checking for the CUDA backend.  Every runtime call and every kernel launch is checked;
// a failure becomes a std::runtime_error (the engine's error type; applications print it in
// OpenFOAM's style) whose message, "sph: CUDA: ...", names the operation (kernel, allocation or
// copy) and the source line, so that a user sees "kernel interactForces: an illegal memory
// access..." rather than a bare error code.  Out-of-memory names the bytes asked for, the bytes
// free on the device, and the way out (fewer particles, or `-device cpu`).
//
// Kernel errors are asynchronous: a fault shows up at the next synchronising call.  Setting the
// environment variable SCOUR_CUDA_SYNC=1 synchronises after every launch so that the failing kernel
// is the one named (slow; for debugging).

#include <cuda_runtime.h>

#include <cstddef>

namespace scour::sph::gpu
{

// Throws std::runtime_error describing `error` raised by `what` at file:line.
[[noreturn]] void throwCudaError(cudaError_t error, const char* what, const char* file, int line);

// Throws std::runtime_error for a failed allocation of `bytes` for `what`, with the device's free
// and total memory and the advice to use fewer particles or `-device cpu`.
[[noreturn]] void throwOutOfMemory(const char* what, std::size_t bytes);

inline void check(cudaError_t error, const char* what, const char* file, int line)
{
    if (error != cudaSuccess)
    {
        throwCudaError(error, what, file, line);
    }
}

// After a kernel launch: reports a launch failure (bad configuration, too many resources) at once,
// and, when SCOUR_CUDA_SYNC is set, any fault of the kernel itself.
void checkLaunch(const char* kernel, const char* file, int line);

// Bytes as "1.23 GiB (1320702443 bytes)" for messages.
const char* formatBytes(std::size_t bytes, char (&buffer)[64]);

} // namespace scour::sph::gpu

#define SCOUR_CUDA_CHECK(call, what) ::scour::sph::gpu::check((call), (what), __FILE__, __LINE__)
#define SCOUR_CUDA_LAUNCHED(kernel) ::scour::sph::gpu::checkLaunch((kernel), __FILE__, __LINE__)
