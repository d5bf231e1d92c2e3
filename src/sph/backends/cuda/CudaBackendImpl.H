#pragma once
// The definitions of CudaBackend<Real> (kernels, phases, diagnostics), included by
// CudaBackendFloat.cu and CudaBackendDouble.cu, which instantiate one Real each: the two halves of
// the CUDA build compile in parallel.

#include "backends/CellSelection.H"
#include "backends/OptionalState.H"
#include "backends/PhaseReport.H"
#include "backends/PositionTransfer.H"
#include "backends/cuda/CudaBackend.H"
#include "backends/cuda/FastInteraction.H"
#include "backends/cuda/InteractionKernel.H"
#include "backends/cuda/ReciprocalInteraction.H"

#include "boundaries/ModifiedDynamicBoundary.H"
#include "integration/IntegrateParticle.H"
#include "interaction/ComputeInteraction.H"
#include "neighbours/CellGrid.H"
#include "neighbours/NeighbourIteration.H"

#include <cub/device/device_reduce.cuh>
#include <cub/device/device_select.cuh>
#include <thrust/iterator/counting_iterator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace scour::sph
{

// Registration in the engine's backend factory (backends/BackendFactory.H); instantiated with the
// backend in CudaBackendFloat.cu and CudaBackendDouble.cu.
template <class Real> std::unique_ptr<Backend<Real>> makeCudaBackend()
{
    return std::make_unique<gpu::CudaBackend<Real>>();
}

namespace gpu
{

namespace
{

// The interaction kernel's block (interactionBlock) is in InteractionKernel.H; the light kernels
// use 256 threads.
constexpr unsigned lightBlock = 256;

unsigned blocksFor(unsigned n, unsigned block)
{
    return (n + block - 1) / block;
}

// --- kernels: one thread per particle, each calls one SPH_HD function of the engine -------------

// split: the sort key is then (cell, wall) = 2 cell + wall (wallSplitSortKey), the cell
// restored from it after the sort (halveKeysKernel).
template <class Real>
__global__ void computeCellKeysKernel(const ParticleView<Real> v, const CellGridView<Real> g,
                                      bool split)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < v.n)
    {
        computeCellKey(i, v, g);
        if (split)
        {
            v.cellKey[i] = wallSplitSortKey(v.cellKey[i], v.type[i], g.numCells);
        }
    }
}

// After a wall-split sort: the cells of the sorted (cell, wall) keys (in place when src == dst).
__global__ void halveKeysKernel(const std::uint32_t* src, std::uint32_t* dst, unsigned n)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        dst[i] = src[i] >> 1;
    }
}

// The permutation after the sort, array by array through the scratch (no second copy of the
// state): a pass moves up to maxGatherWords 4-byte words of every particle, taken from up to
// maxGatherSegments pieces of the persistent arrays (a piece: words [offset, offset + words) of
// each element of `stride` words), first gathered by the permutation into the scratch
// (word k of particle d at scratch[k n + d]), then put back in place.  The same copies as
// copyParticle: the outputs are bit-identical.
constexpr unsigned maxGatherWords = 8;
constexpr int maxGatherSegments = 8;
struct GatherSegment
{
    std::uint32_t* base;
    unsigned stride, offset, words;
};
struct GatherPass
{
    GatherSegment segment[maxGatherSegments];
    int segments = 0;
    unsigned words = 0;
};

__global__ void gatherPassKernel(const __grid_constant__ GatherPass pass,
                                 const std::uint32_t* __restrict__ permutation,
                                 std::uint32_t* __restrict__ scratch, unsigned n)
{
    const unsigned d = blockIdx.x * blockDim.x + threadIdx.x;
    if (d < n)
    {
        const std::size_t from = permutation[d];
        unsigned k = 0;
        for (int m = 0; m < pass.segments; ++m)
        {
            const GatherSegment& seg = pass.segment[m];
            const std::uint32_t* src = seg.base + from * seg.stride + seg.offset;
            for (unsigned w = 0; w < seg.words; ++w)
            {
                scratch[std::size_t(k + w) * n + d] = src[w];
            }
            k += seg.words;
        }
    }
}

__global__ void placePassKernel(const __grid_constant__ GatherPass pass,
                                const std::uint32_t* __restrict__ scratch, unsigned n)
{
    const unsigned d = blockIdx.x * blockDim.x + threadIdx.x;
    if (d < n)
    {
        unsigned k = 0;
        for (int m = 0; m < pass.segments; ++m)
        {
            const GatherSegment& seg = pass.segment[m];
            std::uint32_t* dst = seg.base + std::size_t(d) * seg.stride + seg.offset;
            for (unsigned w = 0; w < seg.words; ++w)
            {
                dst[w] = scratch[std::size_t(k + w) * n + d];
            }
            k += seg.words;
        }
    }
}

// flags[i] = 1 when particle i's current cell is marked (Backend::downloadCells).
template <class Real>
__global__ void markInCellsKernel(const ParticleView<Real> v, const CellGridView<Real> g,
                                  const std::uint8_t* __restrict__ cells,
                                  std::uint8_t* __restrict__ flags)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < v.n)
    {
        flags[i] = inMarkedCell(i, v, g, cells) ? 1 : 0;
    }
}

// The permutation of one array into another (sorted position d <- old position permutation[d]).
template <class T>
__global__ void gatherElementsKernel(const T* __restrict__ src,
                                     const std::uint32_t* __restrict__ permutation,
                                     T* __restrict__ dst, unsigned n)
{
    const unsigned d = blockIdx.x * blockDim.x + threadIdx.x;
    if (d < n)
    {
        dst[d] = src[permutation[d]];
    }
}

// First position of the n sorted keys holding a key >= c.
__device__ std::uint32_t lowerBound(const std::uint32_t* __restrict__ keys, std::uint32_t n,
                                    std::uint32_t c)
{
    std::uint32_t lo = 0, hi = n;
    while (lo < hi)
    {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (keys[mid] < c)
        {
            lo = mid + 1;
        }
        else
        {
            hi = mid;
        }
    }
    return lo;
}

// The cell table, one thread a cell: [cellBegin, cellEnd) of every cell, empty cells included
// (begin = end = the position of the first later particle; the device walk reads only the
// cells' own ranges, so a zeroed empty cell would do as well).  The same ranges as markCellRange
// for the cells that hold particles.  fluidCell: 1 when the cell holds a fluid particle (the wall
// pruning of the interaction reads it).  fluidEnd non-null (the wall split: fluid first in each
// cell): the end of the cell's fluid.  nonLiquidCell non-null (multiphase): 1 when the cell holds
// a fluid particle of another phase than liquidPhase (the liquid split: LiquidOnlySearch.H).
__global__ void cellTableKernel(const std::uint32_t* __restrict__ sortedKeys, unsigned n,
                                const std::uint32_t* __restrict__ type, std::uint32_t numCells,
                                std::uint32_t* __restrict__ cellBegin,
                                std::uint32_t* __restrict__ cellEnd,
                                std::uint8_t* __restrict__ fluidCell,
                                std::uint32_t* __restrict__ fluidEnd, int liquidPhase,
                                std::uint8_t* __restrict__ nonLiquidCell)
{
    const std::uint32_t c = blockIdx.x * blockDim.x + threadIdx.x;
    if (c < numCells)
    {
        const std::uint32_t begin = lowerBound(sortedKeys, n, c);
        const std::uint32_t end = lowerBound(sortedKeys, n, c + 1);
        cellBegin[c] = begin;
        cellEnd[c] = end;
        std::uint8_t fluid = 0;
        for (std::uint32_t j = begin; j < end && fluid == 0; ++j)
        {
            fluid = isFluid(type[j]) ? 1 : 0;
        }
        fluidCell[c] = fluid;
        if (nonLiquidCell != nullptr)
        {
            std::uint8_t other = 0;
            for (std::uint32_t j = begin; j < end && other == 0; ++j)
            {
                other = nonLiquidFluid(type[j], liquidPhase) ? 1 : 0;
            }
            nonLiquidCell[c] = other;
        }
        if (fluidEnd != nullptr)
        {
            std::uint32_t e = begin;
            while (e < end && isFluid(type[e]))
            {
                ++e;
            }
            fluidEnd[c] = e;
        }
    }
}

// The cell table in one pass over the sorted particles (the default; cellTableKernel above with
// SCOUR_CUDA_CELL_TABLE=0): a particle whose key differs from its predecessor's begins its cell,
// one whose key differs from its successor's ends it (markCellRange, as the CPU backend), and the
// first fluid particle of each run of fluid in a cell flags the cell.  The three tables are zeroed
// before (empty cells: [0, 0), which the device walk reads as empty as it did the per-cell
// kernel's [first later particle, same)).  Reads 3 words a particle, coalesced, where the per-cell
// kernel made two binary searches of ~21 dependent loads per cell and a scan of its types.
// fluidEnd non-null (the wall split: fluid first in each cell): markFluidEnd, as the CPU backend.
// nonLiquidCell non-null (zeroed before): the first particle of each run of non-liquid fluid in a
// cell flags it (as cellTableKernel).
__global__ void cellRangeKernel(const std::uint32_t* __restrict__ sortedKeys, unsigned n,
                                const std::uint32_t* __restrict__ type, std::uint32_t numCells,
                                std::uint32_t* __restrict__ cellBegin,
                                std::uint32_t* __restrict__ cellEnd,
                                std::uint8_t* __restrict__ fluidCell,
                                std::uint32_t* __restrict__ fluidEnd, int liquidPhase,
                                std::uint8_t* __restrict__ nonLiquidCell)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        markCellRange(i, sortedKeys, n, numCells, cellBegin, cellEnd);
        const std::uint32_t key = sortedKeys[i];
        if (key < numCells && isFluid(type[i]) &&
            (i == 0 || sortedKeys[i - 1] != key || !isFluid(type[i - 1])))
        {
            fluidCell[key] = 1;
        }
        if (nonLiquidCell != nullptr && key < numCells && nonLiquidFluid(type[i], liquidPhase) &&
            (i == 0 || sortedKeys[i - 1] != key || !nonLiquidFluid(type[i - 1], liquidPhase)))
        {
            nonLiquidCell[key] = 1;
        }
        if (fluidEnd != nullptr)
        {
            markFluidEnd(i, sortedKeys, type, n, numCells, fluidEnd);
        }
    }
}

template <class Real>
__global__ void mdbcDensityKernel(const ParticleView<Real> v, const CellGridView<Real> g,
                                  const __grid_constant__ Parameters<Real> p)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < v.n)
    {
        computeMdbcDensity(i, v, g, p);
    }
}

template <class Real>
using InteractionKernel = void (*)(ParticleView<Real>, CellGridView<Real>, Parameters<Real>,
                                   const std::uint8_t*, const std::uint32_t*, const std::uint8_t*);

