#pragma once
// The lean interaction kernels (single phase and multiphase, the one loop a cell or the walk by
// kind; InteractionKernel.H) in float with the divisions of a pair replaced by reciprocals and
// the square root by the reciprocal square root (computeInteraction's Reciprocal path,
// kernels/ApproximateArithmetic.H).  The default on the single-phase lean path since session
// 10, opt-in on the multiphase one (CudaBackend::setReciprocal says why; SCOUR_CUDA_RECIPROCAL;
// docs/performance.md, sessions 8 to 10): the results differ from the IEEE kernels' (and the CPU
// backend's) by round-off, a few ulps a term.

#include "core/CellGridView.H"
#include "core/Parameters.H"
#include "core/ParticleView.H"

#include <cuda_runtime.h>

#include <cstdint>

namespace scour::sph::gpu
{

// Launches the reciprocal lean kernel (multiphase or single phase, the walk by kind or not) with
// the register cap of `variant` (selectInteractionKernel's) over the v.n particles on the stream;
// fluidCell: wall pruning; wallEnd: the wall/fluid split (InteractionKernel.H; required by the
// walk by kind); active: restrictToCells' mask (null: every particle).
void launchReciprocalLeanInteraction(int variant, bool multiphase, bool knownKinds,
                                     const ParticleView<float>& v, const CellGridView<float>& g,
                                     const Parameters<float>& p, const std::uint8_t* fluidCell,
                                     const std::uint32_t* wallEnd, const std::uint8_t* active,
                                     cudaStream_t stream);

// The kernel launchReciprocalLeanInteraction takes for these arguments (for its attributes).
const void* reciprocalLeanKernel(int variant, bool multiphase, bool knownKinds);

// Gives the reciprocal kernels all of the unified cache as L1, as the backend does for the
// others.
void configureReciprocalLeanInteraction();

// The same kernels on the walk by kind with the density diffusion's Taylor branch only
// (computeInteraction's TaylorDiffusion; SCOUR_CUDA_TAYLOR_DIFFUSION=1, where
// taylorDiffusionApplies: bitwise the reciprocal kernels' results; InteractionTaylorFloat.cu).
void launchTaylorLeanInteraction(int variant, bool multiphase, const ParticleView<float>& v,
                                 const CellGridView<float>& g, const Parameters<float>& p,
                                 const std::uint8_t* fluidCell, const std::uint32_t* wallEnd,
                                 const std::uint8_t* active, cudaStream_t stream);
const void* taylorLeanKernel(int variant, bool multiphase);
void configureTaylorLeanInteraction();

// The reciprocal kernels on the walk by kind (with or without the Taylor branch) reading the
// neighbours' pressures and sound speeds from v.pressureSound (computeInteraction's ParticleEos;
// SCOUR_CUDA_PARTICLE_EOS=1; InteractionParticleEosFloat.cu), and the pass that writes them
// first (computeParticleEos over the v.n particles: run it after the mDBC densities and before
// the interaction).  The same values the pair would compute.  nonLiquidCell non-null
// (multiphase; CudaBackend::setLiquidSplit): the liquid split of
// liquidSplitInteractionKernel (InteractionKernel.H), at the default variant's register cap
// whatever `variant` says, with warpLiquid its scratch of one byte a warp of 32 particles.
// rowWalk (CudaBackend::setRowWalk; taylor only): the kernels of the row walk by kind
// (forEachNeighbourByKindRows), at the default variant's cap whatever `variant` says.
void launchParticleEos(bool multiphase, const ParticleView<float>& v, const Parameters<float>& p,
                       cudaStream_t stream);
void launchParticleEosLeanInteraction(int variant, bool multiphase, bool taylor,
                                      const ParticleView<float>& v, const CellGridView<float>& g,
                                      const Parameters<float>& p, const std::uint8_t* fluidCell,
                                      const std::uint32_t* wallEnd, const std::uint8_t* active,
                                      const std::uint8_t* nonLiquidCell, std::uint8_t* warpLiquid,
                                      bool rowWalk, cudaStream_t stream);
const void* particleEosLeanKernel(int variant, bool multiphase, bool taylor, bool liquidSplit,
                                  bool rowWalk);
void configureParticleEosLeanInteraction();

} // namespace scour::sph::gpu
