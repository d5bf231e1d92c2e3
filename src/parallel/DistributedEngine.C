#include "DistributedEngine.H"

#include "ParticlePacking.H"

#include "RankDevice.H"

#include "backends/BackendFactory.H"
#include "core/FinaliseParameters.H"
#include "errors/FatalError.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>

namespace scour::parallel
{

namespace
{

// What rank 0 broadcasts first (ok = 0: the setup failed there, nothing follows).
struct InitHeader
{
    int ok = 0;
    int doublePrecision = 0;
    int balanceEvery = 0;
    int cuda = 0;     // the backend: 1 cuda (one GPU per rank), 0 cpu
    int overlap = 1;  // the exchange overlapped with the local work (EngineSetup)
    int interior = 1; // and with the interior corrector (EngineSetup::overlapInterior)
    double balanceTolerance = 0.1;
    std::uint32_t idLimit = 0; // max id + 1
    sph::Parameters<double> params;
};
static_assert(std::is_trivially_copyable_v<InitHeader>);
static_assert(std::is_trivially_copyable_v<sph::ExcludedParticle>);

template <class Real> std::array<int, 3> cellOf(std::uint32_t key, const sph::CellGridView<Real>& g)
{
    std::array<int, 3> c{};
    sph::cellCoordinates(key, g, c[0], c[1], c[2]);
    return c;
}

// The cell of a position, clamped into the grid (the owner of a particle outside the domain:
// the first sort drops it, as the serial engine's does).
template <class Real>
std::array<int, 3> clampedCellOf(const sph::Vec3<double>& x, const sph::CellGridView<Real>& g)
{
    const auto along = [](double v, double origin, double size, int n)
    {
        const double f = std::floor((v - origin) / size);
        return f != f ? 0 : (f < 0 ? 0 : (f >= double(n) ? n - 1 : int(f)));
    };
    return {along(x.x, g.origin.x, g.cellSize.x, g.nx),
            g.dimension == 2 ? 0 : along(x.y, g.origin.y, g.cellSize.y, g.ny),
            along(x.z, g.origin.z, g.cellSize.z, g.nz)};
}

template <class Real> class EngineImpl final : public DistributedEngine
{
public:
    EngineImpl(Communicator& comm, const InitHeader& h, const EngineSetup* setup,
               const Decomposition& decomposition, const sph::CellGridView<Real>& grid,
               const sph::Parameters<Real>& p, std::vector<std::string> placement)
        : comm_(comm), params_(h.params), p_(p), grid_(grid), decomposition_(decomposition),
          placement_(std::move(placement)), overlap_(h.overlap != 0),
          interior_(h.overlap != 0 && h.interior != 0 &&
                    p.integrator == sph::TimeIntegrator::Symplectic && comm.size() > 1),
          balanceEvery_(h.balanceEvery), balanceTolerance_(h.balanceTolerance)
    {
        backend_ = sph::makeBackend<Real>(h.cuda != 0 ? "cuda" : "cpu");
        backend_->setParameters(p_, grid_);
        counted_.assign(h.idLimit, 0);

        // Rank 0 scatters the particles: each to its owner, copies to the halos it is in; the
        // order tag of a particle is its index in the file (the order of the serial upload).
        std::vector<std::vector<char>> send(std::size_t(comm_.size()));
        if (setup != nullptr)
        {
            const sph::ParticleSet& all = setup->particles;
            std::vector<std::vector<std::size_t>> owned(send.size()), ghosts(send.size());
            for (std::size_t i = 0; i < all.size(); ++i)
            {
                // Outside the grid: the serial engine's first sort drops it (unreported), so
                // it is not sent.
                if (sph::cellKeyOfPosition(all.position[i], grid_) < grid_.numCells)
                {
                    route(i, clampedCellOf(all.position[i], grid_), owned, ghosts);
                }
            }
            std::vector<std::uint64_t> tags(all.size());
            std::iota(tags.begin(), tags.end(), std::uint64_t(0));
            packAll(all, tags, owned, ghosts, send);
            hasPrevious_ = all.previousVelocity.size() == all.size() &&
                           all.previousDensity.size() == all.size();
        }
        int hp = hasPrevious_ ? 1 : 0;
        comm_.broadcastValue(hp);
        hasPrevious_ = hp != 0;
        receive(comm_.exchange(send));
        globalCount_ = comm_.sumAll(std::uint64_t(ownedCount_));
    }

    double step(const StepArguments& a) override
    {
        const double start = MPI_Wtime();
        const double comm0 = comm_.seconds();
        lastExcludedIds_.clear();
        std::vector<sph::ExcludedParticle> excluded;

        const sph::StepReductions<Real> r = evaluateForces();
        double dt = double(sph::timeStepFromCriteria(r, p_));
        lastCriteria_ = {dt, double(r.maxSpeed), double(r.maxAcceleration),
                         double(r.maxSoundSpeed)};
        if (dt > a.dtMax)
        {
            dt = a.dtMax;
        }
        if (dt >= a.stopIn)
        {
            dt = a.stopIn;
        }
        else if (2 * dt > a.stopIn)
        {
            dt = 0.5 * a.stopIn;
        }
        const Real dtr = Real(dt);
        if (p_.integrator == sph::TimeIntegrator::Symplectic)
        {
            backend_->integrate(sph::IntegrationStage::SymplecticPredictor, dtr, a.time);
            collect(excluded);
            if (interior_)
            {
                correctAndExchange(dtr, a.time, start, comm0, excluded);
                return dt == a.stopIn ? a.stopIn : double(dtr);
            }
            evaluateForces(false);
            backend_->integrate(sph::IntegrationStage::SymplecticCorrector, dtr, a.time);
        }
        else
        {
            const bool euler = p_.verletEulerEvery > 0 &&
                               (a.stepIndex + 1) % std::uint64_t(p_.verletEulerEvery) == 0;
            backend_->integrate((a.firstStep != 0 && !hasPrevious_) || euler
                                    ? sph::IntegrationStage::VerletEuler
                                    : sph::IntegrationStage::Verlet,
                                dtr, a.time);
        }
        collect(excluded);
        exchange(start, comm0, excluded);
        return dt == a.stopIn ? a.stopIn : double(dtr);
    }

    std::vector<sph::ExcludedParticle> takeExcluded() override
    {
        std::vector<sph::ExcludedParticle> out;
        out.swap(excludedAtRoot_);
        return out;
    }

    sph::ParticleSet gather() override
    {
        ByteWriter w;
        if (stepped_)
        {
            // The owned particles are on the backend (the interior never left it): all of them
            // are downloaded here (only at write times) and tagged as at an exchange.
            sph::ParticleSet all;
            backend_->downloadParticles(all);
            const Tags t = tagRows(all, [](std::uint32_t) { return true; });
            packRows(w, all, t.tagOfRow, t.mine);
        }
        else
        {
            std::vector<std::size_t> rows(lastOwned_.size());
            std::iota(rows.begin(), rows.end(), std::size_t(0));
            packBlock(w, lastOwned_, rows, lastOwnedTags_);
        }
        const std::vector<std::vector<char>> all = comm_.gather(w.bytes());
        sph::ParticleSet ps;
        if (!comm_.master())
        {
            return ps;
        }
        std::vector<std::uint64_t> tags;
        for (const std::vector<char>& b : all)
        {
            if (b.empty())
            {
                continue;
            }
            ByteReader in(b);
            unpackBlock(in, ps, tags);
        }
        return selectRows(ps, tagOrder(tags));
    }

    std::vector<RankStatistics> statistics() override
    {
        static_assert(std::is_trivially_copyable_v<RankStatistics>);
        std::vector<char> mine(sizeof(RankStatistics));
        std::memcpy(mine.data(), &stats_, sizeof(RankStatistics));
        std::vector<RankStatistics> out;
        for (const std::vector<char>& b : comm_.gather(mine))
        {
            RankStatistics s;
            std::memcpy(&s, b.data(), sizeof s);
            out.push_back(s);
        }
        return out;
    }

    std::uint64_t particleCount() const override { return globalCount_; }
    bool doublePrecision() const override { return sizeof(Real) == sizeof(double); }
    const sph::Parameters<double>& parameters() const override { return params_; }
    const Decomposition& decomposition() const override { return decomposition_; }
    std::array<double, 4> lastCriteria() const override { return lastCriteria_; }
    std::string backendName() const override { return backend_->name(); }
    const std::vector<std::string>& placement() const override { return placement_; }

private:
    sph::StepReductions<Real> evaluateForces(bool reduce = true)
    {
        backend_->sortParticles();
        backend_->computeBoundaryDensity();
        backend_->computeInteraction();
        backend_->updateSpsStress();
        backend_->updateSedimentState();
        if (!reduce)
        {
            return {};
        }
        // The maxima over the owned particles of all ranks: the serial maxima (max is exact in
        // any order).  Real -> double -> Real is exact.
        const sph::StepReductions<Real> r = backend_->reduceCounted(counted_);
        double m[5] = {double(r.maxAcceleration), double(r.maxSoundSpeed), double(r.maxViscousTerm),
                       double(r.maxSpeed), double(r.maxViscosity)};
        const double before = comm_.seconds();
        comm_.maxAll(m, 5);
        stats_.reduceSeconds += comm_.seconds() - before;
        sph::StepReductions<Real> g;
        g.maxAcceleration = Real(m[0]);
        g.maxSoundSpeed = Real(m[1]);
        g.maxViscousTerm = Real(m[2]);
        g.maxSpeed = Real(m[3]);
        g.maxViscosity = Real(m[4]);
        return g;
    }

    // Exclusions of an integration stage: those of owned particles are reported (a ghost's is
    // its owner's to report); all leave the local arrays.
    // A particle flagged stays in the arrays until the next sort, so a second collect before it
    // (correctAndExchange: the send zone, then the rest) returns it again: it counts once.
    void collect(std::vector<sph::ExcludedParticle>& excluded)
    {
        for (const sph::ExcludedParticle& e : backend_->collectExcluded())
        {
            if (lastExcludedIds_.insert(e.id).second && isOwned(e.id))
            {
                excluded.push_back(e);
            }
        }
    }

    std::array<double, 4> lastCriteria_{};

    // Adds the time since the last lap (or construction) to a statistic (RankStatistics: the
    // split of the exchange's host work).
    struct Lap
    {
        double t = MPI_Wtime();
        void to(double& total)
        {
            const double now = MPI_Wtime();
            total += now - t;
            t = now;
        }
    };

    bool isOwned(std::uint32_t id) const { return id < counted_.size() && counted_[id] != 0; }

    // Particle "row" in cell c: to its owner, and as a ghost to every other rank within the halo.
    void route(std::size_t row, const std::array<int, 3>& c,
               std::vector<std::vector<std::size_t>>& owned,
               std::vector<std::vector<std::size_t>>& ghosts) const
    {
        const int owner = decomposition_.ownerOf(c);
        owned[std::size_t(owner)].push_back(row);
        for (int r = 0; r < comm_.size(); ++r)
        {
            if (r != owner && decomposition_.distance(r, c) <= decomposition_.haloCells())
            {
                ghosts[std::size_t(r)].push_back(row);
            }
        }
    }

    static void packAll(const sph::ParticleSet& ps, const std::vector<std::uint64_t>& tagOfRow,
                        const std::vector<std::vector<std::size_t>>& owned,
                        const std::vector<std::vector<std::size_t>>& ghosts,
                        std::vector<std::vector<char>>& send)
    {
        for (std::size_t r = 0; r < send.size(); ++r)
        {
            ByteWriter w;
            for (const std::vector<std::size_t>* rows : {&owned[r], &ghosts[r]})
            {
                std::vector<std::uint64_t> tags(rows->size());
                for (std::size_t k = 0; k < rows->size(); ++k)
                {
                    tags[k] = tagOfRow[(*rows)[k]];
                }
                packBlock(w, ps, *rows, tags);
            }
            send[r].swap(w.bytes());
        }
    }

    static std::vector<std::size_t> tagOrder(const std::vector<std::uint64_t>& tags)
    {
        std::vector<std::size_t> order(tags.size());
        std::iota(order.begin(), order.end(), std::size_t(0));
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return tags[a] < tags[b]; });
        return order;
    }

