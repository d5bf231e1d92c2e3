#include "backends/cpu/CpuBackend.H"

#include "backends/CellSelection.H"

#include "backends/OptionalState.H"
#include "backends/PositionTransfer.H"

#include "boundaries/ModifiedDynamicBoundary.H"
#include "integration/IntegrateParticle.H"
#include "interaction/ComputeInteraction.H"
#include "interaction/LiquidOnlySearch.H"
#include "interaction/ParticleEquationOfState.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace scour::sph
{

namespace
{

// Below this many particles the loops run on one thread: a step then takes well under a
// millisecond, less than what OpenMP's barriers cost on a loaded machine.
constexpr unsigned minParallelParticles = 4096;

// Particles per chunk of the dynamically scheduled interaction loop: pruned walls cost a few
// candidates, fluid particles about a thousand, and the sorted order groups them by cell, so
// static halves can differ by a factor of two; 256-particle chunks keep the scheduling cost
// (one atomic per chunk) far below a chunk's work.
constexpr int interactionChunk = 256;

// computeInteraction over particles [begin, end), compiled with everything it calls inlined
// (flatten): the neighbour walk and the force loop's lambda then live in one function, so the
// sums the lambda accumulates stay in registers instead of being read and written through the
// closure at every pair (GCC does not inline that lambda on its own: it is too large).
// DBC walls (computeInteraction skips wall-wall pairs, so a wall's sums run over fluid only),
// when wallTable (wall pruning or the wall split): with no fluid in its search block
// (fluidNear non-null and fluidNear[cell] == 0) a wall gets the grid "own" (range 0: its own
// cell, which holds no fluid either); otherwise the grid "walls", whose cell table leaves out the
// cells that hold no fluid (with the wall split: ends every cell at its last fluid particle).
// Either way only wall-wall candidates are dropped, so the walls' outputs are bit-identical to
// the full search.
// active non-null (restrictToCells): only the particles of the marked cells.
// nonLiquidNear non-null (the lean multiphase path, CpuBackend::setLiquidSplit): a particle whose
// search block holds no fluid of another phase than the liquid (nonLiquidNear[cell] == 0) takes
// computeInteraction's LiquidOnly variant: the same results without the sediment's terms.
template <bool Multiphase, bool Lean, class Real>
[[gnu::flatten]] void interactionRange(int begin, int end, const ParticleView<Real>& v,
                                       const CellGridView<Real>& g, const CellGridView<Real>& walls,
                                       const CellGridView<Real>& own, bool wallTable,
                                       const std::uint8_t* fluidNear, const std::uint8_t* active,
                                       const std::uint8_t* nonLiquidNear, const Parameters<Real>& p)
{
    for (int i = begin; i < end; ++i)
    {
        if (active != nullptr && active[v.cellKey[i]] == 0)
        {
            continue;
        }
        const CellGridView<Real>* gi = &g;
        if (wallTable && !isFluid(v.type[i]))
        {
            gi = fluidNear == nullptr || fluidNear[v.cellKey[i]] != 0 ? &walls : &own;
        }
        // The neighbours' pressures and sound speeds from particleEosRange (the same values as
        // the EOS at every pair: ParticleEquationOfState.H); the liquid-only variant where the
        // block holds only liquid.
        if constexpr (Multiphase && Lean)
        {
            if (nonLiquidNear != nullptr && nonLiquidNear[v.cellKey[i]] == 0)
            {
                computeInteraction<true, true, false, false, false, true, true>(unsigned(i), v, *gi,
                                                                                p);
                continue;
            }
        }
        computeInteraction<Multiphase, Lean, false, false, false, true>(unsigned(i), v, *gi, p);
    }
}

// computeParticleEos over [begin, end): every particle's pressure and sound speed for the
// evaluation that follows.
template <bool Multiphase, bool Lean, class Real>
void particleEosRange(int begin, int end, const ParticleView<Real>& v, const Parameters<Real>& p)
{
    for (int i = begin; i < end; ++i)
    {
        computeParticleEos<Multiphase, Lean>(unsigned(i), v, p);
    }
}

// computeMdbcDensity over [begin, end), flattened as interactionRange.
template <class Real>
[[gnu::flatten]] void mdbcDensityRange(int begin, int end, const ParticleView<Real>& v,
                                       const CellGridView<Real>& g, const Parameters<Real>& p)
{
    for (int i = begin; i < end; ++i)
    {
        computeMdbcDensity(unsigned(i), v, g, p);
    }
}

// The pairs computeInteraction evaluates for particles [begin, end) (wall-wall excluded), over
// the same grids as interactionRange (the pruned candidates are wall-wall pairs, so the count
// does not depend on the pruning; the time of this walk is that of the interaction's walk).
template <class Real>
[[gnu::flatten]] unsigned long long
pairsOfRange(int begin, int end, const ParticleView<Real>& v, const CellGridView<Real>& g,
             const CellGridView<Real>& walls, const CellGridView<Real>& own, bool wallTable,
             const std::uint8_t* fluidNear, Real support2)
{
    unsigned long long pairs = 0;
    for (int i = begin; i < end; ++i)
    {
        const unsigned self = unsigned(i);
        const bool fluidI = isFluid(v.type[self]);
        const CellGridView<Real>* gi = &g;
        if (wallTable && !fluidI)
        {
            gi = fluidNear == nullptr || fluidNear[v.cellKey[i]] != 0 ? &walls : &own;
        }
        forEachNeighbour(self, v, *gi, support2,
                         [&](unsigned j, const Vec3<Real>&, Real)
                         {
                             if (j != self && (fluidI || isFluid(v.type[j])))
                             {
                                 ++pairs;
                             }
                         });
    }
    return pairs;
}

// Adds the wall-clock time from construction to destruction to *total when on.
class PhaseTimer
{
public:
    PhaseTimer(bool on, double& total) : on_(on), total_(total)
    {
        if (on_)
        {
            start_ = std::chrono::steady_clock::now();
        }
    }
    ~PhaseTimer()
    {
        if (on_)
        {
            total_ +=
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
                    .count();
        }
    }
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;

private:
    bool on_;
    double& total_;
    std::chrono::steady_clock::time_point start_{};
};

// One axis of the search-block dilation: out[c] = 1 when in[c'] is set for some cell c' within
// range cells of c along the axis (n cells, stride between neighbours), wrapped when periodic and
// cut at the ends otherwise, exactly as forEachSearchCell walks.  The block is the product of its
// three axis ranges, so three passes give "some cell of the search block of c holds fluid".
void dilateAxis(const std::uint8_t* in, std::uint8_t* out, std::uint32_t numCells, int n,
                std::uint32_t stride, int range, bool periodic)
{
    const long long cells = (long long)numCells;
#pragma omp parallel for schedule(static) if (numCells >= minParallelParticles)
    for (long long c = 0; c < cells; ++c)
    {
        const int k = int((std::uint32_t(c) / stride) % std::uint32_t(n));
        const long long base = c - (long long)k * (long long)stride;
        std::uint8_t any = 0;
        for (int d = -range; d <= range && any == 0; ++d)
        {
            int kk = k + d;
            if (periodic)
            {
                kk = (kk + n) % n;
            }
            else if (kk < 0 || kk >= n)
            {
                continue;
            }
            any = in[base + (long long)kk * (long long)stride];
        }
        out[c] = any;
    }
}

} // namespace

template <class Real> void CpuBackend<Real>::State::resize(std::size_t n)
{
    pos0.resize(n);
    relPosMass.resize(n);
    velRho.resize(n);
    velRho0.resize(n);
    type.resize(n);
    id.resize(n);
    ghostOffset.resize(n);
    stress.resize(n);
    porePressure.resize(n);
    viscosity.resize(n);
    exclusion.resize(n);
}

template <class Real> ParticleView<Real> CpuBackend<Real>::view(State& s)
{
    ParticleView<Real> v;
    v.n = n_;
    v.pos0 = params_.integrator == TimeIntegrator::Symplectic ? s.pos0.data() : nullptr;
    v.relPosMass = s.relPosMass.data();
    v.velRho = s.velRho.data();
    v.velRho0 = s.velRho0.data();
    v.type = s.type.data();
    v.id = s.id.data();
    v.ghostOffset = s.ghostOffset.data();
    v.stress = s.stress.data();
    v.porePressure = s.porePressure.data();
    v.viscosity = s.viscosity.data();
    v.exclusion = s.exclusion.data();
    v.cellKey = cellKey_.data();
    v.accDrho = accDrho_.data();
    v.shiftDivr = shiftDivr_.empty() ? nullptr : shiftDivr_.data(); // shifting only
    v.strain = strain_.data();
    v.viscDt = viscDt_.data();
    v.sediment = sediment_.data();
    v.yielded = yielded_.data();
    v.pressureSound = pressureSound_.data(); // sized by computeInteraction
    return v;
}

template <class Real> CellGridView<Real> CpuBackend<Real>::grid() const
{
    CellGridView<Real> g = grid_;
    g.cellBegin = cellBegin_.data();
    g.cellEnd = cellEnd_.data();
    return g;
}

template <class Real>
void CpuBackend<Real>::setParameters(const Parameters<Real>& params, const CellGridView<Real>& grid)
{
    params_ = params;
    grid_ = grid;
    activeCells_.clear();
    currentKeyValid_ = false;
    cellBegin_.assign(grid_.numCells, 0);
    cellEnd_.assign(grid_.numCells, 0);
    cellCount_.assign(2 * std::size_t(grid_.numCells) + 1, 0); // room for the split's keys
    fluidCell_.assign(grid_.numCells, 0);
    cellEndWalls_.assign(grid_.numCells, 0);
    splitSorted_ = false; // the tables of the new grid are built by the next sort
    fluidNear_.assign(grid_.numCells, 0);
    fluidNearTmp_.assign(grid_.numCells, 0);
    nonLiquidNear_.clear(); // (markNonLiquidNear at the next sort)
    // The shifting gradient and div(r) only when shifting is on (as the CUDA backend).
    if (params_.shifting == ShiftingModel::None)
    {
        shiftDivr_ = {};
    }
    else if (shiftDivr_.size() != state_.velRho.size())
    {
        shiftDivr_.assign(state_.velRho.size(), Real4<Real>{0, 0, 0, 0});
    }
}

template <class Real> void CpuBackend<Real>::uploadParticles(const ParticleSet& ps)
{
    currentKeyValid_ = false;
    const std::size_t n = ps.size();
    n_ = unsigned(n);
    activeCells_.clear();
    state_.resize(n);
    other_.resize(n);
    cellKey_.assign(n, 0);
    sortedKey_.assign(n, 0);
    order_.assign(n, 0);
    accDrho_.assign(n, Real4<Real>{0, 0, 0, 0});
    if (params_.shifting != ShiftingModel::None)
    {
        shiftDivr_.assign(n, Real4<Real>{0, 0, 0, 0});
    }
    else
    {
        shiftDivr_ = {};
    }
    strain_.assign(n, zeroSymTensor<Real>());
    viscDt_.assign(n, Real(0));
    sediment_.assign(n, Real4<Real>{0, 0, 0, 0});
    yielded_.assign(n, 0);
    writeRows(0, ps, planeY_, false);
    fixedWalls_.capture(ps);
}

template <class Real>
void CpuBackend<Real>::writeRows(std::size_t at, const ParticleSet& ps, double& planeY,
                                 bool outputs)
{
    const std::size_t n = ps.size();
    const bool hasPrevious = ps.previousVelocity.size() == n && ps.previousDensity.size() == n;
    const bool hasStress = ps.stress.size() == n;
    const bool hasPore = ps.porePressure.size() == n;
    const bool hasViscosity = ps.apparentViscosity.size() == n;
    const bool hasOutputs = outputs && ps.skeletonPressure.size() == n &&
                            ps.volumeFraction.size() == n && ps.strainRate.size() == n &&
                            ps.yielded.size() == n && hasViscosity;
    std::vector<Real4<Real>> relPosMass;
    const std::vector<std::uint32_t> keys = splitPositions(ps, grid_, relPosMass, planeY);
    const auto count = (long long)n;
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (long long k = 0; k < count; ++k)
    {
        const auto j = std::size_t(k);
        const std::size_t i = at + j;
        cellKey_[i] = keys[j];
        state_.relPosMass[i] = relPosMass[j];
        state_.pos0[i] = state_.relPosMass[i].xyz();
        const Vec3<double>& u = ps.velocity[j];
        state_.velRho[i] = {Real(u.x), Real(u.y), Real(u.z), Real(ps.density[j])};
        if (hasPrevious)
        {
            const Vec3<double>& u0 = ps.previousVelocity[j];
            state_.velRho0[i] = {Real(u0.x), Real(u0.y), Real(u0.z), Real(ps.previousDensity[j])};
        }
        else
        {
            state_.velRho0[i] = state_.velRho[i];
        }
        state_.relPosMass[i].w = Real(ps.mass[j]);
        state_.type[i] = ps.type[j];
        state_.id[i] = ps.id[j];
        const Vec3<double>& go = ps.ghostOffset[j];
        state_.ghostOffset[i] = {Real(go.x), Real(go.y), Real(go.z)};
        state_.stress[i] = hasStress ? convertSymTensor<Real>(ps.stress[j]) : zeroSymTensor<Real>();
        state_.porePressure[i] = hasPore ? Real(ps.porePressure[j]) : Real(0);
        state_.viscosity[i] = hasViscosity ? Real(ps.apparentViscosity[j]) : Real(0);
        state_.exclusion[i] = 0;
        if (hasOutputs)
        {
            sediment_[i] = {Real(ps.skeletonPressure[j]), Real(ps.apparentViscosity[j]),
                            Real(ps.volumeFraction[j]), Real(ps.strainRate[j])};
            yielded_[i] = ps.yielded[j];
        }
        else if (outputs)
        {
            sediment_[i] = Real4<Real>{0, 0, 0, 0};
            yielded_[i] = 0;
        }
    }
}

template <class Real>
std::vector<unsigned> CpuBackend<Real>::rowsInCells(const std::vector<std::uint8_t>& cells) const
{
    if (cells.size() != grid_.numCells)
    {
        throw std::invalid_argument("sph: a cell selection of " + std::to_string(cells.size()) +
                                    " flags for a grid of " + std::to_string(grid_.numCells) +
                                    " cells");
    }
    // The current cells, computed once for the selections between two changes of the state.
    if (!currentKeyValid_)
    {
        const ParticleView<Real> v = view();
        const CellGridView<Real> g = grid();
        currentKey_.resize(n_);
        const auto count = (long long)n_;
#pragma omp parallel for schedule(static) if (n_ >= minParallelParticles)
        for (long long k = 0; k < count; ++k)
        {
            currentKey_[std::size_t(k)] = currentCellKey(unsigned(k), v, g);
        }
        currentKeyValid_ = true;
    }
    std::vector<unsigned> rows;
    const std::uint32_t numCells = grid_.numCells;
    for (unsigned i = 0; i < n_; ++i)
    {
        const std::uint32_t k = currentKey_[i];
        if (k < numCells && cells[k] != 0)
        {
            rows.push_back(i);
        }
    }
    return rows;
}

template <class Real> void CpuBackend<Real>::downloadParticles(ParticleSet& ps) const
{
    ps.resize(n_);
    const auto count = (long long)n_;
#pragma omp parallel for schedule(static) if (n_ >= minParallelParticles)
    for (long long k = 0; k < count; ++k)
    {
        const auto i = std::size_t(k);
        ps.position[i] =
            fixedWalls_.position(state_.id[i], state_.type[i],
                                 globalPosition(cellKey_[i], state_.relPosMass[i], grid_, planeY_));
        const Real4<Real>& vr = state_.velRho[i];
        ps.velocity[i] = {double(vr.x), double(vr.y), double(vr.z)};
        ps.density[i] = double(vr.w);
        ps.mass[i] = double(state_.relPosMass[i].w);
        ps.type[i] = state_.type[i];
        ps.id[i] = state_.id[i];
        const Vec3<Real>& go = state_.ghostOffset[i];
        ps.ghostOffset[i] = {double(go.x), double(go.y), double(go.z)};
    }
    fillOptionalState(ps, params_, n_, state_.velRho0.data(), state_.stress.data(),
                      state_.porePressure.data(), sediment_.data(), yielded_.data());
}

template <class Real>
void CpuBackend<Real>::downloadCells(const std::vector<std::uint8_t>& cells, ParticleSet& ps) const
{
    const std::vector<unsigned> rows = rowsInCells(cells);
    const std::size_t m = rows.size();
    ps.resize(m);
    std::vector<Real4<Real>> velRho0(m), sediment(m);
    std::vector<SymTensor<Real>> stress(m);
    std::vector<Real> pore(m);
    std::vector<std::uint8_t> yielded(m);
    for (std::size_t k = 0; k < m; ++k)
    {
        const unsigned i = rows[k];
        ps.position[k] =
            fixedWalls_.position(state_.id[i], state_.type[i],
                                 globalPosition(cellKey_[i], state_.relPosMass[i], grid_, planeY_));
        const Real4<Real>& vr = state_.velRho[i];
        ps.velocity[k] = {double(vr.x), double(vr.y), double(vr.z)};
        ps.density[k] = double(vr.w);
        ps.mass[k] = double(state_.relPosMass[i].w);
        ps.type[k] = state_.type[i];
        ps.id[k] = state_.id[i];
        const Vec3<Real>& go = state_.ghostOffset[i];
        ps.ghostOffset[k] = {double(go.x), double(go.y), double(go.z)};
        velRho0[k] = state_.velRho0[i];
        stress[k] = state_.stress[i];
        pore[k] = state_.porePressure[i];
        sediment[k] = sediment_[i];
        yielded[k] = yielded_[i];
    }
    fillOptionalState(ps, params_, unsigned(m), velRho0.data(), stress.data(), pore.data(),
                      sediment.data(), yielded.data());
}

template <class Real>
void CpuBackend<Real>::keepCellsAndAppend(const std::vector<std::uint8_t>& cells,
                                          const ParticleSet& ps)
{
    const std::vector<unsigned> rows = rowsInCells(cells);
    const std::size_t kept = rows.size(), n = kept + ps.size();
    // The kept particles compacted in place (row d <= rows[d], in increasing order: nothing is
    // overwritten before it is read), then the new ones after them.
    const ParticleView<Real> v = view();
    for (std::size_t d = 0; d < kept; ++d)
    {
        const unsigned i = rows[d];
        if (i != d)
        {
            copyParticle(v, unsigned(d), v, i);
            cellKey_[d] = cellKey_[i];
            sediment_[d] = sediment_[i];
            yielded_[d] = yielded_[i];
        }
    }
    currentKeyValid_ = false;
    state_.resize(n);
    other_.resize(n);
    cellKey_.resize(n);
    sortedKey_.resize(n);
    order_.resize(n);
    accDrho_.resize(n);
    if (params_.shifting != ShiftingModel::None)
    {
        shiftDivr_.resize(n);
    }
    strain_.resize(n, zeroSymTensor<Real>());
    viscDt_.resize(n);
    sediment_.resize(n);
    yielded_.resize(n);
    n_ = unsigned(n);
    activeCells_.clear();
    double planeY = planeY_;
    writeRows(kept, ps, planeY, true);
    if (grid_.dimension == 2 && kept > 0 && ps.size() > 0 && !(planeY == planeY_))
    {
        throw std::invalid_argument(
            "sph: particles appended to a 2-D run at y = " + std::to_string(planeY) +
            ", not in the plane y = " + std::to_string(planeY_) + " of the others");
    }
    if (kept == 0 && ps.size() > 0)
    {
        planeY_ = planeY;
    }
    fixedWalls_.add(ps);
}

template <class Real> void CpuBackend<Real>::sortParticles()
{
    const PhaseTimer timer(profiling_, profile_.neighbourMs);
    ++profile_.sorts;
    currentKeyValid_ = false;
    const unsigned n = n_;
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        computeCellKey(i, v, g);
    }
    // Stable counting sort over the keys 0..numCells (numCells: excluded, sorted last); with the
    // wall split over (cell, wall), wallSplitSortKey's 0..2 numCells (the CUDA backend's keys).
    const bool split = wallSplit();
    const std::uint32_t* type = state_.type.data();
    const std::uint32_t numKeys = split ? 2 * grid_.numCells + 1 : grid_.numCells + 1;
    const auto sortKey = [&](unsigned i)
    { return split ? wallSplitSortKey(cellKey_[i], type[i], grid_.numCells) : cellKey_[i]; };
    std::fill(cellCount_.begin(), cellCount_.begin() + numKeys, 0u);
    for (unsigned i = 0; i < n; ++i)
    {
        ++cellCount_[sortKey(i)];
    }
    std::uint32_t sum = 0;
    for (std::uint32_t k = 0; k < numKeys; ++k)
    {
        const std::uint32_t c = cellCount_[k];
        cellCount_[k] = sum;
        sum += c;
    }
    for (unsigned i = 0; i < n; ++i)
    {
        const std::uint32_t slot = cellCount_[sortKey(i)]++;
        order_[slot] = i;
        sortedKey_[slot] = cellKey_[i];
    }
    const ParticleView<Real> dst = view(other_);
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned d = 0; d < n; ++d)
    {
        copyParticle(dst, d, v, order_[d]);
    }
    std::swap(state_, other_);
    std::copy(sortedKey_.begin(), sortedKey_.begin() + n, cellKey_.begin());
    unsigned active = n;
    while (active > 0 && cellKey_[active - 1] >= grid_.numCells)
    {
        --active;
    }
    n_ = active;

    std::fill(cellBegin_.begin(), cellBegin_.end(), 0u);
    std::fill(cellEnd_.begin(), cellEnd_.end(), 0u);
    std::uint32_t* begin = cellBegin_.data();
    std::uint32_t* end = cellEnd_.data();
    const std::uint32_t* keys = cellKey_.data();
    const std::uint32_t numCells = grid_.numCells;
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < active; ++i)
    {
        markCellRange(i, keys, active, numCells, begin, end);
    }
    splitSorted_ = split;
    if (wallsWalkTheirTable())
    {
        markFluidNear();
    }
    if (liquidSplit())
    {
        markNonLiquidNear();
    }
}

