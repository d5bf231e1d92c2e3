// The lean interaction kernels in float with reciprocals for the divisions of a pair
// (ReciprocalInteraction.H): the same source (InteractionKernel.H), Reciprocal = true.

#include "backends/cuda/CudaCheck.H"
#include "backends/cuda/InteractionKernel.H"
#include "backends/cuda/ReciprocalInteraction.H"

namespace scour::sph::gpu
{

namespace
{

using ReciprocalKernel = void (*)(ParticleView<float>, CellGridView<float>, Parameters<float>,
                                  const std::uint8_t*, const std::uint32_t*, const std::uint8_t*);

template <bool Multiphase, bool KnownKinds> ReciprocalKernel selectFor(int variant)
{
    // The variants of selectInteractionKernel (CudaBackendImpl.H): 0 no cap, 1 80, 2 64, 3 72
    // registers.
    switch (variant)
    {
    case 1:
        return interactionKernel<float, 6, Multiphase, true, KnownKinds, true>;
    case 2:
        return interactionKernel<float, 8, Multiphase, true, KnownKinds, true>;
    case 3:
        return interactionKernel<float, 7, Multiphase, true, KnownKinds, true>;
    default:
        return interactionKernel<float, 1, Multiphase, true, KnownKinds, true>;
    }
}

ReciprocalKernel selectReciprocalKernel(int variant, bool multiphase, bool knownKinds)
{
    if (knownKinds)
    {
        return multiphase ? selectFor<true, true>(variant) : selectFor<false, true>(variant);
    }
    return multiphase ? selectFor<true, false>(variant) : selectFor<false, false>(variant);
}

} // namespace

void launchReciprocalLeanInteraction(int variant, bool multiphase, bool knownKinds,
                                     const ParticleView<float>& v, const CellGridView<float>& g,
                                     const Parameters<float>& p, const std::uint8_t* fluidCell,
                                     const std::uint32_t* wallEnd, const std::uint8_t* active,
                                     cudaStream_t stream)
{
    const unsigned blocks = (v.n + interactionBlock - 1) / interactionBlock;
    selectReciprocalKernel(variant, multiphase,
                           knownKinds)<<<blocks, interactionBlock, 0, stream>>>(v, g, p, fluidCell,
                                                                                wallEnd, active);
    SCOUR_CUDA_LAUNCHED("computeInteraction (lean, reciprocals)");
}

const void* reciprocalLeanKernel(int variant, bool multiphase, bool knownKinds)
{
    return reinterpret_cast<const void*>(selectReciprocalKernel(variant, multiphase, knownKinds));
}

void configureReciprocalLeanInteraction()
{
    for (int variant = 0; variant <= 3; ++variant)
    {
        for (const bool multiphase : {false, true})
        {
            for (const bool knownKinds : {false, true})
            {
                SCOUR_CUDA_CHECK(
                    cudaFuncSetAttribute(selectReciprocalKernel(variant, multiphase, knownKinds),
                                         cudaFuncAttributePreferredSharedMemoryCarveout,
                                         int(cudaSharedmemCarveoutMaxL1)),
                    "cudaFuncSetAttribute (L1 carve-out, reciprocals)");
            }
        }
    }
}

} // namespace scour::sph::gpu
