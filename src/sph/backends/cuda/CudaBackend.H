#pragma once
// The CUDA backend: the particle arrays in device memory (structure of arrays, as the engine's
// ParticleView), and one kernel per phase that runs the engine's SPH_HD per-particle function with
// one thread per particle: the gather of the interaction (each pair evaluated from both sides, no
// atomics, the sums in registers, one write per particle) is exactly computeInteraction.  No
// physics is written here.
//
// Neighbour search as DualSPHysics: every sort computes the cell keys, radix-sorts (key, index)
// with CUB (CellSort), permutes the persistent arrays into the second copy (copyParticle) and
// builds the cell table in one pass.  Positions are cell + offset (core/ParticleView.H): the
// cell keys are persistent (the key kernel re-bins the particles that left their cells) and the
// global positions exist only on the host, in double, after a download.
//
// Synchronisation: the host waits for the device only where it needs a number: reduce() (the
// time step), collectExcluded() (how many particles were flagged), and the first sort after an
// upload or an integrate() that was not followed by collectExcluded() (how many particles remain).
//
// Profiling (enableProfiling): CUDA events around the phases, summed per group: neighbour search
// (keys, sort, permutation, cell table), interaction (mDBC, forces, SPS), update (reductions,
// integration, exclusion count).
//
// This header compiles with the host compiler too (no kernels in it): benchmarks and tests use it.