template <class Real> bool CpuBackend<Real>::liquidSplitByDefault()
{
    const char* env = std::getenv("SCOUR_CPU_LIQUID_SPLIT");
    return env == nullptr || std::atoi(env) != 0;
}

template <class Real> bool CpuBackend<Real>::liquidSplit() const
{
    return liquidSplit_ && leanAllowed_ && params_.multiphase != 0 && leanPathApplies(params_);
}

template <class Real> void CpuBackend<Real>::markNonLiquidNear()
{
    const std::uint32_t numCells = grid_.numCells;
    nonLiquidCell_.resize(numCells);
    nonLiquidNear_.resize(numCells);
    fluidNearTmp_.resize(numCells);
    const long long cells = (long long)numCells;
    const std::uint32_t* type = state_.type.data();
    const std::uint32_t* begin = cellBegin_.data();
    const std::uint32_t* end = cellEnd_.data();
    std::uint8_t* flag = nonLiquidCell_.data();
    const int liquid = params_.liquidPhase;
#pragma omp parallel for schedule(static) if (numCells >= minParallelParticles)
    for (long long c = 0; c < cells; ++c)
    {
        std::uint8_t any = 0;
        for (std::uint32_t j = begin[c]; j < end[c] && any == 0; ++j)
        {
            any = nonLiquidFluid(type[j], liquid) ? 1 : 0;
        }
        flag[c] = any;
    }
    dilateOverSearchBlock(flag, nonLiquidNear_.data(), fluidNearTmp_.data());
}

