// The reciprocal lean kernels with the walk by kind reading the neighbours' pressures and sound
// speeds from a per-particle array (SCOUR_CUDA_PARTICLE_EOS=1; ReciprocalInteraction.H): the
// same source (InteractionKernel.H), ParticleEos = true, with and without the density
// diffusion's Taylor branch (SCOUR_CUDA_TAYLOR_DIFFUSION=1), and the pass that fills the array
// (computeParticleEos, interaction/ParticleEquationOfState.H).  The values the pair reads are
// those it would compute (the same evaluator on the same density).

#include "backends/cuda/CudaCheck.H"
#include "backends/cuda/InteractionKernel.H"
#include "backends/cuda/ReciprocalInteraction.H"
#include "interaction/ParticleEquationOfState.H"

namespace scour::sph::gpu
{

namespace
{

using ParticleEosKernel = void (*)(ParticleView<float>, CellGridView<float>, Parameters<float>,
                                   const std::uint8_t*, const std::uint32_t*, const std::uint8_t*);

template <bool Multiphase, bool Taylor> ParticleEosKernel selectFor(int variant)
{
    // The variants of selectInteractionKernel (CudaBackendImpl.H): 0 no cap, 1 80, 2 64, 3 72
    // registers.
    switch (variant)
    {
    case 1:
        return interactionKernel<float, 6, Multiphase, true, true, true, Taylor, true>;
    case 2:
        return interactionKernel<float, 8, Multiphase, true, true, true, Taylor, true>;
    case 3:
        return interactionKernel<float, 7, Multiphase, true, true, true, Taylor, true>;
    default:
        return interactionKernel<float, 1, Multiphase, true, true, true, Taylor, true>;
    }
}

// The liquid split (liquidSplitInteractionKernel; CudaBackend::setLiquidSplit) at
// the default variant's cap (2: 64 registers) only, whatever the variant asked (the other caps are
// A/B runs of the past).
using LiquidSplitKernel = void (*)(ParticleView<float>, CellGridView<float>, Parameters<float>,
                                   const std::uint8_t*, const std::uint32_t*, const std::uint8_t*,
                                   const std::uint8_t*);

LiquidSplitKernel selectLiquidSplitKernel(bool taylor, bool liquidOnly, bool rowWalk)
{
    if (rowWalk) // with the Taylor branch only (CudaBackend::rowWalk)
    {
        return liquidOnly ? liquidSplitInteractionKernel<8, true, true, true>
                          : liquidSplitInteractionKernel<8, true, false, true>;
    }
    if (taylor)
    {
        return liquidOnly ? liquidSplitInteractionKernel<8, true, true>
                          : liquidSplitInteractionKernel<8, true, false>;
    }
    return liquidOnly ? liquidSplitInteractionKernel<8, false, true>
                      : liquidSplitInteractionKernel<8, false, false>;
}

// The row walk (CudaBackend::setRowWalk): with the Taylor branch, at the default variant's cap (2:
// 64 registers) only, as the liquid split.
ParticleEosKernel selectParticleEosKernel(int variant, bool multiphase, bool taylor, bool rowWalk)
{
    if (rowWalk)
    {
        return multiphase ? interactionKernel<float, 8, true, true, true, true, true, true, true>
                          : interactionKernel<float, 8, false, true, true, true, true, true, true>;
    }
    if (taylor)
    {
        return multiphase ? selectFor<true, true>(variant) : selectFor<false, true>(variant);
    }
    return multiphase ? selectFor<true, false>(variant) : selectFor<false, false>(variant);
}

// Every particle of the view (not restrictToCells' subset: the neighbours of the active particles
// are read too).  Lean = true: the kernels above are the lean ones.
template <bool Multiphase>
__global__ void particleEosKernel(const ParticleView<float> v,
                                  const __grid_constant__ Parameters<float> p)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < v.n)
    {
        computeParticleEos<Multiphase, true>(i, v, p);
    }
}

constexpr unsigned particleEosBlock = 256;

// The liquid split's vote (liquidSplitInteractionKernel, InteractionKernel.H): warpLiquid[w] = 1
// where every lane of warp w votes yes (w < (v.n + 31) / 32), with the interaction's blocks so
// that the warps are the same.  A lane with no particle and a DBC wall (its sums, continuity from
// the fluid, read no phase: the same in both variants) vote yes.
__global__ void liquidWarpKernel(const ParticleView<float> v, const CellGridView<float> g,
                                 const std::uint8_t* __restrict__ active,
                                 const std::uint8_t* __restrict__ nonLiquidCell,
                                 std::uint8_t* __restrict__ warpLiquid)
{
    static_assert(interactionBlock % 32 == 0, "the vote needs whole warps");
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if ((i & ~31u) >= v.n)
    {
        return; // a whole warp past the last particle (warpLiquid has (v.n + 31) / 32 bytes)
    }
    const bool participates = i < v.n && inActiveCell(active, v.cellKey[i]);
    const bool liquidBlock = !participates || !isFluid(v.type[i]) ||
                             searchBlockHoldsOnlyLiquid(v.cellKey[i], g, nonLiquidCell);
    const bool liquid = __all_sync(0xffffffffu, liquidBlock);
    if (threadIdx.x % 32 == 0)
    {
        warpLiquid[i / 32] = liquid ? 1 : 0;
    }
}

} // namespace