// The interaction kernels: the single-phase and the multiphase one, each in its general and lean
// paths (leanInteractionApplies, leanMultiphaseApplies), each with the variant's register cap
// (__launch_bounds__ minimum blocks a SM: 0 none, 1 six blocks of 128, 80 registers, 2 eight
// blocks, 64 registers, 3 seven blocks, 72 registers: where the single-phase lean path spills
// nothing, ptxas -v, sm_90, float, 2026-12-13; docs/performance.md, session 5).
// knownKinds (the lean paths only): the walk by kind (SCOUR_CUDA_WALL_SPLIT=2).
template <class Real, bool Multiphase> InteractionKernel<Real> selectKnownKindsKernel(int variant)
{
    switch (variant)
    {
    case 1:
        return interactionKernel<Real, 6, Multiphase, true, true>;
    case 3:
        return interactionKernel<Real, 7, Multiphase, true, true>;
    case 2:
        return interactionKernel<Real, 8, Multiphase, true, true>;
    default:
        return interactionKernel<Real, 1, Multiphase, true, true>;
    }
}

template <class Real>
InteractionKernel<Real> selectInteractionKernel(int variant, bool multiphase, bool lean,
                                                bool knownKinds = false)
{
    if (lean && knownKinds)
    {
        return multiphase ? selectKnownKindsKernel<Real, true>(variant)
                          : selectKnownKindsKernel<Real, false>(variant);
    }
    switch (variant)
    {
    case 1:
        return multiphase ? (lean ? interactionKernel<Real, 6, true, true>
                                  : interactionKernel<Real, 6, true>)
               : lean     ? interactionKernel<Real, 6, false, true>
                          : interactionKernel<Real, 6, false>;
    case 3:
        return multiphase ? (lean ? interactionKernel<Real, 7, true, true>
                                  : interactionKernel<Real, 7, true>)
               : lean     ? interactionKernel<Real, 7, false, true>
                          : interactionKernel<Real, 7, false>;
    case 2:
        return multiphase ? (lean ? interactionKernel<Real, 8, true, true>
                                  : interactionKernel<Real, 8, true>)
               : lean     ? interactionKernel<Real, 8, false, true>
                          : interactionKernel<Real, 8, false>;
    default:
        return multiphase ? (lean ? interactionKernel<Real, 1, true, true>
                                  : interactionKernel<Real, 1, true>)
               : lean     ? interactionKernel<Real, 1, false, true>
                          : interactionKernel<Real, 1, false>;
    }
}

template <class Real>
__global__ void spsStressKernel(const ParticleView<Real> v,
                                const __grid_constant__ Parameters<Real> p,
                                const std::uint8_t* __restrict__ active)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < v.n && inActiveCell(active, v.cellKey[i]))
    {
        updateSpsStress(i, v, p);
    }
}

template <class Real>
__global__ void sedimentStateKernel(const ParticleView<Real> v,
                                    const __grid_constant__ Parameters<Real> p,
                                    const std::uint8_t* __restrict__ active)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < v.n && inActiveCell(active, v.cellKey[i]))
    {
        updateSedimentState(i, v, p);
    }
}

template <class Real>
__global__ void integrateKernel(const ParticleView<Real> v, const CellGridView<Real> g,
                                const __grid_constant__ Parameters<Real> p, IntegrationStage stage,
                                Real dt, double time, const std::uint8_t* __restrict__ active)
{
    const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < v.n && inActiveCell(active, v.cellKey[i]))
    {
        integrateParticle(i, v, g, p, stage, dt, time);
    }
}

// --- reductions: CUB over the engine's reductionTerms / combineReductions
// -------------------------

// The engine's maxima plus a flag for non-finite terms (the engine's max comparisons let a NaN
// through or drop it depending on the order; the flag does not depend on it).
template <class Real> struct FlaggedReductions
{
    StepReductions<Real> r;
    int nonFinite;
};

template <class Real> struct ParticleReductionTerms
{
    ParticleView<Real> v;
    const Parameters<Real>* p; // device copy (CudaBackend::deviceParams_)
    __device__ FlaggedReductions<Real> operator()(unsigned i) const
    {
        const StepReductions<Real> r = reductionTerms(i, v, *p);
        const bool finite = isfinite(r.maxAcceleration) && isfinite(r.maxSoundSpeed) &&
                            isfinite(r.maxViscousTerm) && isfinite(r.maxSpeed);
        return {r, finite ? 0 : 1};
    }
};

template <class Real> struct CombineFlagged
{
    __device__ FlaggedReductions<Real> operator()(const FlaggedReductions<Real>& a,
                                                  const FlaggedReductions<Real>& b) const
    {
        return {combineReductions(a.r, b.r), a.nonFinite | b.nonFinite};
    }
};

// The terms of the particles whose id is marked (reduceCounted: a parallel rank's own
// particles); the others give the identity of combineReductions.
template <class Real> struct CountedReductionTerms
{
    ParticleReductionTerms<Real> terms;
    const std::uint8_t* counted;
    std::uint32_t marks;
    __device__ FlaggedReductions<Real> operator()(unsigned i) const
    {
        const std::uint32_t id = terms.v.id[i];
        if (id >= marks || counted[id] == 0)
        {
            return {StepReductions<Real>{}, 0};
        }
        return terms(i);
    }
};

struct IsFlagged
{
    const int* exclusion;
    __device__ std::uint32_t operator()(unsigned i) const { return exclusion[i] != 0 ? 1u : 0u; }
};

struct Sum
{
    template <class T> __device__ T operator()(T a, T b) const { return a + b; }
};

// The pairs computeInteraction evaluates for particle i (a diagnostic: no physics, only the
// engine's neighbour iteration).
template <class Real> struct PairsOfParticle
{
    ParticleView<Real> v;
    CellGridView<Real> g;
    Real support2;
    __device__ unsigned long long operator()(unsigned i) const
    {
        const bool fluidI = isFluid(v.type[i]);
        unsigned long long count = 0;
        forEachNeighbour(i, v, g, support2,
                         [&](unsigned j, const Vec3<Real>&, Real)
                         {
                             if (j != i && (fluidI || isFluid(v.type[j])))
                             {
                                 ++count;
                             }
                         });
        return count;
    }
};

// Runs cub::DeviceReduce::TransformReduce over the indices [0, n) into result (device), growing
// temp as needed.
template <class T, class Transform, class Combine>
void transformReduce(DeviceBuffer<std::uint8_t>& temp, T* result, unsigned n,
                     const Transform& transform, const Combine& combine, const T& init,
                     cudaStream_t stream, const char* what)
{
    const thrust::counting_iterator<unsigned> first(0u);
    std::size_t bytes = 0;
    SCOUR_CUDA_CHECK(cub::DeviceReduce::TransformReduce(nullptr, bytes, first, result, n, combine,
                                                        transform, init, stream),
                     what);
    temp.resize(bytes);
    SCOUR_CUDA_CHECK(cub::DeviceReduce::TransformReduce(temp.data(), bytes, first, result, n,
                                                        combine, transform, init, stream),
                     what);
}

// Host staging for uploads and downloads.
template <class T>
void downloadVector(const DeviceBuffer<T>& d, std::vector<T>& h, unsigned n, cudaStream_t stream)
{
    h.resize(n);
    d.download(h.data(), n, stream);
}

template <class T> void downloadRaw(const T* d, std::vector<T>& h, unsigned n, cudaStream_t stream)
{
    h.resize(n);
    if (n > 0)
    {
        SCOUR_CUDA_CHECK(
            cudaMemcpyAsync(h.data(), d, n * sizeof(T), cudaMemcpyDeviceToHost, stream),
            "download of the derivatives");
        SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream), "download of the derivatives");
    }
}

// Bytes of a region of the evaluation pool, rounded to 256 (every region starts aligned).
std::size_t poolRegion(std::size_t bytes)
{
    return (bytes + 255) / 256 * 256;
}

// Elements of accBuffer_ and of the three arrays of its type whose allocations the permutation
// swaps with it (so that each of the four can serve as accBuffer_): n, or more for tiny n, where
// the sort's two index buffers (2 regions of poolRegion(4 n) bytes) need more than n elements.
template <class Real> std::size_t real4Elements(std::size_t n)
{
    const std::size_t index = poolRegion(n * sizeof(std::uint32_t));
    return std::max(n, (2 * index + sizeof(Real4<Real>) - 1) / sizeof(Real4<Real>));
}

// A persistent array as 4-byte words (every element type is a multiple of 4 bytes).
template <class T> void addGatherArray(std::vector<GatherSegment>& arrays, T* data)
{
    static_assert(sizeof(T) % 4 == 0, "the gather moves 4-byte words");
    if (data != nullptr)
    {
        const auto words = unsigned(sizeof(T) / 4);
        arrays.push_back({reinterpret_cast<std::uint32_t*>(data), words, 0, words});
    }
}

} // namespace

// --- the evaluation pool and the permutation
// ------------------------------------------------------------------------------------

template <class Real> void CudaBackend<Real>::makePool(std::size_t n)
{
    // The derivatives: accDrho (accBuffer_), shiftDivr (only with shifting: nothing else reads
    // it), viscDt (pool_); dead from the integration to the next force evaluation, so the sort
    // may use their bytes.  The same bytes as one pool of accDrho + shiftDivr + viscDt.
    poolShifting_ = params_.shifting != ShiftingModel::None;
    const std::size_t shift = poolShifting_ ? poolRegion(n * sizeof(Real4<Real>)) : 0;
    const std::size_t visc = poolRegion(n * sizeof(Real));
    // The per-particle EOS (setParticleEos): written before the interaction, read by it only.
    const std::size_t eos = particleEosAllowed_ ? poolRegion(n * sizeof(Real2<Real>)) : 0;
    // The sort: keysAlt and indicesAlt at the start of accBuffer_ (dead once the sorted keys and
    // the permutation are copied out; at least 2 index regions, which only tiny n needs beyond n
    // elements), the permutation at the start of pool_ (over shiftDivr and viscDt).
    const std::size_t index = poolRegion(n * sizeof(std::uint32_t));
    accBuffer_.resize(real4Elements<Real>(n));
    pool_.resize(std::max(shift + visc + eos, index));
    poolCapacity_ = n;
    // The gather scratch: accBuffer_, 4 words a particle in float, 8 in double.
    static_assert(sizeof(Real4<Real>) / sizeof(std::uint32_t) <= maxGatherWords,
                  "a gather pass holds at most maxGatherWords words a particle");
    gatherWords_ = unsigned(sizeof(Real4<Real>) / sizeof(std::uint32_t));
    std::uint8_t* base = pool_.data();
    shiftDivr_ = poolShifting_ ? reinterpret_cast<Real4<Real>*>(base) : nullptr;
    viscDt_ = reinterpret_cast<Real*>(base + shift);
    pressureSound_ =
        particleEosAllowed_ ? reinterpret_cast<Real2<Real>*>(base + shift + visc) : nullptr;
    sortIndices_ = reinterpret_cast<std::uint32_t*>(base);
    pointAtAccBuffer();
}

template <class Real> void CudaBackend<Real>::pointAtAccBuffer()
{
    auto* base = reinterpret_cast<std::uint8_t*>(accBuffer_.data());
    accDrho_ = accBuffer_.data();
    gatherScratch_ = reinterpret_cast<std::uint32_t*>(base);
    sortKeysAlt_ = reinterpret_cast<std::uint32_t*>(base);
    sortIndicesAlt_ =
        reinterpret_cast<std::uint32_t*>(base + poolRegion(poolCapacity_ * sizeof(std::uint32_t)));
}