template <class Real>
void CpuBackend<Real>::dilateOverSearchBlock(const std::uint8_t* in, std::uint8_t* out,
                                             std::uint8_t* tmp) const
{
    // Along x into out, along y (3-D) and z through tmp: the block of forEachSearchCell.
    const CellGridView<Real>& g = grid_;
    const std::uint32_t numCells = g.numCells;
    const std::uint32_t nx = std::uint32_t(g.nx), nxy = nx * std::uint32_t(g.ny);
    dilateAxis(in, out, numCells, g.nx, 1, g.range, g.periodicX != 0);
    if (g.dimension == 3)
    {
        dilateAxis(out, tmp, numCells, g.ny, nx, g.range, g.periodicY != 0);
        std::copy(tmp, tmp + numCells, out);
    }
    dilateAxis(out, tmp, numCells, g.nz, nxy, g.range, g.periodicZ != 0);
    std::copy(tmp, tmp + numCells, out);
}

template <class Real> bool CpuBackend<Real>::wallSplitByDefault()
{
    const char* env = std::getenv("SCOUR_CPU_WALL_SPLIT");
    return env == nullptr || std::atoi(env) != 0;
}

template <class Real> bool CpuBackend<Real>::wallSplit() const
{
    return wallSplit_ && wallSplitFits(grid_.numCells);
}

