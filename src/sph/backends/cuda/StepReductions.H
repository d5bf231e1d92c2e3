#pragma once
// The per-step reductions of the CUDA backend, in one pass with cub::DeviceReduce::TransformReduce:
// max |a| and max |v| (the time-step limits of Monaghan & Kos 1999, dt = CFL min(sqrt(h/|a|max),
// h/(c0 + h max visc))), the max of the per-particle viscous term, and a flag raised when any
// acceleration, velocity, viscous term or density is not finite (NaN or Inf), so that a blown-up
// run stops at the step where it blew up.  The result comes back through pinned host memory.

#include "backends/cuda/DeviceMemory.H"
#include "core/Vec3.H"

#include <cstdint>

namespace scour::sph::gpu
{

template <class Real> struct StepExtremes
{
    Real maxAcceleration = 0; // max |a|
    Real maxSpeed = 0;        // max |v|
    Real maxViscous = 0;      // max of the viscous term
    bool nonFinite = false;   // any a, v, viscous term or density NaN or Inf
};

template <class Real> class StepReductions
{
public:
    StepReductions();
    ~StepReductions();
    StepReductions(const StepReductions&) = delete;
    StepReductions& operator=(const StepReductions&) = delete;

    // Over particles [0, n): any of the arrays may be null (then it takes no part).  Synchronises
    // the stream (the host needs the result to choose the next dt).
    StepExtremes<Real> compute(const Vec3<Real>* acceleration, const Vec3<Real>* velocity,
                               const Real* viscous, const Real* density, std::uint32_t n,
                               cudaStream_t stream);

    // The reduced value, in squared norms and a flag, as the device computes it.
    struct Packed
    {
        Real acceleration2;
        Real speed2;
        Real viscous;
        int nonFinite;
    };

private:
    DeviceBuffer<std::uint8_t> temp_;
    DeviceBuffer<Packed> result_;
    Packed* host_ = nullptr; // pinned
};

extern template class StepReductions<float>;
extern template class StepReductions<double>;

} // namespace scour::sph::gpu