template <class Real> Vec3<Real> CudaBackend<Real>::hostGhostOffset(std::uint32_t id) const
{
    const auto it = std::lower_bound(
        hostGhost_.begin(), hostGhost_.end(), id,
        [](const std::pair<std::uint32_t, Vec3<Real>>& a, std::uint32_t b) { return a.first < b; });
    return it != hostGhost_.end() && it->first == id ? it->second : Vec3<Real>{0, 0, 0};
}

template <class Real>
void CudaBackend<Real>::permuteState(const std::uint32_t* permutation, unsigned active)
{
    if (active == 0)
    {
        return;
    }
    // The arrays of accBuffer_'s type: gathered into it, then the two allocations swapped (each
    // word moves once; through the scratch it moves twice).  The same copies: bit-identical.
    std::vector<GatherSegment> arrays;
    if (gatherSwap_)
    {
        for (DeviceBuffer<Real4<Real>>* a : {&state_.relPosMass, &state_.velRho, &state_.velRho0})
        {
            gatherElementsKernel<<<blocksFor(active, lightBlock), lightBlock, 0, stream_>>>(
                a->data(), permutation, accBuffer_.data(), active);
            SCOUR_CUDA_LAUNCHED("gather (permutation into the spare buffer)");
            a->swapStorage(accBuffer_);
        }
        pointAtAccBuffer(); // now the storage the last array left
    }
    // The other persistent arrays of copyParticle that this run holds.
    if (!gatherSwap_)
    {
        addGatherArray(arrays, state_.relPosMass.data());
        addGatherArray(arrays, state_.velRho.data());
    }
    addGatherArray(arrays, state_.type.data());
    addGatherArray(arrays, state_.id.data());
    if (symplectic())
    {
        addGatherArray(arrays, state_.pos0.data());
    }
    if (!gatherSwap_)
    {
        addGatherArray(arrays, state_.velRho0.data());
    }
    if (ghostNeeded_)
    {
        addGatherArray(arrays, state_.ghostOffset.data());
    }
    if (useStress())
    {
        addGatherArray(arrays, state_.stress.data());
    }
    if (multiphase())
    {
        addGatherArray(arrays, state_.porePressure.data());
        addGatherArray(arrays, state_.viscosity.data());
    }
    addGatherArray(arrays, state_.exclusion.data());

    GatherPass pass;
    const auto flush = [&]()
    {
        if (pass.segments == 0)
        {
            return;
        }
        gatherPassKernel<<<blocksFor(active, lightBlock), lightBlock, 0, stream_>>>(
            pass, permutation, gatherScratch_, active);
        SCOUR_CUDA_LAUNCHED("gather (permutation into the scratch)");
        placePassKernel<<<blocksFor(active, lightBlock), lightBlock, 0, stream_>>>(
            pass, gatherScratch_, active);
        SCOUR_CUDA_LAUNCHED("gather (scratch back in place)");
        pass = GatherPass{};
    };
    for (const GatherSegment& a : arrays)
    {
        unsigned done = 0;
        while (done < a.words)
        {
            const unsigned room = gatherWords_ - pass.words;
            const unsigned take = a.words - done < room ? a.words - done : room;
            pass.segment[pass.segments++] = {a.base, a.stride, done, take};
            pass.words += take;
            done += take;
            if (pass.words == gatherWords_ || pass.segments == maxGatherSegments)
            {
                flush();
            }
        }
    }
    flush();
}

// --- State
// -----------------------------------------------------------------------------------------

template <class Real>
void CudaBackend<Real>::State::resize(std::size_t n, bool stressNeeded, bool multiphase,
                                      bool ghostNeeded, bool symplectic)
{
    if (symplectic)
    {
        pos0.resize(n);
    }
    else
    {
        pos0.release();
    }
    // (real4Elements: each of the three may become accBuffer_ in the permutation.)
    relPosMass.resize(real4Elements<Real>(n));
    velRho.resize(real4Elements<Real>(n));
    velRho0.resize(real4Elements<Real>(n));
    type.resize(n);
    id.resize(n);
    if (ghostNeeded)
    {
        ghostOffset.resize(n);
    }
    else
    {
        ghostOffset.release();
    }
    if (stressNeeded)
    {
        stress.resize(n);
    }
    else
    {
        stress.release();
    }
    if (multiphase)
    {
        porePressure.resize(n);
        viscosity.resize(n);
    }
    else
    {
        porePressure.release();
        viscosity.release();
    }
    exclusion.resize(n);
}

template <class Real> std::size_t CudaBackend<Real>::State::bytes() const
{
    return pos0.capacityBytes() + relPosMass.capacityBytes() + velRho.capacityBytes() +
           velRho0.capacityBytes() + type.capacityBytes() + id.capacityBytes() +
           ghostOffset.capacityBytes() + stress.capacityBytes() + porePressure.capacityBytes() +
           viscosity.capacityBytes() + exclusion.capacityBytes();
}

// --- construction
// ------------------------------------------------------------------------------------

template <class Real> CudaBackend<Real>::CudaBackend()
{
    if (const char* env = std::getenv("SCOUR_CUDA_INTERACTION_VARIANT"))
    {
        setInteractionVariant(std::atoi(env));
    }
    if (const char* env = std::getenv("SCOUR_CUDA_PRUNE_WALLS"))
    {
        pruneWalls_ = std::atoi(env) != 0;
    }
    if (const char* env = std::getenv("SCOUR_CUDA_LEAN"))
    {
        leanAllowed_ = std::atoi(env) != 0; // 0: the general path always (benchmarks)
    }
    if (const char* env = std::getenv("SCOUR_CUDA_LEAN_MULTIPHASE"))
    {
        leanMultiphaseAllowed_ = std::atoi(env) != 0; // 0: the general multiphase path (A/B)
    }
    if (const char* env = std::getenv("SCOUR_CUDA_FAST_DIVISION"))
    {
        // 1: the lean kernels with approximate division (float only; an experiment).
        fastDivisionAllowed_ = std::atoi(env) != 0;
    }
    if (const char* env = std::getenv("SCOUR_CUDA_RECIPROCAL"))
    {
        // 0: the lean kernels with IEEE divisions (A/B); unset or 1: the reciprocals on both
        // lean paths (float only).
        reciprocalAllowed_ = reciprocalMultiphaseAllowed_ = std::atoi(env) != 0;
    }
    if (const char* env = std::getenv("SCOUR_CUDA_TAYLOR_DIFFUSION"))
    {
        // Default (1): with the reciprocals and the walk by kind, the density diffusion's Taylor
        // branch only where every pair takes it (bitwise the same results); 0: off (A/B).
        taylorDiffusionAllowed_ = std::atoi(env) != 0;
    }
    if (const char* env = std::getenv("SCOUR_CUDA_PARTICLE_EOS"))
    {
        // Default (1): with the reciprocals and the walk by kind, the neighbours' pressures and
        // sound speeds from a per-particle array (the same values); 0: off (A/B).
        particleEosAllowed_ = std::atoi(env) != 0;
    }
    if (const char* env = std::getenv("SCOUR_CUDA_LIQUID_SPLIT"))
    {
        // 1: the liquid split of the lean multiphase kernel with the per-particle EOS (the same
        // results), 0: not (the A/B); unset: setLiquidSplit's default (CudaBackend.H).
        liquidSplitAllowed_ = std::atoi(env) != 0;
    }
    if (const char* env = std::getenv("SCOUR_CUDA_ROW_WALK"))
    {
        // 1: the row walk by kind (results within round-off), 0: not; unset: setRowWalk's
        // default (CudaBackend.H).
        rowWalkAllowed_ = std::atoi(env) != 0;
    }
    if constexpr (std::is_same_v<Real, float>)
    {
        configureFastLeanInteraction();
        configureReciprocalLeanInteraction();
        configureTaylorLeanInteraction();
        configureParticleEosLeanInteraction();
    }
    if (const char* env = std::getenv("SCOUR_CUDA_GATHER_SWAP"))
    {
        // 0: every persistent array through the gather scratch (benchmarks).
        gatherSwap_ = std::atoi(env) != 0;
    }
    if (const char* env = std::getenv("SCOUR_CUDA_WALL_SPLIT"))
    {
        // 0: sorted by cell only, 1: by (cell, wall), walls walk the fluid only; 2 (default):
        // also the walk by kind (two loops a cell, the lean paths).
        wallSplit_ = std::atoi(env) != 0;
        knownKinds_ = std::atoi(env) == 2;
    }
    if (const char* env = std::getenv("SCOUR_CUDA_CELL_TABLE"))
    {
        // 0: the cell table per cell (binary searches), 1 (default): per particle (benchmarks).
        cellTablePerParticle_ = std::atoi(env) != 0;
    }
    // The interaction uses no shared memory: all of the unified cache goes to L1, where the
    // neighbours' positions, velocities and types are re-read by the threads of nearby particles.
    for (int v = 0; v <= 3; ++v)
    {
        for (const bool multi : {false, true})
        {
            for (const int lean : {0, 1, 2}) // 2: lean, the walk by kind
            {
                SCOUR_CUDA_CHECK(cudaFuncSetAttribute(
                                     selectInteractionKernel<Real>(v, multi, lean != 0, lean == 2),
                                     cudaFuncAttributePreferredSharedMemoryCarveout,
                                     int(cudaSharedmemCarveoutMaxL1)),
                                 "cudaFuncSetAttribute (L1 carve-out of computeInteraction)");
            }
        }
    }
    SCOUR_CUDA_CHECK(cudaStreamCreateWithFlags(&stream_, cudaStreamNonBlocking),
                     "cudaStreamCreate for the CUDA backend");
    SCOUR_CUDA_CHECK(cudaMallocHost(&pinned_, 64), "pinned host memory for the read-backs");
    reduceResult_.resize(64);
}

template <class Real> CudaBackend<Real>::~CudaBackend()
{
    // Errors here come from a context broken earlier (already reported); a destructor must not
    // throw, so the return codes are not checked.
    cudaStreamSynchronize(stream_);
    for (const PendingPhase& p : pending_)
    {
        cudaEventDestroy(p.start);
        cudaEventDestroy(p.stop);
    }
    for (cudaEvent_t e : eventPool_)
    {
        cudaEventDestroy(e);
    }
    if (openStart_ != nullptr)
    {
        cudaEventDestroy(openStart_);
    }
    cudaFreeHost(pinned_);
    cudaStreamDestroy(stream_);
}