template <class Real> bool CpuBackend<Real>::wallsWalkTheirTable() const
{
    return params_.boundary == BoundaryModel::Dbc && (pruneWalls_ || splitSorted_);
}

template <class Real> void CpuBackend<Real>::markFluidNear()
{
    const std::uint32_t numCells = grid_.numCells;
    const long long cells = (long long)numCells;
    const std::uint32_t* type = state_.type.data();
    const std::uint32_t* begin = cellBegin_.data();
    const std::uint32_t* end = cellEnd_.data();
    std::uint8_t* fluid = fluidCell_.data();
    std::uint32_t* endWalls = cellEndWalls_.data();
    const bool split = splitSorted_;
#pragma omp parallel for schedule(static) if (numCells >= minParallelParticles)
    for (long long c = 0; c < cells; ++c)
    {
        // With the split the cell's fluid is [begin, its first wall): the wall walk's table
        // ends there (markFluidEnd's value); otherwise cells without fluid are empty.
        std::uint32_t j = begin[c];
        if (split)
        {
            while (j < end[c] && isFluid(type[j]))
            {
                ++j;
            }
            fluid[c] = j > begin[c] ? 1 : 0;
            endWalls[c] = j;
            continue;
        }
        std::uint8_t any = 0;
        for (; j < end[c] && any == 0; ++j)
        {
            any = isFluid(type[j]) ? 1 : 0;
        }
        fluid[c] = any;
        endWalls[c] = any != 0 ? end[c] : begin[c];
    }
    dilateOverSearchBlock(fluid, fluidNear_.data(), fluidNearTmp_.data());
}

