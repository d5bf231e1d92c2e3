#pragma once
// The interaction kernel of the CUDA backend (one thread a particle, computeInteraction of the
// engine) and the wall pruning it applies, in a header so that the kernels compiled with other
// floating-point flags (InteractionFastFloat.cu) are the same source.  Included by the .cu files
// only; the anonymous namespace gives each of them its own instances.

#include "core/CellGridView.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "interaction/ComputeInteraction.H"
#include "interaction/LiquidOnlySearch.H"
#include "neighbours/CellGrid.H"
#include "neighbours/NeighbourIteration.H"

#include <cstdint>

namespace scour::sph::gpu
{

namespace
{

// The interaction kernel is register-heavy (all the optional terms are run-time switches);
// 128 threads a block leave the compiler free to use up to 255 registers while keeping 4+ blocks
// per multiprocessor.
constexpr unsigned interactionBlock = 128;

// Wall pruning (neighbour search only, no physics): a DBC wall particle interacts with fluid
// particles only (computeInteraction skips wall-wall pairs), so when none of the cells its search
// visits holds fluid its sums are empty.  The cells are those forEachNeighbour visits: the block
// of 2 range + 1 cells a side, periodic axes wrapped the same way.
template <class Real>
__device__ bool fluidInSearchBlock(std::uint32_t key, const CellGridView<Real>& g,
                                   const std::uint8_t* __restrict__ fluidCell)
{
    int cx, cy, cz;
    cellCoordinates(key, g, cx, cy, cz);
    // The walk stops (returns false) at the first cell holding fluid.
    return !forEachSearchCell(
        cx, cy, cz, g, [&](std::uint32_t cell, int, int, int) { return fluidCell[cell] == 0; });
}

// MinBlocks caps the registers (65536 / (MinBlocks * 128) a thread): 1 lets the compiler use what
// it wants (about 110 registers in float, 4 blocks a multiprocessor), 6 and 8 trade registers for
// occupancy (the variants the benchmark compares; setInteractionVariant).
// fluidCell non-null: wall pruning.  A DBC wall particle with no fluid in its search block runs
// computeInteraction on its own cell only (range 0): that cell holds no fluid either, so every
// candidate is a skipped wall-wall pair and the outputs are bit-identical to the full search.
// wallEnd non-null: the wall/fluid split of the cell ranges (CudaBackend::setWallSplit): the
// particles are sorted by (cell, wall), so the fluid of a cell is [cellBegin, wallEnd) and its
// walls [wallEnd, cellEnd).  A DBC wall particle sums over fluid neighbours only (wall-wall pairs
// are skipped), so it walks the fluid ranges only: the same fluid candidates in the same order as
// the full ranges give it, none of the wall ones.
// restrictToCells: active null (all particles) or one flag a cell, read at the particle's key.
__device__ inline bool inActiveCell(const std::uint8_t* __restrict__ active, std::uint32_t key)
{
    return active == nullptr || active[key] != 0;
}

// The grid particle i walks: g, or for a DBC wall the fluid ranges of the wall split (not on the
// walk by kind, which reads wallEnd itself) and, pruned, its own cell only.
template <class Real, bool KnownKinds>
__device__ CellGridView<Real> walkGridOf(unsigned i, const ParticleView<Real>& v,
                                         const CellGridView<Real>& g, const Parameters<Real>& p,
                                         const std::uint8_t* __restrict__ fluidCell,
                                         const std::uint32_t* __restrict__ wallEnd)
{
    CellGridView<Real> gi = g;
    if (p.boundary == BoundaryModel::Dbc && !isFluid(v.type[i]))
    {
        if (!KnownKinds && wallEnd != nullptr)
        {
            gi.cellEnd = wallEnd;
        }
        if (fluidCell != nullptr && !fluidInSearchBlock(v.cellKey[i], g, fluidCell))
        {
            gi.range = 0;
        }
    }
    return gi;
}

// KnownKinds (SCOUR_CUDA_WALL_SPLIT=2, lean paths only; wallEnd non-null): computeInteraction's
// walk by kind, two loops per cell (ComputeInteraction.H).  Reciprocal (SCOUR_CUDA_RECIPROCAL=1,
// lean paths only, ReciprocalInteraction.H): the divisions of a pair as reciprocals.
// TaylorDiffusion (SCOUR_CUDA_TAYLOR_DIFFUSION=1, the reciprocal kernels with the walk by kind;
// InteractionTaylorFloat.cu): the diffusion's Taylor branch only (computeInteraction).
// ParticleEos (SCOUR_CUDA_PARTICLE_EOS=1, the reciprocal kernels with the walk by kind;
// InteractionParticleEosFloat.cu): the neighbours' pressures and sound speeds read from
// v.pressureSound (computeParticleEos, run before) instead of evaluated a pair.
// RowWalk (SCOUR_CUDA_ROW_WALK=1, the per-particle EOS kernels with the Taylor branch): the walk
// by kind with each row of cells one loop a kind (forEachNeighbourByKindRows).
template <class Real, int MinBlocks, bool Multiphase, bool Lean = false, bool KnownKinds = false,
          bool Reciprocal = false, bool TaylorDiffusion = false, bool ParticleEos = false,
          bool RowWalk = false>
__global__ void __launch_bounds__(interactionBlock, MinBlocks)
    interactionKernel(const ParticleView<Real> v, const CellGridView<Real> g,
                      const __grid_constant__ Parameters<Real> p,
                      const std::uint8_t* __restrict__ fluidCell,
                      const std::uint32_t* __restrict__ wallEnd,
                      const std::uint8_t* __restrict__ active)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < v.n && inActiveCell(active, v.cellKey[i]))
    {
        computeInteraction<Multiphase, Lean, KnownKinds, Reciprocal, TaylorDiffusion, ParticleEos,
                           false, RowWalk>(
            i, v, walkGridOf<Real, KnownKinds>(i, v, g, p, fluidCell, wallEnd), p, wallEnd);
    }
}

