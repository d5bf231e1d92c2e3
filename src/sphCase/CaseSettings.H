#pragma once
// What a case folder says about an SPH run beyond the engine's Parameters: the phases of
// constant/sphProperties, gravity from constant/g (case coordinates), the 2-D plane, the cloud
// name, the compute device and precision, the output options and where each came from.

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scour::sphCase
{

// The plane of motion of a 2-D case in case coordinates.  The engine always computes 2-D cases
// in its x-z plane (y = 0, core/Parameters.H); CaseAxes maps between the two.  OpenFOAM's 2-D
// meshes (damBreak) are x-y with one cell across z, hence the default xy.
enum class Plane
{
    xy,
    xz,
    yz
};

const char* planeName(Plane plane);

// One phase of constant/sphProperties.  Only "liquid" exists for now; the sediment phase adds
// its own type (the reader refuses types it does not know, naming the valid ones).
struct PhaseProperties
{
    std::string name = "liquid";
    std::string type = "liquid";
    double rho0 = 1000; // reference density [kg/m^3]
    double gamma = 7;   // Tait exponent
    // Speed of sound: c0 when given (> 0), else coefSound * sqrt(|g| referenceDepth)
    // (Monaghan 1994: c0 >= 10 u_max with u_max ~ sqrt(2 g H)).
    double c0 = 0;
    double coefSound = 10;
    double referenceDepth = 0; // [m]; 0: the vertical extent of the fluid particles
    double nu = 1e-6;          // kinematic viscosity [m^2/s] (laminar and laminar+SPS models)
};

struct CaseSettings
{
    std::filesystem::path caseDir;
    std::filesystem::path sphDictFile;
    std::filesystem::path sphPropertiesFile;
    std::filesystem::path gravityFile;

    std::string cloudName = "sph";
    int dimension = 2;
    Plane plane = Plane::xy;

    std::string device = "cpu";   // engine backend (the -device option overrides)
    bool doublePrecision = false; // engine arithmetic: single (default) or double
    bool writeVTK = true;         // VTK/<cloud>_<index>.vtp + .vtp.series per write time

    Eigen::Vector3d gravity{0, -9.81, 0}; // case coordinates (constant/g)

    // Domain in case coordinates: given in sphDict (domain { min; max; }) or, when absent, the
    // bounding box of the initial particles grown by "margin" times its extent on every side
    // (at least one kernel support).
    bool domainGiven = false;
    Eigen::Vector3d domainMin{0, 0, 0};
    Eigen::Vector3d domainMax{0, 0, 0};
    double domainMargin = 0.1;
    std::array<bool, 3> periodic{false, false, false}; // case axes

    std::vector<PhaseProperties> phases{PhaseProperties{}};
    std::vector<std::string> motionNames; // order = motion index of moving boundary particles

    // The liquid phase (the first phase of type liquid).
    const PhaseProperties& liquid() const;
};

} // namespace scour::sphCase