template <class Real> void CpuBackend<Real>::computeBoundaryDensity()
{
    if (params_.boundary != BoundaryModel::Mdbc)
    {
        return;
    }
    const PhaseTimer timer(profiling_, profile_.interactionMs);
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
    const int count = int(n);
    const int chunks = (count + interactionChunk - 1) / interactionChunk;
#pragma omp parallel for schedule(dynamic, 1) if (n >= minParallelParticles)
    for (int c = 0; c < chunks; ++c)
    {
        const int begin = c * interactionChunk;
        mdbcDensityRange(begin, std::min(count, begin + interactionChunk), v, g, p);
    }
}

template <class Real> void CpuBackend<Real>::computeInteraction()
{
    const PhaseTimer timer(profiling_, profile_.interactionMs);
    ++profile_.interactions;
    if (pressureSound_.size() < n_)
    {
        pressureSound_.resize(n_);
    }
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
    CellGridView<Real> own = g;
    own.range = 0;
    CellGridView<Real> walls = g;
    walls.cellEnd = cellEndWalls_.data();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
    const bool wallTable = wallsWalkTheirTable();
    const std::uint8_t* fluidNear =
        pruneWalls_ && p.boundary == BoundaryModel::Dbc ? fluidNear_.data() : nullptr;
    const int count = int(n);
    const int chunks = (count + interactionChunk - 1) / interactionChunk;
    const bool lean = leanAllowed_ && leanPathApplies(p);
    const std::uint8_t* active = activeCells_.empty() ? nullptr : activeCells_.data();
    // The liquid-only flags of the last sort (markNonLiquidNear; a sort precedes every evaluation).
    const std::uint8_t* nonLiquidNear =
        liquidSplit() && nonLiquidNear_.size() == grid_.numCells ? nonLiquidNear_.data() : nullptr;
    // Every particle's pressure and sound speed first (all of them, restricted or not: the
    // active particles' neighbours may lie outside the active cells), then the force loop.
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (int c = 0; c < chunks; ++c)
    {
        const int begin = c * interactionChunk;
        const int end = std::min(count, begin + interactionChunk);
        if (p.multiphase && lean)
        {
            particleEosRange<true, true>(begin, end, v, p);
        }
        else if (p.multiphase)
        {
            particleEosRange<true, false>(begin, end, v, p);
        }
        else
        {
            particleEosRange<false, false>(begin, end, v, p);
        }
    }
#pragma omp parallel for schedule(dynamic, 1) if (n >= minParallelParticles)
    for (int c = 0; c < chunks; ++c)
    {
        const int begin = c * interactionChunk;
        const int end = std::min(count, begin + interactionChunk);
        if (p.multiphase && lean)
        {
            interactionRange<true, true>(begin, end, v, g, walls, own, wallTable, fluidNear, active,
                                         nonLiquidNear, p);
        }
        else if (p.multiphase)
        {
            interactionRange<true, false>(begin, end, v, g, walls, own, wallTable, fluidNear,
                                          active, nullptr, p);
        }
        else if (lean)
        {
            interactionRange<false, true>(begin, end, v, g, walls, own, wallTable, fluidNear,
                                          active, nullptr, p);
        }
        else
        {
            interactionRange<false, false>(begin, end, v, g, walls, own, wallTable, fluidNear,
                                           active, nullptr, p);
        }
    }
}

