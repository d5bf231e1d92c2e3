#pragma once
// The reciprocal and square root of the interaction's reciprocal path (computeInteraction with
// Reciprocal = true: the CUDA backend's SCOUR_CUDA_RECIPROCAL=1, an A/B switch, off by default;
// docs/performance.md, session 8).  On the GPU in float they are the hardware approximations
// (PTX rcp.approx.ftz.f32 and rsqrt.approx.ftz.f32: one MUFU instruction each; the PTX ISA
// gives at most 1 ulp for the reciprocal and a relative error of 2^-22.9 for the reciprocal
// square root; subnormal inputs flushed to zero, which the operands here never are: densities
// near rho0, squared distances plus eta^2 = 0.01 h^2) instead of the IEEE-rounded division and
// square root (12 to 15 SASS instructions each with a slow-path branch in the lean kernel,
// sm_90, CUDA 13.0; CUDA's __fdividef, with its range check, is 5).  Elsewhere (the host,
// double) they are the IEEE operations.

#include "core/HostDevice.H"

#include <cmath>
#include <type_traits>

namespace scour::sph
{

// 1 / x for a positive normal x (a density, a squared distance plus eta^2).
template <class Real> SPH_HD Real approximateReciprocal(Real x)
{
#if defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<Real, float>)
    {
        float r;
        asm("rcp.approx.ftz.f32 %0, %1;" : "=f"(r) : "f"(x));
        return r;
    }
#endif
    return Real(1) / x;
}

// sqrt(rr) for rr >= 0: rr / sqrt(rr) through the reciprocal square root, 0 at rr = 0 (two
// distinct particles at one point: rsqrt(0) is infinite).
template <class Real> SPH_HD Real approximateSqrt(Real rr)
{
#if defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<Real, float>)
    {
        float q;
        asm("rsqrt.approx.ftz.f32 %0, %1;" : "=f"(q) : "f"(rr));
        return rr > 0.0f ? rr * q : 0.0f;
    }
#endif
    return std::sqrt(rr);
}

} // namespace scour::sph
