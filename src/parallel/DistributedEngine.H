#pragma once
// The SPH engine over MPI ranks (issue 10): every rank runs the CPU backend on the particles of
// its box of cells (Decomposition.H) plus a halo of ghost copies of its neighbours' particles,
// and the ranks together take exactly the steps of the serial engine.
//
// One step on each rank (the phase order of scourSphFoam's serial SphEngine):
//   sort, mDBC, interaction, SPS, sediment state; reduce over the OWNED particles, MPI_Allreduce
//   (max) -> the global dt; predictor; sort, mDBC, interaction, SPS, sediment state; corrector
//   (Verlet: one stage); then the exchange: the particles this rank owned at the start of the
//   step go to the owner of the cell they are in now (migration), and copies of them to every
//   rank whose box is within the halo width of that cell (the ghosts of the next step).
// Ghosts are integrated with the owned particles (the backend loops run over all) and thrown
// away at the exchange: the halo is wide enough that the ghosts that matter are computed as
// their owner computes them, so one exchange per step is enough (no refresh between predictor
// and corrector).  Its width is H cells of the neighbour search (size c; the support is r c,
// r = 1 for cells of 2h, 2 for cells of h): every particle within H c of the box.  A particle
// moves less than c/2 along each axis per step (checked at every exchange).  The only values a
// force evaluation computes from the neighbours and then reads at the neighbours are the mDBC
// wall densities (a wall reads the neighbours of its ghost node, up to g cells away: g is the
// largest ghost offset in cells, rounded up); let m = r + g with mDBC, 0 with DBC.  Then, in
// units of c, distances from the box:
//   the predictor forces are exact for particles within P = H - r - m (r for their neighbours,
//   m more for the mDBC densities of the walls among them); the corrector forces, at the
//   predicted positions, within P - r - m - 1/2 (the neighbours' predicted state must be exact,
//   and they moved by up to 1/2); the particles whose order within their cell makes the next
//   step's order tags are those that end within one cell of the box (within 3/2 at the
//   corrector), so all is exact when H >= 2r + 2m + 2: 4 cells for DBC and cells of 2h,
//   8 + 2g for mDBC (Verlet, with one force evaluation, needs less).
//
// Same arithmetic as the serial run: the per-particle sums of the interaction run over the
// neighbours in cell order and, within a cell, in the order of the sorted arrays.  The serial
// backend sorts stably by cell, so its order within a cell is inherited from the previous sort.
// Each particle carries an order tag: its place in the serial run's arrays before the next sort
// (at the start, its index in the file; after a step, (cell << 32) | its index within that
// cell), and each rank uploads its particles in tag order, a subsequence of the serial arrays;
// the stable sorts then keep every cell's particles in the serial order, so the sums are the
// serial ones term by term: the parallel run is bitwise equal to the serial run (float or
// double), whatever the number of ranks, and restarts cross between serial and parallel runs.
//
// Output: gather() collects every particle at rank 0 in the serial order (the serial layout of
// the time directories is written there).
//
// Backends: cpu, or cuda with one GPU per rank (RankDevice.H selects it).  The engine uses only
// the Backend interface (upload, download, the phases and reduceCounted), so both run the same
// code; the exchange goes through the host (download, pack, upload) on either.
//
// The exchange is non-blocking (PendingExchange): while the sizes and then the messages travel,
// the rank checks the movement, selects the particles it keeps and the ghosts it makes for
// itself, marks its owned ids and unpacks each message as it arrives; it then uploads the new
// local set.  With Symplectic and overlapInterior (the default) the exchange also hides the
// interior's second force evaluation and corrector: the rank evaluates and corrects first the
// "send zone" (cells within H + 1 of another box: what the others receive ends within H, and a
// particle moves less than a cell in the corrector, checked); the forces are evaluated first for
// the send zone and r cells more (every particle that reads a send-zone particle, so that the
// send zone's SPS stress and sediment state may then be updated).  It sends, and evaluates and
// corrects the rest while the messages travel (Backend::restrictToCells; docs/parallel.md,
// "Overlap").  The rest reads no send-zone particle, so every particle is computed as in the
// non-overlapped step.  The step's exclusions and count reach rank 0 in a second, small
// exchange.