template <class Real> std::uint64_t CpuBackend<Real>::countPairs() const
{
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
    CellGridView<Real> own = g;
    own.range = 0;
    CellGridView<Real> walls = g;
    walls.cellEnd = cellEndWalls_.data();
    const bool wallTable = wallsWalkTheirTable();
    const std::uint8_t* fluidNear =
        pruneWalls_ && params_.boundary == BoundaryModel::Dbc ? fluidNear_.data() : nullptr;
    const Real support2 = params_.support * params_.support;
    const int count = int(n_);
    const int chunks = (count + interactionChunk - 1) / interactionChunk;
    unsigned long long total = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : total)
    for (int c = 0; c < chunks; ++c)
    {
        const int begin = c * interactionChunk;
        total += pairsOfRange(begin, std::min(count, begin + interactionChunk), v, g, walls, own,
                              wallTable, fluidNear, support2);
    }
    return std::uint64_t(total);
}

template <class Real> void CpuBackend<Real>::updateSpsStress()
{
    if (params_.viscosity != ViscosityModel::LaminarSps)
    {
        return;
    }
    const PhaseTimer timer(profiling_, profile_.interactionMs);
    const ParticleView<Real> v = view();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
    const std::uint8_t* active = activeCells_.empty() ? nullptr : activeCells_.data();
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        if (active == nullptr || active[v.cellKey[i]] != 0)
        {
            scour::sph::updateSpsStress(i, v, p);
        }
    }
}

