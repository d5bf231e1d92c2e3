#pragma once
// The CPU backend: std::vector storage and OpenMP "parallel for" loops over the particles calling
// the SPH_HD functions; a stable counting sort by cell key.  DBC wall particles with no fluid in
// the cells their search visits skip the search (wall pruning, as the CUDA backend does:
// computeInteraction skips wall-wall pairs, so their sums are empty and the outputs are
// bit-identical to the full search); the other walls skip the cells that hold no fluid.

#include "backends/Backend.H"
#include "backends/PhaseReport.H"
#include "backends/PositionTransfer.H"
#include "core/ParticleView.H"

#include <cstdint>
#include <string>
#include <vector>

namespace scour::sph
{

// Wall-clock time per phase group since the last resetProfile() (CpuBackend::enableProfiling).
struct CpuProfile
{
    double neighbourMs = 0;   // cell keys, counting sort, permutation, cell table, fluid flags
    double interactionMs = 0; // mDBC densities, computeInteraction, SPS stress, sediment state
    double updateMs = 0;      // reductions, integration
    std::uint64_t sorts = 0;
    std::uint64_t interactions = 0; // force evaluations
};

} // namespace scour::sph

namespace scour::sph
{

template <class Real> class CpuBackend final : public Backend<Real>
{
public:
    std::string name() const override { return "cpu"; }
    void setParameters(const Parameters<Real>& params, const CellGridView<Real>& grid) override;
    void uploadParticles(const ParticleSet& particles) override;
    void downloadParticles(ParticleSet& particles) const override;
    void downloadCells(const std::vector<std::uint8_t>& cells,
                       ParticleSet& particles) const override;
    void keepCellsAndAppend(const std::vector<std::uint8_t>& cells,
                            const ParticleSet& particles) override;
    unsigned countInCells(const std::vector<std::uint8_t>& cells) const override
    {
        return unsigned(rowsInCells(cells).size());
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

    // --- CPU-specific diagnostics (benchmarks)
    void enableProfiling(bool on) override
    {
        if (on && !profiling_)
        {
            resetProfile(); // the counts per force evaluation start with the timing
        }
        profiling_ = on;
    }
    std::string runReport() const override { return phaseReport(profile_, "wall clock"); }
    CpuProfile profile() const { return profile_; }
    void resetProfile() { profile_ = CpuProfile{}; }
    // Wall pruning (default on; the results do not depend on it, only the time).
    void setWallPruning(bool on) { pruneWalls_ = on; }
    bool wallPruning() const { return pruneWalls_; }
    // The wall/fluid split of each cell's range (default on, as the CUDA backend's, so that both
    // hold the particles in the same order; SCOUR_CPU_WALL_SPLIT=0 turns it off; the CUDA
    // backend's setWallSplit): the sort orders by (cell, wall), fluid first in each cell, and DBC
    // wall particles walk the fluid ranges only.  The walls' sums are bit-identical; a fluid
    // particle meets the neighbours of a cell holding both kinds in another order (fluid, then
    // walls), so its sums change by round-off.
    void setWallSplit(bool on) { wallSplit_ = on; }
    bool wallSplit() const; // on and possible (2 numCells + 1 keys fit in 32 bits)
    // The lean interaction path (ComputeInteraction.H) where it applies (default); off: always
    // the general path (the test of their equality).
    void setLeanInteraction(bool on) { leanAllowed_ = on; }
    // The liquid-only variant of the lean multiphase interaction for the particles whose search
    // block holds no fluid of another phase than the liquid (default on; SCOUR_CPU_LIQUID_SPLIT=0
    // turns it off; interaction/LiquidOnlySearch.H): the same results, the sediment's terms
    // left out where they have no pair.
    void setLiquidSplit(bool on) { liquidSplit_ = on; }
    bool liquidSplit() const; // on and applicable (a lean multiphase run)
    // Pairs (i, j != i) within the support that computeInteraction evaluates now (wall-wall
    // pairs excluded, as there): the count behind "pair interactions per second".
    std::uint64_t countPairs() const;

private:
    // One copy of the persistent arrays (two of them: the sort permutes from one to the other).
    struct State
    {
        std::vector<Vec3<Real>> pos0; // Symplectic start of step (offset; ParticleView)
        std::vector<Real4<Real>> relPosMass, velRho, velRho0;
        std::vector<std::uint32_t> type, id;
        std::vector<Vec3<Real>> ghostOffset;
        std::vector<SymTensor<Real>> stress;
        std::vector<Real> porePressure;
        std::vector<Real> viscosity;
        std::vector<int> exclusion;
        void resize(std::size_t n);
    };

    ParticleView<Real> view(State& s);
    ParticleView<Real> view() { return view(state_); }
    ParticleView<Real> view() const { return const_cast<CpuBackend*>(this)->view(); }
    CellGridView<Real> grid() const;
    // The upload's conversion of ps into rows at.. of the state and cellKey_ (planeY: the 2-D
    // plane, set from ps); with outputs, the multiphase outputs too (0 where ps has none).
    void writeRows(std::size_t at, const ParticleSet& ps, double& planeY, bool outputs);
    // The active particles whose current cell is marked, in order (downloadCells).
    std::vector<unsigned> rowsInCells(const std::vector<std::uint8_t>& cells) const;
    // After the cell table: fluidCell_ and cellEndWalls_ per cell, then fluidNear_ (wall pruning).
    void markFluidNear();
    // Whether DBC walls walk the cell table of cellEndWalls_ (wall pruning or the wall split).
    bool wallsWalkTheirTable() const;
    // After the cell table (liquidSplit): nonLiquidCell_ per cell, then nonLiquidNear_.
    void markNonLiquidNear();
    // out per cell: whether some cell of its search block (forEachSearchCell's) is flagged in
    // in; tmp: scratch of numCells.
    void dilateOverSearchBlock(const std::uint8_t* in, std::uint8_t* out, std::uint8_t* tmp) const;

    Parameters<Real> params_{};
    CellGridView<Real> grid_{};
    unsigned n_ = 0;
    State state_, other_;
    // cellKey_ is persistent: with relPosMass.xyz it is the position (cell + offset; permuted by
    // the sort as its keys).  planeY_: the y of every particle in 2-D (not stored per particle).
    std::vector<std::uint32_t> cellKey_, sortedKey_, order_, cellCount_;
    double planeY_ = 0;
    FixedWallPositions fixedWalls_; // the fixed walls' uploaded positions (download)
    std::vector<std::uint32_t> cellBegin_, cellEnd_;
    std::vector<Real4<Real>> accDrho_, shiftDivr_;
    std::vector<SymTensor<Real>> strain_;
    std::vector<Real> viscDt_;
    std::vector<Real4<Real>> sediment_;
    std::vector<std::uint8_t> yielded_;
    // Every particle's (pressure, sound speed) of the current force evaluation (computeInteraction
    // writes them first: interaction/ParticleEquationOfState.H).
    std::vector<Real2<Real>> pressureSound_;
    // Per cell (DBC wall pruning): 1 when the cell holds fluid; 1 when some cell of its search
    // block does; the end of its range in the wall walk's cell table (its begin when no fluid;
    // with the wall split, the end of its fluid always).
    std::vector<std::uint8_t> fluidCell_, fluidNear_, fluidNearTmp_;
    // Per cell (liquidSplit): 1 when the cell holds a fluid particle of another phase than the
    // liquid (nonLiquidFluid); 1 when some cell of its search block does.
    std::vector<std::uint8_t> nonLiquidCell_, nonLiquidNear_;
    std::vector<std::uint32_t> cellEndWalls_;
    // The cell of every particle's current position (rowsInCells), until the state changes.
    mutable std::vector<std::uint32_t> currentKey_;
    mutable bool currentKeyValid_ = false;
    // restrictToCells: the marked cells (empty: all particles).
    std::vector<std::uint8_t> activeCells_;
    bool pruneWalls_ = true;
    bool wallSplit_ = wallSplitByDefault(); // SCOUR_CPU_WALL_SPLIT=1: sort by (cell, wall)
    bool splitSorted_ = false;              // the last sort split the cells
    static bool wallSplitByDefault();
    bool leanAllowed_ = true;
    bool liquidSplit_ = liquidSplitByDefault();
    static bool liquidSplitByDefault();
    bool profiling_ = false;
    mutable CpuProfile profile_{};
};

} // namespace scour::sph