    // The particles a rank receives in an exchange (its own share first, then the messages as
    // they arrive), installed once all are in.
    struct Incoming
    {
        sph::ParticleSet owned, ghosts;
        std::vector<std::uint64_t> ownedTags, ghostTags;
        std::uint64_t total = 0; // rank 0: the particles all ranks sent to their owners
        // Rank 0: the exclusions reported by each rank (kept in rank order for the log).
        std::vector<std::vector<sph::ExcludedParticle>> excluded;
    };

    // Starts the next local set: no start positions; the ids of the particles that leave the
    // backend (those downloaded, "all", and the excluded ones) no longer owned (the residents
    // stay owned; every id at a full exchange).
    void beginIncoming(const sph::ParticleSet& all, bool full)
    {
        if (full)
        {
            std::fill(counted_.begin(), counted_.end(), std::uint8_t(0));
        }
        else
        {
            for (std::uint32_t id : all.id)
            {
                if (id < counted_.size())
                {
                    counted_[id] = 0;
                }
            }
            for (std::uint32_t id : lastExcludedIds_)
            {
                if (id < counted_.size())
                {
                    counted_[id] = 0;
                }
            }
        }
        startPosition_.clear();
        startPosition_.reserve(std::size_t(1.25 * double(all.size())) + 16);
    }

