#pragma once
// Gather of a particle array into the cell-sorted order: dst[i] = src[permutation[i]].  One thread
// per particle; the reads are scattered, the writes coalesced.  Included by .cu files only.

#include "backends/cuda/CudaCheck.H"

#include <cstdint>

namespace scour::sph::gpu
{

template <class T>
__global__ void gatherKernel(const T* __restrict__ src, T* __restrict__ dst,
                             const std::uint32_t* __restrict__ permutation, std::uint32_t n)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        dst[i] = src[permutation[i]];
    }
}

template <class T>
void gather(const T* src, T* dst, const std::uint32_t* permutation, std::uint32_t n,
            cudaStream_t stream)
{
    if (n == 0 || src == nullptr)
    {
        return;
    }
    constexpr unsigned block = 256;
    gatherKernel<T><<<(n + block - 1) / block, block, 0, stream>>>(src, dst, permutation, n);
    SCOUR_CUDA_LAUNCHED("gatherKernel");
}

} // namespace scour::sph::gpu
