#pragma once
// sphProbes: probes and water levels of the SPH particles, in the layouts of OpenFOAM's probes
// and interfaceHeight function objects (PostProcessingFiles.H), so that the SPH results sit
// beside an Eulerian case's and the same tools read both.  As a controlDict function of
// scourSphFoam (every step or interval, writeControl as for every function) or from the
// sphProbes utility on written times (the same dictionary, system/sphProbes):
//
//   sphProbes
//   {
//       type            sphProbes;
//       writeControl    timeStep;
//       writeInterval   10;
//       fields          (p U);              // any of p U rho alpha.water alpha.sediment
//       probeLocations  ((0.1 0.05 0.0073) (0.3 0.02 0.0073));
//       interfaceHeight yes;                // height.dat and position.dat (default yes)
//       heightLocations ((0.1 0.1 0.0073)); // default: probeLocations
//       alpha           alpha.water;        // the phase of the water level (or alpha.sediment)
//       direction       (0 -1 0);           // default: constant/g
//       spacing         0.00125;            // sample spacing along the lines (default dp/4)
//       regionDownload  yes;                // fetch only the particles near the probes and
//                                           // lines (default yes; no: every particle)
//   }
//
// Output: postProcessing/<name>/<start time>/<field> (probes layout: p, U, ...), height.dat and
// position.dat.
//
// Values at a probe: Shepard kernel interpolation over the fluid particles (sampling/
// ParticleSampler.H): sum_j V_j f_j W / sum_j V_j W with V_j = m_j / rho_j; alpha.* are the
// SPH phase fractions of sampling/PhaseFraction.H.  Where no fluid particle is within the
// kernel support 2h (a probe in the air) p, U and rho are OpenFOAM's "no value", -1e+300.
//
// Water level: the same definition as interfaceHeight's on a mesh, with the phase fraction of
// the particles for alpha.  Along the line through the location in the gravity direction, from
// 2h below the lowest particle within 2h of the line to 2h above the highest (the location
// alone when there is none), alpha is sampled every `spacing`; the
// bed (interfaceHeight's "boundary") is the top of the highest stretch below the location where
// the wall particles fill at least half the kernel support (S_boundary / S_ref >= 1/2: the
// surface of a DBC wall, as a half-full support is the surface of a half-space), or the start of
// the line where no wall is below.  Then
//     hB = integral of alpha ds from the bed up (trapezoid rule),
//     hL = hB - (height of the location above the bed),  position = location - gHat hL.
// At a free surface alpha falls from 1 to 0 over 2h, symmetrically about the surface to the
// lattice's discreteness (S(H + u) + S(H - u) = S_ref for a half-space), so hB is the depth of
// the water column.
//
// Region (FunctionObject::region, SampledRegion.H): a probe reads the particles within 2h of it,
// a water level those within 2h of its line, and nothing else; in scourSphFoam only the cells
// around the box of each probe (+-2h) and the column of each line (+-2h across, unbounded along)
// are downloaded from the engine.  A line that is not along a case axis reads everything, as
// does regionDownload no (the comparison of tests/solver/testSphRunRegionDownloads.C).  The
// results are the same bit for bit either way (the sampler's cells do not depend on which
// particles it holds: sampling/ParticleSampler.H).

#include "FunctionObject.H"
#include "PostProcessingFiles.H"
#include "SamplingCase.H"

#include <memory>
#include <string>
#include <vector>

namespace scour::functionObjects
{

class SphProbes final : public FunctionObject
{
public:
    // Reads the case's system/sphDict, constant/sphProperties and constant/g for the kernel,
    // the phases and gravity.
    SphProbes(const std::string& name, const Dictionary& dict, const RunContext& context);
    std::string type() const override { return "sphProbes"; }

    // Samples the particles of time "time" and appends a row to every file (the files are
    // created, with their headers, on the first call).  The cloud's pressure must be set when
    // p is sampled.
    void sample(double time, const std::string& timeName, const sphCase::SphCloudData& cloud,
                std::ostream& log);

    // The results of the last sample: per field, per probe, nComponents values; the heights.
    const std::vector<std::vector<double>>& lastValues() const { return lastValues_; }
    const std::vector<InterfaceHeight>& lastHeights() const { return lastHeights_; }
    const std::vector<std::string>& fields() const { return fields_; }
    const std::vector<Point>& probeLocations() const { return probes_; }
    const std::vector<Point>& heightLocations() const { return heightLocations_; }

    SampledRegion region() const override;

private:
    void write(const StepInfo& step, CloudAccess& cloud, std::ostream& log) override;
    void openFiles();

    sampling::SamplingCase case_;
    std::vector<std::string> fields_;
    std::vector<Point> probes_;
    bool interfaceHeight_ = true;
    std::vector<Point> heightLocations_;
    bool sediment_ = false; // the water level of alpha.sediment (else alpha.water)
    Point gHat_{0, -1, 0};
    double spacing_ = 0;
    bool regionDownload_ = true;

    std::vector<std::unique_ptr<ProbesFileWriter>> probeFiles_;
    std::unique_ptr<InterfaceHeightWriter> heightFile_;
    std::vector<std::vector<double>> lastValues_;
    std::vector<InterfaceHeight> lastHeights_;
};

} // namespace scour::functionObjects