    // Marks the owned particles in.owned from row "from" on (ids counted, start positions kept).
    void markOwned(const Incoming& in, std::size_t from)
    {
        for (std::size_t k = from; k < in.owned.size(); ++k)
        {
            const std::uint32_t id = in.owned.id[k];
            if (id >= counted_.size())
            {
                throw std::logic_error("parallel: particle id beyond the id range");
            }
            counted_[id] = 1;
            startPosition_.emplace(id, in.owned.position[k]);
        }
    }

    // One message of the exchange, from rank "from": its owned and ghost blocks and, at rank 0
    // after a step, the sender's count sent to owners and its exclusions.
    void absorb(Incoming& in, const std::vector<char>& m, int from, bool migration,
                bool withTail = true)
    {
        if (m.empty())
        {
            return; // at the start only rank 0 sends
        }
        ByteReader r(m);
        const std::size_t before = in.owned.size();
        unpackBlock(r, in.owned, in.ownedTags);
        if (migration && from != comm_.rank())
        {
            stats_.migratedIn += in.owned.size() - before;
        }
        markOwned(in, before);
        unpackBlock(r, in.ghosts, in.ghostTags);
        if (migration && withTail && comm_.master())
        {
            readTail(in, r, from);
        }
    }

    // The new local set: owned and ghosts in tag order, uploaded (at the start), or appended
    // to the residents the backend kept (after a step: "kept" of them, the particles whose cells
    // "keep" marks; conservation: the backend must have kept exactly those).
    void install(Incoming& in, bool migration, const std::vector<std::uint8_t>& keep = {},
                 std::size_t kept = 0)
    {
        if (migration && comm_.master())
        {
            globalCount_ = in.total;
            for (const std::vector<sph::ExcludedParticle>& e : in.excluded)
            {
                excludedAtRoot_.insert(excludedAtRoot_.end(), e.begin(), e.end());
            }
        }
        Lap lap;
        // The gather before the first step sees the owned particles in tag order (after it,
        // the gather downloads them).
        if (!migration)
        {
            const std::vector<std::size_t> ownedOrder = tagOrder(in.ownedTags);
            lastOwned_ = selectRows(in.owned, ownedOrder);
            lastOwnedTags_.resize(in.ownedTags.size());
            for (std::size_t k = 0; k < ownedOrder.size(); ++k)
            {
                lastOwnedTags_[k] = in.ownedTags[ownedOrder[k]];
            }
        }
        else
        {
            lastOwned_ = {};
            lastOwnedTags_.clear();
        }
        ownedCount_ = kept + in.owned.size();
        ghostCount_ = in.ghosts.size();

        // One set, owned then ghosts, uploaded in tag order.
        std::vector<std::uint64_t> tags = std::move(in.ownedTags);
        tags.insert(tags.end(), in.ghostTags.begin(), in.ghostTags.end());
        sph::ParticleSet local = std::move(in.owned);
        if (in.ghosts.size() > 0)
        {
            if (local.size() == 0)
            {
                local = std::move(in.ghosts);
            }
            else
            {
                appendAll(local, in.ghosts);
            }
        }
        const sph::ParticleSet ordered = selectRows(local, tagOrder(tags));
        lap.to(stats_.tagSeconds);
        if (!migration)
        {
            backend_->uploadParticles(ordered);
        }
        else
        {
            // The residents stay, in their order (each of their cells holds residents only);
            // the appended particles are in tag order and fill cells of their own, so the next
            // stable sort gives every cell the serial order.
            backend_->keepCellsAndAppend(keep, ordered);
            stepped_ = true;
            if (backend_->particleCount() != kept + ordered.size())
            {
                throw std::logic_error("parallel: rank " + std::to_string(comm_.rank()) +
                                       ": the backend kept " +
                                       std::to_string(backend_->particleCount() - ordered.size()) +
                                       " resident particles, expected " + std::to_string(kept));
            }
        }
        lap.to(stats_.uploadSeconds);
    }

