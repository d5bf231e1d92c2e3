#pragma once
// The SPH cloud of a time directory, in the form scourSphFoam reads at its start time and
// writes at every write time (sphCreateParticles writes 0/ with the same functions):
//
//   <t>/lagrangian/<cloud>/positions      (x y z) celli   case coordinates, owner cell in
//                                                         constant/polyMesh
//   <t>/lagrangian/<cloud>/U              vectorField     velocity [m/s]
//   <t>/lagrangian/<cloud>/rho            scalarField     density [kg/m^3]
//   <t>/lagrangian/<cloud>/p              scalarField     pressure (Tait) [Pa]; output only
//   <t>/lagrangian/<cloud>/mass           scalarField     [kg] (2-D: per unit depth, kg/m)
//   <t>/lagrangian/<cloud>/phase          labelField      index into sphProperties phases
//   <t>/lagrangian/<cloud>/origId         labelField      particle id, unique, kept for life
//   <t>/lagrangian/<cloud>/type           labelField      engine type code (core/ParticleType.H):
//                                                         0 fluid, 1 fixed wall, 2 + 256 k wall
//                                                         moving with motion k of sphDict
//   <t>/lagrangian/<cloud>/ghostOffset    vectorField     mDBC ghost node minus position (walls;
//                                                         0 for fluid and under DBC)
//   multiphase runs only (the liquid-sediment model; outputs, never read):
//   <t>/lagrangian/<cloud>/yielded        labelField      1: yielded sediment, else 0
//   <t>/lagrangian/<cloud>/pSkeleton      scalarField     skeleton (effective) pressure [Pa]
//   <t>/lagrangian/<cloud>/pPore          scalarField     pore-water pressure [Pa] (sediment)
//   <t>/lagrangian/<cloud>/muApparent     scalarField     apparent dynamic viscosity [Pa s]
//   <t>/lagrangian/<cloud>/cv             scalarField     sediment volume fraction c_v
//   <t>/lagrangian/<cloud>/strainRate     scalarField     |gammaDot| = sqrt(2 D':D') [1/s]
//   <t>/uniform/lagrangian/<cloud>/cloudProperties        geometry positions; particleCount
//   <t>/uniform/lagrangian/<cloud>/sphParticles/<field>   the same fields (not p, not the
//                                                         multiphase outputs) for EVERY
//                                                         particle, binary (exact doubles), and
//                                                         the rest of the engine state when the
//                                                         run uses it (sph::ParticleSet):
//       previousU (vectorField), previousRho (scalarField)  Verlet's u^{n-1}, rho^{n-1}
//       stress (symmTensorField)                            the lagged stress [Pa]: SPS, or the
//                                                           multiphase 2 mu D'
//       porePressure (scalarField)                          multiphase pore-water pressure [Pa]
//   so that a restart from a write time continues exactly as the uninterrupted run.
//
// The lagrangian cloud holds only the particles inside the mesh when there is one (foamToVTK
// aborts on a particle outside it: openfoam-interop.md section 3); typically the wall particles
// of a tank the mesh fills.  sphParticles holds all of them, exactly, and is what a run starts
// from when present; a hand-made 0/ with only lagrangian/<cloud>/ is read from there (U, rho,
// mass, type, origId required; phase, ghostOffset default to 0).

#include "CaseAxes.H"
#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "output/TimeDirectoryWriter.H"
#include "output/WriteOptions.H"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace scour::sphCase
{

// A cloud in case coordinates.
struct SphCloudData
{
    std::vector<std::array<double, 3>> position;
    std::vector<std::array<double, 3>> velocity;
    std::vector<double> density;
    std::vector<double> pressure; // written, never read
    std::vector<double> mass;
    std::vector<std::int32_t> phase;
    std::vector<std::int32_t> origId;
    std::vector<std::int32_t> type;
    std::vector<std::array<double, 3>> ghostOffset;

    // The rest of the engine state (sphParticles only); each is empty or has one value per
    // particle.  Case coordinates (the stress xx xy xz yy yz zz).
    std::vector<std::array<double, 3>> previousVelocity;
    std::vector<double> previousDensity;
    std::vector<std::array<double, 6>> stress;
    std::vector<double> porePressure; // also written as the output pPore

    // Multiphase outputs (lagrangian cloud only, written when not empty, never read).
    std::vector<double> skeletonPressure, apparentViscosity, volumeFraction, strainRate;
    std::vector<std::int32_t> yielded;

    std::size_t size() const { return position.size(); }
    // FatalError naming the field whose length differs from position's.
    void checkSizes(const std::string& where) const;
};

// Writes the cloud into "dir": the lagrangian cloud of the particles with cells[i] >= 0 (all
// particles, cell -1, when "cells" is empty: a case without polyMesh) and sphParticles with
// all of them.  Returns how many were left out of the lagrangian cloud.
std::size_t writeSphCloud(TimeDirectoryWriter& dir, const std::string& cloudName,
                          const SphCloudData& cloud, const std::vector<std::int32_t>& cells,
                          const WriteOptions& options);

// Reads the cloud of time directory "timeDir" (sphParticles when present, else the lagrangian
// cloud).  FatalError naming the file when a field is missing or its length is wrong; a list
// longer than maxParticles (the positions) or than the positions (the other fields) is a
// FatalIOError before it is allocated.
SphCloudData readSphCloud(const std::filesystem::path& timeDir, const std::string& cloudName,
                          std::int64_t maxParticles = INT32_MAX);

// Case cloud -> engine particles.  In 2-D every position must have the same coordinate normal to
// the plane (within 1e-9 of the cloud's extent); it is stored in "axes".
sph::ParticleSet toEngine(const SphCloudData& cloud, CaseAxes& axes);

// The engine's type code is the cloud's type (kind and motion) plus, for fluid particles, the
// phase in bits 16-23 (core/ParticleType.H): toEngine combines type and phase, fromEngine splits
// them again.  A cloud type with phase bits must agree with the phase field.

// Engine particles -> case cloud, with the optional state of the set; the pressure from the Tait
// equation p = B((rho/rho0)^gamma - 1) of each particle's phase (walls: phase 0).  "params":
// finalised (Solver::parameters()).
SphCloudData fromEngine(const sph::ParticleSet& particles, const CaseAxes& axes,
                        const sph::Parameters<double>& params);

// The same with one equation of state for every particle.
SphCloudData fromEngine(const sph::ParticleSet& particles, const CaseAxes& axes, double rho0,
                        double B, double gamma);

} // namespace scour::sphCase
