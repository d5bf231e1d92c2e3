#include "SphEngine.H"

#include "backends/BackendFactory.H"
#include "core/FinaliseParameters.H"
#include "errors/FatalError.H"
#include "neighbours/CellGrid.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

namespace scour
{

namespace
{

template <class Real> class EngineOf final : public SphEngine
{
public:
    EngineOf(const std::string& backend, const sph::Parameters<double>& params,
             const sph::ParticleSet& particles)
        : params_(params), p_(sph::convertParameters<Real>(params))
    {
        try
        {
            backend_ = sph::makeBackend<Real>(backend);
        }
        catch (const std::invalid_argument& e)
        {
            throw FatalError(e.what());
        }
        sph::finaliseParameters(p_);
        grid_ = sph::makeCellGrid(p_);
        backend_->setParameters(p_, grid_);
        backend_->uploadParticles(particles);
        // The phases' clocks for the run summary: a clock read (CPU) or an event pair (GPU,
        // read back at the step's own synchronisations) a phase, nothing next to a step.
        backend_->enableProfiling(true);
        hasPrevious_ = particles.previousVelocity.size() == particles.size() &&
                       particles.previousDensity.size() == particles.size();
    }

    double step(double time, double dtMax, double stopIn, std::uint64_t stepIndex,
                bool firstStep) override
    {
        lastExcludedIds_.clear();
        const sph::StepReductions<Real> r = evaluateForces();
        double dt = double(sph::timeStepFromCriteria(r, p_));
        diagnostics_ = {dt, double(r.maxSpeed), double(r.maxAcceleration), double(r.maxSoundSpeed)};
        if (dt > dtMax)
        {
            dt = dtMax;
        }
        if (dt >= stopIn)
        {
            dt = stopIn;
        }
        else if (2 * dt > stopIn)
        {
            dt = 0.5 * stopIn;
        }
        const Real dtr = Real(dt);
        if (p_.integrator == sph::TimeIntegrator::Symplectic)
        {
            backend_->integrate(sph::IntegrationStage::SymplecticPredictor, dtr, time);
            collect();
            evaluateForces();
            backend_->integrate(sph::IntegrationStage::SymplecticCorrector, dtr, time);
        }
        else
        {
            const bool euler = p_.verletEulerEvery > 0 &&
                               (stepIndex + 1) % std::uint64_t(p_.verletEulerEvery) == 0;
            backend_->integrate((firstStep && !hasPrevious_) || euler
                                    ? sph::IntegrationStage::VerletEuler
                                    : sph::IntegrationStage::Verlet,
                                dtr, time);
        }
        collect();
        // A step cut to reach the stop (a write time, the end) lands on it exactly: in float the
        // rounded dt would miss a small write interval by more than the run's tolerance.
        return dt == stopIn ? stopIn : double(dtr);
    }

    std::vector<sph::ExcludedParticle> takeExcluded() override
    {
        std::vector<sph::ExcludedParticle> out;
        out.swap(excluded_);
        return out;
    }

    sph::ParticleSet particles() const override
    {
        sph::ParticleSet all;
        backend_->downloadParticles(all);
        if (lastExcludedIds_.empty())
        {
            return all;
        }
        // Particles excluded by the last corrector are still in the arrays until the next sort
        // removes them: leave them out, as the next step would (with all their state).
        std::vector<std::size_t> keep;
        for (std::size_t i = 0; i < all.size(); ++i)
        {
            if (lastExcludedIds_.count(all.id[i]) == 0)
            {
                keep.push_back(i);
            }
        }
        const auto pick = [&](auto& v)
        {
            if (v.size() != all.size())
            {
                return;
            }
            auto out = v;
            out.resize(keep.size());
            for (std::size_t k = 0; k < keep.size(); ++k)
            {
                out[k] = v[keep[k]];
            }
            v.swap(out);
        };
        sph::ParticleSet& ps = all;
        pick(ps.previousVelocity);
        pick(ps.previousDensity);
        pick(ps.stress);
        pick(ps.porePressure);
        pick(ps.skeletonPressure);
        pick(ps.apparentViscosity);
        pick(ps.volumeFraction);
        pick(ps.strainRate);
        pick(ps.yielded);
        pick(ps.velocity);
        pick(ps.density);
        pick(ps.mass);
        pick(ps.type);
        pick(ps.id);
        pick(ps.ghostOffset);
        pick(ps.position); // last: the others compare their size with position's
        return ps;
    }
    sph::ParticleSet particlesNear(const std::vector<EngineBox>& boxes) const override
    {
        // The cells of the grid that overlap a box, widened by a thousandth of a cell so that a
        // particle on a box face is not lost to the rounding of its cell split.  Flagged
        // (excluded) particles have no cell: downloadCells leaves them out, as particles()
        // does.
        std::vector<std::uint8_t> cells(grid_.numCells, 0);
        const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
        const double origin[3] = {grid_.origin.x, grid_.origin.y, grid_.origin.z};
        const double size[3] = {grid_.cellSize.x, grid_.cellSize.y, grid_.cellSize.z};
        for (const EngineBox& b : boxes)
        {
            const double lo[3] = {b.min.x, b.min.y, b.min.z}, hi[3] = {b.max.x, b.max.y, b.max.z};
            int c0[3], c1[3];
            bool inside = true;
            for (int a = 0; a < 3; ++a)
            {
                const double margin = 1e-3 * size[a];
                const double first = std::floor((lo[a] - margin - origin[a]) / size[a]);
                const double last = std::floor((hi[a] + margin - origin[a]) / size[a]);
                c0[a] = int(std::clamp(first, 0.0, double(n[a])));
                c1[a] = int(std::clamp(last, -1.0, double(n[a] - 1)));
                // In 2-D the engine's y is 0 and the grid one cell deep: that cell is taken.
                if (n[a] == 1 && a == 1 && grid_.dimension == 2)
                {
                    c0[a] = c1[a] = 0;
                }
                inside = inside && c0[a] <= c1[a];
            }
            for (int k = c0[2]; inside && k <= c1[2]; ++k)
            {
                for (int j = c0[1]; j <= c1[1]; ++j)
                {
                    for (int i = c0[0]; i <= c1[0]; ++i)
                    {
                        cells[std::size_t(i) +
                              std::size_t(n[0]) *
                                  (std::size_t(j) + std::size_t(n[1]) * std::size_t(k))] = 1;
                    }
                }
            }
        }
        sph::ParticleSet near;
        backend_->downloadCells(cells, near);
        return near;
    }
    StepDiagnostics lastStepDiagnostics() const override { return diagnostics_; }
    unsigned particleCount() const override { return backend_->particleCount(); }
    std::string backendName() const override { return backend_->name(); }
    std::string backendReport() const override { return backend_->runReport(); }
    bool doublePrecision() const override { return sizeof(Real) == sizeof(double); }
    const sph::Parameters<double>& parameters() const override { return params_; }

private:
    sph::StepReductions<Real> evaluateForces()
    {
        backend_->sortParticles();
        backend_->computeBoundaryDensity();
        backend_->computeInteraction();
        backend_->updateSpsStress();
        backend_->updateSedimentState();
        return backend_->reduce();
    }
    void collect()
    {
        for (const sph::ExcludedParticle& e : backend_->collectExcluded())
        {
            excluded_.push_back(e);
            lastExcludedIds_.insert(e.id);
        }
    }

    sph::Parameters<double> params_;
    sph::Parameters<Real> p_;
    std::unique_ptr<sph::Backend<Real>> backend_;
    sph::CellGridView<Real> grid_; // the grid given to the backend (its cell pointers unused)
    std::vector<sph::ExcludedParticle> excluded_;
    std::unordered_set<std::uint32_t> lastExcludedIds_;
    bool hasPrevious_ = false; // uploaded with Verlet's previous step
    StepDiagnostics diagnostics_;
};

} // namespace

std::unique_ptr<SphEngine> makeSphEngine(const std::string& backend, bool doublePrecision,
                                         const sph::Parameters<double>& params,
                                         const sph::ParticleSet& particles)
{
    if (doublePrecision)
    {
        return std::make_unique<EngineOf<double>>(backend, params, particles);
    }
    return std::make_unique<EngineOf<float>>(backend, params, particles);
}

} // namespace scour
