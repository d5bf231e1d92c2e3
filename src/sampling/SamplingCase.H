#pragma once
// What a post-processor of an SPH case needs from its dictionaries, and the particle groups of
// its cloud:
//   system/sphDict          dimension, plane, dp, kernel, coefh, cloud   (through sphCase's
//                           parser, so the entries, defaults and errors are scourSphFoam's)
//   constant/g              gravity (the vertical of interface heights)
//   constant/sphProperties  the phases list and each phase's type (liquid | sediment; a phase
//                           without type is a liquid).  Read here with the dictionary reader
//                           rather than through sphCase's phase parser, so that the utilities
//                           read every phase type a cloud may carry.
// The particle groups (PhaseFraction.H): boundary for wall particles (type field not fluid),
// otherwise water or sediment by the type of the phase the particle's "phase" field names.

#include "PhaseFraction.H"
#include "SamplingKernel.H"

#include "CaseSettings.H"
#include "SphCloud.H"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace scour::sampling
{

struct SamplingCase
{
    std::filesystem::path caseDir;
    int dimension = 2;
    sphCase::Plane plane = sphCase::Plane::xy;
    int normalAxis = 2; // 2-D: the case axis normal to the plane; -1 in 3-D
    sph::KernelType kernelType = sph::KernelType::WendlandC2;
    double dp = 0;
    double coefh = 0;
    std::string cloudName = "sph";
    Eigen::Vector3d gravity{0, -9.81, 0};
    std::vector<std::string> phaseNames;
    std::vector<std::string> phaseTypes; // "liquid" or "sediment", per phase
    std::filesystem::path sphPropertiesFile;

    SamplingKernel kernel() const;
    // The unit vector against gravity (-g/|g|); FatalError when constant/g is zero.
    Eigen::Vector3d up() const;
};

// FatalError when a file is missing; FatalIOError for a bad entry (as scourSphFoam reports it).
SamplingCase readSamplingCase(const std::filesystem::path& caseDir);

// The group (waterGroup, sedimentGroup, boundaryGroup) of every particle.  FatalError naming the
// first particle whose phase index is not one of the case's phases.
std::vector<int> particleGroups(const sphCase::SphCloudData& cloud, const SamplingCase& c);

// V_j = m_j / rho_j.  FatalError naming the first particle whose mass or density is not
// positive and finite.
std::vector<double> particleVolumes(const sphCase::SphCloudData& cloud);

} // namespace scour::sampling