    void receive(const std::vector<std::vector<char>>& messages)
    {
        Incoming in;
        beginIncoming({}, true);
        for (std::size_t r = 0; r < messages.size(); ++r)
        {
            absorb(in, messages[r], int(r), false);
        }
        install(in, false);
    }

    static void appendAll(sph::ParticleSet& a, const sph::ParticleSet& b)
    {
        const auto cat = [](auto& x, const auto& y) { x.insert(x.end(), y.begin(), y.end()); };
        if (optionalFlags(a) != optionalFlags(b))
        {
            throw std::logic_error("parallel: owned and ghost particles with different state");
        }
        cat(a.position, b.position);
        cat(a.velocity, b.velocity);
        cat(a.density, b.density);
        cat(a.mass, b.mass);
        cat(a.type, b.type);
        cat(a.id, b.id);
        cat(a.ghostOffset, b.ghostOffset);
        cat(a.previousVelocity, b.previousVelocity);
        cat(a.previousDensity, b.previousDensity);
        cat(a.stress, b.stress);
        cat(a.porePressure, b.porePressure);
        cat(a.skeletonPressure, b.skeletonPressure);
        cat(a.apparentViscosity, b.apparentViscosity);
        cat(a.volumeFraction, b.volumeFraction);
        cat(a.strainRate, b.strainRate);
        cat(a.yielded, b.yielded);
    }

    // Dynamic load balancing by the measured compute time since the last rebalance (up to the
    // call); counts the step.
    bool balance(double start, double comm0)
    {
        bool changed = false;
        balanceSeconds_ += (MPI_Wtime() - start) - (comm_.seconds() - comm0);
        ++stats_.steps;
        if (balanceEvery_ > 0 && stats_.steps % std::uint64_t(balanceEvery_) == 0)
        {
            if (decomposition_.rebalance(comm_.allGather(balanceSeconds_), balanceTolerance_))
            {
                ++stats_.rebalances;
                zonesValid_ = false;
                changed = true;
            }
            balanceSeconds_ = 0;
        }
        return changed;
    }

    // The particles' order tags before the next sort (see exchange): rows (in-grid, not
    // excluded, with key < numCells) stably sorted by the cell of their position, tagged
    // (cell << 32) | index within the cell; "mine": the owned ones, in that order.  Only the
    // rows whose cell passes "take" are considered (the cell's particles are all taken or none).
    struct Tags
    {
        std::vector<std::uint32_t> keyOf;
        std::vector<std::uint64_t> tagOfRow;
        std::vector<std::array<int, 3>> cellOfRow;
        std::vector<std::size_t> mine;
    };
    template <class Take> Tags tagRows(const sph::ParticleSet& all, Take take) const
    {
        Tags t;
        t.keyOf.assign(all.size(), grid_.numCells);
        std::vector<std::size_t> rows;
        rows.reserve(all.size());
        for (std::size_t i = 0; i < all.size(); ++i)
        {
            // Excluded by the corrector: still in the arrays, dropped by the next sort.
            if (lastExcludedIds_.count(all.id[i]) != 0)
            {
                continue;
            }
            const std::uint32_t key = sph::cellKeyOfPosition(all.position[i], grid_);
            if (key < grid_.numCells && take(key))
            {
                t.keyOf[i] = key;
                rows.push_back(i);
            }
        }
        std::stable_sort(rows.begin(), rows.end(),
                         [&](std::size_t a, std::size_t b) { return t.keyOf[a] < t.keyOf[b]; });
        t.tagOfRow.assign(all.size(), 0);
        t.cellOfRow.resize(all.size());
        for (std::size_t k = 0; k < rows.size(); ++k)
        {
            const std::size_t i = rows[k];
            const std::uint32_t key = t.keyOf[i];
            std::uint64_t within = 0;
            if (k > 0 && t.keyOf[rows[k - 1]] == key)
            {
                within = (t.tagOfRow[rows[k - 1]] & 0xffffffffu) + 1;
            }
            t.tagOfRow[i] = (std::uint64_t(key) << 32) | within;
            t.cellOfRow[i] = cellOf(key, grid_);
            if (isOwned(all.id[i]))
            {
                t.mine.push_back(i);
            }
        }
        return t;
    }

    // The zones of the overlapped corrector (correctAndExchange), per cell key, from the
    // Chebyshev distance d of the cell to the nearest other rank's box (H: the halo width,
    // r: the search range): "send" d <= H + 1, "zone" d <= H + 1 + r, "rest" the others.
    void makeZones()
    {
        if (zonesValid_)
        {
            return;
        }
        const int halo = decomposition_.haloCells();
        const int send = halo + 1, zone = halo + 1 + grid_.range;
        sendCells_.assign(grid_.numCells, 0);
        zoneCells_.assign(grid_.numCells, 0);
        restCells_.assign(grid_.numCells, 0);
        notSendCells_.assign(grid_.numCells, 0);
        nearCells_.assign(grid_.numCells, 0);
        exchangeCells_.assign(grid_.numCells, 0);
        residentCells_.assign(grid_.numCells, 0);
        allCells_.assign(grid_.numCells, 1);
        noCells_.assign(grid_.numCells, 0);
        for (std::uint32_t key = 0; key < grid_.numCells; ++key)
        {
            const std::array<int, 3> c = cellOf(key, grid_);
            int d = 1 << 30;
            for (int r = 0; r < comm_.size(); ++r)
            {
                if (r != comm_.rank())
                {
                    d = std::min(d, decomposition_.distance(r, c));
                }
            }
            sendCells_[key] = d <= send ? 1 : 0;
            notSendCells_[key] = d <= send ? 0 : 1;
            zoneCells_[key] = d <= zone ? 1 : 0;
            restCells_[key] = d <= zone ? 0 : 1;
            nearCells_[key] = d <= halo ? 1 : 0;
            exchangeCells_[key] = d <= halo + 1 ? 1 : 0;
            residentCells_[key] = d <= halo + 1 ? 0 : 1;
        }
        zonesValid_ = true;
    }

