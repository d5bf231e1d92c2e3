#pragma once
// The time loop of the engine for one Real: time step from the criteria, the phases of the
// selected integrator on the backend, exclusion reports, step counting.

#include "backends/Backend.H"
#include "solver/Solver.H"

#include <memory>

namespace scour::sph
{

template <class Real> class Simulation final : public Solver
{
public:
    // params: finalised here (in Real).
    Simulation(const std::string& backendName, const Parameters<Real>& params,
               const ParticleSet& particles);

    void step() override;
    void advanceTo(double endTime) override;
    double time() const override { return time_; }
    double lastTimeStep() const override { return dt_; }
    std::uint64_t stepCount() const override { return steps_; }
    void setClock(double time, std::uint64_t stepCount) override;
    std::string backendName() const override { return backend_->name(); }
    bool doublePrecision() const override { return sizeof(Real) == sizeof(double); }
    ParticleSet particles() const override;
    const std::vector<ExcludedParticle>& excluded() const override { return excluded_; }
    void onExclusion(std::function<void(const ExcludedParticle&)> report) override;

    Parameters<double> parameters() const override;
    const Parameters<Real>& parametersReal() const { return params_; }
    Backend<Real>& backend() { return *backend_; }

    // One force evaluation (sort, mDBC, interaction, SPS) and the maxima for the time step:
    // what a step starts with; public for tests of the forces.
    StepReductions<Real> evaluateForces();

private:
    void takeStep(double dtLimit);
    void collectExcluded();

    Parameters<Real> params_;
    std::unique_ptr<Backend<Real>> backend_;
    double time_ = 0;
    double dt_ = 0;
    std::uint64_t steps_ = 0;
    bool eulerStart_ = true; // Verlet: the next step is an Euler step (no u^{n-1} yet)
    std::vector<ExcludedParticle> excluded_;
    std::function<void(const ExcludedParticle&)> report_;
};

} // namespace scour::sph
