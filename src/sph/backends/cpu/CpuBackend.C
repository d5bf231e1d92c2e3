#include "backends/cpu/CpuBackend.H"

#include "backends/OptionalState.H"

#include "boundaries/ModifiedDynamicBoundary.H"
#include "integration/IntegrateParticle.H"
#include "interaction/ComputeInteraction.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <stdexcept>

namespace scour::sph
{

namespace
{

// Below this many particles the loops run on one thread: a step then takes well under a
// millisecond, less than what OpenMP's barriers cost on a loaded machine.
constexpr unsigned minParallelParticles = 4096;

} // namespace

template <class Real> void CpuBackend<Real>::State::resize(std::size_t n)
{
    pos.resize(n);
    pos0.resize(n);
    relPosMass.resize(n);
    velRho.resize(n);
    velRho0.resize(n);
    type.resize(n);
    id.resize(n);
    ghostOffset.resize(n);
    stress.resize(n);
    porePressure.resize(n);
    exclusion.resize(n);
}

template <class Real> ParticleView<Real> CpuBackend<Real>::view(State& s)
{
    ParticleView<Real> v;
    v.n = n_;
    v.pos = s.pos.data();
    v.pos0 = s.pos0.data();
    v.relPosMass = s.relPosMass.data();
    v.velRho = s.velRho.data();
    v.velRho0 = s.velRho0.data();
    v.type = s.type.data();
    v.id = s.id.data();
    v.ghostOffset = s.ghostOffset.data();
    v.stress = s.stress.data();
    v.porePressure = s.porePressure.data();
    v.exclusion = s.exclusion.data();
    v.cellKey = cellKey_.data();
    v.accDrho = accDrho_.data();
    v.shiftDivr = shiftDivr_.data();
    v.strain = strain_.data();
    v.viscDt = viscDt_.data();
    v.sediment = sediment_.data();
    v.yielded = yielded_.data();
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
    cellBegin_.assign(grid_.numCells, 0);
    cellEnd_.assign(grid_.numCells, 0);
    cellCount_.assign(std::size_t(grid_.numCells) + 1, 0);
}

template <class Real> void CpuBackend<Real>::uploadParticles(const ParticleSet& ps)
{
    const std::size_t n = ps.size();
    n_ = unsigned(n);
    state_.resize(n);
    other_.resize(n);
    cellKey_.assign(n, 0);
    sortedKey_.assign(n, 0);
    order_.assign(n, 0);
    accDrho_.assign(n, Real4<Real>{0, 0, 0, 0});
    shiftDivr_.assign(n, Real4<Real>{0, 0, 0, 0});
    strain_.assign(n, zeroSymTensor<Real>());
    viscDt_.assign(n, Real(0));
    sediment_.assign(n, Real4<Real>{0, 0, 0, 0});
    yielded_.assign(n, 0);
    const bool hasPrevious = ps.previousVelocity.size() == n && ps.previousDensity.size() == n;
    const bool hasStress = ps.stress.size() == n;
    const bool hasPore = ps.porePressure.size() == n;
    for (std::size_t i = 0; i < n; ++i)
    {
        state_.pos[i] = ps.position[i];
        state_.pos0[i] = ps.position[i];
        const Vec3<double>& u = ps.velocity[i];
        state_.velRho[i] = {Real(u.x), Real(u.y), Real(u.z), Real(ps.density[i])};
        if (hasPrevious)
        {
            const Vec3<double>& u0 = ps.previousVelocity[i];
            state_.velRho0[i] = {Real(u0.x), Real(u0.y), Real(u0.z), Real(ps.previousDensity[i])};
        }
        else
        {
            state_.velRho0[i] = state_.velRho[i];
        }
        state_.relPosMass[i] = {0, 0, 0, Real(ps.mass[i])};
        state_.type[i] = ps.type[i];
        state_.id[i] = ps.id[i];
        const Vec3<double>& go = ps.ghostOffset[i];
        state_.ghostOffset[i] = {Real(go.x), Real(go.y), Real(go.z)};
        state_.stress[i] = hasStress ? convertSymTensor<Real>(ps.stress[i]) : zeroSymTensor<Real>();
        state_.porePressure[i] = hasPore ? Real(ps.porePressure[i]) : Real(0);
        state_.exclusion[i] = 0;
    }
}

template <class Real> void CpuBackend<Real>::downloadParticles(ParticleSet& ps) const
{
    ps.resize(n_);
    for (std::size_t i = 0; i < n_; ++i)
    {
        ps.position[i] = state_.pos[i];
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

template <class Real> void CpuBackend<Real>::sortParticles()
{
    const unsigned n = n_;
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        computeCellKey(i, v, g);
    }
    // Stable counting sort over the keys 0..numCells (numCells: excluded, sorted last).
    std::fill(cellCount_.begin(), cellCount_.end(), 0u);
    for (unsigned i = 0; i < n; ++i)
    {
        ++cellCount_[cellKey_[i]];
    }
    std::uint32_t sum = 0;
    for (std::uint32_t& c : cellCount_)
    {
        const std::uint32_t k = c;
        c = sum;
        sum += k;
    }
    for (unsigned i = 0; i < n; ++i)
    {
        const std::uint32_t slot = cellCount_[cellKey_[i]]++;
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
    const ParticleView<Real> s = view();
    const CellGridView<Real> gs = grid();
    std::uint32_t* begin = cellBegin_.data();
    std::uint32_t* end = cellEnd_.data();
    const std::uint32_t* keys = cellKey_.data();
    const std::uint32_t numCells = grid_.numCells;
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < active; ++i)
    {
        markCellRange(i, keys, active, numCells, begin, end);
        updateRelativePosition(i, s, gs);
    }
}

template <class Real> void CpuBackend<Real>::computeBoundaryDensity()
{
    if (params_.boundary != BoundaryModel::Mdbc)
    {
        return;
    }
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        computeMdbcDensity(i, v, g, p);
    }
}

template <class Real> void CpuBackend<Real>::computeInteraction()
{
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
    if (p.multiphase)
    {
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
        for (unsigned i = 0; i < n; ++i)
        {
            scour::sph::computeInteraction<true>(i, v, g, p);
        }
        return;
    }
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        scour::sph::computeInteraction<false>(i, v, g, p);
    }
}

template <class Real> void CpuBackend<Real>::updateSpsStress()
{
    if (params_.viscosity != ViscosityModel::LaminarSps)
    {
        return;
    }
    const ParticleView<Real> v = view();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        scour::sph::updateSpsStress(i, v, p);
    }
}

template <class Real> void CpuBackend<Real>::updateSedimentState()
{
    if (!params_.multiphase)
    {
        return;
    }
    const ParticleView<Real> v = view();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        scour::sph::updateSedimentState(i, v, p);
    }
}

template <class Real> StepReductions<Real> CpuBackend<Real>::reduce() const
{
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

template <class Real> void CpuBackend<Real>::integrate(IntegrationStage stage, Real dt, double time)
{
    const ParticleView<Real> v = view();
    const CellGridView<Real> g = grid();
    const Parameters<Real> p = params_;
    const unsigned n = n_;
#pragma omp parallel for schedule(static) if (n >= minParallelParticles)
    for (unsigned i = 0; i < n; ++i)
    {
        integrateParticle(i, v, g, p, stage, dt, time);
    }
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
            e.position = state_.pos[i];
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
    shiftDivr.assign(shiftDivr_.begin(), shiftDivr_.begin() + n_);
}

template class CpuBackend<float>;
template class CpuBackend<double>;

} // namespace scour::sph