    // Symplectic's second force evaluation and corrector, overlapped with the exchange.  The
    // particles that other ranks receive are those that end within H cells of their boxes
    // (migrants and ghosts).  They start the corrector within H + 1 cells (a particle moves
    // less than a cell in the corrector: checked below), the "send" zone.  So the rank
    // evaluates the forces of the "zone" (the send zone and r cells more: every particle that
    // reads a send-zone neighbour), updates the SPS stress and sediment state of the send zone
    // and corrects it, downloads the particles within H cells of another box, and sends what the
    // other ranks need.  While the sizes and then the messages travel it evaluates the forces of
    // the rest (which read no particle of the send zone, so they see the neighbours' state of
    // the predictor, as in serial) and corrects it, then downloads the send zone (the exchange
    // zone: see exchange), prepares its own share and unpacks the messages.  Every particle is
    // computed exactly as in the non-overlapped step: the results are bitwise the same.
    // The exclusions of the step and the count sent to owners, known only at the end, reach
    // rank 0 in a second small exchange.
    void correctAndExchange(Real dt, double time, double start, double comm0,
                            std::vector<sph::ExcludedParticle>& excluded)
    {
        const bool full = balance(start, comm0);
        makeZones();
        backend_->sortParticles();
        backend_->computeBoundaryDensity(); // walls only; read by both parts
        backend_->restrictToCells(zoneCells_);
        backend_->computeInteraction();
        backend_->restrictToCells(sendCells_);
        backend_->updateSpsStress();
        backend_->updateSedimentState();
        backend_->integrate(sph::IntegrationStage::SymplecticCorrector, dt, time);
        backend_->restrictToCells({});
        collect(excluded);

        // The particles that end within H cells of another box: final now (the others there
        // hold their predicted state, in cells more than H + 1 away).
        Lap lap;
        sph::ParticleSet early;
        backend_->downloadCells(nearCells_, early);
        lap.to(stats_.downloadSeconds);
        const Tags t = tagRows(early, [](std::uint32_t) { return true; });
        lap.to(stats_.tagSeconds);
        const std::size_t interior = backend_->countInCells(restCells_);
        std::vector<std::vector<std::size_t>> owned(std::size_t(comm_.size())),
            ghosts(std::size_t(comm_.size()));
        for (std::size_t i : t.mine)
        {
            route(i, t.cellOfRow[i], owned, ghosts);
        }
        const auto me = std::size_t(comm_.rank());
        std::vector<std::vector<char>> send(std::size_t(comm_.size()));
        for (std::size_t r = 0; r < send.size(); ++r)
        {
            if (r != me)
            {
                ByteWriter w;
                packRows(w, early, t.tagOfRow, owned[r]);
                packRows(w, early, t.tagOfRow, ghosts[r]);
                send[r].swap(w.bytes());
            }
        }
        lap.to(stats_.packSeconds);
        const double beforeExchange = comm_.seconds();
        const double windowStart = MPI_Wtime();
        const std::unique_ptr<PendingExchange> x = comm_.startExchange(std::move(send));

        // While the sizes travel: the forces of the rest.
        const double interiorStart = MPI_Wtime();
        backend_->restrictToCells(restCells_);
        backend_->computeInteraction();
        stats_.interiorSeconds += MPI_Wtime() - interiorStart;
        x->post();
        // While the messages travel: the rest of the corrector, and this rank's own share.
        backend_->restrictToCells(notSendCells_);
        backend_->updateSpsStress();
        backend_->updateSedimentState();
        backend_->integrate(sph::IntegrationStage::SymplecticCorrector, dt, time);
        backend_->restrictToCells({});
        collect(excluded);
        lap = Lap{};
        sph::ParticleSet all;
        backend_->downloadCells(full ? allCells_ : sendCells_, all);
        lap.to(stats_.downloadSeconds);
        const Tags a = tagRows(all, [](std::uint32_t) { return true; });
        lap.to(stats_.tagSeconds);
        // What was sent must be final: a particle ending within H cells of another box was
        // corrected before the first download (there, at the same position).
        std::unordered_map<std::uint32_t, std::size_t> earlyRow;
        earlyRow.reserve(early.size());
        for (std::size_t i = 0; i < early.size(); ++i)
        {
            earlyRow.emplace(early.id[i], i);
        }
        const auto same = [](const sph::Vec3<double>& u, const sph::Vec3<double>& v)
        { return u.x == v.x && u.y == v.y && u.z == v.z; };
        for (std::size_t i = 0; i < all.size(); ++i)
        {
            if (a.keyOf[i] >= grid_.numCells || nearCells_[a.keyOf[i]] == 0)
            {
                continue;
            }
            const auto at = earlyRow.find(all.id[i]);
            if (at == earlyRow.end() || !same(early.position[at->second], all.position[i]))
            {
                std::ostringstream os;
                os << "parallel: particle " << all.id[i]
                   << " moved more than a cell of the neighbour search in the corrector; the "
                      "overlapped halo exchange assumes less (lower the CFL number, or set "
                      "overlapInterior no in decomposeParDict)";
                throw FatalError(os.str());
            }
        }
        std::vector<std::vector<std::size_t>> ownedAll(std::size_t(comm_.size())),
            ghostsAll(std::size_t(comm_.size()));
        lap.to(stats_.unpackSeconds);
        for (std::size_t i : a.mine)
        {
            route(i, a.cellOfRow[i], ownedAll, ghostsAll);
        }
        lap.to(stats_.packSeconds);
        const std::size_t kept = residentCount(excluded, a.mine, full);
        checkMovement(all, a, full);
        Incoming in;
        in.owned = selectRows(all, ownedAll[me]);
        in.ownedTags = tagsOf(a.tagOfRow, ownedAll[me]);
        in.ghosts = selectRows(all, ghostsAll[me]);
        in.ghostTags = tagsOf(a.tagOfRow, ghostsAll[me]);
        // Rank 0: the count sent to owners (the residents included) and the exclusions of
        // every rank (the tail).
        std::vector<std::vector<char>> tail(std::size_t(comm_.size()));
        if (comm_.master())
        {
            in.total = a.mine.size() + kept;
            in.excluded.resize(std::size_t(comm_.size()));
            in.excluded[0] = excluded;
        }
        else
        {
            ByteWriter w;
            w.put(std::uint64_t(a.mine.size() + kept));
            w.put(std::uint64_t(excluded.size()));
            for (const sph::ExcludedParticle& e : excluded)
            {
                w.put(e);
            }
            tail[0].swap(w.bytes());
        }
        lap.to(stats_.unpackSeconds);
        const std::unique_ptr<PendingExchange> y = comm_.startExchange(std::move(tail));
        receiveMigration(in, all, full, *x, false);
        for (int from = y->next(); from >= 0; from = y->next())
        {
            const std::vector<char>& m = y->received(from);
            if (!m.empty())
            {
                ByteReader r(m);
                readTail(in, r, from);
            }
        }
        stats_.exchangeSeconds += comm_.seconds() - beforeExchange;
        stats_.windowWorkSeconds +=
            (MPI_Wtime() - windowStart) - (comm_.seconds() - beforeExchange);
        stats_.interiorSum += double(interior);
        install(in, true, full ? noCells_ : notSendCells_, kept);
        stats_.ownedSum += double(ownedCount_);
        stats_.ghostSum += double(ghostCount_);
        stats_.commSeconds += comm_.seconds() - comm0;
        stats_.computeSeconds += (MPI_Wtime() - start) - (comm_.seconds() - comm0);
    }