template <class Real> ParticleView<Real> CudaBackend<Real>::view(const State& s) const
{
    // The view is a bundle of device pointers; the kernels write through them, the backend's
    // const methods do not.
    State& m = const_cast<State&>(s);
    CudaBackend& self = const_cast<CudaBackend&>(*this);
    ParticleView<Real> v;
    v.n = n_;
    v.pos0 = symplectic() ? m.pos0.data() : nullptr;
    v.relPosMass = m.relPosMass.data();
    v.velRho = m.velRho.data();
    v.velRho0 = m.velRho0.data();
    v.type = m.type.data();
    v.id = m.id.data();
    v.ghostOffset = ghostNeeded_ ? m.ghostOffset.data() : nullptr;
    v.stress = useStress() ? m.stress.data() : nullptr;
    v.porePressure = multiphase() ? m.porePressure.data() : nullptr;
    v.viscosity = multiphase() ? m.viscosity.data() : nullptr;
    v.exclusion = m.exclusion.data();
    v.cellKey = self.cellKey_.data();
    v.accDrho = accDrho_;
    v.shiftDivr = shiftDivr_;
    v.strain = useStress() ? self.strain_.data() : nullptr;
    v.viscDt = viscDt_;
    v.sediment = multiphase() ? self.sediment_.data() : nullptr;
    v.yielded = multiphase() ? self.yielded_.data() : nullptr;
    v.pressureSound = pressureSound_;
    return v;
}

template <class Real> CellGridView<Real> CudaBackend<Real>::grid() const
{
    CellGridView<Real> g = grid_;
    g.cellBegin = cellBegin_.data();
    g.cellEnd = cellEnd_.data();
    return g;
}

template <class Real>
void CudaBackend<Real>::setParameters(const Parameters<Real>& params,
                                      const CellGridView<Real>& grid)
{
    const bool hadStress = useStress();
    const bool hadMultiphase = multiphase();
    params_ = params;
    grid_ = grid;
    restricted_ = false;
    deviceParams_.upload(&params_, 1, stream_);
    excludedKnown_ = false; // a new grid may leave particles outside: the next sort counts
    cellBegin_.resize(grid_.numCells);
    cellEnd_.resize(grid_.numCells);
    fluidCell_.resize(grid_.numCells);
    cellBegin_.fillBytes(0, stream_);
    cellEnd_.fillBytes(0, stream_);
    fluidCell_.fillBytes(0, stream_);
    if (params_.multiphase != 0)
    {
        nonLiquidCell_.resize(grid_.numCells);
        nonLiquidCell_.fillBytes(0, stream_);
    }
    if (wallSplit())
    {
        cellFluidEnd_.resize(grid_.numCells);
        cellFluidEnd_.fillBytes(0, stream_);
    }
    splitSorted_ = false;       // the table of the new grid is built by the next sort
    liquidSplitSorted_ = false; // and its liquid flags
    if ((params_.shifting != ShiftingModel::None) != poolShifting_ && n_ > 0)
    {
        // Shifting switched on or off after the upload: the pool with or without shiftDivr.
        makePool(poolCapacity_);
        accBuffer_.fillBytes(0, stream_);
        pool_.fillBytes(0, stream_);
    }
    if (symplectic() && state_.pos0.size() < n_)
    {
        // Symplectic chosen after the upload: the start-of-step offsets (written by the first
        // predictor before anything reads them).
        state_.pos0.resize(n_);
        state_.pos0.fillBytes(0, stream_);
    }
    if (useStress() && !hadStress && n_ > 0)
    {
        // SPS or multiphase switched on after the upload: stresses start at zero, as
        // uploadParticles does.
        state_.stress.resize(n_);
        state_.stress.fillBytes(0, stream_);
        strain_.resize(n_);
        strain_.fillBytes(0, stream_);
    }
    if (multiphase() && !hadMultiphase && n_ > 0)
    {
        state_.porePressure.resize(n_);
        state_.porePressure.fillBytes(0, stream_);
        state_.viscosity.resize(n_);
        state_.viscosity.fillBytes(0, stream_);
        sediment_.resize(n_);
        sediment_.fillBytes(0, stream_);
        yielded_.resize(n_);
        yielded_.fillBytes(0, stream_);
    }
    if (params_.boundary == BoundaryModel::Mdbc && !ghostNeeded_ && n_ > 0)
    {
        // mDBC switched on after the upload: the host copy goes to the device, in today's order.
        std::vector<std::uint32_t> id;
        downloadVector(state_.id, id, n_, stream_);
        std::vector<Vec3<Real>> ghost(n_);
        for (unsigned i = 0; i < n_; ++i)
        {
            ghost[i] = hostGhostOffset(id[i]);
        }
        state_.ghostOffset.upload(ghost.data(), n_, stream_);
        SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "upload of the ghost offsets");
        ghostNeeded_ = true;
        hostGhost_.clear();
    }
    // The pageable source of the parameter copy is a member: it outlives the copy.
}

// The device rows of particles of a host ParticleSet, as the CPU backend holds them in Real:
// velocity and density, the previous ones (restarts of a Verlet run), the start-of-step offset
// (Symplectic: the cell offset itself) and the ghost offset (mDBC).  Shared by uploadParticles
// (chunks of the whole set) and keepCellsAndAppend (the appended particles), so that both
// convert a particle the same way.
template <class Real> struct HostParticleRows
{
    std::vector<Real4<Real>> velRho, velRho0;
    std::vector<Vec3<Real>> pos0, ghost;

    HostParticleRows(std::size_t rows, bool previous, bool symplectic, bool ghostOffsets)
        : velRho(rows), velRho0(previous ? rows : 0), pos0(symplectic ? rows : 0),
          ghost(ghostOffsets ? rows : 0)
    {
    }

    static Vec3<Real> toReal(const Vec3<double>& v) { return {Real(v.x), Real(v.y), Real(v.z)}; }

    // Particle i of ps into row j; relPosMass (its cell offset from splitPositions) takes the
    // mass.
    void convert(const ParticleSet& ps, std::size_t i, std::size_t j, Real4<Real>& relPosMass)
    {
        velRho[j] = makeReal4(toReal(ps.velocity[i]), Real(ps.density[i]));
        if (!velRho0.empty())
        {
            velRho0[j] = makeReal4(toReal(ps.previousVelocity[i]), Real(ps.previousDensity[i]));
        }
        relPosMass.w = Real(ps.mass[i]);
        if (!pos0.empty())
        {
            pos0[j] = relPosMass.xyz();
        }
        if (!ghost.empty())
        {
            ghost[j] = toReal(ps.ghostOffset[i]);
        }
    }

    // The start-of-step velocities and densities: the previous ones where the set has them.
    const std::vector<Real4<Real>>& startOfStep() const
    {
        return velRho0.empty() ? velRho : velRho0;
    }
};

template <class Real> void CudaBackend<Real>::uploadParticles(const ParticleSet& ps)
{
    const auto n = static_cast<unsigned>(ps.size());
    n_ = n;
    restricted_ = false;
    const bool stressNeeded = useStress();
    const bool multi = multiphase();
    // Ghost offsets on the device for mDBC; else a host copy by id (unless ids repeat).
    hostGhost_.clear();
    ghostNeeded_ = params_.boundary == BoundaryModel::Mdbc;
    const auto count = (long long)n;
    long long notIncreasing = count; // the first i > 0 with id[i] <= id[i - 1]
    if (!ghostNeeded_)
    {
#pragma omp parallel for schedule(static) reduction(min : notIncreasing) if (count >= 65536)
        for (long long k = 1; k < count; ++k)
        {
            if (ps.id[std::size_t(k)] <= ps.id[std::size_t(k) - 1] && k < notIncreasing)
            {
                notIncreasing = k;
            }
        }
    }
    if (!ghostNeeded_ && notIncreasing == count)
    {
        // Ids increasing (a fresh set-up's): only the offsets that are not +0 (the walls'), in
        // order, since hostGhostOffset gives +0 for an id it does not hold (a fraction of the
        // memory and no sort of hundreds of millions of entries).
        const auto offset = [&](std::size_t i)
        { return HostParticleRows<Real>::toReal(ps.ghostOffset[i]); };
        compactInOrder(
            n, hostGhost_,
            [&](std::size_t i)
            {
                const Vec3<Real> g = offset(i);
                return !(g.x == 0 && g.y == 0 && g.z == 0 && !std::signbit(g.x) &&
                         !std::signbit(g.y) && !std::signbit(g.z));
            },
            [&](std::size_t i) { return std::make_pair(ps.id[i], offset(i)); });
    }
    else if (!ghostNeeded_)
    {
        hostGhost_.resize(n);
        for (unsigned i = 0; i < n; ++i)
        {
            hostGhost_[i] = {ps.id[i], HostParticleRows<Real>::toReal(ps.ghostOffset[i])};
        }
        std::sort(hostGhost_.begin(), hostGhost_.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        const auto same = [](const auto& a, const auto& b) { return a.first == b.first; };
        if (std::adjacent_find(hostGhost_.begin(), hostGhost_.end(), same) != hostGhost_.end())
        {
            hostGhost_.clear();
            ghostNeeded_ = true;
        }
    }
    state_.resize(n, stressNeeded, multi, ghostNeeded_, symplectic());
    cellKey_.resize(n);
    makePool(n);
    stateCapacity_ = n; // keepCellsAndAppend grows beyond
    if (stressNeeded)
    {
        strain_.resize(n);
    }
    if (multi)
    {
        sediment_.resize(n);
        yielded_.resize(n);
    }

    // Convert on the host, as the CPU backend does, then copy.
    // Cell keys and offsets (the positions), as the CPU backend splits them.
    std::vector<Real4<Real>> relPosMass;
    const std::vector<std::uint32_t> keys = splitPositions(ps, grid_, relPosMass, planeY_);
    fixedWalls_.capture(ps);
    const bool hasPrevious = ps.previousVelocity.size() == n && ps.previousDensity.size() == n;
    // The velocities, densities, start-of-step offsets and ghost offsets through staging arrays
    // of 2^20 particles, a copy per array and chunk: full-size ones would add 28 B a particle to
    // the host's peak (17 GB at the 600 M particles a large card holds).
    const std::size_t chunk = std::min<std::size_t>(n, std::size_t(1) << 20);
    HostParticleRows<Real> rows(chunk, hasPrevious, symplectic(), ghostNeeded_);
    state_.velRho.resize(n);
    state_.velRho0.resize(n);
    if (symplectic())
    {
        state_.pos0.resize(n);
    }
    if (ghostNeeded_)
    {
        state_.ghostOffset.resize(n);
    }
    const auto copyRows = [&](auto& buffer, std::size_t at, const auto& staged, std::size_t m)
    {
        SCOUR_CUDA_CHECK(cudaMemcpyAsync(buffer.data() + at, staged.data(), m * sizeof(staged[0]),
                                         cudaMemcpyHostToDevice, stream_),
                         "upload of the particles");
    };
    for (std::size_t begin = 0; begin < n; begin += chunk)
    {
        const std::size_t m = std::min<std::size_t>(chunk, n - begin);
#pragma omp parallel for schedule(static) if (m >= 65536)
        for (long long k = 0; k < (long long)m; ++k)
        {
            const auto j = std::size_t(k);
            rows.convert(ps, begin + j, j, relPosMass[begin + j]);
        }
        copyRows(state_.velRho, begin, rows.velRho, m);
        copyRows(state_.velRho0, begin, rows.startOfStep(), m);
        if (symplectic())
        {
            copyRows(state_.pos0, begin, rows.pos0, m);
        }
        if (ghostNeeded_)
        {
            copyRows(state_.ghostOffset, begin, rows.ghost, m);
        }
        // The staging arrays take the next chunk: wait for these copies.
        SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "upload of the particles");
    }
    cellKey_.upload(keys.data(), n, stream_);
    state_.relPosMass.upload(relPosMass.data(), n, stream_);
    state_.type.upload(ps.type.data(), n, stream_);
    state_.id.upload(ps.id.data(), n, stream_);
    state_.exclusion.fillBytes(0, stream_);
    std::vector<SymTensor<Real>> stress;
    std::vector<Real> pore, viscosity;
    if (stressNeeded)
    {
        if (ps.stress.size() == n)
        {
            stress.resize(n);
            for (unsigned i = 0; i < n; ++i)
            {
                stress[i] = convertSymTensor<Real>(ps.stress[i]);
            }
            state_.stress.upload(stress.data(), n, stream_);
        }
        else
        {
            state_.stress.fillBytes(0, stream_);
        }
        strain_.fillBytes(0, stream_);
    }
    if (multi)
    {
        if (ps.porePressure.size() == n)
        {
            pore.assign(ps.porePressure.begin(), ps.porePressure.end());
            state_.porePressure.upload(pore.data(), n, stream_);
        }
        else
        {
            state_.porePressure.fillBytes(0, stream_);
        }
        if (ps.apparentViscosity.size() == n)
        {
            viscosity.assign(ps.apparentViscosity.begin(), ps.apparentViscosity.end());
            state_.viscosity.upload(viscosity.data(), n, stream_);
        }
        else
        {
            state_.viscosity.fillBytes(0, stream_);
        }
        sediment_.fillBytes(0, stream_);
        yielded_.fillBytes(0, stream_);
    }
    accBuffer_.fillBytes(0, stream_); // accDrho
    pool_.fillBytes(0, stream_);      // shiftDivr, viscDt
    // The staging vectors die at return: wait for the copies.
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "upload of the particles");
    excludedKnown_ = false; // particles may start outside the grid: the first sort counts
}