template <class Real> void CpuBackend<Real>::updateSedimentState()
{
    if (!params_.multiphase)
    {
        return;
    }
    const PhaseTimer timer(profiling_, profile_.interactionMs);
    const ParticleView<Real> v = view();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
    const std::uint8_t* active = activeCells_.empty() ? nullptr : activeCells_.data();
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        if (active == nullptr || active[v.cellKey[i]] != 0)
        {
            scour::sph::updateSedimentState(i, v, p);
        }
    }
}

template <class Real> StepReductions<Real> CpuBackend<Real>::reduce() const
{
    const PhaseTimer timer(profiling_, profile_.updateMs);
    const ParticleView<Real> v = view();
    const Parameters<Real> p = params_;
    StepReductions<Real> total;
    const unsigned n = n_;
#pragma omp parallel if (n >= minParallelParticles)
    {
        StepReductions<Real> local;
#pragma omp for schedule(static) nowait
        for (unsigned i = 0; i < n; ++i)
        {
            local = combineReductions(local, reductionTerms(i, v, p));
        }
#pragma omp critical
        total = combineReductions(total, local);
    }
    return total;
}

template <class Real>
StepReductions<Real> CpuBackend<Real>::reduceCounted(const std::vector<std::uint8_t>& counted) const
{
    const PhaseTimer timer(profiling_, profile_.updateMs);
    const ParticleView<Real> v = view();
    const Parameters<Real> p = params_;
    StepReductions<Real> total;
    const unsigned n = n_;
    const std::size_t marks = counted.size();
    const std::uint8_t* mark = counted.data();
#pragma omp parallel if (n >= minParallelParticles)
    {
        StepReductions<Real> local;
#pragma omp for schedule(static) nowait
        for (unsigned i = 0; i < n; ++i)
        {
            const std::uint32_t id = v.id[i];
            if (id < marks && mark[id] != 0)
            {
                local = combineReductions(local, reductionTerms(i, v, p));
            }
        }
#pragma omp critical
        total = combineReductions(total, local);
    }
    return total;
}