    // The migration's incoming side: this rank's own share (beginIncoming, then the ids of its
    // owned particles), then each message of x as it arrives.  withTail: rank 0 reads the
    // counts and exclusions at the end of each message (otherwise they travel in an exchange of
    // their own, the overlapped corrector's "tail").
    void receiveMigration(Incoming& in, const sph::ParticleSet& all, bool full, PendingExchange& x,
                          bool withTail)
    {
        Lap lap;
        beginIncoming(all, full);
        markOwned(in, 0);
        lap.to(stats_.unpackSeconds);
        for (int from = x.next(); from >= 0; from = x.next())
        {
            lap = Lap{};
            absorb(in, x.received(from), from, true, withTail);
            lap.to(stats_.unpackSeconds);
        }
    }

    // Rank 0: a rank's count sent to owners and its exclusions.
    void readTail(Incoming& in, ByteReader& r, int from)
    {
        in.total += r.get<std::uint64_t>();
        const auto n = std::size_t(r.get<std::uint64_t>());
        in.excluded.resize(std::size_t(comm_.size()));
        for (std::size_t k = 0; k < n; ++k)
        {
            in.excluded[std::size_t(from)].push_back(r.get<sph::ExcludedParticle>());
        }
    }

    // Conservation through migration: every particle owned at the start of the step is sent
    // to exactly one owner (itself included), unless it was excluded, or stays on the backend
    // (a resident): the residents are those left, which the backend must keep (install checks).
    // Checked on each rank; the exchange delivers what was sent.
    std::size_t residentCount(const std::vector<sph::ExcludedParticle>& excluded,
                              const std::vector<std::size_t>& mine, bool full) const
    {
        const std::size_t gone = excluded.size() + mine.size();
        if (gone > ownedCount_ || (full && gone != ownedCount_))
        {
            throw std::logic_error(
                "parallel: rank " + std::to_string(comm_.rank()) + ": " +
                std::to_string(ownedCount_) + " particles - " + std::to_string(excluded.size()) +
                " excluded != " + std::to_string(mine.size()) + " sent to their owners");
        }
        return ownedCount_ - gone;
    }