#include "backends/Backend.H"
#include "backends/PositionTransfer.H"
#include "backends/cuda/CellSort.H"
#include "backends/cuda/DeviceMemory.H"
#include "core/ParticleView.H"
#include "core/SymTensor.H"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace scour::sph::gpu
{

// Time spent on the device per phase group since the last resetProfile().
struct CudaProfile
{
    double neighbourMs = 0;   // cell keys, radix sort, permutation, cell table
    double interactionMs = 0; // mDBC densities, computeInteraction, SPS stress
    double updateMs = 0;      // reductions, integration, exclusion count
    std::uint64_t sorts = 0;
    std::uint64_t interactions = 0; // force evaluations
};

template <class Real> class CudaBackend final : public Backend<Real>
{
public:
    CudaBackend();
    ~CudaBackend() override;
    CudaBackend(const CudaBackend&) = delete;
    CudaBackend& operator=(const CudaBackend&) = delete;

    std::string name() const override { return "cuda"; }
    void setParameters(const Parameters<Real>& params, const CellGridView<Real>& grid) override;
    void uploadParticles(const ParticleSet& particles) override;
    void downloadParticles(ParticleSet& particles) const override;
    void downloadCells(const std::vector<std::uint8_t>& cells,
                       ParticleSet& particles) const override;
    void keepCellsAndAppend(const std::vector<std::uint8_t>& cells,
                            const ParticleSet& particles) override;
    unsigned countInCells(const std::vector<std::uint8_t>& cells) const override
    {
        return selectCells(cells);
    }
    unsigned particleCount() const override { return n_; }
    void sortParticles() override;
    void computeBoundaryDensity() override;
    void computeInteraction() override;
    void updateSpsStress() override;
    void updateSedimentState() override;
    StepReductions<Real> reduce() const override;
    StepReductions<Real> reduceCounted(const std::vector<std::uint8_t>& counted) const override;
    void integrate(IntegrationStage stage, Real dt, double time) override;
    void restrictToCells(const std::vector<std::uint8_t>& cells) override;
    std::vector<ExcludedParticle> collectExcluded() const override;
    void downloadDerivatives(std::vector<Real4<Real>>& accDrho,
                             std::vector<Real4<Real>>& shiftDivr) const override;

    // --- CUDA-specific diagnostics (benchmarks, logs)
    void enableProfiling(bool on) override;
    // The phases' device times per force evaluation (when profiling) and kernelReport().
    // Synchronises.
    std::string runReport() const override;
    CudaProfile profile() const; // synchronises
    void resetProfile();
    // Bytes of device memory this backend holds now.
    std::size_t deviceBytes() const;
    // True once a reduction met a non-finite acceleration, sound speed, viscous term or speed.
    bool nonFiniteSeen() const { return nonFiniteSeen_; }
    // Register cap of the interaction kernel: 0 none, 1 about 80, 2 64 (default), 3 72 registers
    // (the environment variable SCOUR_CUDA_INTERACTION_VARIANT sets it at construction).
    void setInteractionVariant(int variant);
    int interactionVariant() const { return variant_; }
    bool lean() const; // the lean interaction path (ComputeInteraction.H) is taken
    // The lean path where it applies (default; SCOUR_CUDA_LEAN=0 turns it off, and
    // SCOUR_CUDA_LEAN_MULTIPHASE=0 the multiphase one only); off: always the general path
    // (benchmarks, the test of their equality).
    void setLeanInteraction(bool on) { leanAllowed_ = on; }
    // Wall pruning (default on; SCOUR_CUDA_PRUNE_WALLS=0 turns it off): DBC wall particles with no
    // fluid in the cells their search visits skip the search (bit-identical results).
    void setWallPruning(bool on) { pruneWalls_ = on; }
    bool wallPruning() const { return pruneWalls_; }
    // The wall/fluid split of each cell's range (default on since the `cuda` suite passed with it
    // on an H100, 2026-12-14, but for two tests of the multiphase reciprocals below;
    // SCOUR_CUDA_WALL_SPLIT=0 turns it off; docs/performance.md, sessions 7 to 10): the sort orders
    // by (cell, wall), fluid first in each cell, as the CPU backend's setWallSplit, and DBC wall
    // particles walk the fluid ranges only (InteractionKernel.H).  The walls' sums are
    // bit-identical; a fluid particle meets the neighbours of a cell holding both kinds in another
    // order (fluid, then walls), so its sums change by round-off.
    void setWallSplit(bool on) { wallSplit_ = on; }
    bool wallSplit() const; // on and possible (2 numCells + 1 keys fit in 32 bits)
    // With the split, the lean interaction paths' walk by kind (default on;
    // SCOUR_CUDA_WALL_SPLIT=1 keeps the split without it): a fluid particle walks each cell's fluid
    // and walls as two loops with the neighbour's kind known at compile time (ComputeInteraction.H,
    // KnownKinds).  The same pairs in the same order as the split's one loop; not the fast-division
    // kernels.  On an H100 at dp 0.01 with the reciprocals: -4.6% single phase, -13% with the
    // sediment bed (session 9).
    void setKnownKindLoops(bool on) { knownKinds_ = on; }
    bool knownKinds() const; // on, the last sort split and the lean path taken
    // The cell table built in one pass over the sorted particles (default) or per cell with two
    // binary searches of the sorted keys (SCOUR_CUDA_CELL_TABLE=0): the same non-empty ranges,
    // bit-identical results.
    void setCellTablePerParticle(bool on) { cellTablePerParticle_ = on; }
    // The sort's permutation of relPosMass, velRho and velRho0 by a gather into a spare buffer
    // and a swap of the allocations (default), or through the gather scratch and back like the
    // other arrays (SCOUR_CUDA_GATHER_SWAP=0): the same copies, bit-identical results.
    void setGatherSwap(bool on) { gatherSwap_ = on; }
    // An experiment (FastInteraction.H): the lean kernels compiled with approximate division and
    // square root, float only (SCOUR_CUDA_FAST_DIVISION=1; default off).  Results within
    // round-off of the default kernels', not bitwise.
    void setFastDivision(bool on) { fastDivisionAllowed_ = on; }
    bool fastDivision() const; // the fast kernels are taken (allowed, float, lean path)
    // The lean kernels with the divisions of a pair as multiplies by approximate reciprocals and
    // the square root as rr rsqrt(rr) (ReciprocalInteraction.H), float only, taken before the
    // fast-division kernels.  Results within round-off of the IEEE kernels', not bitwise.
    // Single phase: default on since the `cuda` suite passed with it on an H100 and it took
    // 17-21% off the step (2026-12-14, docs/performance.md sessions 9 and 10).  Multiphase:
    // default on since session 12, when its comparisons with the IEEE kernels under a swirl
    // (testCudaBackend, ReciprocalMultiphaseKernelAgreesWithTheCpuUnderASwirl and
    // ReciprocalPathAgreesWithinRoundOffMultiphaseSedimentState) passed on an H100 and the
    // sediment programs passed with it; it takes 19% off the bed's step.  Session 10's failure
    // of those comparisons was the pore-pressure sweep's step at zero pore pressure (a round-off
    // flipped particles at the wetting front), made continuous in session 11 (PorePressure.H).
    // SCOUR_CUDA_RECIPROCAL=0 turns both off (the A/B). setReciprocal(on) sets both.
    void setReciprocal(bool on) { reciprocalAllowed_ = reciprocalMultiphaseAllowed_ = on; }
    // The reciprocal kernels are taken: allowed (for this path's phases), float, the lean path,
    // no Coulomb wall friction (reciprocalPathApplies).
    bool reciprocal() const;
    // The reciprocal kernels with the walk by kind and the density diffusion's Taylor branch
    // only (default on since session 12: 4% off the single-phase step on an H100;
    // SCOUR_CUDA_TAYLOR_DIFFUSION=0 turns it off): bitwise the
    // same results wherever taylorDiffusionApplies (ComputeInteraction.H), which taylorDiffusion()
    // asks with reciprocal() and knownKinds(); otherwise the reciprocal kernels.
    void setTaylorDiffusion(bool on) { taylorDiffusionAllowed_ = on; }
    bool taylorDiffusion() const;
    // The reciprocal kernels with the walk by kind (with or without the Taylor branch) reading
    // the neighbours' pressures and sound speeds from a per-particle array that one pass fills
    // before the interaction (default on since session 12: with the Taylor branch 5.5% off the
    // single-phase step and 8% off the bed's on an H100; SCOUR_CUDA_PARTICLE_EOS=0 turns it off;
    // interaction/ParticleEquationOfState.H; docs/performance.md, sessions 11 and 12): the same
    // evaluator on the same densities, 8 B a particle more (in the evaluation pool).
    // particleEos() asks it with reciprocal() and knownKinds(); otherwise the EOS at every pair.
    void setParticleEos(bool on) { particleEosAllowed_ = on; }
    bool particleEos() const;
    // The liquid split of the lean multiphase interaction with the per-particle EOS (opt-in until
    // the whole `cuda` suite has run with it: 2.6% off the bed's step at its start, 0.8% at t =
    // 0.4 s, on an H200; SCOUR_CUDA_LIQUID_SPLIT=1 turns it on; interaction/LiquidOnlySearch.H,
    // liquidSplitInteractionKernel; docs/performance.md, session 14): the warps whose fluid
    // particles' search blocks hold only liquid run computeInteraction's LiquidOnly variant,
    // without the sediment's terms; bitwise the same results.  One byte a cell and one a warp more.
    // liquidSplit() asks it with particleEos() and a multiphase run.
    void setLiquidSplit(bool on) { liquidSplitAllowed_ = on; }
    bool liquidSplit() const;
    // The row walk by kind (opt-in, SCOUR_CUDA_ROW_WALK=1, until measured against the walk by kind
    // on a GPU: docs/performance.md, session 15): the per-particle EOS kernels with the Taylor
    // branch walking each row of cells along x as one loop a kind (forEachNeighbourByKindRows,
    // NeighbourIteration.H), at the default variant's register cap; the same pairs in another
    // order, so results within round-off.  rowWalk() asks it with particleEos() and
    // taylorDiffusion().
    void setRowWalk(bool on) { rowWalkAllowed_ = on; }
    bool rowWalk() const;
    // The share of the warps that the last interaction ran on the liquid-only kernel (0 when it
    // ran without the split).  Synchronises.
    double liquidWarpShare() const;
    // Registers, local (spill) bytes and block size of the interaction kernel, and the device.
    std::string kernelReport() const;
    // Pairs (i, j != i) within the support that computeInteraction evaluates now (wall-wall
    // pairs excluded, as there): the count behind "pair interactions per second".  Synchronises.
    std::uint64_t countPairs() const;

private:
    // The persistent arrays (ParticleView): one copy each.  The sort permutes them one after the
    // other through a scratch region of the evaluation pool (below), not into a second copy.
    struct State
    {
        // Symplectic only: the start-of-step offsets (the positions are cellKey_ + relPosMass.xyz).
        DeviceBuffer<Vec3<Real>> pos0{"start-of-step offsets (Symplectic)"};
        DeviceBuffer<Real4<Real>> relPosMass{"cell-relative positions and masses"},
            velRho{"velocities and densities"}, velRho0{"start-of-step velocities and densities"};
        DeviceBuffer<std::uint32_t> type{"particle types"}, id{"particle ids"};
        DeviceBuffer<Vec3<Real>> ghostOffset{"mDBC ghost offsets"}; // mDBC, or offsets given
        DeviceBuffer<SymTensor<Real>> stress{"lagged stresses (SPS or multiphase)"};
        DeviceBuffer<Real> porePressure{"pore pressures (multiphase)"};
        DeviceBuffer<Real> viscosity{"lagged apparent viscosities (multiphase)"};
        DeviceBuffer<int> exclusion{"exclusion flags"};
        void resize(std::size_t n, bool stressNeeded, bool multiphase, bool ghostNeeded,
                    bool symplectic);
        std::size_t bytes() const;
    };

    enum Phase
    {
        phaseNeighbours = 0,
        phaseInteraction = 1,
        phaseUpdate = 2
    };
    // Records an event pair around a phase when profiling; harvested after synchronisations.
    void beginPhase(Phase phase) const;
    void endPhase() const;
    void harvestPhases() const;
    StepReductions<Real> readReduction(const void* deviceResult) const;

    ParticleView<Real> view(const State& s) const;
    ParticleView<Real> view() const { return view(state_); }
    CellGridView<Real> grid() const;
    bool useSps() const { return params_.viscosity == ViscosityModel::LaminarSps; }
    bool multiphase() const { return params_.multiphase != 0; }
    // The lagged stress and the strain rate: SPS or the multiphase rheology.
    bool useStress() const { return useSps() || multiphase(); }
    bool symplectic() const { return params_.integrator == TimeIntegrator::Symplectic; }
    std::uint32_t countExcluded() const; // flagged among the n_ particles; synchronises

    cudaStream_t stream_ = nullptr;
    // The register cap of the interaction (selectInteractionKernel): 2 (64 registers, 8 blocks of
    // 128 a SM) was the fastest measured on an H100 and an H200 in both paths
    // (docs/performance.md).
    int variant_ = 2;
    bool pruneWalls_ = true;
    bool leanAllowed_ = true;           // SCOUR_CUDA_LEAN=0: never the lean interaction path
    bool leanMultiphaseAllowed_ = true; // SCOUR_CUDA_LEAN_MULTIPHASE=0: not the multiphase one
    bool cellTablePerParticle_ = true;  // SCOUR_CUDA_CELL_TABLE=0: the per-cell table kernel
    bool gatherSwap_ = true; // SCOUR_CUDA_GATHER_SWAP=0: every array through the gather scratch
    bool fastDivisionAllowed_ = false;        // SCOUR_CUDA_FAST_DIVISION=1: FastInteraction.H
    bool reciprocalAllowed_ = true;           // SCOUR_CUDA_RECIPROCAL=0: the IEEE divisions
    bool reciprocalMultiphaseAllowed_ = true; // and on the multiphase path
    bool wallSplit_ = true;                   // SCOUR_CUDA_WALL_SPLIT=0: sort by cell only
    bool knownKinds_ = true;                  // SCOUR_CUDA_WALL_SPLIT=1: no walk by kind
    bool splitSorted_ = false;                // the last sort split the cells (cellFluidEnd_ valid)
    bool liquidSplitSorted_ = false;          // the last sort flagged nonLiquidCell_

    // SCOUR_CUDA_TAYLOR_DIFFUSION=0: not the Taylor kernels (InteractionTaylorFloat.cu).
    bool taylorDiffusionAllowed_ = true;
    // SCOUR_CUDA_PARTICLE_EOS=0: not the per-particle EOS kernels (InteractionParticleEosFloat.cu).
    bool particleEosAllowed_ = true;
    // SCOUR_CUDA_LIQUID_SPLIT=1: the liquid split (setLiquidSplit).
    bool liquidSplitAllowed_ = false;
    // SCOUR_CUDA_ROW_WALK=1: the row walk (setRowWalk).
    bool rowWalkAllowed_ = false;
    Parameters<Real> params_{};
    // The same parameters in device memory, for the functors of the CUB reductions (a functor
    // holding the whole struct by value would be copied to local memory by every thread that
    // indexes its phase table; the kernels take it as a __grid_constant__ parameter instead).
    DeviceBuffer<Parameters<Real>> deviceParams_{"parameters"};
    CellGridView<Real> grid_{};
    unsigned n_ = 0;
    State state_;
    // Ghost offsets: on the device for mDBC (or when particle ids repeat); otherwise only a host
    // copy by id (rounded to Real, as the device copy would be), which downloadParticles gives
    // back: under DBC nothing reads or changes them.
    bool ghostNeeded_ = false;
    std::vector<std::pair<std::uint32_t, Vec3<Real>>> hostGhost_; // sorted by id
    double planeY_ = 0;             // 2-D: the y of every particle (not stored per particle)
    FixedWallPositions fixedWalls_; // host: the fixed walls' uploaded positions (download)
    // cellKey_ is persistent (with relPosMass.xyz, the position), sorted in place by the sort.
    DeviceBuffer<std::uint32_t> cellKey_{"cell keys"}, cellBegin_{"cell begin table"},
        cellEnd_{"cell end table"};
    DeviceBuffer<std::uint8_t> fluidCell_{"cells holding fluid"};
    // Multiphase: 1 where the cell holds a fluid particle of another phase than the liquid
    // (nonLiquidFluid; the liquid split reads it).
    DeviceBuffer<std::uint8_t> nonLiquidCell_{"cells holding non-liquid fluid"};
    // The liquid split's vote, one byte a warp of 32 particles (liquidWarpKernel).
    DeviceBuffer<std::uint8_t> warpLiquid_{"liquid warps (liquid split)"};
    bool lastInteractionSplit_ = false; // warpLiquid_ holds the last interaction's vote
    // With the wall split: the end of each cell's fluid (its walls are [cellFluidEnd, cellEnd)).
    DeviceBuffer<std::uint32_t> cellFluidEnd_{"cell fluid end table (wall split)"};
    const std::uint32_t* wallEnd() const;
    // restrictToCells: one flag a cell, used when restricted_.
    DeviceBuffer<std::uint8_t> activeCells_{"active cells (restrictToCells)"};
    bool restricted_ = false;
    const std::uint8_t* activeCells() const { return restricted_ ? activeCells_.data() : nullptr; }
    // The evaluation pool: accDrho (accBuffer_), shiftDivr (with shifting only) and viscDt
    // (pool_), the outputs of computeInteraction, read until the next sort (and the per-particle
    // EOS, pressureSound_, with SCOUR_CUDA_PARTICLE_EOS=1); during the sort, when
    // they are dead, the same bytes hold the radix sort's second key and index buffers and the
    // gather scratch (accBuffer_, gatherWords_ 4-byte words a particle) and the permutation
    // (pool_).  accBuffer_ has the type of relPosMass, velRho and velRho0: the permutation gathers
    // each of them into it and swaps the two allocations (permuteState).  Layout in makePool().
    DeviceBuffer<Real4<Real>> accBuffer_{"accelerations and density rates (sort scratch)"};
    DeviceBuffer<std::uint8_t> pool_{"evaluation pool (derivatives; sort scratch)"};
    std::size_t poolCapacity_ = 0; // particles the pool is laid out for
    bool poolShifting_ = false;    // the pool holds shiftDivr (particle shifting on)
    Real4<Real>* accDrho_ = nullptr;
    Real4<Real>* shiftDivr_ = nullptr;
    Real* viscDt_ = nullptr;
    // With particleEosAllowed_ at makePool (else null): every particle's (pressure, sound speed)
    // of the current evaluation, after viscDt in pool_ (written by the pass before the
    // interaction, dead from the integration on like the derivatives).
    Real2<Real>* pressureSound_ = nullptr;
    std::uint32_t* sortKeysAlt_ = nullptr;
    std::uint32_t* sortIndices_ = nullptr;
    std::uint32_t* sortIndicesAlt_ = nullptr;
    std::uint32_t* gatherScratch_ = nullptr;
    unsigned gatherWords_ = 0;
    void makePool(std::size_t n);
    void pointAtAccBuffer(); // accDrho_, the sort's buffers and the scratch in accBuffer_
    Vec3<Real> hostGhostOffset(std::uint32_t id) const; // from hostGhost_
    // downloadCells, keepCellsAndAppend: the indices of the particles whose current cell is
    // marked into selected_ (CUB DeviceSelect::Flagged over the flags of a kernel), their count
    // (synchronises).
    unsigned selectCells(const std::vector<std::uint8_t>& cells) const;
    // downloadParticles, downloadCells: "rows" particles of the device state to the host, in the
    // device order of the rows.  fetch(buffer, host) copies the rows (all of them, or the
    // selected ones) of one device array into a host vector; the conversion (positions from the
    // cell keys and offsets, fixed walls, ghost offsets, the optional state) is the same.
    template <class Fetch>
    void downloadRows(unsigned rows, const Fetch& fetch, ParticleSet& particles) const;
    mutable DeviceBuffer<std::uint8_t> selectCells_{"cell selection (parallel exchange)"};
    mutable DeviceBuffer<std::uint8_t> selectFlags_{"selected particles' flags"};
    mutable DeviceBuffer<std::uint32_t> selected_{"selected particles' indices"};
    mutable DeviceBuffer<std::uint32_t> selectedCount_{"selected particles' count"};
    mutable DeviceBuffer<std::uint8_t> selectScratch_{"selected particles' gather scratch"};
    // The particles the persistent arrays, the cell keys, strain_, sediment_, yielded_ and the
    // evaluation pool have room for (uploadParticles: n; keepCellsAndAppend grows by 1/8).
    std::size_t stateCapacity_ = 0;
    // Permutes every persistent array by the sorted order (permutation: sorted -> old position).
    void permuteState(const std::uint32_t* permutation, unsigned active);
    DeviceBuffer<SymTensor<Real>> strain_{"strain rates (SPS or multiphase)"};
    DeviceBuffer<Real4<Real>> sediment_{"multiphase sediment state"};
    DeviceBuffer<std::uint8_t> yielded_{"multiphase yield flags"};
    CellSort sorter_;

    // Reductions (const methods: scratch is mutable).
    mutable DeviceBuffer<std::uint8_t> reduceTemp_{"reduction temporary storage"};
    mutable DeviceBuffer<std::uint8_t> reduceResult_{"reduction result"};
    mutable DeviceBuffer<std::uint8_t> counted_{"counted particles by id (parallel ranks)"};
    void* pinned_ = nullptr; // page-locked host word(s) for the read-backs
    mutable bool nonFiniteSeen_ = false;
    // Flagged particles counted by collectExcluded since the last integrate (known: the next sort
    // needs no read-back).
    mutable bool excludedKnown_ = false;
    mutable std::uint32_t excludedCount_ = 0;

    // Profiling.
    bool profiling_ = false;
    mutable std::vector<cudaEvent_t> eventPool_;
    struct PendingPhase
    {
        int phase;
        cudaEvent_t start, stop;
    };
    mutable std::vector<PendingPhase> pending_;
    mutable std::array<double, 3> phaseMs_{0, 0, 0};
    mutable std::uint64_t sorts_ = 0, interactions_ = 0;
    mutable int openPhase_ = -1;
    mutable cudaEvent_t openStart_ = nullptr;
};

} // namespace scour::sph::gpu
