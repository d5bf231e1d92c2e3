#pragma once
// All run-time parameters of the engine in one plain struct, passed by value to every SPH_HD
// function (and as a kernel argument on the GPU).  Options are run-time switches (enums), never
// template parameters, so that only Real = float and Real = double are instantiated.
// The application maps the case dictionaries onto this struct; finaliseParameters() computes the
// derived constants.

#include "boundaries/PrescribedMotion.H"
#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

enum class KernelType : int
{
    WendlandC2 = 0, // Wendland (1995) C2, the default
    CubicSpline = 1 // Monaghan & Lattanzio (1985) M4 cubic spline
};

enum class ViscosityModel : int
{
    Artificial = 0, // Monaghan (1992), coefficient alpha
    Laminar = 1,    // Lo & Shao (2002) / Morris et al. (1997), kinematic viscosity nu
    LaminarSps = 2  // laminar + SPS turbulence, Dalrymple & Rogers (2006)
};

enum class DensityDiffusionModel : int
{
    None = 0,
    MolteniColagrossi = 1, // Molteni & Colagrossi (2009)
    Fourtakas = 2          // Fourtakas et al. (2019), hydrostatic-corrected
};

enum class ShiftingModel : int
{
    None = 0,
    Lind = 1 // Lind et al. (2012) with tangential-only shifting at the free surface
};

enum class PressureGradientForm : int
{
    SumOverProduct = 0, // (P_i + P_j) / (rho_i rho_j): model.md, DualSPHysics
    Monaghan = 1        // P_i / rho_i^2 + P_j / rho_j^2: Monaghan (1992, 2005), variational form
};

enum class BoundaryModel : int
{
    Dbc = 0, // dynamic boundary particles, Crespo et al. (2007)
    Mdbc = 1 // modified DBC with ghost nodes, English et al. (2022)
};

enum class TimeIntegrator : int
{
    Symplectic = 0, // symplectic position Verlet (Leimkuhler et al. 1996), two force evaluations
    Verlet = 1      // Verlet with an Euler step every verletEulerEvery steps
};

enum class CellSizeMode : int
{
    TwoH = 0, // cell = kernel support 2h, 3x3(x3) cells searched
    H = 1     // cell = h, 5x5(x5) cells searched (fewer candidate pairs)
};

inline constexpr int maxPrescribedMotions = 8;
inline constexpr int maxPhases = 4;

enum class PhaseKind : int
{
    Liquid = 0,  // Newtonian liquid (water)
    Sediment = 1 // saturated sediment: yield, skeleton pressure, rheology (physics/Sediment*.H)
};

enum class RheologyModel : int
{
    // Herschel-Bulkley-Papanastasiou, Fourtakas & Rogers (2016) eq. 20 (the default)
    HerschelBulkleyPapanastasiou = 0,
    Bingham = 1, // mu = tau_y / |gammaDot| + mu_d, capped (the slides' "simple Bingham")
    MuI = 2      // mu(I) of Jop, Forterre & Pouliquen (2006), capped (physics/MuIRheology.H)
};

enum class PorePressureModel : int
{
    // The water pressure continued hydrostatically into the bed (physics/PorePressure.H): exact
    // Terzaghi effective stress at rest under any water depth.  The default.
    Hydrostatic = 0,
    // The slides' water EOS on the sediment density ratio, p = B_w ((rho/rho_sat0)^gamma - 1).
    EquationOfState = 1
};

// How the Drucker-Prager cone constants follow from phi and c (physics/DruckerPragerYield.H).
enum class YieldMatch : int
{
    ShearPlane = 0, // alpha_phi = tan(phi), k_c = c: Coulomb on the plane of shear (the default)
    PlaneStrain = 1 // alpha_phi = tan(phi)/sqrt(9 + 12 tan^2 phi), k_c = 3c/sqrt(...): the slides
};

// Friction of a cohesionless sediment on the walls (physics/WallFriction.H).
enum class WallFrictionModel : int
{
    Viscous = 0,      // the Morris wall term with the particle's apparent viscosity (the default)
    Coulomb = 1,      // on the base its tangential part bounded by alpha_phi times the normal force
    StaticCoulomb = 2 // on the base: held (the wall term at muMax) up to alpha_phi N, slides at it
};

// The viscous pairs of sediment (physics/ApparentViscosityTerm.H).
enum class SedimentViscousPairs : int
{
    Harmonic = 0, // Morris et al. (1997): r^2 + eta^2, the harmonic pair mean (the default)
    Series = 1    // max(r^2, eta^2); same-phase pairs: the series mean of an exponential mu
};

