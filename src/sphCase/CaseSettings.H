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

// One phase of constant/sphProperties (etc/caseDicts/annotated/sphProperties documents every
// entry).  "liquid": a Newtonian liquid (water); "sediment": saturated sediment, the second phase
// of the liquid-sediment model (src/sph/physics/SaturatedSediment.H and the headers named below).
struct PhaseProperties
{
    std::string name = "liquid";
    std::string type = "liquid"; // liquid | sediment
    // Reference density [kg/m^3].  Sediment: the saturated density, given as rho0 or computed
    // from grainDensity and porosity, rho_sat = n rho_w + (1 - n) rho_s (SaturatedSediment.H)
    // with rho_w the rho0 of the first liquid phase (the pore water).
    double rho0 = 1000;
    double gamma = 7; // Tait exponent
    // Speed of sound: c0 when given (> 0), else coefSound * sqrt(|g| referenceDepth)
    // (Monaghan 1994: c0 >= 10 u_max with u_max ~ sqrt(2 g H)).  A sediment phase with neither
    // takes the c0 of the first liquid phase (followLiquidC0).
    double c0 = 0;
    double coefSound = 10;
    bool followLiquidC0 = false;
    double referenceDepth = 0; // [m]; 0: the vertical extent of the fluid particles
    double nu = 1e-6;          // liquid: kinematic viscosity [m^2/s] (laminar, laminarSPS)

    // --- sediment only
    double porosity = 0.4;                 // n, in (0, 1)
    double grainDensity = 0;               // rho_s [kg/m^3]; 0 when rho0 was given instead
    double frictionAngle = 30;             // phi [degrees], in [0, 90) (DruckerPragerYield.H)
    double cohesion = 0;                   // c [Pa], >= 0
    bool holdUnyielded = true;             // unyielded sediment keeps its position
    std::string yieldMatch = "shearPlane"; // shearPlane | planeStrain (DruckerPragerYield.H)
    std::string wallFriction = "viscous";  // viscous | coulomb | staticCoulomb (WallFriction.H)
    // alpha of the artificial viscosity of its pairs (SedimentArtificialViscosity.H); < 0: that
    // of sphDict
    double artificialViscosity = -1;
    // the same on its pairs with walls; < 0: artificialViscosity
    double wallArtificialViscosity = -1;
    // on a Coulomb base only the normal part of the wall pairs' artificial viscosity
    // (BaseImpactDamping.H)
    bool baseImpactDamping = false;
    std::string rheology = "HBP";    // HBP (HerschelBulkleyPapanastasiou) | Bingham | muI
    double consistency = 0;          // mu: K of HBP [Pa s^n] / mu_d of Bingham [Pa s]
    double powerIndex = 1;           // n of HBP
    double papanastasiouM = 100;     // m of HBP [s]
    double muMax = 1000;             // cap of the apparent viscosity [Pa s]
    double permeability = 0;         // Darcy k [m/s]; 0: no seepage force (SeepageForce.H)
    std::string suspension = "none"; // none | Vand (SuspensionViscosity.H)
    double cvMax = 0.3;              // Vand viscosity for c_v <= cvMax
    // muI (physics/MuIRheology.H): mu_s (default tan(frictionAngle)), mu_2, I0, d [m], rho_s
    // [kg/m^3] of the inertial number (default the phase's grainDensity)
    double muS = 0, mu2 = 0, muI0 = 0.279, grainDiameter = 0.5e-3, muIGrainDensity = 0;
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

    std::string device = "cpu";   // engine backend (the -device option overrides: applyDevice)
    bool cellSizeAuto = true;     // cellSize auto: the cells follow the device (autoCellSize)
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
    std::string porePressure = "hydrostatic"; // hydrostatic | equationOfState (PorePressure.H)
    std::vector<std::string> motionNames;     // order = motion index of moving boundary particles

    // What a run does on a fault (sphDict limits; docs/reliability.md).  A particle beyond the
    // limits or out of the domain is excluded and reported ("exclude", DualSPHysics' way), or
    // stops the run ("stop"): reported, the last good state written, exit code 1.  A value that
    // is not finite, a particle escaped through a wall and a time step below dtFloor always
    // stop the run.
    std::string onLimit = "exclude"; // exclude | stop
    double dtFloor = -1;             // [s]; < 0: 1e-3 of the time step at rest
    int lastGoodEvery = 0;           // steps between copies of the last good state; 0: auto

    // Where the entries checked against the particles were read (FatalIOError lines; 0 when the
    // entry is absent).
    int domainLine = 0;
    int phasesLine = 0;

    // The liquid phase (the first phase of type liquid: the pore water of the sediment).
    const PhaseProperties& liquid() const;
    // Index of the phase called "name" in phases, -1 when there is none.
    int phaseIndex(const std::string& name) const;
};

} // namespace scour::sphCase
