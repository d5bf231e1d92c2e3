// The CUDA backend for Real = double (CudaBackendImpl.H has the definitions).

#include "backends/cuda/CudaBackendImpl.H"

namespace scour::sph
{

template std::unique_ptr<Backend<double>> makeCudaBackend<double>();

namespace gpu
{
template class CudaBackend<double>;
} // namespace gpu

} // namespace scour::sph
