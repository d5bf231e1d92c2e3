#pragma once
// The lean interaction kernels (single phase and multiphase, InteractionKernel.H) in float,
// compiled with approximate division and square root (-prec-div=false -prec-sqrt=false, for
// InteractionFastFloat.cu only: src/sph/CMakeLists.txt).  An experiment, never the default: it
// measures what the IEEE-rounded divisions and square root of every pair cost
// (SCOUR_CUDA_FAST_DIVISION=1; docs/performance.md, session 5).  CUDA's approximate division is
// within 2 ulp (the IEEE one 0.5), so the results differ from the default kernels' (and the CPU
// backend's) by round-off, not bit for bit.

#include "core/CellGridView.H"
#include "core/Parameters.H"
#include "core/ParticleView.H"

#include <cuda_runtime.h>

#include <cstdint>

namespace scour::sph::gpu
{

// Launches the lean kernel (multiphase or single phase) with the register cap of `variant`
// (selectInteractionKernel's) over the v.n particles on the stream; fluidCell: wall pruning;
// wallEnd: the wall/fluid split (InteractionKernel.H); active: restrictToCells' mask (null:
// every particle).
void launchFastLeanInteraction(int variant, bool multiphase, const ParticleView<float>& v,
                               const CellGridView<float>& g, const Parameters<float>& p,
                               const std::uint8_t* fluidCell, const std::uint32_t* wallEnd,
                               const std::uint8_t* active, cudaStream_t stream);

// Gives the fast kernels all of the unified cache as L1, as the backend does for the others.
void configureFastLeanInteraction();

} // namespace scour::sph::gpu
