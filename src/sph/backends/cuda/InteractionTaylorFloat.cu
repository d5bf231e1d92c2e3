// The reciprocal lean kernels with the walk by kind and the density diffusion's Taylor branch
// only (SCOUR_CUDA_TAYLOR_DIFFUSION=1; ReciprocalInteraction.H): the same source
// (InteractionKernel.H), TaylorDiffusion = true.  Bitwise the kernels of
// InteractionReciprocalFloat.cu with the walk by kind wherever taylorDiffusionApplies.

#include "backends/cuda/CudaCheck.H"
#include "backends/cuda/InteractionKernel.H"
#include "backends/cuda/ReciprocalInteraction.H"

namespace scour::sph::gpu
{

namespace
{

using TaylorKernel = void (*)(ParticleView<float>, CellGridView<float>, Parameters<float>,
                              const std::uint8_t*, const std::uint32_t*, const std::uint8_t*);

template <bool Multiphase> TaylorKernel selectFor(int variant)
{
    // The variants of selectInteractionKernel (CudaBackendImpl.H): 0 no cap, 1 80, 2 64, 3 72
    // registers.
    switch (variant)
    {
    case 1:
        return interactionKernel<float, 6, Multiphase, true, true, true, true>;
    case 2:
        return interactionKernel<float, 8, Multiphase, true, true, true, true>;
    case 3:
        return interactionKernel<float, 7, Multiphase, true, true, true, true>;
    default:
        return interactionKernel<float, 1, Multiphase, true, true, true, true>;
    }
}

TaylorKernel selectTaylorKernel(int variant, bool multiphase)
{
    return multiphase ? selectFor<true>(variant) : selectFor<false>(variant);
}

} // namespace

void launchTaylorLeanInteraction(int variant, bool multiphase, const ParticleView<float>& v,
                                 const CellGridView<float>& g, const Parameters<float>& p,
                                 const std::uint8_t* fluidCell, const std::uint32_t* wallEnd,
                                 const std::uint8_t* active, cudaStream_t stream)
{
    const unsigned blocks = (v.n + interactionBlock - 1) / interactionBlock;
    selectTaylorKernel(variant, multiphase)<<<blocks, interactionBlock, 0, stream>>>(
        v, g, p, fluidCell, wallEnd, active);
    SCOUR_CUDA_LAUNCHED("computeInteraction (lean, reciprocals, walk by kind, Taylor diffusion)");
}

const void* taylorLeanKernel(int variant, bool multiphase)
{
    return reinterpret_cast<const void*>(selectTaylorKernel(variant, multiphase));
}

void configureTaylorLeanInteraction()
{
    for (int variant = 0; variant <= 3; ++variant)
    {
        for (const bool multiphase : {false, true})
        {
            SCOUR_CUDA_CHECK(cudaFuncSetAttribute(selectTaylorKernel(variant, multiphase),
                                                  cudaFuncAttributePreferredSharedMemoryCarveout,
                                                  int(cudaSharedmemCarveoutMaxL1)),
                             "cudaFuncSetAttribute (L1 carve-out, Taylor diffusion)");
        }
    }
}

} // namespace scour::sph::gpu
