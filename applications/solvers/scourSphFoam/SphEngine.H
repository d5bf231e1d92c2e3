#pragma once
// The engine as scourSphFoam drives it: the phases of one time step on a Backend, with the time
// and the step count owned by the application (not by sph::Simulation), so that a run restarted
// from a write time continues with exactly the time, step count and time-step limit the
// uninterrupted run had (bitwise on the CPU backend).  The phase order is Simulation::takeStep's
// (SPH_API.md): sort, mDBC, interaction, SPS, sediment state, reduce -> dt, predictor,
// exclusions, sort, mDBC, interaction, SPS, sediment state, corrector, exclusions.

#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "diagnostics/ParticleExclusion.H"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace scour
{

// What the stability criteria saw in the last step (engine units), for the fault reports.
struct StepDiagnostics
{
    double dtCriteria = 0; // the criteria's dt (after dtMin, before dtMax and the stop cuts)
    double maxSpeed = 0;
    double maxAcceleration = 0;
    double maxSoundSpeed = 0;
};

// An axis-aligned box in engine coordinates.
struct EngineBox
{
    sph::Vec3<double> min, max;
};

class SphEngine
{
public:
    virtual ~SphEngine() = default;

    // One step from "time" with dt = min(criteria, dtMax), shortened to land on a stop (write
    // or end time) "stopIn" ahead: dt = stopIn when it is within reach, stopIn/2 when it is
    // within two steps (no sliver of a step before the stop).  Returns the dt taken (in the
    // engine's Real, as a double).  "firstStep": the first step of this run: Verlet starts with
    // an Euler step unless the particles came with their previous step (previousVelocity and
    // previousDensity: a restart continues as the uninterrupted run).
    virtual double step(double time, double dtMax, double stopIn, std::uint64_t stepIndex,
                        bool firstStep) = 0;

    // The criteria of the last step's first force evaluation.
    virtual StepDiagnostics lastStepDiagnostics() const = 0;

    // Particles excluded by the last step (time filled in by the caller).
    virtual std::vector<sph::ExcludedParticle> takeExcluded() = 0;

    virtual sph::ParticleSet particles() const = 0;

    // The particles of particles() whose cell overlaps one of "boxes" (engine coordinates,
    // bounds may be infinite): all those inside the boxes and the others of their cells, in the
    // order of particles(), from Backend::downloadCells (on the GPU only these cross PCIe).
    // The function objects of a step read their regions through it (SphRun.C).  Default: all
    // of particles() (a parallel run gathers every rank's particles to rank 0).
    virtual sph::ParticleSet particlesNear(const std::vector<EngineBox>& /*boxes*/) const
    {
        return particles();
    }
    virtual unsigned particleCount() const = 0;
    virtual std::string backendName() const = 0;
    // The backend's Backend::runReport (the phases' times per force evaluation, the GPU's
    // interaction kernel), for the run summary.  Empty by default: a parallel run's ranks
    // each have their own (not gathered).
    virtual std::string backendReport() const { return {}; }
    virtual bool doublePrecision() const = 0;
    // The finalised parameters, in double.
    virtual const sph::Parameters<double>& parameters() const = 0;
};

// "params" must be finalised.  FatalError for an unknown backend.
std::unique_ptr<SphEngine> makeSphEngine(const std::string& backend, bool doublePrecision,
                                         const sph::Parameters<double>& params,
                                         const sph::ParticleSet& particles);

} // namespace scour
