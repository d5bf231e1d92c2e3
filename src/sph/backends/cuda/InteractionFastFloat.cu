// The lean interaction kernels in float with approximate division and square root
// (FastInteraction.H): the same source (InteractionKernel.H), other floating-point flags.

#include "backends/cuda/CudaCheck.H"
#include "backends/cuda/FastInteraction.H"
#include "backends/cuda/InteractionKernel.H"

namespace scour::sph::gpu
{

namespace
{

using FastKernel = void (*)(ParticleView<float>, CellGridView<float>, Parameters<float>,
                            const std::uint8_t*, const std::uint32_t*, const std::uint8_t*);

// The variants of selectInteractionKernel (CudaBackendImpl.H): 0 no cap, 1 80, 2 64, 3 72
// registers.
FastKernel selectFastKernel(int variant, bool multiphase)
{
    switch (variant)
    {
    case 1:
        return multiphase ? interactionKernel<float, 6, true, true>
                          : interactionKernel<float, 6, false, true>;
    case 2:
        return multiphase ? interactionKernel<float, 8, true, true>
                          : interactionKernel<float, 8, false, true>;
    case 3:
        return multiphase ? interactionKernel<float, 7, true, true>
                          : interactionKernel<float, 7, false, true>;
    default:
        return multiphase ? interactionKernel<float, 1, true, true>
                          : interactionKernel<float, 1, false, true>;
    }
}

} // namespace

void launchFastLeanInteraction(int variant, bool multiphase, const ParticleView<float>& v,
                               const CellGridView<float>& g, const Parameters<float>& p,
                               const std::uint8_t* fluidCell, const std::uint32_t* wallEnd,
                               const std::uint8_t* active, cudaStream_t stream)
{
    const unsigned blocks = (v.n + interactionBlock - 1) / interactionBlock;
    selectFastKernel(variant, multiphase)<<<blocks, interactionBlock, 0, stream>>>(
        v, g, p, fluidCell, wallEnd, active);
    SCOUR_CUDA_LAUNCHED("computeInteraction (lean, fast division)");
}

void configureFastLeanInteraction()
{
    for (int variant = 0; variant <= 3; ++variant)
    {
        for (const bool multiphase : {false, true})
        {
            SCOUR_CUDA_CHECK(cudaFuncSetAttribute(selectFastKernel(variant, multiphase),
                                                  cudaFuncAttributePreferredSharedMemoryCarveout,
                                                  int(cudaSharedmemCarveoutMaxL1)),
                             "cudaFuncSetAttribute (L1 carve-out, fast division)");
        }
    }
}

} // namespace scour::sph::gpu
