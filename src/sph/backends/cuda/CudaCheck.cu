#include "backends/cuda/CudaCheck.H"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace scour::sph::gpu
{

const char* formatBytes(std::size_t bytes, char (&buffer)[64])
{
    const double b = static_cast<double>(bytes);
    if (b >= 1024.0 * 1024.0 * 1024.0)
    {
        std::snprintf(buffer, sizeof buffer, "%.2f GiB (%zu bytes)", b / (1024.0 * 1024.0 * 1024.0),
                      bytes);
    }
    else
    {
        std::snprintf(buffer, sizeof buffer, "%.2f MiB (%zu bytes)", b / (1024.0 * 1024.0), bytes);
    }
    return buffer;
}

void throwCudaError(cudaError_t error, const char* what, const char* file, int line)
{
    // Clear a non-sticky error so that a caller that catches the exception can go on.
    cudaGetLastError();
    std::string message = std::string("sph: CUDA: ") + what + ": " + cudaGetErrorName(error) +
                          " (" + cudaGetErrorString(error) + ") at " + file + ":" +
                          std::to_string(line);
    if (error == cudaErrorMemoryAllocation)
    {
        message += ". The device is out of memory: run fewer particles or run on the CPU with "
                   "`-device cpu`";
    }
    else if (error == cudaErrorNoDevice || error == cudaErrorInsufficientDriver)
    {
        message += ". No usable CUDA device: run on the CPU with `-device cpu`";
    }
    else
    {
        // Kernel faults are reported by the next synchronising call, not by their launch.
        message += ". The same case runs on the CPU with `-device cpu`; SCOUR_CUDA_SYNC=1 "
                   "synchronises after every kernel launch so that the failing kernel is named";
    }
    throw std::runtime_error(message);
}

void throwOutOfMemory(const char* what, std::size_t bytes)
{
    cudaGetLastError();
    std::size_t freeBytes = 0;
    std::size_t totalBytes = 0;
    cudaMemGetInfo(&freeBytes, &totalBytes);
    cudaGetLastError();
    int device = 0;
    cudaGetDevice(&device);
    cudaDeviceProp prop{};
    cudaGetDeviceProperties(&prop, device);
    cudaGetLastError();
    char asked[64];
    char freeText[64];
    char total[64];
    throw std::runtime_error(
        std::string("sph: CUDA: cudaMalloc of ") + formatBytes(bytes, asked) + " for " + what +
        " failed: out of memory on device " + std::to_string(device) + " '" + prop.name +
        "', which has " + formatBytes(freeBytes, freeText) + " free of " +
        formatBytes(totalBytes, total) +
        ". Run fewer particles (a larger dp) or run on the CPU with `-device cpu`");
}

void checkLaunch(const char* kernel, const char* file, int line)
{
    const cudaError_t launch = cudaGetLastError();
    if (launch != cudaSuccess)
    {
        throwCudaError(launch, (std::string("launch of kernel ") + kernel).c_str(), file, line);
    }
    static const bool syncEachLaunch = []
    {
        const char* env = std::getenv("SCOUR_CUDA_SYNC");
        return env != nullptr && env[0] != '\0' && env[0] != '0';
    }();
    if (syncEachLaunch)
    {
        const cudaError_t run = cudaDeviceSynchronize();
        if (run != cudaSuccess)
        {
            throwCudaError(run, (std::string("kernel ") + kernel).c_str(), file, line);
        }
    }
}

} // namespace scour::sph::gpu
