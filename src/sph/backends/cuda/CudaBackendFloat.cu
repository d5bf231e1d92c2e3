// The CUDA backend for Real = float (CudaBackendImpl.H has the definitions).

#include "backends/cuda/CudaBackendImpl.H"

namespace scour::sph
{

template std::unique_ptr<Backend<float>> makeCudaBackend<float>();

namespace gpu
{
template class CudaBackend<float>;
} // namespace gpu

} // namespace scour::sph