template <class Real>
template <class Fetch>
void CudaBackend<Real>::downloadRows(unsigned rows, const Fetch& fetch, ParticleSet& ps) const
{
    std::vector<std::uint32_t> keys;
    std::vector<Real4<Real>> velRho, relPosMass;
    std::vector<Vec3<Real>> ghost;
    fetch(cellKey_, keys);
    fetch(state_.velRho, velRho);
    fetch(state_.relPosMass, relPosMass);
    if (ghostNeeded_)
    {
        fetch(state_.ghostOffset, ghost);
    }
    ps.resize(rows);
    fetch(state_.type, ps.type);
    fetch(state_.id, ps.id);
    for (unsigned i = 0; i < rows; ++i)
    {
        ps.position[i] = fixedWalls_.position(
            ps.id[i], ps.type[i], globalPosition(keys[i], relPosMass[i], grid_, planeY_));
        const Real4<Real>& vr = velRho[i];
        ps.velocity[i] = {double(vr.x), double(vr.y), double(vr.z)};
        ps.density[i] = double(vr.w);
        ps.mass[i] = double(relPosMass[i].w);
        const Vec3<Real> go = ghostNeeded_ ? ghost[i] : hostGhostOffset(ps.id[i]);
        ps.ghostOffset[i] = {double(go.x), double(go.y), double(go.z)};
    }
    std::vector<Real4<Real>> velRho0, sediment;
    std::vector<SymTensor<Real>> stress;
    std::vector<Real> pore;
    std::vector<std::uint8_t> yielded;
    if (params_.integrator == TimeIntegrator::Verlet)
    {
        fetch(state_.velRho0, velRho0);
    }
    if (useStress())
    {
        fetch(state_.stress, stress);
    }
    if (multiphase())
    {
        fetch(state_.porePressure, pore);
        fetch(sediment_, sediment);
        fetch(yielded_, yielded);
    }
    // An array of a model that is off stays empty: null, fillOptionalState leaves it out.
    const auto rowsOf = [](const auto& host) { return host.empty() ? nullptr : host.data(); };
    fillOptionalState(ps, params_, rows, rowsOf(velRho0), rowsOf(stress), rowsOf(pore),
                      rowsOf(sediment), rowsOf(yielded));
}

template <class Real> void CudaBackend<Real>::downloadParticles(ParticleSet& ps) const
{
    const unsigned n = n_;
    downloadRows(
        n, [&](const auto& buffer, auto& host) { downloadVector(buffer, host, n, stream_); }, ps);
}

// --- cell selections (a parallel rank's exchange, src/parallel)
// ------------------------------------------------------------------------------------

template <class Real>
unsigned CudaBackend<Real>::selectCells(const std::vector<std::uint8_t>& cells) const
{
    if (cells.size() != grid_.numCells)
    {
        throw std::invalid_argument("sph: a cell selection of " + std::to_string(cells.size()) +
                                    " flags for a grid of " + std::to_string(grid_.numCells) +
                                    " cells");
    }
    if (n_ == 0)
    {
        return 0;
    }
    selectCells_.upload(cells.data(), cells.size(), stream_);
    selectFlags_.resize(n_);
    selected_.resize(n_);
    selectedCount_.resize(1);
    markInCellsKernel<Real><<<blocksFor(n_, lightBlock), lightBlock, 0, stream_>>>(
        view(), grid(), selectCells_.data(), selectFlags_.data());
    SCOUR_CUDA_LAUNCHED("markInCells (cell selection)");
    // The stable compaction of the indices (a library's: CUB).
    const thrust::counting_iterator<std::uint32_t> first(0u);
    std::size_t bytes = 0;
    SCOUR_CUDA_CHECK(cub::DeviceSelect::Flagged(nullptr, bytes, first, selectFlags_.data(),
                                                selected_.data(), selectedCount_.data(), n_,
                                                stream_),
                     "cub::DeviceSelect::Flagged (cell selection)");
    reduceTemp_.resize(bytes);
    SCOUR_CUDA_CHECK(cub::DeviceSelect::Flagged(reduceTemp_.data(), bytes, first,
                                                selectFlags_.data(), selected_.data(),
                                                selectedCount_.data(), n_, stream_),
                     "cub::DeviceSelect::Flagged (cell selection)");
    std::uint32_t count = 0;
    selectedCount_.download(&count, 1, stream_); // waits (the host vector of cells too)
    return count;
}

namespace
{

// The m selected elements of a device array, gathered on the device and copied to the host.
template <class T>
void downloadSelected(const T* src, const std::uint32_t* selected, unsigned m,
                      DeviceBuffer<std::uint8_t>& scratch, std::vector<T>& out, cudaStream_t stream)
{
    out.resize(m);
    if (m == 0 || src == nullptr)
    {
        return;
    }
    scratch.resize(std::size_t(m) * sizeof(T));
    T* dst = reinterpret_cast<T*>(scratch.data());
    gatherElementsKernel<<<blocksFor(m, lightBlock), lightBlock, 0, stream>>>(src, selected, dst,
                                                                              m);
    SCOUR_CUDA_LAUNCHED("gather (downloadCells)");
    SCOUR_CUDA_CHECK(
        cudaMemcpyAsync(out.data(), dst, m * sizeof(T), cudaMemcpyDeviceToHost, stream),
        "download of selected particles");
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream), "download of selected particles");
}

// dst[0, m) = src[selected[0, m)] on the device (keepCellsAndAppend: the kept particles).
template <class T>
void gatherSelected(const T* src, T* dst, const std::uint32_t* selected, unsigned m,
                    cudaStream_t stream)
{
    if (m == 0 || src == nullptr || dst == nullptr)
    {
        return;
    }
    gatherElementsKernel<<<blocksFor(m, lightBlock), lightBlock, 0, stream>>>(src, selected, dst,
                                                                              m);
    SCOUR_CUDA_LAUNCHED("gather (keepCellsAndAppend)");
}

// Host rows copied to dst[at, at + rows.size()).
template <class T>
void uploadAt(T* dst, std::size_t at, const std::vector<T>& rows, cudaStream_t stream)
{
    if (!rows.empty())
    {
        SCOUR_CUDA_CHECK(cudaMemcpyAsync(dst + at, rows.data(), rows.size() * sizeof(T),
                                         cudaMemcpyHostToDevice, stream),
                         "upload of appended particles");
    }
}

} // namespace

template <class Real>
void CudaBackend<Real>::downloadCells(const std::vector<std::uint8_t>& cells, ParticleSet& ps) const
{
    const unsigned m = selectCells(cells);
    const std::uint32_t* sel = selected_.data();
    downloadRows(
        m,
        [&](const auto& buffer, auto& host)
        { downloadSelected(buffer.data(), sel, m, selectScratch_, host, stream_); },
        ps);
}