enum class SuspensionModel : int
{
    None = 0,
    Vand = 1 // Vand (1948): mu = mu_w exp(2.5 c_v / (1 - 39/64 c_v)), c_v <= cvMax
};

// One phase: its equation of state and, for sediment, the soil and rheology constants.
template <class Real> struct PhaseParameters
{
    PhaseKind kind = PhaseKind::Liquid;
    Real rho0 = Real(1000); // reference density (sediment: the saturated density)
    Real c0 = Real(20);
    Real gamma = Real(7);
    Real nu = Real(1e-6); // liquid: kinematic viscosity (also the suspension's base viscosity)

    // --- sediment only
    Real porosity = Real(0.4);
    Real grainDensity = Real(0);  // > 0: rho0 = n rho_w + (1 - n) rho_grain (finaliseParameters)
    Real frictionAngle = Real(0); // [rad]
    Real cohesion = Real(0);      // [Pa]
    YieldMatch yieldMatch = YieldMatch::ShearPlane;
    RheologyModel rheology = RheologyModel::HerschelBulkleyPapanastasiou;
    Real consistency = Real(0);      // K of HBP / mu_d of Bingham [Pa s^n]
    Real powerIndex = Real(1);       // n of HBP
    Real papanastasiouM = Real(100); // m of HBP [s]
    Real muMax = Real(1000);         // cap of the apparent viscosity [Pa s]
    Real permeability = Real(0);     // Darcy permeability k [m/s]; 0: no seepage force
    SuspensionModel suspension = SuspensionModel::None;
    Real cvMax = Real(0.3);
    // 1: unyielded particles of this phase keep their positions (the seed slides' bed: "below a
    // critical level of deformation sediment particles remain still", IntegrateParticle.H);
    // 0: they move with their velocity, the regularised rheology alone keeping them near-rigid,
    // as a viscoplastic fluid whose unyielded plug translates (Bingham or Herschel-Bulkley flow
    // in a channel: held still, the plug would stay behind while the sheared layers slide past).
    int holdUnyielded = 1;
    WallFrictionModel wallFriction = WallFrictionModel::Viscous;
    // Artificial viscosity coefficient of the pairs with a particle of this sediment phase
    // (physics/SedimentArtificialViscosity.H); < 0: Parameters::alpha (finaliseParameters).
    Real artificialAlpha = Real(-1);
    // The same on its pairs with wall particles; < 0: artificialAlpha (finaliseParameters).
    Real wallArtificialAlpha = Real(-1);
    // 1 (with wallFriction Coulomb or StaticCoulomb): on the base only the normal part of the wall
    // pairs' artificial viscosity (physics/BaseImpactDamping.H); 0: all of it.
    int baseImpactDamping = 0;
    // mu(I) (physics/MuIRheology.H); defaults: the glass beads of Jop et al. (2006)
    Real muS = Real(0);                   // static friction mu_s; 0: tan(frictionAngle)
    Real mu2 = Real(0);                   // limiting friction mu_2; 0: mu_s + tan 32.76 - tan 20.9
    Real muI0 = Real(0.279);              // I0
    Real muIGrainDiameter = Real(0.5e-3); // d [m]
    Real muIGrainDensity = Real(0);       // rho_s [kg/m^3]; 0: grainDensity (which must be > 0)

    // --- derived by finaliseParameters()
    Real B = Real(0);          // Tait constant
    Real yieldAlpha = Real(0); // yield cone slope alpha_phi = tan(phi) (DruckerPragerYield.H)
    Real yieldKappa = Real(0); // yield cone intercept k_c = c
    Real seepageCoefficient = Real(0); // n rho_w |g| / k (Darcy), 0 without permeability
};