template <class Real> void CpuBackend<Real>::integrate(IntegrationStage stage, Real dt, double time)
{
    currentKeyValid_ = false;
    const PhaseTimer timer(profiling_, profile_.updateMs);
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
    const std::uint8_t* active = activeCells_.empty() ? nullptr : activeCells_.data();
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        if (active == nullptr || active[v.cellKey[i]] != 0)
        {
            integrateParticle(i, v, g, p, stage, dt, time);
        }
    }
}

template <class Real> void CpuBackend<Real>::restrictToCells(const std::vector<std::uint8_t>& cells)
{
    if (!cells.empty() && cells.size() != grid_.numCells)
    {
        throw std::logic_error("CpuBackend::restrictToCells: the mask is not one entry a cell");
    }
    activeCells_ = cells;
}

template <class Real> std::vector<ExcludedParticle> CpuBackend<Real>::collectExcluded() const
{
    std::vector<ExcludedParticle> out;
    for (unsigned i = 0; i < n_; ++i)
    {
        if (state_.exclusion[i] != exclusionNone)
        {
            ExcludedParticle e;
            e.id = state_.id[i];
            e.position = globalPosition(cellKey_[i], state_.relPosMass[i], grid_, planeY_);
            const Real4<Real>& vr = state_.velRho[i];
            e.velocity = {double(vr.x), double(vr.y), double(vr.z)};
            e.density = double(vr.w);
            e.reason = state_.exclusion[i];
            out.push_back(e);
        }
    }
    return out;
}

template <class Real>
void CpuBackend<Real>::downloadDerivatives(std::vector<Real4<Real>>& accDrho,
                                           std::vector<Real4<Real>>& shiftDivr) const
{
    accDrho.assign(accDrho_.begin(), accDrho_.begin() + n_);
    if (shiftDivr_.empty())
    {
        // Shifting off: what computeInteraction would have written (no gradient, div(r) = d).
        shiftDivr.assign(n_, Real4<Real>{0, 0, 0, Real(grid_.dimension)});
    }
    else
    {
        shiftDivr.assign(shiftDivr_.begin(), shiftDivr_.begin() + n_);
    }
}

template class CpuBackend<float>;
template class CpuBackend<double>;

} // namespace scour::sph