#include "Communicator.H"
#include "Decomposition.H"
#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "diagnostics/ParticleExclusion.H"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace scour::parallel
{

// What rank 0 starts the engine with.
struct EngineSetup
{
    bool doublePrecision = false;
    sph::Parameters<double> params; // finalised
    sph::ParticleSet particles;     // all of them
    DecompositionSettings decomposition;
    int balanceEvery = 0;          // dynamic load balancing every N steps (0: off)
    double balanceTolerance = 0.1; // a slab boundary moves when one side is 10% slower
    std::string backend = "cpu";   // or "cuda": one GPU per rank (RankDevice.H)
    bool overlapExchange = true;   // the exchange travels while the rank does its local share
    // ... and while it evaluates and corrects its interior (Symplectic; with overlapExchange)
    bool overlapInterior = true;
};

struct StepArguments
{
    double time = 0;
    double dtMax = 1e30;
    double stopIn = 1e30;
    std::uint64_t stepIndex = 0;
    int firstStep = 0;
};

// Per-rank totals since the start (statistics(): all ranks' at rank 0).
struct RankStatistics
{
    std::uint64_t steps = 0;
    double computeSeconds = 0;  // outside MPI calls: the phases, the exchange's host work
    double commSeconds = 0;     // inside MPI calls (including the wait for the other ranks)
    double reduceSeconds = 0;   // of which the global dt (waits for the slowest force evaluation)
    double exchangeSeconds = 0; // of which migration and halo (the all-to-all)
    // The local work between the start of the exchange and the last message (overlapped with
    // the messages when overlapExchange; done after them otherwise).
    double windowWorkSeconds = 0;
    // Of which the interior forces (overlapInterior): the interaction of the particles more
    // than H + 1 + r cells from the other boxes, computed while the sizes travel.
    double interiorSeconds = 0;
    double interiorSum = 0;       // those particles summed over steps
    double ownedSum = 0;          // owned particles summed over steps
    double ghostSum = 0;          // ghosts summed over steps
    std::uint64_t migratedIn = 0; // particles that came from another rank's box
    // The exchange's host work (of computeSeconds): the backend download, the order tags (the
    // stable sort by cell), routing and packing, unpacking (own share, messages, owned ids and
    // start positions, movement check), and the new local set to the backend (tag sort and
    // upload; the tags include the sort of the new set by tag).
    double downloadSeconds = 0;
    double tagSeconds = 0;
    double packSeconds = 0;
    double unpackSeconds = 0;
    double uploadSeconds = 0;
    std::uint64_t rebalances = 0;
};

class DistributedEngine
{
public:
    virtual ~DistributedEngine() = default;

    // Collective: one step; returns the dt taken (as SphEngine::step: dt = min(criteria, dtMax),
    // shortened to land on the stop "stopIn" ahead).  The arguments must be the same on all ranks.
    virtual double step(const StepArguments& args) = 0;
    // Rank 0: the particles excluded by the steps since the last call, from all ranks.
    virtual std::vector<sph::ExcludedParticle> takeExcluded() = 0;
    // Collective: every particle at rank 0, in the serial run's order (empty elsewhere).
    virtual sph::ParticleSet gather() = 0;
    // Collective: every rank's statistics at rank 0 (empty elsewhere).
    virtual std::vector<RankStatistics> statistics() = 0;

    // The stability criteria of the last step's first force evaluation, the same on all ranks
    // (the global maxima): {criteria dt, max speed, max acceleration, max sound speed}.
    virtual std::array<double, 4> lastCriteria() const = 0;

    // Rank 0: the particles of all ranks (after the last step).
    virtual std::uint64_t particleCount() const = 0;
    virtual bool doublePrecision() const = 0;
    virtual const sph::Parameters<double>& parameters() const = 0;
    virtual const Decomposition& decomposition() const = 0;
    // "cpu" or "cuda".
    virtual std::string backendName() const = 0;
    // Rank 0: where each rank runs (host, local rank, device), one line per rank.
    virtual const std::vector<std::string>& placement() const = 0;
};

// Collective: rank 0 passes the setup, the other ranks nullptr.  FatalError (on rank 0, before
// anything is sent) for a decomposition that does not fit the grid; FatalError on rank 0 naming
// the ranks when a rank found no GPU for -device cuda (nullptr on the other ranks).
std::unique_ptr<DistributedEngine> makeDistributedEngine(Communicator& comm,
                                                         const EngineSetup* setup);

// The halo width in cells (see above) for a neighbour search of "range" cells each side and,
// with mDBC, ghost nodes up to "ghostCells" cells from their walls.
constexpr int haloCellsFor(int range, bool mdbc, int ghostCells)
{
    return 2 * range + 2 + (mdbc ? 2 * (range + ghostCells) : 0);
}

} // namespace scour::parallel