void launchParticleEos(bool multiphase, const ParticleView<float>& v, const Parameters<float>& p,
                       cudaStream_t stream)
{
    const unsigned blocks = (v.n + particleEosBlock - 1) / particleEosBlock;
    if (multiphase)
    {
        particleEosKernel<true><<<blocks, particleEosBlock, 0, stream>>>(v, p);
    }
    else
    {
        particleEosKernel<false><<<blocks, particleEosBlock, 0, stream>>>(v, p);
    }
    SCOUR_CUDA_LAUNCHED("computeParticleEos (pressure and sound speed a particle)");
}

void launchParticleEosLeanInteraction(int variant, bool multiphase, bool taylor,
                                      const ParticleView<float>& v, const CellGridView<float>& g,
                                      const Parameters<float>& p, const std::uint8_t* fluidCell,
                                      const std::uint32_t* wallEnd, const std::uint8_t* active,
                                      const std::uint8_t* nonLiquidCell, std::uint8_t* warpLiquid,
                                      bool rowWalk, cudaStream_t stream)
{
    const unsigned blocks = (v.n + interactionBlock - 1) / interactionBlock;
    if (multiphase && nonLiquidCell != nullptr)
    {
        liquidWarpKernel<<<blocks, interactionBlock, 0, stream>>>(v, g, active, nonLiquidCell,
                                                                  warpLiquid);
        SCOUR_CUDA_LAUNCHED("liquidWarp (the liquid split's vote)");
        for (const bool liquidOnly : {false, true})
        {
            selectLiquidSplitKernel(taylor, liquidOnly,
                                    rowWalk)<<<blocks, interactionBlock, 0, stream>>>(
                v, g, p, fluidCell, wallEnd, active, warpLiquid);
            SCOUR_CUDA_LAUNCHED(liquidOnly ? "computeInteraction (lean multiphase, particle EOS, "
                                             "liquid split: the liquid warps)"
                                           : "computeInteraction (lean multiphase, particle EOS, "
                                             "liquid split: the other warps)");
        }
        return;
    }
    selectParticleEosKernel(variant, multiphase, taylor,
                            rowWalk)<<<blocks, interactionBlock, 0, stream>>>(v, g, p, fluidCell,
                                                                              wallEnd, active);
    SCOUR_CUDA_LAUNCHED("computeInteraction (lean, reciprocals, walk by kind, particle EOS)");
}

const void* particleEosLeanKernel(int variant, bool multiphase, bool taylor, bool liquidSplit,
                                  bool rowWalk)
{
    if (multiphase && liquidSplit)
    {
        // The full body's kernel (the liquid one has fewer registers live).
        return reinterpret_cast<const void*>(selectLiquidSplitKernel(taylor, false, rowWalk));
    }
    return reinterpret_cast<const void*>(
        selectParticleEosKernel(variant, multiphase, taylor, rowWalk));
}

void configureParticleEosLeanInteraction()
{
    for (int variant = 0; variant <= 3; ++variant)
    {
        for (const bool multiphase : {false, true})
        {
            for (const bool taylor : {false, true})
            {
                for (const bool rowWalk : {false, true})
                {
                    SCOUR_CUDA_CHECK(
                        cudaFuncSetAttribute(
                            selectParticleEosKernel(variant, multiphase, taylor, rowWalk),
                            cudaFuncAttributePreferredSharedMemoryCarveout,
                            int(cudaSharedmemCarveoutMaxL1)),
                        "cudaFuncSetAttribute (L1 carve-out, particle EOS)");
                }
            }
        }
    }
    for (const bool taylor : {false, true})
    {
        for (const bool liquidOnly : {false, true})
        {
            for (const bool rowWalk : {false, true})
            {
                SCOUR_CUDA_CHECK(
                    cudaFuncSetAttribute(selectLiquidSplitKernel(taylor, liquidOnly, rowWalk),
                                         cudaFuncAttributePreferredSharedMemoryCarveout,
                                         int(cudaSharedmemCarveoutMaxL1)),
                    "cudaFuncSetAttribute (L1 carve-out, liquid split)");
            }
        }
    }
}

} // namespace scour::sph::gpu
