#pragma once
// The interface every backend implements: storage of the particle arrays and the loops that run
// the SPH_HD per-particle functions over them.  Backends hold no physics; Simulation (the time
// loop) calls the phases in order:
//   sortParticles -> [computeBoundaryDensity (mDBC)] -> computeInteraction -> [updateSpsStress]
//   -> [updateSedimentState (multiphase)] -> reduce (time step) -> integrate(stage)
//   -> collectExcluded
// Header-only so that the CUDA library needs nothing compiled in the CPU library.

#include "core/CellGridView.H"
#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "core/Real4.H"
#include "diagnostics/ParticleExclusion.H"
#include "integration/IntegrationStage.H"
#include "integration/TimeStepCriteria.H"

#include <cstdint>
#include <string>
#include <vector>

namespace scour::sph
{

template <class Real> class Backend
{
public:
    virtual ~Backend() = default;

    // "cpu", "cuda".
    virtual std::string name() const = 0;

    // Parameters (finalised) and the cell grid (makeCellGrid; its cellBegin/cellEnd pointers are
    // ignored: the backend owns those arrays).  Called before uploadParticles and whenever they
    // change.
    virtual void setParameters(const Parameters<Real>& params, const CellGridView<Real>& grid) = 0;

    // Copies particles in (converted to Real; the positions split into cell key and offset by
    // splitPositions, backends/PositionTransfer.H; replaces any earlier set; the start-of-step
    // copies pos0/velRho0 are initialised to the same state, or velRho0 to previousVelocity/Density
    // when given (Verlet restart); exclusion flags to 0; the lagged stress and the pore pressure to
    // the given ones, or 0).
    virtual void uploadParticles(const ParticleSet& particles) = 0;

    // Copies the active particles out, in the current (sorted) order, with the optional state
    // of ParticleSet that is in use (Verlet's previous step, the lagged stress, the multiphase
    // pore pressure and outputs).
    virtual void downloadParticles(ParticleSet& particles) const = 0;

    // The active particles whose cell is marked (cells[key] != 0, cells.size() == numCells), in
    // the current order, with what downloadParticles gives.  A particle's cell here is that of
    // its current position, the one the next sortParticles bins it in (currentCellKey,
    // backends/CellSelection.H); flagged particles and those outside the grid have none.  A
    // parallel rank (src/parallel) downloads only the particles near the other ranks' boxes.
    virtual void downloadCells(const std::vector<std::uint8_t>& cells,
                               ParticleSet& particles) const = 0;

    // How many active particles downloadCells would give (a parallel rank's statistics).
    virtual unsigned countInCells(const std::vector<std::uint8_t>& cells) const = 0;

    // Keeps the active particles whose cell (as downloadCells) is marked, in their current
    // order and with all their state bit for bit (nothing goes through the host), drops the
    // others (flagged ones and those outside the grid too: the next sort would), and appends
    // "particles" after them, converted as uploadParticles converts (plus the multiphase
    // outputs of the set where given, 0 otherwise, so that a download before the next force
    // evaluation gives them back).  Lifts restrictToCells.  The next sortParticles sorts all of
    // them (stable: a cell whose particles are all kept, or all appended, keeps their order).
    // A parallel rank keeps its interior and appends what the exchange brought.
    virtual void keepCellsAndAppend(const std::vector<std::uint8_t>& cells,
                                    const ParticleSet& particles) = 0;

    // Active particles (excluded ones are removed by the next sortParticles).
    virtual unsigned particleCount() const = 0;

    // Cell keys (computeCellKey: re-bins the particles whose offsets left their cells, wraps
    // periodic axes), stable sort by key (CUB radix sort on the GPU, a counting sort on the CPU:
    // both stable, so both backends keep the same order), permutation of the persistent arrays
    // (copyParticle), removal of the excluded particles (they sort last), cell ranges.
    virtual void sortParticles() = 0;

    // mDBC: computeMdbcDensity over all particles (only walls do work).
    virtual void computeBoundaryDensity() = 0;

    // computeInteraction over all particles.
    virtual void computeInteraction() = 0;

    // updateSpsStress over all particles (LaminarSps only).
    virtual void updateSpsStress() = 0;

    // updateSedimentState over all particles (Parameters::multiphase only).
    virtual void updateSedimentState() = 0;

    // Max over particles of reductionTerms (combineReductions).
    virtual StepReductions<Real> reduce() const = 0;

    // reduce() over the particles whose id is marked (counted[id] != 0; ids at or beyond
    // counted.size() are not counted): a rank of a parallel run (src/parallel) leaves out the
    // ghost copies of its neighbours' particles, whose outputs near the edge of the halo are
    // computed from incomplete neighbourhoods and must not decide the global time step.
    virtual StepReductions<Real> reduceCounted(const std::vector<std::uint8_t>& counted) const = 0;

    // integrateParticle over all particles; time is t^n, the start of the step.
    virtual void integrate(IntegrationStage stage, Real dt, double time) = 0;

    // Restricts computeInteraction, updateSpsStress, updateSedimentState and integrate to the
    // particles whose cell is marked (cells[key] != 0, key of the last sortParticles: integrate
    // moves a particle without changing its key; cells.size() == numCells); an empty vector
    // lifts the restriction (the default; uploadParticles and setParameters lift it too).  The
    // other particles keep what they hold.  A parallel rank (src/parallel) evaluates and
    // integrates the particles near its subdomain's boundary first, sends them, and does the
    // rest while the messages travel; the per-particle results do not depend on the split.
    virtual void restrictToCells(const std::vector<std::uint8_t>& cells) = 0;

    // The particles flagged by integrate since the last call (not yet removed), with time left 0
    // for the caller to fill; the order is that of the sorted arrays.
    virtual std::vector<ExcludedParticle> collectExcluded() const = 0;

    // Interaction outputs of the active particles in sorted order, for tests: acceleration and
    // drho/dt, shifting gradient and div(r).
    virtual void downloadDerivatives(std::vector<Real4<Real>>& accDrho,
                                     std::vector<Real4<Real>>& shiftDivr) const = 0;

    // Where the time went, for a run's summary: the phases' times per force evaluation once
    // enableProfiling(true) is on (the CPU's clocks, the GPU's events: no extra synchronisation)
    // and, on the GPU, the interaction kernel that ran.  One line a fact, no trailing newline.
    virtual void enableProfiling(bool on) = 0;
    virtual std::string runReport() const = 0;
};

} // namespace scour::sph