    // After the step: the particles owned at its start, in the order of the next step's sort
    // (stable by the cell of the new positions: what the serial sort will do), tagged with
    // (cell, index within the cell), migrate to their new owners and are copied to the halos.
    //
    // Only the exchange zone leaves the backend: the particles in cells within H + 1 of another
    // box (the send zone of correctAndExchange), which holds every particle sent (those ending
    // within H of another box), every old ghost (they end within a cell of their owner's box)
    // and every cell a received particle lands in.  The others, the residents, stay on the
    // backend in their order; the new particles of the zone are appended in tag order
    // (Backend::keepCellsAndAppend).  A cell holds residents only or appended particles only, so
    // the next stable sort gives every cell the serial order.  When the decomposition has just
    // changed, every particle is exchanged (no residents).
    //
    // The messages travel while the rank prepares its own share of the next local set (the
    // particles it keeps and the ghosts it makes of its own particles), checks the movement and
    // unpacks the messages that have arrived (PendingExchange: sizes, then the messages, then
    // each as it arrives).  With overlap off, each part is waited for as soon as it is posted
    // (the measurement of what the overlap saves; the results are the same).
    void exchange(double start, double comm0, const std::vector<sph::ExcludedParticle>& excluded)
    {
        // Dynamic load balancing by the measured compute time since the last rebalance (up to
        // here: the force evaluations and integration).
        const bool full = balance(start, comm0);
        makeZones();
        Lap lap;
        sph::ParticleSet all;
        backend_->downloadCells(full ? allCells_ : sendCells_, all);
        lap.to(stats_.downloadSeconds);
        const Tags t = tagRows(all, [](std::uint32_t) { return true; });
        lap.to(stats_.tagSeconds);
        const std::vector<std::uint64_t>& tagOfRow = t.tagOfRow;
        const std::vector<std::size_t>& mine = t.mine;
        const std::size_t kept = residentCount(excluded, mine, full);

        std::vector<std::vector<std::size_t>> owned(std::size_t(comm_.size())),
            ghosts(std::size_t(comm_.size()));
        for (std::size_t i : mine)
        {
            route(i, t.cellOfRow[i], owned, ghosts);
        }
        // The messages to the other ranks; this rank's own share is not packed.
        const auto me = std::size_t(comm_.rank());
        std::vector<std::vector<char>> send(std::size_t(comm_.size()));
        for (std::size_t r = 0; r < send.size(); ++r)
        {
            if (r == me)
            {
                continue;
            }
            ByteWriter w;
            packRows(w, all, tagOfRow, owned[r]);
            packRows(w, all, tagOfRow, ghosts[r]);
            // Rank 0's message carries the exclusions and the count sent to owners (the
            // residents included): the global count and the exclusion report without another
            // collective.
            if (r == 0)
            {
                w.put(std::uint64_t(mine.size() + kept));
                w.put(std::uint64_t(excluded.size()));
                for (const sph::ExcludedParticle& e : excluded)
                {
                    w.put(e);
                }
            }
            send[r].swap(w.bytes());
        }
        lap.to(stats_.packSeconds);
        const double beforeExchange = comm_.seconds();
        const double windowStart = MPI_Wtime();
        const std::unique_ptr<PendingExchange> x = comm_.startExchange(std::move(send));
        if (!overlap_)
        {
            x->complete();
        }

        // While the sizes travel: the movement check, and this rank's own share.
        lap = Lap{};
        checkMovement(all, t, full);
        Incoming in;
        in.owned = selectRows(all, owned[me]);
        in.ownedTags = tagsOf(tagOfRow, owned[me]);
        in.ghosts = selectRows(all, ghosts[me]);
        in.ghostTags = tagsOf(tagOfRow, ghosts[me]);
        if (comm_.master())
        {
            in.total = mine.size() + kept;
            in.excluded.resize(std::size_t(comm_.size()));
            in.excluded[0] = excluded;
        }
        lap.to(stats_.unpackSeconds);
        x->post();

        // While the messages travel: the ids and start positions of the particles it keeps.
        receiveMigration(in, all, full, *x, true);
        stats_.exchangeSeconds += comm_.seconds() - beforeExchange;
        stats_.windowWorkSeconds +=
            (MPI_Wtime() - windowStart) - (comm_.seconds() - beforeExchange);
        install(in, true, full ? noCells_ : notSendCells_, kept);
        stats_.ownedSum += double(ownedCount_);
        stats_.ghostSum += double(ghostCount_);
        stats_.commSeconds += comm_.seconds() - comm0;
        stats_.computeSeconds += (MPI_Wtime() - start) - (comm_.seconds() - comm0);
    }

    static std::vector<std::uint64_t> tagsOf(const std::vector<std::uint64_t>& tagOfRow,
                                             const std::vector<std::size_t>& rows)
    {
        std::vector<std::uint64_t> tags(rows.size());
        for (std::size_t k = 0; k < rows.size(); ++k)
        {
            tags[k] = tagOfRow[rows[k]];
        }
        return tags;
    }

    static void packRows(ByteWriter& w, const sph::ParticleSet& ps,
                         const std::vector<std::uint64_t>& tagOfRow,
                         const std::vector<std::size_t>& rows)
    {
        packBlock(w, ps, rows, tagsOf(tagOfRow, rows));
    }

    // The halo assumes a particle moves less than half a cell along each axis per step.  The
    // start positions are those of the owned particles of the last exchange zone (within H + 1
    // of another box): a particle ending within H of another box (where the halo relies on
    // it) with none came from farther, more than half a cell (not known after a rebalance,
    // when the zone moved; the residents stay far from the other boxes and are not checked).
    void checkMovement(const sph::ParticleSet& all, const Tags& t, bool full) const
    {
        for (std::size_t i : t.mine)
        {
            const auto start = startPosition_.find(all.id[i]);
            if (start == startPosition_.end())
            {
                if (!full && nearCells_[t.keyOf[i]] != 0)
                {
                    movedTooFar(all.id[i]);
                }
                continue;
            }
            sph::Vec3<double> d = all.position[i] - start->second;
            // Across a periodic boundary the position jumps by the period.
            const auto unwrap = [](double& v, int periodic, int n, double size)
            {
                if (periodic != 0)
                {
                    const double length = double(n) * size;
                    v -= length * std::round(v / length);
                }
            };
            unwrap(d.x, grid_.periodicX, grid_.nx, grid_.cellSize.x);
            unwrap(d.y, grid_.periodicY, grid_.ny, grid_.cellSize.y);
            unwrap(d.z, grid_.periodicZ, grid_.nz, grid_.cellSize.z);
            if (std::fabs(d.x) > 0.5 * grid_.cellSize.x ||
                std::fabs(d.y) > 0.5 * grid_.cellSize.y || std::fabs(d.z) > 0.5 * grid_.cellSize.z)
            {
                movedTooFar(all.id[i]);
            }
        }
    }

    [[noreturn]] static void movedTooFar(std::uint32_t id)
    {
        std::ostringstream os;
        os << "parallel: particle " << id
           << " moved more than half a cell of the neighbour search in one step; the halo of "
              "the domain decomposition assumes less (lower the CFL number)";
        throw FatalError(os.str());
    }

