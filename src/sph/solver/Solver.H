#pragma once
// The engine as the application sees it: a Solver built from double parameters and a particle
// set, running in float or double (SolverOptions::doublePrecision) on the backend named in
// SolverOptions::backend.  No file I/O: the application writes the particles it downloads.

#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "diagnostics/ParticleExclusion.H"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace scour::sph
{

struct SolverOptions
{
    std::string backend = "cpu";  // "cpu" | "cuda"
    bool doublePrecision = false; // double arithmetic throughout (verification)
};

class Solver
{
public:
    virtual ~Solver() = default;

    // One time step (two force evaluations with Symplectic, one with Verlet).
    virtual void step() = 0;

    // Steps until time() >= endTime; the last step is shortened to land on endTime.
    virtual void advanceTo(double endTime) = 0;

    virtual double time() const = 0;
    virtual double lastTimeStep() const = 0;
    virtual std::uint64_t stepCount() const = 0;

    // Restart: continues the clock of the run whose particles() this solver was built from (the
    // time of a moving wall's motion, and the step count that decides Verlet's Euler steps: the
    // first step is an Euler step only when stepCount() is 0, or when the particle set had no
    // previousVelocity/previousDensity).
    virtual void setClock(double time, std::uint64_t stepCount) = 0;
    virtual std::string backendName() const = 0;
    virtual bool doublePrecision() const = 0;

    // The parameters in use, finalised (derived constants filled in), in double.
    virtual Parameters<double> parameters() const = 0;

    // The active particles, in the engine's current order (sorted by cell).
    virtual ParticleSet particles() const = 0;

    // Every particle excluded so far, in order of exclusion.
    virtual const std::vector<ExcludedParticle>& excluded() const = 0;

    // Called for every excluded particle as it is excluded (default: one line on std::cerr).
    virtual void onExclusion(std::function<void(const ExcludedParticle&)> report) = 0;
};

// Throws std::invalid_argument for bad parameters or an unknown backend.
std::unique_ptr<Solver> makeSolver(const SolverOptions& options, const Parameters<double>& params,
                                   const ParticleSet& particles);

} // namespace scour::sph