template <class Real>
void CudaBackend<Real>::keepCellsAndAppend(const std::vector<std::uint8_t>& cells,
                                           const ParticleSet& ps)
{
    const unsigned kept = selectCells(cells);
    const auto added = static_cast<unsigned>(ps.size());
    const unsigned n = kept + added;
    const bool stressNeeded = useStress();
    const bool multi = multiphase();
    const std::uint32_t* sel = selected_.data();

    // The host side of the appended particles first (it may throw: nothing changed yet).
    double planeY = planeY_;
    std::vector<Real4<Real>> relPosMass;
    const std::vector<std::uint32_t> keys = splitPositions(ps, grid_, relPosMass, planeY);
    if (grid_.dimension == 2 && kept > 0 && added > 0 && !(planeY == planeY_))
    {
        throw std::invalid_argument(
            "sph: particles appended to a 2-D run at y = " + std::to_string(planeY) +
            ", not in the plane y = " + std::to_string(planeY_) + " of the others");
    }
    std::vector<std::pair<std::uint32_t, Vec3<Real>>> hostGhost;
    if (!ghostNeeded_ && added > 0)
    {
        hostGhost.reserve(hostGhost_.size() + added);
        for (unsigned i = 0; i < added; ++i)
        {
            hostGhost.push_back({ps.id[i], HostParticleRows<Real>::toReal(ps.ghostOffset[i])});
        }
        const auto less = [](const auto& a, const auto& b) { return a.first < b.first; };
        const auto same = [](const auto& a, const auto& b) { return a.first == b.first; };
        std::sort(hostGhost.begin(), hostGhost.end(), less);
        if (std::adjacent_find(hostGhost.begin(), hostGhost.end(), same) != hostGhost.end())
        {
            throw std::invalid_argument("sph: particles appended with repeated ids");
        }
        // The new entries first among equal ids (a particle that left and came back), then the
        // first of each id.
        const std::size_t fresh = hostGhost.size();
        hostGhost.insert(hostGhost.end(), hostGhost_.begin(), hostGhost_.end());
        std::inplace_merge(hostGhost.begin(), hostGhost.begin() + std::ptrdiff_t(fresh),
                           hostGhost.end(), less);
        hostGhost.erase(std::unique(hostGhost.begin(), hostGhost.end(), same), hostGhost.end());
    }
    const bool hasPrevious =
        ps.previousVelocity.size() == added && ps.previousDensity.size() == added;
    HostParticleRows<Real> rows(added, hasPrevious, symplectic(), ghostNeeded_);
    for (unsigned i = 0; i < added; ++i)
    {
        rows.convert(ps, i, i, relPosMass[i]);
    }
    std::vector<SymTensor<Real>> stress;
    if (stressNeeded)
    {
        stress.assign(added, zeroSymTensor<Real>());
        if (ps.stress.size() == added)
        {
            for (unsigned i = 0; i < added; ++i)
            {
                stress[i] = convertSymTensor<Real>(ps.stress[i]);
            }
        }
    }
    std::vector<Real> pore, viscosity;
    std::vector<Real4<Real>> sediment;
    std::vector<std::uint8_t> yielded;
    if (multi)
    {
        pore.assign(added, Real(0));
        viscosity.assign(added, Real(0));
        sediment.assign(added, Real4<Real>{0, 0, 0, 0});
        yielded.assign(added, 0);
        const bool hasOutputs = ps.skeletonPressure.size() == added &&
                                ps.volumeFraction.size() == added &&
                                ps.strainRate.size() == added && ps.yielded.size() == added &&
                                ps.apparentViscosity.size() == added;
        for (unsigned i = 0; i < added; ++i)
        {
            if (ps.porePressure.size() == added)
            {
                pore[i] = Real(ps.porePressure[i]);
            }
            if (ps.apparentViscosity.size() == added)
            {
                viscosity[i] = Real(ps.apparentViscosity[i]);
            }
            if (hasOutputs)
            {
                sediment[i] = {Real(ps.skeletonPressure[i]), Real(ps.apparentViscosity[i]),
                               Real(ps.volumeFraction[i]), Real(ps.strainRate[i])};
                yielded[i] = ps.yielded[i];
            }
        }
    }

    if (n > stateCapacity_)
    {
        // Growth: the kept particles gathered into a fresh state with room for 1/8 more (the
        // old one is freed at the swap), so that the next exchanges fit in place.
        const std::size_t capacity = std::size_t(n) + n / 8;
        State next;
        next.resize(capacity, stressNeeded, multi, ghostNeeded_, symplectic());
        DeviceBuffer<std::uint32_t> nextKey("cell keys", capacity);
        gatherSelected(cellKey_.data(), nextKey.data(), sel, kept, stream_);
        gatherSelected(state_.relPosMass.data(), next.relPosMass.data(), sel, kept, stream_);
        gatherSelected(state_.velRho.data(), next.velRho.data(), sel, kept, stream_);
        gatherSelected(state_.velRho0.data(), next.velRho0.data(), sel, kept, stream_);
        gatherSelected(state_.type.data(), next.type.data(), sel, kept, stream_);
        gatherSelected(state_.id.data(), next.id.data(), sel, kept, stream_);
        if (symplectic())
        {
            gatherSelected(state_.pos0.data(), next.pos0.data(), sel, kept, stream_);
        }
        if (ghostNeeded_)
        {
            gatherSelected(state_.ghostOffset.data(), next.ghostOffset.data(), sel, kept, stream_);
        }
        if (stressNeeded)
        {
            gatherSelected(state_.stress.data(), next.stress.data(), sel, kept, stream_);
        }
        DeviceBuffer<Real4<Real>> nextSediment("multiphase sediment state");
        DeviceBuffer<std::uint8_t> nextYielded("multiphase yield flags");
        if (multi)
        {
            nextSediment.resize(capacity);
            nextYielded.resize(capacity);
            gatherSelected(state_.porePressure.data(), next.porePressure.data(), sel, kept,
                           stream_);
            gatherSelected(state_.viscosity.data(), next.viscosity.data(), sel, kept, stream_);
            gatherSelected(sediment_.data(), nextSediment.data(), sel, kept, stream_);
            gatherSelected(yielded_.data(), nextYielded.data(), sel, kept, stream_);
        }
        // The old arrays are freed below: the gathers must be done.
        SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "keepCellsAndAppend (growth)");
        state_ = std::move(next);
        cellKey_.swapStorage(nextKey);
        if (multi)
        {
            sediment_.swapStorage(nextSediment);
            yielded_.swapStorage(nextYielded);
        }
        if (stressNeeded)
        {
            strain_.resize(capacity);
        }
        makePool(capacity); // the derivatives and the sort's scratch: dead until the evaluation
        stateCapacity_ = capacity;
    }
    else if (kept > 0)
    {
        // In place, through the sort's scratch (dead until the next force evaluation): the
        // keys, the multiphase outputs, then every persistent array as the sort permutes them
        // (the kept indices are the permutation of the first kept rows).
        gatherElementsKernel<<<blocksFor(kept, lightBlock), lightBlock, 0, stream_>>>(
            cellKey_.data(), sel, sortKeysAlt_, kept);
        SCOUR_CUDA_LAUNCHED("gather (kept cell keys)");
        SCOUR_CUDA_CHECK(cudaMemcpyAsync(cellKey_.data(), sortKeysAlt_,
                                         kept * sizeof(std::uint32_t), cudaMemcpyDeviceToDevice,
                                         stream_),
                         "copy of the kept cell keys");
        if (multi)
        {
            gatherElementsKernel<<<blocksFor(kept, lightBlock), lightBlock, 0, stream_>>>(
                sediment_.data(), sel, accBuffer_.data(), kept);
            SCOUR_CUDA_LAUNCHED("gather (kept sediment state)");
            SCOUR_CUDA_CHECK(cudaMemcpyAsync(sediment_.data(), accBuffer_.data(),
                                             kept * sizeof(Real4<Real>), cudaMemcpyDeviceToDevice,
                                             stream_),
                             "copy of the kept sediment state");
            auto* bytes = reinterpret_cast<std::uint8_t*>(sortKeysAlt_);
            gatherElementsKernel<<<blocksFor(kept, lightBlock), lightBlock, 0, stream_>>>(
                yielded_.data(), sel, bytes, kept);
            SCOUR_CUDA_LAUNCHED("gather (kept yield flags)");
            SCOUR_CUDA_CHECK(
                cudaMemcpyAsync(yielded_.data(), bytes, kept, cudaMemcpyDeviceToDevice, stream_),
                "copy of the kept yield flags");
        }
        permuteState(sel, kept);
    }
    // Room for n in every array now (stateCapacity_ >= n): the sizes, then the appended rows.
    cellKey_.resize(n);
    state_.exclusion.resize(n);
    state_.exclusion.fillBytes(0, stream_); // the kept ones are not flagged
    if (multi)
    {
        sediment_.resize(n);
        yielded_.resize(n);
    }
    uploadAt(cellKey_.data(), kept, keys, stream_);
    uploadAt(state_.relPosMass.data(), kept, relPosMass, stream_);
    uploadAt(state_.velRho.data(), kept, rows.velRho, stream_);
    uploadAt(state_.velRho0.data(), kept, rows.startOfStep(), stream_);
    uploadAt(state_.type.data(), kept, ps.type, stream_);
    uploadAt(state_.id.data(), kept, ps.id, stream_);
    if (symplectic())
    {
        uploadAt(state_.pos0.data(), kept, rows.pos0, stream_);
    }
    if (ghostNeeded_)
    {
        uploadAt(state_.ghostOffset.data(), kept, rows.ghost, stream_);
    }
    if (stressNeeded)
    {
        uploadAt(state_.stress.data(), kept, stress, stream_);
        strain_.resize(n);
        strain_.fillBytes(0, stream_);
    }
    if (multi)
    {
        uploadAt(state_.porePressure.data(), kept, pore, stream_);
        uploadAt(state_.viscosity.data(), kept, viscosity, stream_);
        uploadAt(sediment_.data(), kept, sediment, stream_);
        uploadAt(yielded_.data(), kept, yielded, stream_);
    }
    // The staging vectors die at return: wait for the copies.
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "keepCellsAndAppend");
    n_ = n;
    restricted_ = false;
    if (!ghostNeeded_ && added > 0)
    {
        hostGhost_.swap(hostGhost);
    }
    if (kept == 0 && added > 0)
    {
        planeY_ = planeY;
    }
    fixedWalls_.add(ps);
    excludedKnown_ = false; // appended particles may lie outside the grid: the sort counts
}

// --- the phases
// ------------------------------------------------------------------------------------

template <class Real> void CudaBackend<Real>::sortParticles()
{
    const unsigned n = n_;
    const bool split = wallSplit();
    if (split)
    {
        cellFluidEnd_.resize(grid_.numCells); // the switch may have been set after setParameters
    }
    beginPhase(phaseNeighbours);
    if (n > 0)
    {
        computeCellKeysKernel<Real>
            <<<blocksFor(n, lightBlock), lightBlock, 0, stream_>>>(view(), grid(), split);
        SCOUR_CUDA_LAUNCHED("computeCellKeys");
    }
    // The split's keys 2 cell + wall: 0 .. 2 numCells (excluded and outside: 2 numCells), one
    // more bit for the radix sort (which sorts on the bits the largest key needs).
    sorter_.sort(cellKey_.data(), sortKeysAlt_, sortIndices_, sortIndicesAlt_, n,
                 split ? 2u * grid_.numCells : grid_.numCells, stream_);

    // Flagged and out-of-grid particles sort last and are dropped: how many remain is known from
    // collectExcluded (every flag is set by integrate, which also flags leaving the grid), else
    // read back from the sort.
    const unsigned active = excludedKnown_ ? n - excludedCount_ : sorter_.insideCount(stream_);
    // The sorted keys to cellKey and the permutation out of the gather scratch (each lies in
    // one of its two buffers, depending on the number of radix passes).
    if (split && active > 0)
    {
        halveKeysKernel<<<blocksFor(active, lightBlock), lightBlock, 0, stream_>>>(
            sorter_.sortedKeys(), cellKey_.data(), active);
        SCOUR_CUDA_LAUNCHED("halveKeys (cells of the wall-split keys)");
    }
    else if (active > 0 && sorter_.sortedKeys() != cellKey_.data())
    {
        SCOUR_CUDA_CHECK(cudaMemcpyAsync(cellKey_.data(), sorter_.sortedKeys(),
                                         active * sizeof(std::uint32_t), cudaMemcpyDeviceToDevice,
                                         stream_),
                         "copy of the sorted cell keys");
    }
    if (active > 0 && sorter_.permutation() != sortIndices_)
    {
        SCOUR_CUDA_CHECK(cudaMemcpyAsync(sortIndices_, sorter_.permutation(),
                                         active * sizeof(std::uint32_t), cudaMemcpyDeviceToDevice,
                                         stream_),
                         "copy of the sort permutation");
    }
    permuteState(sortIndices_, active);
    n_ = active;
    excludedKnown_ = true; // nobody left is flagged
    excludedCount_ = 0;

    std::uint32_t* fluidEnd = split ? cellFluidEnd_.data() : nullptr;
    // The tables below are this split's (knownKinds, and so liquidSplit, ask it).
    splitSorted_ = split;
    // The liquid split's flags (liquidSplit: multiphase, so sized by setParameters).
    std::uint8_t* nonLiquid = liquidSplit() ? nonLiquidCell_.data() : nullptr;
    liquidSplitSorted_ = nonLiquid != nullptr;
    if (active == 0 || cellTablePerParticle_)
    {
        cellBegin_.fillBytes(0, stream_);
        cellEnd_.fillBytes(0, stream_);
        fluidCell_.fillBytes(0, stream_);
        if (split)
        {
            cellFluidEnd_.fillBytes(0, stream_);
        }
        if (nonLiquid != nullptr)
        {
            nonLiquidCell_.fillBytes(0, stream_);
        }
    }
    if (active != 0 && cellTablePerParticle_)
    {
        cellRangeKernel<<<blocksFor(active, lightBlock), lightBlock, 0, stream_>>>(
            cellKey_.data(), active, state_.type.data(), grid_.numCells, cellBegin_.data(),
            cellEnd_.data(), fluidCell_.data(), fluidEnd, params_.liquidPhase, nonLiquid);
        SCOUR_CUDA_LAUNCHED("cellRange (cell ranges, fluid flags)");
    }
    else if (active != 0)
    {
        cellTableKernel<<<blocksFor(grid_.numCells, lightBlock), lightBlock, 0, stream_>>>(
            cellKey_.data(), active, state_.type.data(), grid_.numCells, cellBegin_.data(),
            cellEnd_.data(), fluidCell_.data(), fluidEnd, params_.liquidPhase, nonLiquid);
        SCOUR_CUDA_LAUNCHED("cellTable (cell ranges, fluid flags)");
    }
    endPhase();
    ++sorts_;
}