    Communicator& comm_;
    sph::Parameters<double> params_;
    sph::Parameters<Real> p_;
    sph::CellGridView<Real> grid_;
    Decomposition decomposition_;
    std::vector<std::string> placement_; // rank 0: one line per rank
    bool overlap_ = true;
    bool interior_ = true; // correctAndExchange
    // Its zones by cell key (makeZones; made again when the decomposition changes).
    std::vector<std::uint8_t> sendCells_, notSendCells_, zoneCells_, restCells_, nearCells_;
    // The exchange zone (within H + 1 of another box: downloaded at the exchange), the
    // residents' cells (the others: never leave the backend), and all cells / none (a full
    // exchange, when the decomposition changed).
    std::vector<std::uint8_t> exchangeCells_, residentCells_, allCells_, noCells_;
    bool stepped_ = false; // an exchange installed the local set (gather downloads)
    bool zonesValid_ = false;
    std::unique_ptr<sph::Backend<Real>> backend_;
    std::vector<std::uint8_t> counted_; // by id: owned by this rank
    std::size_t ownedCount_ = 0, ghostCount_ = 0;
    std::uint64_t globalCount_ = 0;
    sph::ParticleSet lastOwned_;
    std::vector<std::uint64_t> lastOwnedTags_;
    std::unordered_set<std::uint32_t> lastExcludedIds_;
    std::unordered_map<std::uint32_t, sph::Vec3<double>> startPosition_; // owned, by id
    std::vector<sph::ExcludedParticle> excludedAtRoot_;
    bool hasPrevious_ = false;
    int balanceEvery_ = 0;
    double balanceTolerance_ = 0.1;
    double balanceSeconds_ = 0;
    RankStatistics stats_{};
};

template <class Real>
std::unique_ptr<DistributedEngine> makeOf(Communicator& comm, const InitHeader& h,
                                          const EngineSetup* setup,
                                          std::vector<std::string> placement)
{
    sph::Parameters<Real> p = sph::convertParameters<Real>(h.params);
    sph::finaliseParameters(p);
    const sph::CellGridView<Real> grid = sph::makeCellGrid(p);
    // Rank 0 decomposes (hierarchical: from the particles) and broadcasts the boxes.
    std::vector<char> bytes;
    if (setup != nullptr)
    {
        std::vector<std::array<int, 3>> cells;
        if (setup->decomposition.method == DecompositionMethod::Hierarchical)
        {
            cells.reserve(setup->particles.size());
            for (const sph::Vec3<double>& x : setup->particles.position)
            {
                cells.push_back(clampedCellOf(x, grid));
            }
        }
        // mDBC: the farthest ghost node from its wall, in cells (the halo widens by twice it).
        int ghostCells = 0;
        if (p.boundary == sph::BoundaryModel::Mdbc)
        {
            const sph::ParticleSet& ps = setup->particles;
            for (std::size_t i = 0; i < ps.size(); ++i)
            {
                const sph::Vec3<double>& go = ps.ghostOffset[i];
                const double offset =
                    std::max({std::fabs(go.x) / grid.cellSize.x, std::fabs(go.y) / grid.cellSize.y,
                              std::fabs(go.z) / grid.cellSize.z});
                ghostCells = std::max(ghostCells, int(std::ceil(offset)));
            }
        }
        std::vector<int> data;
        try
        {
            const Decomposition d(
                setup->decomposition, {grid.nx, grid.ny, grid.nz}, cells,
                {grid.periodicX, grid.periodicY, grid.periodicZ},
                haloCellsFor(grid.range, p.boundary == sph::BoundaryModel::Mdbc, ghostCells));
            data = d.serialize();
        }
        catch (...)
        {
            comm.broadcast(bytes); // empty: the other ranks give up too
            throw;
        }
        bytes.resize(data.size() * sizeof(int));
        std::memcpy(bytes.data(), data.data(), bytes.size());
    }
    comm.broadcast(bytes);
    std::vector<int> data(bytes.size() / sizeof(int));
    std::memcpy(data.data(), bytes.data(), bytes.size());
    if (data.empty())
    {
        return nullptr; // rank 0 failed to decompose
    }
    return std::make_unique<EngineImpl<Real>>(comm, h, setup, Decomposition::deserialize(data),
                                              grid, p, std::move(placement));
}

} // namespace

std::unique_ptr<DistributedEngine> makeDistributedEngine(Communicator& comm,
                                                         const EngineSetup* setup)
{
    InitHeader h;
    if (setup != nullptr)
    {
        h.ok = 1;
        h.doublePrecision = setup->doublePrecision ? 1 : 0;
        h.balanceEvery = setup->balanceEvery;
        h.balanceTolerance = setup->balanceTolerance;
        h.cuda = setup->backend == "cuda" ? 1 : 0;
        h.overlap = setup->overlapExchange ? 1 : 0;
        h.interior = setup->overlapInterior ? 1 : 0;
        h.params = setup->params;
        std::uint32_t maxId = 0;
        for (std::uint32_t id : setup->particles.id)
        {
            maxId = std::max(maxId, id);
        }
        h.idLimit = setup->particles.size() > 0 ? maxId + 1 : 0;
    }
    comm.broadcastValue(h);
    if (h.ok == 0)
    {
        return nullptr;
    }
    // Each rank takes its device (cuda: its GPU, before the backend is made) and says where it
    // runs; a rank that cannot stops all of them, with every rank's reason at rank 0.
    std::vector<std::string> placement;
    if (!placeRanks(comm, h.cuda != 0, placement))
    {
        return nullptr;
    }
    return h.doublePrecision != 0 ? makeOf<double>(comm, h, setup, std::move(placement))
                                  : makeOf<float>(comm, h, setup, std::move(placement));
}

} // namespace scour::parallel