// The liquid split (CudaBackend::setLiquidSplit; LiquidOnlySearch.H) of the lean
// multiphase kernel of the per-particle EOS (reciprocals, walk by kind): a warp whose fluid
// particles' search blocks hold only liquid (nonLiquidCell, flagged with the cell table) runs
// computeInteraction's LiquidOnly variant, the others the full multiphase body.  The choice is a
// warp's, so that a warp runs one body, and the two bodies are two kernels, so that each has its
// own registers (one kernel holding both spilled 208 / 232 B at the 64-register cap, against 126 /
// 128 for the full body alone: ptxas, sm_90): liquidWarpKernel (InteractionParticleEosFloat.cu)
// votes once per warp into warpLiquid, then each of the two kernels runs the warps of its kind and
// returns at once for the others.  This kernel runs the warps whose warpLiquid flag is LiquidOnly
// (launched with interactionBlock threads, as liquidWarpKernel).  RowWalk: as interactionKernel's.
template <int MinBlocks, bool TaylorDiffusion, bool LiquidOnly, bool RowWalk = false>
__global__ void __launch_bounds__(interactionBlock, MinBlocks)
    liquidSplitInteractionKernel(const ParticleView<float> v, const CellGridView<float> g,
                                 const __grid_constant__ Parameters<float> p,
                                 const std::uint8_t* __restrict__ fluidCell,
                                 const std::uint32_t* __restrict__ wallEnd,
                                 const std::uint8_t* __restrict__ active,
                                 const std::uint8_t* __restrict__ warpLiquid)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if ((i & ~31u) >= v.n || (warpLiquid[i / 32] != 0) != LiquidOnly)
    {
        return; // a warp past the last particle, or the other kernel's
    }
    if (i < v.n && inActiveCell(active, v.cellKey[i]))
    {
        computeInteraction<true, true, true, true, TaylorDiffusion, true, LiquidOnly, RowWalk>(
            i, v, walkGridOf<float, true>(i, v, g, p, fluidCell, wallEnd), p, wallEnd);
    }
}

} // namespace

} // namespace scour::sph::gpu