template <class Real> bool CudaBackend<Real>::wallSplit() const
{
    return wallSplit_ && wallSplitFits(grid_.numCells);
}

template <class Real> bool CudaBackend<Real>::knownKinds() const
{
    return knownKinds_ && splitSorted_ && lean();
}

template <class Real> const std::uint32_t* CudaBackend<Real>::wallEnd() const
{
    return splitSorted_ ? cellFluidEnd_.data() : nullptr;
}

template <class Real> void CudaBackend<Real>::computeBoundaryDensity()
{
    if (params_.boundary != BoundaryModel::Mdbc || n_ == 0)
    {
        return;
    }
    beginPhase(phaseInteraction);
    mdbcDensityKernel<Real>
        <<<blocksFor(n_, lightBlock), lightBlock, 0, stream_>>>(view(), grid(), params_);
    SCOUR_CUDA_LAUNCHED("computeMdbcDensity");
    endPhase();
}

template <class Real> void CudaBackend<Real>::computeInteraction()
{
    if (n_ == 0)
    {
        return;
    }
    lastInteractionSplit_ = false;
    beginPhase(phaseInteraction);
    if constexpr (std::is_same_v<Real, float>)
    {
        if (particleEos())
        {
            if (pressureSound_ == nullptr)
            {
                // Switched on after the upload: the pool with the array (its contents are dead
                // before an evaluation).
                makePool(poolCapacity_);
            }
            // Every particle's pressure and sound speed (after the mDBC densities), then the
            // interaction that reads them.
            launchParticleEos(multiphase(), view(), params_, stream_);
            const bool split = liquidSplit() && liquidSplitSorted_;
            if (split)
            {
                warpLiquid_.resize((n_ + 31) / 32);
            }
            lastInteractionSplit_ = split;
            launchParticleEosLeanInteraction(
                variant_, multiphase(), taylorDiffusion(), view(), grid(), params_,
                pruneWalls_ ? fluidCell_.data() : nullptr, wallEnd(), activeCells(),
                split ? nonLiquidCell_.data() : nullptr, warpLiquid_.data(), rowWalk(), stream_);
            endPhase();
            ++interactions_;
            return;
        }
        if (taylorDiffusion())
        {
            launchTaylorLeanInteraction(variant_, multiphase(), view(), grid(), params_,
                                        pruneWalls_ ? fluidCell_.data() : nullptr, wallEnd(),
                                        activeCells(), stream_);
            endPhase();
            ++interactions_;
            return;
        }
        if (reciprocal())
        {
            launchReciprocalLeanInteraction(variant_, multiphase(), knownKinds(), view(), grid(),
                                            params_, pruneWalls_ ? fluidCell_.data() : nullptr,
                                            wallEnd(), activeCells(), stream_);
            endPhase();
            ++interactions_;
            return;
        }
        if (fastDivision())
        {
            launchFastLeanInteraction(variant_, multiphase(), view(), grid(), params_,
                                      pruneWalls_ ? fluidCell_.data() : nullptr, wallEnd(),
                                      activeCells(), stream_);
            endPhase();
            ++interactions_;
            return;
        }
    }
    const InteractionKernel<Real> kernel =
        selectInteractionKernel<Real>(variant_, multiphase(), lean(), knownKinds());
    kernel<<<blocksFor(n_, interactionBlock), interactionBlock, 0, stream_>>>(
        view(), grid(), params_, pruneWalls_ ? fluidCell_.data() : nullptr, wallEnd(),
        activeCells());
    SCOUR_CUDA_LAUNCHED("computeInteraction");
    endPhase();
    ++interactions_;
}

template <class Real> void CudaBackend<Real>::updateSpsStress()
{
    if (!useSps() || n_ == 0)
    {
        return;
    }
    beginPhase(phaseInteraction);
    spsStressKernel<Real>
        <<<blocksFor(n_, lightBlock), lightBlock, 0, stream_>>>(view(), params_, activeCells());
    SCOUR_CUDA_LAUNCHED("updateSpsStress");
    endPhase();
}

template <class Real> void CudaBackend<Real>::updateSedimentState()
{
    if (!multiphase() || n_ == 0)
    {
        return;
    }
    beginPhase(phaseInteraction);
    sedimentStateKernel<Real>
        <<<blocksFor(n_, lightBlock), lightBlock, 0, stream_>>>(view(), params_, activeCells());
    SCOUR_CUDA_LAUNCHED("updateSedimentState");
    endPhase();
}

template <class Real> StepReductions<Real> CudaBackend<Real>::reduce() const
{
    if (n_ == 0)
    {
        return StepReductions<Real>{};
    }
    beginPhase(phaseUpdate);
    using Flagged = FlaggedReductions<Real>;
    auto* result = reinterpret_cast<Flagged*>(reduceResult_.data());
    transformReduce(reduceTemp_, result, n_,
                    ParticleReductionTerms<Real>{view(), deviceParams_.data()},
                    CombineFlagged<Real>{}, Flagged{StepReductions<Real>{}, 0}, stream_,
                    "cub::DeviceReduce::TransformReduce (time-step maxima)");
    return readReduction(result);
}

// The end of reduce and reduceCounted: the reduction's result (device) read back, the update
// phase closed, a non-finite term remembered.
template <class Real>
StepReductions<Real> CudaBackend<Real>::readReduction(const void* deviceResult) const
{
    using Flagged = FlaggedReductions<Real>;
    SCOUR_CUDA_CHECK(
        cudaMemcpyAsync(pinned_, deviceResult, sizeof(Flagged), cudaMemcpyDeviceToHost, stream_),
        "read back of the time-step maxima");
    endPhase();
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "time-step maxima");
    harvestPhases();
    const Flagged host = *static_cast<const Flagged*>(pinned_);
    if (host.nonFinite != 0)
    {
        nonFiniteSeen_ = true;
    }
    return host.r;
}

template <class Real>
StepReductions<Real>
CudaBackend<Real>::reduceCounted(const std::vector<std::uint8_t>& counted) const
{
    if (n_ == 0)
    {
        return StepReductions<Real>{};
    }
    beginPhase(phaseUpdate);
    // The marks change with every exchange of a parallel run (once a step): copied each call.
    counted_.upload(counted.data(), counted.size(), stream_);
    using Flagged = FlaggedReductions<Real>;
    auto* result = reinterpret_cast<Flagged*>(reduceResult_.data());
    transformReduce(
        reduceTemp_, result, n_,
        CountedReductionTerms<Real>{ParticleReductionTerms<Real>{view(), deviceParams_.data()},
                                    counted_.data(), std::uint32_t(counted.size())},
        CombineFlagged<Real>{}, Flagged{StepReductions<Real>{}, 0}, stream_,
        "cub::DeviceReduce::TransformReduce (time-step maxima of counted particles)");
    return readReduction(result);
}

template <class Real>
void CudaBackend<Real>::integrate(IntegrationStage stage, Real dt, double time)
{
    excludedKnown_ = false;
    if (n_ == 0)
    {
        return;
    }
    beginPhase(phaseUpdate);
    integrateKernel<Real><<<blocksFor(n_, lightBlock), lightBlock, 0, stream_>>>(
        view(), grid(), params_, stage, dt, time, activeCells());
    SCOUR_CUDA_LAUNCHED("integrateParticle");
    endPhase();
}

template <class Real>
void CudaBackend<Real>::restrictToCells(const std::vector<std::uint8_t>& cells)
{
    if (!cells.empty() && cells.size() != grid_.numCells)
    {
        throw std::logic_error("CudaBackend::restrictToCells: the mask is not one entry a cell");
    }
    restricted_ = !cells.empty();
    if (restricted_)
    {
        activeCells_.upload(cells.data(), cells.size(), stream_);
        // The host vector may die at return: wait for the copy.
        SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "upload of the active cells");
    }
}

template <class Real> std::uint32_t CudaBackend<Real>::countExcluded() const
{
    if (n_ == 0)
    {
        return 0;
    }
    beginPhase(phaseUpdate);
    auto* result = reinterpret_cast<std::uint32_t*>(reduceResult_.data());
    transformReduce(reduceTemp_, result, n_, IsFlagged{state_.exclusion.data()}, Sum{}, 0u, stream_,
                    "cub::DeviceReduce::TransformReduce (excluded particles)");
    SCOUR_CUDA_CHECK(
        cudaMemcpyAsync(pinned_, result, sizeof(std::uint32_t), cudaMemcpyDeviceToHost, stream_),
        "read back of the excluded count");
    endPhase();
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "count of excluded particles");
    harvestPhases();
    return *static_cast<const std::uint32_t*>(pinned_);
}

template <class Real> std::vector<ExcludedParticle> CudaBackend<Real>::collectExcluded() const
{
    const std::uint32_t count = countExcluded();
    excludedCount_ = count;
    excludedKnown_ = true;
    std::vector<ExcludedParticle> out;
    if (count == 0)
    {
        return out;
    }
    // Rare (a particle leaves or blows up): download what the report needs.
    std::vector<int> exclusion;
    std::vector<std::uint32_t> id;
    std::vector<std::uint32_t> keys;
    std::vector<Real4<Real>> velRho, relPosMass;
    downloadVector(state_.exclusion, exclusion, n_, stream_);
    downloadVector(state_.id, id, n_, stream_);
    downloadVector(cellKey_, keys, n_, stream_);
    downloadVector(state_.relPosMass, relPosMass, n_, stream_);
    downloadVector(state_.velRho, velRho, n_, stream_);
    for (unsigned i = 0; i < n_; ++i)
    {
        if (exclusion[i] != exclusionNone)
        {
            ExcludedParticle e;
            e.id = id[i];
            e.position = globalPosition(keys[i], relPosMass[i], grid_, planeY_);
            e.velocity = {double(velRho[i].x), double(velRho[i].y), double(velRho[i].z)};
            e.density = double(velRho[i].w);
            e.reason = exclusion[i];
            out.push_back(e);
        }
    }
    return out;
}