template <class Real> struct Parameters
{
    // --- geometry and kernel
    int dimension = 2; // 2: x-z plane (y = 0, gravity along -z); 3
    KernelType kernel = KernelType::WendlandC2;
    Real dp = Real(0.01);   // initial inter-particle distance
    Real coefh = Real(1.5); // h = coefh * dp
    CellSizeMode cellSizeMode = CellSizeMode::TwoH;

    // --- fluid and equation of state (Tait).  rho0, c0 and gamma are those of phase 0 (walls use
    // them); with numPhases > 1 finaliseParameters copies them from phase[0].
    Real rho0 = Real(1000);
    Real c0 = Real(20); // reference speed of sound, >= 10 * maximum expected speed
    Real gamma = Real(7);
    PressureGradientForm pressureGradient = PressureGradientForm::SumOverProduct;

    // --- phases.  numPhases = 0: one liquid phase from rho0, c0, gamma, nu (finaliseParameters).
    int numPhases = 0;
    PhaseParameters<Real> phase[maxPhases];
    PorePressureModel porePressure = PorePressureModel::Hydrostatic;

    // --- viscosity
    ViscosityModel viscosity = ViscosityModel::Artificial;
    Real alpha = Real(0.01);                // artificial viscosity coefficient
    Real nu = Real(1e-6);                   // kinematic viscosity (laminar, laminar + SPS)
    Real viscosityBoundaryFactor = Real(1); // multiplies the viscous term of fluid-boundary pairs
    Real smagorinsky = Real(0.12);          // Cs, Dalrymple & Rogers (2006)
    Real blin = Real(0.0066);               // CI, Dalrymple & Rogers (2006)
    // The viscous term of the pairs with a sediment particle (physics/ApparentViscosityTerm.H).
    SedimentViscousPairs sedimentPairs = SedimentViscousPairs::Harmonic;

    // --- density diffusion
    DensityDiffusionModel diffusion = DensityDiffusionModel::Fourtakas;
    Real delta = Real(0.1);

    // --- forces
    Vec3<Real> gravity{0, 0, Real(-9.81)};
    Vec3<Real> bodyForce{0, 0, 0}; // constant acceleration added to fluid particles

    // --- particle shifting (Lind et al. 2012, Skillen et al. 2013)
    ShiftingModel shifting = ShiftingModel::None;
    Real shiftingA = Real(2);             // dr = -A h |u| dt grad C
    Real shiftingMaxFraction = Real(0.1); // |dr| <= shiftingMaxFraction * dp
    Real shiftingTensileR = Real(0.2);    // Lind et al. (2012) eq. 13: R and n
    Real shiftingTensileN = Real(4);
    Real freeSurfaceThreshold = Real(0); // div(r) below it: free surface; 0: 1.5 (2-D) or 2.4 (3-D)

    // --- walls
    BoundaryModel boundary = BoundaryModel::Dbc;
    // mDBC only: 0 keeps the wall velocity (English et al. 2022); 1 no-slip, the wall particle
    // velocity set to 2 u_wall - u_ghost so that the velocity vanishes (relative to the wall) at
    // the wall surface, midway between particle and ghost node.
    int mdbcNoSlip = 0;
    // mDBC only: 1 solves the ghost node's corrected interpolation for (value, h grad value), a
    // system whose pivots do not depend on the unit of length; 0 (default) in SI units, which
    // falls back to the Shepard value in the first wall layer where dp < 1.6 mm
    // (ModifiedDynamicBoundary.H).
    int mdbcScaledSystem = 0;
    int numMotions = 0;
    PrescribedMotion<Real> motion[maxPrescribedMotions];

    // --- time integration
    TimeIntegrator integrator = TimeIntegrator::Symplectic;
    int verletEulerEvery = 40;
    Real cfl = Real(0.2);
    Real dtMin =
        Real(0); // dt below it: the step is taken with dtMin and counted (DualSPHysics DtMin)
    Real dtFixed = Real(0); // > 0: constant time step instead of the criteria

    // --- exclusion limits (a particle beyond them is taken out and reported)
    Real rhoMinFactor = Real(0.7); // rho < rhoMinFactor * rho0
    Real rhoMaxFactor = Real(1.3); // rho > rhoMaxFactor * rho0
    Real speedMax = Real(1e30);    // |u| > speedMax

    // --- domain: particles outside [domainMin, domainMax] are excluded, except along periodic axes
    Vec3<double> domainMin{0, 0, 0};
    Vec3<double> domainMax{1, 0, 1};
    int periodic[3] = {0, 0, 0};

    // --- derived by finaliseParameters()
    Real h = Real(0);           // smoothing length
    Real support = Real(0);     // kernel support radius 2h
    Real support2 = Real(0);    // support^2 in Real (the interaction's reciprocal path)
    Real B = Real(0);           // Tait constant c0^2 rho0 / gamma
    Real eta2 = Real(0);        // 0.01 h^2, the singularity guard of the viscous terms
    Real kernelAlpha = Real(0); // kernel normalisation for this dimension
    Real wDp = Real(0);         // W(dp), the reference of the shifting tensile term
    Real freeSurfaceDivr = Real(0);
    // 1 / (rho_w |g| dp), the pore-pressure sweep's wetting ramp (physics/PorePressure.H)
    Real invWettingPressure = Real(0);
    int multiphase = 0;  // more than one phase or a sediment phase: the multiphase interaction
    int liquidPhase = 0; // the first liquid phase (pore water, suspension base viscosity)
};

} // namespace scour::sph
