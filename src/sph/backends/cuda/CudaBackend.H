#pragma once
// The CUDA backend: the particle arrays in device memory (structure of arrays, as the engine's
// ParticleView), and one kernel per phase that runs the engine's SPH_HD per-particle function with
// one thread per particle: the gather of the interaction (each pair evaluated from both sides, no
// atomics, the sums in registers, one write per particle) is exactly computeInteraction.  No
// physics is written here.
//
// Neighbour search as DualSPHysics: every sort computes the cell keys, radix-sorts (key, index)
// with CUB (CellSort), permutes the persistent arrays into the second copy (copyParticle) and
// builds the cell table in one pass (markCellRange, updateRelativePosition).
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
#include "backends/cuda/CellSort.H"
#include "backends/cuda/DeviceMemory.H"
#include "core/ParticleView.H"
#include "core/SymTensor.H"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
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
    unsigned particleCount() const override { return n_; }
    void sortParticles() override;
    void computeBoundaryDensity() override;
    void computeInteraction() override;
    void updateSpsStress() override;
    void updateSedimentState() override;
    StepReductions<Real> reduce() const override;
    void integrate(IntegrationStage stage, Real dt, double time) override;
    std::vector<ExcludedParticle> collectExcluded() const override;
    void downloadDerivatives(std::vector<Real4<Real>>& accDrho,
                             std::vector<Real4<Real>>& shiftDivr) const override;

    // --- CUDA-specific diagnostics (benchmarks, logs)
    void enableProfiling(bool on);
    CudaProfile profile() const; // synchronises
    void resetProfile();
    // Bytes of device memory this backend holds now.
    std::size_t deviceBytes() const;
    // True once a reduction met a non-finite acceleration, sound speed, viscous term or speed.
    bool nonFiniteSeen() const { return nonFiniteSeen_; }
    // Register cap of the interaction kernel: 0 none (default), 1 about 80, 2 64 registers (the
    // environment variable SCOUR_CUDA_INTERACTION_VARIANT sets it at construction).
    void setInteractionVariant(int variant);
    int interactionVariant() const { return variant_; }
    // Wall pruning (default on; SCOUR_CUDA_PRUNE_WALLS=0 turns it off): DBC wall particles with no
    // fluid in the cells their search visits skip the search (bit-identical results).
    void setWallPruning(bool on) { pruneWalls_ = on; }
    bool wallPruning() const { return pruneWalls_; }
    // Registers, local (spill) bytes and block size of the interaction kernel, and the device.
    std::string kernelReport() const;
    // Pairs (i, j != i) within the support that computeInteraction evaluates now (wall-wall
    // pairs excluded, as there): the count behind "pair interactions per second".  Synchronises.
    std::uint64_t countPairs() const;

private:
    struct State
    {
        DeviceBuffer<Vec3<double>> pos{"positions"}, pos0{"start-of-step positions"};
        DeviceBuffer<Real4<Real>> relPosMass{"cell-relative positions and masses"},
            velRho{"velocities and densities"}, velRho0{"start-of-step velocities and densities"};
        DeviceBuffer<std::uint32_t> type{"particle types"}, id{"particle ids"};
        DeviceBuffer<Vec3<Real>> ghostOffset{"mDBC ghost offsets"};
        DeviceBuffer<SymTensor<Real>> stress{"lagged stresses (SPS or multiphase)"};
        DeviceBuffer<Real> porePressure{"pore pressures (multiphase)"};
        DeviceBuffer<int> exclusion{"exclusion flags"};
        void resize(std::size_t n, bool stressNeeded, bool multiphase);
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

    ParticleView<Real> view(const State& s) const;
    ParticleView<Real> view() const { return view(state_); }
    CellGridView<Real> grid() const;
    bool useSps() const { return params_.viscosity == ViscosityModel::LaminarSps; }
    bool multiphase() const { return params_.multiphase != 0; }
    // The lagged stress and the strain rate: SPS or the multiphase rheology.
    bool useStress() const { return useSps() || multiphase(); }
    std::uint32_t countExcluded() const; // flagged among the n_ particles; synchronises

    cudaStream_t stream_ = nullptr;
    int variant_ = 0;
    bool pruneWalls_ = true;
    Parameters<Real> params_{};
    CellGridView<Real> grid_{};
    unsigned n_ = 0;
    State state_, other_;
    DeviceBuffer<std::uint32_t> cellKey_{"cell keys"}, cellBegin_{"cell begin table"},
        cellEnd_{"cell end table"};
    DeviceBuffer<std::uint8_t> fluidCell_{"cells holding fluid"};
    DeviceBuffer<Real4<Real>> accDrho_{"accelerations and density rates"},
        shiftDivr_{"shifting gradients"};
    DeviceBuffer<SymTensor<Real>> strain_{"strain rates (SPS or multiphase)"};
    DeviceBuffer<Real4<Real>> sediment_{"multiphase sediment state"};
    DeviceBuffer<std::uint8_t> yielded_{"multiphase yield flags"};
    DeviceBuffer<Real> viscDt_{"viscous time-step terms"};
    CellSort sorter_;

    // Reductions (const methods: scratch is mutable).
    mutable DeviceBuffer<std::uint8_t> reduceTemp_{"reduction temporary storage"};
    mutable DeviceBuffer<std::uint8_t> reduceResult_{"reduction result"};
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