template <class Real>
void CudaBackend<Real>::downloadDerivatives(std::vector<Real4<Real>>& accDrho,
                                            std::vector<Real4<Real>>& shiftDivr) const
{
    downloadRaw(accDrho_, accDrho, n_, stream_);
    if (shiftDivr_ != nullptr)
    {
        downloadRaw(shiftDivr_, shiftDivr, n_, stream_);
    }
    else
    {
        // Shifting off: what computeInteraction would have written (no gradient, div(r) = d).
        shiftDivr.assign(n_, Real4<Real>{0, 0, 0, Real(grid_.dimension)});
    }
}

// --- diagnostics
// -----------------------------------------------------------------------------------

template <class Real> void CudaBackend<Real>::beginPhase(Phase phase) const
{
    if (!profiling_)
    {
        return;
    }
    if (eventPool_.size() < 2)
    {
        for (int k = 0; k < 16; ++k)
        {
            cudaEvent_t e = nullptr;
            SCOUR_CUDA_CHECK(cudaEventCreate(&e), "cudaEventCreate (profiling)");
            eventPool_.push_back(e);
        }
    }
    openStart_ = eventPool_.back();
    eventPool_.pop_back();
    openPhase_ = int(phase);
    SCOUR_CUDA_CHECK(cudaEventRecord(openStart_, stream_), "cudaEventRecord (profiling)");
}

template <class Real> void CudaBackend<Real>::endPhase() const
{
    if (!profiling_ || openPhase_ < 0)
    {
        return;
    }
    cudaEvent_t stop = eventPool_.back();
    eventPool_.pop_back();
    SCOUR_CUDA_CHECK(cudaEventRecord(stop, stream_), "cudaEventRecord (profiling)");
    pending_.push_back({openPhase_, openStart_, stop});
    openPhase_ = -1;
    openStart_ = nullptr;
}

template <class Real> void CudaBackend<Real>::harvestPhases() const
{
    // Called after a stream synchronisation: every recorded event has completed.
    for (const PendingPhase& p : pending_)
    {
        float ms = 0;
        SCOUR_CUDA_CHECK(cudaEventElapsedTime(&ms, p.start, p.stop), "cudaEventElapsedTime");
        phaseMs_[std::size_t(p.phase)] += double(ms);
        eventPool_.push_back(p.start);
        eventPool_.push_back(p.stop);
    }
    pending_.clear();
}

template <class Real> void CudaBackend<Real>::enableProfiling(bool on)
{
    if (on && !profiling_)
    {
        resetProfile(); // the counts per force evaluation start with the timing
    }
    profiling_ = on;
}

template <class Real> std::string CudaBackend<Real>::runReport() const
{
    const std::string phases = profiling_ ? phaseReport(profile(), "CUDA events") : std::string();
    return phases.empty() ? kernelReport() : phases + "\n" + kernelReport();
}

template <class Real> bool CudaBackend<Real>::lean() const
{
    return leanAllowed_ && (multiphase() ? leanMultiphaseAllowed_ && leanMultiphaseApplies(params_)
                                         : leanInteractionApplies(params_));
}

template <class Real> bool CudaBackend<Real>::reciprocal() const
{
    // reciprocalPathApplies: not with a Coulomb wall friction (the default kernels then).
    return reciprocalAllowed_ && (reciprocalMultiphaseAllowed_ || !multiphase()) &&
           sizeof(Real) == sizeof(float) && lean() && reciprocalPathApplies(params_);
}

template <class Real> bool CudaBackend<Real>::taylorDiffusion() const
{
    return taylorDiffusionAllowed_ && reciprocal() && knownKinds() &&
           taylorDiffusionApplies(params_);
}

template <class Real> bool CudaBackend<Real>::particleEos() const
{
    return particleEosAllowed_ && reciprocal() && knownKinds();
}

template <class Real> bool CudaBackend<Real>::liquidSplit() const
{
    return liquidSplitAllowed_ && multiphase() && particleEos();
}

template <class Real> bool CudaBackend<Real>::rowWalk() const
{
    return rowWalkAllowed_ && particleEos() && taylorDiffusion();
}

template <class Real> bool CudaBackend<Real>::fastDivision() const
{
    return fastDivisionAllowed_ && sizeof(Real) == sizeof(float) && lean();
}

template <class Real> void CudaBackend<Real>::setInteractionVariant(int variant)
{
    variant_ = variant >= 0 && variant <= 3 ? variant : 0;
}

template <class Real> CudaProfile CudaBackend<Real>::profile() const
{
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "profile");
    harvestPhases();
    CudaProfile p;
    p.neighbourMs = phaseMs_[phaseNeighbours];
    p.interactionMs = phaseMs_[phaseInteraction];
    p.updateMs = phaseMs_[phaseUpdate];
    p.sorts = sorts_;
    p.interactions = interactions_;
    return p;
}

template <class Real> void CudaBackend<Real>::resetProfile()
{
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "profile reset");
    harvestPhases();
    phaseMs_ = {0, 0, 0};
    sorts_ = 0;
    interactions_ = 0;
}

template <class Real> std::size_t CudaBackend<Real>::deviceBytes() const
{
    return state_.bytes() + cellKey_.capacityBytes() + cellBegin_.capacityBytes() +
           cellEnd_.capacityBytes() + fluidCell_.capacityBytes() + nonLiquidCell_.capacityBytes() +
           warpLiquid_.capacityBytes() + cellFluidEnd_.capacityBytes() + pool_.capacityBytes() +
           accBuffer_.capacityBytes() + strain_.capacityBytes() + sediment_.capacityBytes() +
           yielded_.capacityBytes() + sorter_.bytesHeld() + reduceTemp_.capacityBytes() +
           reduceResult_.capacityBytes() + deviceParams_.capacityBytes();
}

template <class Real> double CudaBackend<Real>::liquidWarpShare() const
{
    if (!lastInteractionSplit_ || n_ == 0)
    {
        return 0;
    }
    const std::size_t warps = (n_ + 31) / 32;
    std::vector<std::uint8_t> flags(warps);
    warpLiquid_.download(flags.data(), warps, stream_);
    std::size_t liquid = 0;
    for (const std::uint8_t f : flags)
    {
        liquid += f != 0 ? 1 : 0;
    }
    return double(liquid) / double(warps);
}

template <class Real> std::uint64_t CudaBackend<Real>::countPairs() const
{
    if (n_ == 0)
    {
        return 0;
    }
    auto* result = reinterpret_cast<unsigned long long*>(reduceResult_.data());
    transformReduce(reduceTemp_, result, n_,
                    PairsOfParticle<Real>{view(), grid(), params_.support * params_.support}, Sum{},
                    0ull, stream_, "cub::DeviceReduce::TransformReduce (pair count)");
    SCOUR_CUDA_CHECK(cudaMemcpyAsync(pinned_, result, sizeof(unsigned long long),
                                     cudaMemcpyDeviceToHost, stream_),
                     "read back of the pair count");
    SCOUR_CUDA_CHECK(cudaStreamSynchronize(stream_), "pair count");
    return *static_cast<const unsigned long long*>(pinned_);
}

template <class Real> std::string CudaBackend<Real>::kernelReport() const
{
    int device = 0;
    SCOUR_CUDA_CHECK(cudaGetDevice(&device), "cudaGetDevice");
    cudaDeviceProp prop{};
    SCOUR_CUDA_CHECK(cudaGetDeviceProperties(&prop, device), "cudaGetDeviceProperties");
    cudaFuncAttributes a{};
    const void* kernel = reinterpret_cast<const void*>(
        selectInteractionKernel<Real>(variant_, multiphase(), lean(), knownKinds()));
    if constexpr (std::is_same_v<Real, float>)
    {
        if (reciprocal())
        {
            kernel = reciprocalLeanKernel(variant_, multiphase(), knownKinds());
        }
        if (taylorDiffusion())
        {
            kernel = taylorLeanKernel(variant_, multiphase());
        }
        if (particleEos())
        {
            kernel = particleEosLeanKernel(variant_, multiphase(), taylorDiffusion(), liquidSplit(),
                                           rowWalk());
        }
    }
    SCOUR_CUDA_CHECK(cudaFuncGetAttributes(&a, kernel),
                     "cudaFuncGetAttributes (computeInteraction)");
    int blocksPerSm = 0;
    SCOUR_CUDA_CHECK(cudaOccupancyMaxActiveBlocksPerMultiprocessor(&blocksPerSm, kernel,
                                                                   int(interactionBlock), 0),
                     "cudaOccupancyMaxActiveBlocksPerMultiprocessor");
    // The update kernels index the phase table with the particle's phase: with the parameters
    // passed by value (not __grid_constant__) each thread copied them to local memory.
    cudaFuncAttributes integrate{};
    SCOUR_CUDA_CHECK(cudaFuncGetAttributes(&integrate, integrateKernel<Real>),
                     "cudaFuncGetAttributes (integrateParticle)");
    char text[640];
    std::snprintf(text, sizeof text,
                  "device %s (sm_%d%d, %d SMs, %.1f GiB); computeInteraction<%s>%s%s%s variant %d, "
                  "wall pruning %s: %d registers, "
                  "%zu bytes local (spills), block %u, %d blocks/SM (occupancy %.0f%%); "
                  "integrateParticle: %d registers, %zu bytes local",
                  prop.name, prop.major, prop.minor, prop.multiProcessorCount,
                  double(prop.totalGlobalMem) / (1024.0 * 1024.0 * 1024.0),
                  sizeof(Real) == 4 ? "float" : "double",
                  particleEos() && taylorDiffusion()
                      ? " lean, reciprocals, walk by kind, Taylor diffusion, particle EOS"
                  : particleEos()     ? " lean, reciprocals, walk by kind, particle EOS"
                  : taylorDiffusion() ? " lean, reciprocals, walk by kind, Taylor diffusion"
                  : reciprocal() && knownKinds() ? " lean, reciprocals, walk by kind"
                  : reciprocal()                 ? " lean, reciprocals"
                  : fastDivision() ? " lean, fast division (attributes of the IEEE kernel)"
                  : knownKinds()   ? " lean, walk by kind"
                  : lean()         ? " lean"
                                   : "",
                  rowWalk() ? ", row walk" : "",
                  liquidSplit() ? ", liquid split (the full body's kernel)" : "", variant_,
                  pruneWalls_ ? "on" : "off", a.numRegs, a.localSizeBytes, interactionBlock,
                  blocksPerSm,
                  100.0 * blocksPerSm * interactionBlock / prop.maxThreadsPerMultiProcessor,
                  integrate.numRegs, integrate.localSizeBytes);
    return text;
}

} // namespace gpu
} // namespace scour::sph
