#pragma once
// One formula, two backends: every physics function of the engine is a small inline function or
// struct marked SPH_HD, compiled for the host by the C++ compiler (CPU backend, OpenMP loops) and
// for the GPU by nvcc (CUDA backend, kernels).  The backends supply loops only, never physics. (The
// pattern is HOOMD-blue's pair evaluators.)

#if defined(__CUDACC__)
#define SPH_HD __host__ __device__ __forceinline__
#define SPH_HOST_DEVICE __host__ __device__
#else
#define SPH_HD inline
#define SPH_HOST_DEVICE
#endif
