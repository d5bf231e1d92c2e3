#include "solver/Simulation.H"

#include "backends/BackendFactory.H"
#include "core/FinaliseParameters.H"
#include "neighbours/CellGrid.H"

#include <iostream>
#include <stdexcept>
#include <string>

namespace scour::sph
{

template <class Real>
Simulation<Real>::Simulation(const std::string& backendName, const Parameters<Real>& params,
                             const ParticleSet& particles)
    : params_(params), backend_(makeBackend<Real>(backendName)),
      report_([](const ExcludedParticle& e) { std::cerr << "sph: " << describe(e) << '\n'; })
{
    finaliseParameters(params_);
    const CellGridView<Real> grid = makeCellGrid(params_);
    // A particle the first sort would drop (outside the domain) or that the first step would
    // exclude (density or speed beyond the limits) is an error of the set-up, not an exclusion:
    // say which one, never drop it silently.  The check runs on the OpenMP threads (hundreds of
    // millions of particles on a large card); the first invalid particle is then reported, as a
    // loop on one thread finds it.
    const auto valid = [&](std::size_t i)
    {
        const Vec3<double>& u = particles.velocity[i];
        const Real4<Real> vr{Real(u.x), Real(u.y), Real(u.z), Real(particles.density[i])};
        return !(isFluid(particles.type[i]) &&
                 int(phaseIndex(particles.type[i])) >= params_.numPhases) &&
               checkExclusion(particles.type[i], particles.position[i], vr, grid, params_) ==
                   exclusionNone;
    };
    const auto count = (long long)particles.size();
    long long firstInvalid = count;
#pragma omp parallel for schedule(static) reduction(min : firstInvalid) if (count >= 65536)
    for (long long k = 0; k < count; ++k)
    {
        if (k < firstInvalid && !valid(std::size_t(k)))
        {
            firstInvalid = k;
        }
    }
    for (auto i = std::size_t(firstInvalid); i < particles.size(); ++i) // throws at firstInvalid
    {
        const Vec3<double>& u = particles.velocity[i];
        const Real4<Real> vr{Real(u.x), Real(u.y), Real(u.z), Real(particles.density[i])};
        if (isFluid(particles.type[i]) && int(phaseIndex(particles.type[i])) >= params_.numPhases)
        {
            throw std::invalid_argument("sph: particle " + std::to_string(particles.id[i]) +
                                        " has phase " +
                                        std::to_string(phaseIndex(particles.type[i])) + " but " +
                                        std::to_string(params_.numPhases) + " phases are defined");
        }
        const int reason =
            checkExclusion(particles.type[i], particles.position[i], vr, grid, params_);
        if (reason != exclusionNone)
        {
            ExcludedParticle e;
            e.id = particles.id[i];
            e.position = particles.position[i];
            e.velocity = u;
            e.density = particles.density[i];
            e.reason = reason;
            throw std::invalid_argument("sph: initial state invalid: " + describe(e));
        }
    }
    backend_->setParameters(params_, grid);
    backend_->uploadParticles(particles);
    eulerStart_ = particles.previousVelocity.size() != particles.size() ||
                  particles.previousDensity.size() != particles.size();
}

template <class Real> void Simulation<Real>::setClock(double time, std::uint64_t stepCount)
{
    time_ = time;
    steps_ = stepCount;
}

template <class Real> StepReductions<Real> Simulation<Real>::evaluateForces()
{
    backend_->sortParticles();
    backend_->computeBoundaryDensity();
    backend_->computeInteraction();
    backend_->updateSpsStress();
    backend_->updateSedimentState();
    return backend_->reduce();
}

template <class Real> void Simulation<Real>::collectExcluded()
{
    for (ExcludedParticle e : backend_->collectExcluded())
    {
        e.time = time_;
        excluded_.push_back(e);
        if (report_)
        {
            report_(e);
        }
    }
}

template <class Real> void Simulation<Real>::takeStep(double dtLimit)
{
    const StepReductions<Real> r = evaluateForces();
    double dt = double(timeStepFromCriteria(r, params_));
    const bool limited = dt >= dtLimit;
    if (limited)
    {
        dt = dtLimit;
    }
    const Real dtr = Real(dt);
    if (params_.integrator == TimeIntegrator::Symplectic)
    {
        backend_->integrate(IntegrationStage::SymplecticPredictor, dtr, time_);
        collectExcluded();
        evaluateForces();
        backend_->integrate(IntegrationStage::SymplecticCorrector, dtr, time_);
    }
    else
    {
        const bool euler = params_.verletEulerEvery > 0 &&
                           (steps_ + 1) % std::uint64_t(params_.verletEulerEvery) == 0;
        backend_->integrate(steps_ == 0 || eulerStart_ || euler ? IntegrationStage::VerletEuler
                                                                : IntegrationStage::Verlet,
                            dtr, time_);
        eulerStart_ = false;
    }
    // A step cut to reach a target time (a write time, the end) lands on it exactly: in float
    // the rounded dt would miss it by more than the caller's tolerance for small intervals.
    time_ = limited ? time_ + dtLimit : time_ + double(dtr);
    dt_ = double(dtr);
    ++steps_;
    collectExcluded();
}

template <class Real> void Simulation<Real>::step()
{
    takeStep(1e30);
}

template <class Real> void Simulation<Real>::advanceTo(double endTime)
{
    // A step within 1e-9 of the end is not worth taking (round-off of the sum of dt).
    while (time_ < endTime - 1e-9 * (endTime > 1 ? endTime : 1))
    {
        takeStep(endTime - time_);
    }
}

template <class Real> Parameters<double> Simulation<Real>::parameters() const
{
    return convertParameters<double>(params_);
}

template <class Real> ParticleSet Simulation<Real>::particles() const
{
    ParticleSet ps;
    backend_->downloadParticles(ps);
    return ps;
}

template <class Real>
void Simulation<Real>::onExclusion(std::function<void(const ExcludedParticle&)> report)
{
    report_ = std::move(report);
}

template class Simulation<float>;
template class Simulation<double>;

std::unique_ptr<Solver> makeSolver(const SolverOptions& options, const Parameters<double>& params,
                                   const ParticleSet& particles)
{
    if (options.doublePrecision)
    {
        return std::make_unique<Simulation<double>>(options.backend, params, particles);
    }
    return std::make_unique<Simulation<float>>(options.backend, convertParameters<float>(params),
                                               particles);
}

} // namespace scour::sph
