#include "backends/cuda/StepReductions.H"

#include <cub/device/device_reduce.cuh>
#include <thrust/iterator/counting_iterator.h>

#include <cmath>

namespace scour::sph::gpu
{

namespace
{

template <class Real> using Packed = typename StepReductions<Real>::Packed;

template <class Real> struct ParticleExtremes
{
    const Vec3<Real>* acceleration;
    const Vec3<Real>* velocity;
    const Real* viscous;
    const Real* density;

    __device__ Packed<Real> operator()(std::uint32_t i) const
    {
        Packed<Real> p{Real(0), Real(0), Real(0), 0};
        bool finite = true;
        if (acceleration != nullptr)
        {
            const Vec3<Real> a = acceleration[i];
            p.acceleration2 = dot(a, a);
            finite = finite && isfinite(p.acceleration2);
        }
        if (velocity != nullptr)
        {
            const Vec3<Real> v = velocity[i];
            p.speed2 = dot(v, v);
            finite = finite && isfinite(p.speed2);
        }
        if (viscous != nullptr)
        {
            p.viscous = viscous[i];
            finite = finite && isfinite(p.viscous);
        }
        if (density != nullptr)
        {
            finite = finite && isfinite(density[i]);
        }
        p.nonFinite = finite ? 0 : 1;
        return p;
    }
};

// fmax ignores a NaN operand, so a NaN never hides the finite maxima; the flag reports it.
template <class Real> struct CombineExtremes
{
    __device__ Packed<Real> operator()(const Packed<Real>& a, const Packed<Real>& b) const
    {
        return {fmax(a.acceleration2, b.acceleration2), fmax(a.speed2, b.speed2),
                fmax(a.viscous, b.viscous), a.nonFinite | b.nonFinite};
    }
};

} // namespace

template <class Real>
StepReductions<Real>::StepReductions()
    : temp_("step reductions temporary storage"), result_("step reductions result", 1)
{
    SCOUR_CUDA_CHECK(cudaMallocHost(reinterpret_cast<void**>(&host_), sizeof(Packed)),
                     "pinned host memory for the step reductions");
}

template <class Real> StepReductions<Real>::~StepReductions()
{
    cudaFreeHost(host_);
}

template <class Real>
StepExtremes<Real> StepReductions<Real>::compute(const Vec3<Real>* acceleration,
                                                 const Vec3<Real>* velocity, const Real* viscous,
                                                 const Real* density, std::uint32_t n,
                                                 cudaStream_t stream)
{
    StepExtremes<Real> extremes;
    if (n == 0)
    {
        return extremes;
    }
    const ParticleExtremes<Real> transform{acceleration, velocity, viscous, density};
    const CombineExtremes<Real> combine{};
    const Packed init{Real(0), Real(0), Real(0), 0};
    const thrust::counting_iterator<std::uint32_t> first(0u);
    std::size_t tempBytes = 0;
    SCOUR_CUDA_CHECK(cub::DeviceReduce::TransformReduce(nullptr, tempBytes, first, result_.data(),
                                                        n, combine, transform, init, stream),
                     "cub::DeviceReduce::TransformReduce (size query)");
    temp_.resize(tempBytes);
    SCOUR_CUDA_CHECK(cub::DeviceReduce::TransformReduce(temp_.data(), tempBytes, first,
                                                        result_.data(), n, combine, transform, init,
                                                        stream),
                     "cub::DeviceReduce::TransformReduce (step extremes)");
    SCOUR_CUDA_CHECK(
        cudaMemcpyAsync(host_, result_.data(), sizeof(Packed), cudaMemcpyDeviceToHost, stream),
        "read back of the step extremes");
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream), "step reductions");
    extremes.maxAcceleration = std::sqrt(host_->acceleration2);
    extremes.maxSpeed = std::sqrt(host_->speed2);
    extremes.maxViscous = host_->viscous;
    extremes.nonFinite = host_->nonFinite != 0;
    return extremes;
}

template class StepReductions<float>;
template class StepReductions<double>;

} // namespace scour::sph::gpu
