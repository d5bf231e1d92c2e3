// Engine-level physics tests of the sediment skeleton (issue 5; label physics): a submerged bed
// at rest (Terzaghi skeleton pressure), a dry bed (no pore pressure without water, DBC and mDBC
// walls), an infinite slope below and above the friction angle, a finite wedge steeper than it
// coming to rest at it.  Coarse 2-D, each test a few to 40 s on one core.
#include "SphTestCases.H"

#include "setup/LayeredHydrostatic.H"
#include "solver/Solver.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

using namespace scour::sph;
using namespace scour::sph::test;

namespace
{

constexpr double g = 9.81;
constexpr double pi = 3.14159265358979323846;

double radians(double deg)
{
    return deg * pi / 180.0;
}

// Water (phase 0) and the saturated sand of the 3-D mobile-bed case of model.md (phase 1):
// porosity 0.42, grain density 2.63 rho_w, cohesion 100 Pa, HBP m = 100 s, n = 1.8, K = 150 Pa s^n.
Parameters<double> waterAndSand(double dp, double c0)
{
    Parameters<double> p;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = 1.5;
    p.numPhases = 2;
    p.phase[0].kind = PhaseKind::Liquid;
    p.phase[0].rho0 = 1000;
    p.phase[0].c0 = c0;
    p.phase[0].nu = 1e-6;
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.porosity = 0.42;
    s.grainDensity = 2630;
    s.c0 = c0;
    s.frictionAngle = radians(30);
    s.cohesion = 100;
    s.rheology = RheologyModel::HerschelBulkleyPapanastasiou;
    s.papanastasiouM = 100;
    s.powerIndex = 1.8;
    s.consistency = 150;
    s.muMax = 150;
    p.viscosity = ViscosityModel::Artificial;
    p.alpha = 0.1;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.boundary = BoundaryModel::Dbc;
    return p;
}

double seconds(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

namespace
{

// A bed of depth d under still water of depth hw, periodic along x over width W, a bottom wall of
// 3 layers; the layered hydrostatic initial state (setup/LayeredHydrostatic.H) with the pore
// pressure initialised to the water pressure continued into the bed.
Case submergedBed(double W, double d, double hw, double dp)
{
    Case c;
    const double H = d + hw;
    c.params = waterAndSand(dp, 10 * std::sqrt(g * H));
    Parameters<double>& p = c.params;
    const int layers = 3;
    p.periodic[0] = 1;
    p.domainMin = {0, 0, -(layers + 1) * dp};
    p.domainMax = {W, 0, 2 * H};
    HydrostaticLayers col;
    col.bedTop = d;
    col.waterSurface = H;
    fillBox(c.particles, {0, 0, 0}, {W, 0, d}, dp, 2, 1000, fluidCode(1),
            [&](const Vec3<double>& x) { return layeredDensity(x.z, 1, col, p); });
    const std::size_t nSed = c.particles.size();
    fillBox(c.particles, {0, 0, d}, {W, 0, H}, dp, 2, 1000, fluidCode(0),
            [&](const Vec3<double>& x) { return layeredDensity(x.z, 0, col, p); });
    const std::size_t nFluid = c.particles.size();
    TankWalls bottom;
    bottom.xMin = bottom.xMax = false;
    addTankWalls(c.particles, {0, 0, 0}, {W, 0, H}, dp, layers, 2, 1000, kindFixedBoundary, bottom);
    for (std::size_t i = nFluid; i < c.particles.size(); ++i)
    {
        c.particles.density[i] = layeredDensity(c.particles.position[i].z, 0, col, p);
    }
    setMassesFromDensity(c.particles, 0, c.particles.size(), dp, 2);
    c.particles.porePressure.assign(c.particles.size(), 0.0);
    for (std::size_t i = 0; i < nSed; ++i)
    {
        c.particles.porePressure[i] = layeredPorePressure(c.particles.position[i].z, col, p);
    }
    return c;
}

// A dry sand layer (phase 1) of width W and depth d on a floor of `layers` wall layers, periodic
// along x; the lithostatic densities from the pressure of `pressure` (its gravity: the slope
// tests give the slope-normal part only).
void addDryLayerOnFloor(ParticleSet& ps, double W, double d, double dp, int layers,
                        const Parameters<double>& pressure)
{
    HydrostaticLayers dry;
    dry.dry = true;
    dry.bedTop = d;
    fillBox(ps, {0, 0, 0}, {W, 0, d}, dp, 2, 1000, fluidCode(1),
            [&](const Vec3<double>& x) { return layeredDensity(x.z, 1, dry, pressure); });
    const std::size_t nSand = ps.size();
    TankWalls bottom;
    bottom.xMin = bottom.xMax = false;
    addTankWalls(ps, {0, 0, 0}, {W, 0, d}, dp, layers, 2, 1000, kindFixedBoundary, bottom);
    for (std::size_t i = nSand; i < ps.size(); ++i)
    {
        ps.density[i] = layeredDensity(ps.position[i].z, 0, dry, pressure);
    }
    setMassesFromDensity(ps, 0, ps.size(), dp, 2);
}

} // namespace

// The 3-D mobile-bed sand of model.md as a 2-D bed 84 mm deep (10 particles, dp = 8.4 mm) under
// 50 mm of still water, periodic along x (18 dp), at rest for 5 s.  Time step: the sound-speed
// limit 0.2 h / c0 = 2.2e-4 s (c0 = 10 sqrt(g H) = 11.5 m/s) and the viscous limit
// 0.125 h^2 rho_sat / muMax = 2.6e-4 s at muMax = 150 Pa s, the sediment viscosity of the
// model.md table: a bed at rest is entirely at the cap (mu = tau_y m > muMax), so muMax sets the
// step; at the engine's default 1000 Pa s the step would be 6.7 times smaller (23 000 steps
// instead of 3 400 a second) for the same statics, since the yield check compares the stress the
// creeping skeleton carries, mu |gammaDot|, whose equilibrium value does not depend on mu.
// Tolerances (the issue's): at every 0.25 s fewer than 1% of the sediment particles yielded; the
// top row of the bed settles by less than 1 dp (mean over the row); at t = 5 s the skeleton
// pressure of every sediment particle deeper than one kernel support (d > 2h: above it the
// kernel straddles the density jump of the interface) within 5% of (1 - n)(rho_s - rho_w) g d.
// Measured: no particle yielded, no settlement (unyielded sediment does not move), skeleton
// pressure error 15% at 0.25 s (the water column and the SPH pressure at the density jump settle
// from the linear hydrostatic start) decreasing to 5.5% at 2 s and 1.4% at 5 s.
TEST(SedimentBed, SubmergedBedAtRest)
{
    const double d = 0.084, hw = 0.05, dp = d / 10, W = 18 * dp;
    Case c = submergedBed(W, d, hw, dp);
    const Parameters<double>& p = c.params;
    const double h = p.coefh * dp;
    auto solver = makeSolver({testBackend(), false}, c.params, c.particles);
    const double rhoSat = solver->parameters().phase[1].rho0;
    const double skeletonWeight = (1 - 0.42) * (2630 - 1000) * g; // (1 - n)(rho_s - rho_w) g
    EXPECT_NEAR(rhoSat - 1000, (1 - 0.42) * (2630 - 1000), 1e-3); // float parameters
    const auto t0 = std::chrono::steady_clock::now();
    double settle = 0, skeletonError = 0;
    std::size_t maxYielded = 0, sediment = 0;
    for (double t = 0.25; t <= 5.0 + 1e-9; t += 0.25)
    {
        solver->advanceTo(t);
        const ParticleSet ps = solver->particles();
        std::size_t yielded = 0, top = 0;
        double topDz = 0;
        sediment = 0;
        skeletonError = 0;
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            if (!isFluid(ps.type[i]) || phaseIndex(ps.type[i]) != 1)
            {
                continue;
            }
            ++sediment;
            yielded += ps.yielded[i];
            const Vec3<double>& x0 = c.particles.position[ps.id[i]];
            if (x0.z > d - dp)
            {
                topDz += x0.z - ps.position[i].z;
                ++top;
            }
            const double depth = d - ps.position[i].z;
            if (depth > 2 * h)
            {
                const double exact = skeletonWeight * depth;
                skeletonError =
                    std::max(skeletonError, std::fabs(ps.skeletonPressure[i] - exact) / exact);
            }
        }
        maxYielded = std::max(maxYielded, yielded);
        settle = topDz / double(top);
        EXPECT_LT(double(yielded), 0.01 * double(sediment)) << "t = " << t;
        EXPECT_LT(settle, dp) << "t = " << t;
    }
    EXPECT_EQ(sediment, 180u);
    EXPECT_LT(skeletonError, 0.05);
    EXPECT_TRUE(solver->excluded().empty());
    std::cout << "bed at rest: yielded at most " << maxYielded << "/" << sediment << ", settled "
              << settle / dp << " dp, skeleton pressure error " << skeletonError << " at t = 5 s ("
              << seconds(t0) << " s)\n";
}

namespace
{

// Dry sand as a single sediment phase in air: the engine needs a liquid phase (the pore fluid of
// the sediment, the EOS of the walls), phase 0, here water without particles; the sand, phase 1,
// has the dry bulk density (1 - n) rho_s = 0.6 x 2650 = 1590 kg/m^3 set directly (grainDensity
// 0), friction angle phi, no cohesion.  Rheology: HBP with m = 100 s, n = 1, K = 1 Pa s (a small
// plastic viscosity: the yielded sand is close to a Coulomb-plastic material).
Parameters<double> drySand(double dp, double c0, double phiDegrees, double muMax)
{
    Parameters<double> p;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = 1.5;
    p.numPhases = 2;
    p.phase[0].kind = PhaseKind::Liquid;
    p.phase[0].rho0 = 1000;
    p.phase[0].c0 = c0;
    p.phase[0].nu = 1e-6;
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.porosity = 0.4;
    s.grainDensity = 0;
    s.rho0 = 0.6 * 2650;
    s.c0 = c0;
    s.frictionAngle = radians(phiDegrees);
    s.cohesion = 0;
    s.rheology = RheologyModel::HerschelBulkleyPapanastasiou;
    s.papanastasiouM = 100;
    s.powerIndex = 1;
    s.consistency = 1;
    s.muMax = muMax;
    p.viscosity = ViscosityModel::Artificial;
    p.alpha = 0.1;
    p.diffusion = DensityDiffusionModel::Fourtakas;
    p.boundary = BoundaryModel::Dbc;
    return p;
}

// The sand model of a slope test: the HBP sand of drySand on the viscous wall (the default), or
// the one model of the collapses in testGranularCollapse.C, mu(I) sand on the static Coulomb base
// with the wall pairs' artificial viscosity as the base's impact damping (docs/sedimentModel.md,
// "Granular collapse (session 7)", "(session 8)" and "(session 9)").
enum class SandModel
{
    HbpViscousWall,
    MuIStaticCoulombBase
};

// mu(I) with the sand's friction (Jop, Forterre & Pouliquen 2006): mu_s = tan(phi), mu_2 = mu_s
// plus Jop et al.'s increment tan(32.76 deg) - tan(20.9 deg) (the engine's default), I0 = 0.279,
// d = 0.5 mm, rho_s = 2650 kg/m^3 (the grains of the bulk density 0.6 x 2650), on the static
// Coulomb base (sphProperties wallFriction staticCoulomb, WallFriction.H), the artificial
// viscosity alpha = 0.1 on the sand's own pairs and on its wall pairs, there as the base's
// impact damping (sphProperties baseImpactDamping yes, BaseImpactDamping.H: on the base only its
// normal part, counted in the base's normal force; the base's tangential friction is the static
// Coulomb law alone).  The walls and the cap muMax stay those of each test's set-up (the wedge:
// mDBC and 1000 Pa s as the collapses; the infinite slope: DBC and 100 Pa s, see there).
void useSandModel(Parameters<double>& p, SandModel model)
{
    if (model == SandModel::MuIStaticCoulombBase)
    {
        PhaseParameters<double>& s = p.phase[1];
        s.rheology = RheologyModel::MuI;
        s.muS = 0;
        s.mu2 = 0;
        s.muI0 = 0.279;
        s.muIGrainDiameter = 0.5e-3;
        s.muIGrainDensity = 2650;
        s.wallFriction = WallFrictionModel::StaticCoulomb;
        s.baseImpactDamping = 1;
    }
}

} // namespace

// Dry pore pressure (a bed in air: the liquid phase exists without particles): the
// hydrostatic sweep must give p_pw = 0 when no water is in reach (PorePressure.H; before the
// rule that only water-connected neighbours count, the sweep relaxed to p = C - rho_w g z and
// reached 600 Pa in a dry heap 0.1 m high).  A dry sand layer 84 mm deep (10 particles),
// periodic along x, at rest for 0.5 s: every sand particle's pore pressure exactly 0 at each
// 0.1 s, its skeleton pressure equal to its total pressure, and, deeper than 2h, within 5% of the
// lithostatic rho_d g d (the same tolerance as the submerged bed; measured below).
namespace
{

void runDryBed(BoundaryModel boundary)
{
    const double d = 0.084, dp = d / 10, W = 18 * dp;
    Case c;
    c.params = drySand(dp, 10 * std::sqrt(g * d), 32, 100);
    Parameters<double>& p = c.params;
    p.boundary = boundary;
    const int layers = 3;
    p.periodic[0] = 1;
    p.domainMin = {0, 0, -(layers + 1) * dp};
    p.domainMax = {W, 0, 2 * d};
    addDryLayerOnFloor(c.particles, W, d, dp, layers, p);
    auto solver = makeSolver({testBackend(), false}, c.params, c.particles);
    const Parameters<double> f = solver->parameters();
    const double h = p.coefh * dp, rhoDry = f.phase[1].rho0, B = f.phase[1].B;
    double maxPore = 0, skeletonError = 0;
    for (double t = 0.1; t <= 0.5 + 1e-9; t += 0.1)
    {
        solver->advanceTo(t);
        const ParticleSet ps = solver->particles();
        skeletonError = 0;
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            if (!isFluid(ps.type[i]))
            {
                continue;
            }
            maxPore = std::max(maxPore, std::fabs(ps.porePressure[i]));
            const double total = B * (std::pow(ps.density[i] / rhoDry, 7) - 1);
            EXPECT_NEAR(ps.skeletonPressure[i], total, 1e-3 * total + 1e-3);
            const double depth = d - ps.position[i].z;
            if (depth > 2 * h)
            {
                const double exact = rhoDry * g * depth;
                skeletonError =
                    std::max(skeletonError, std::fabs(ps.skeletonPressure[i] - exact) / exact);
            }
        }
        EXPECT_EQ(maxPore, 0.0) << "t = " << t;
    }
    EXPECT_LT(skeletonError, 0.05);
    EXPECT_TRUE(solver->excluded().empty());
    std::cout << "dry bed (" << (boundary == BoundaryModel::Mdbc ? "mDBC" : "DBC")
              << "): max |pore pressure| " << maxPore << " Pa, skeleton pressure error "
              << skeletonError << " at t = 0.5 s\n";
}

} // namespace

TEST(SedimentBed, DryBedHasNoPorePressure)
{
    runDryBed(BoundaryModel::Dbc);
}

// The same dry bed on mDBC walls (English et al. 2022), same tolerances.  The walls extrapolate
// the pressure of each phase's own EOS and take the density of the walls' (water) EOS at it
// (ModifiedDynamicBoundary.H); extrapolating the sand density itself and reading it through the
// water EOS gave the wall a pressure B_w ((1590/1000)^7 - 1), 25 B_w, and blew the bed apart
// (the first sand row was excluded for density above the limit within 2 ms).
TEST(SedimentBed, DryBedOnMdbcWalls)
{
    runDryBed(BoundaryModel::Mdbc);
}

namespace
{

struct LayerState
{
    double yieldedFraction = 0, maxYieldedFraction = 0; // at the end, largest over the samples
    double meanSpeed =
        0; // mean |u_x| of the sand at the end (unyielded sand counts 0: it is still)
};

// Dry sand layer 84 mm deep (10 particles) on a bottom wall, periodic along x (an infinite
// slope), gravity tilted by theta; lithostatic start with the slope-normal gravity g cos(theta).
LayerState tiltedLayer(double thetaDegrees, double phiDegrees, double endTime,
                       SandModel model = SandModel::HbpViscousWall)
{
    const double d = 0.084, dp = d / 10, W = 18 * dp, th = radians(thetaDegrees);
    Case c;
    c.params = drySand(dp, 10 * std::sqrt(g * d), phiDegrees, 100);
    useSandModel(c.params, model);
    Parameters<double>& p = c.params;
    const int layers = 3;
    p.periodic[0] = 1;
    p.domainMin = {0, 0, -(layers + 1) * dp};
    p.domainMax = {W, 0, 2 * d};
    Parameters<double> normal = p; // the slope-normal part of gravity sets the initial pressure
    normal.gravity = {0, 0, -g * std::cos(th)};
    p.gravity = {g * std::sin(th), 0, -g * std::cos(th)};
    addDryLayerOnFloor(c.particles, W, d, dp, layers, normal);
    auto solver = makeSolver({testBackend(), false}, c.params, c.particles);
    LayerState s;
    for (double t = 0.1; t <= endTime + 1e-9; t += 0.1)
    {
        solver->advanceTo(t);
        const ParticleSet ps = solver->particles();
        std::size_t n = 0, y = 0;
        double sum = 0;
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            if (isFluid(ps.type[i]))
            {
                ++n;
                y += ps.yielded[i];
                sum += ps.yielded[i] ? std::fabs(ps.velocity[i].x) : 0.0;
            }
        }
        s.yieldedFraction = double(y) / double(n);
        s.meanSpeed = sum / double(n);
        s.maxYieldedFraction = std::max(s.maxYieldedFraction, s.yieldedFraction);
    }
    EXPECT_TRUE(solver->excluded().empty()) << "theta = " << thetaDegrees;
    return s;
}

} // namespace

// Slopes: a dry sand layer (phi = 32 degrees, no cohesion) on an infinite incline (periodic
// along the slope, gravity tilted by theta), 0.5 s from the lithostatic start.  The stress of an
// infinite slope is known exactly, tau = rho g (H - z) sin(theta) and P = rho g (H - z)
// cos(theta): the layer must stand below theta = phi and fail above it (the angle of repose is
// what phi means; DruckerPragerYield.H).  Tolerances: 2 degrees below phi no particle yields at
// any sample (every 0.1 s); 2 and 10 degrees above phi (the "10 degrees steeper") at
// least 90% of the sand has yielded at 0.5 s and moves at a mean speed above 0.1 m/s (a Coulomb
// layer accelerates at g (sin(theta) - tan(phi) cos(theta)) = 0.40 and 2.0 m/s^2).  Measured:
// none yielded at 30 degrees; at 34 degrees 96% yielded, mean speed 0.47 m/s; at 42 degrees
// 99%, 1.04 m/s, accelerating at 1.7 m/s^2 over the last 0.2 s (Coulomb: 2.0).  With the
// slides' cone constants (alpha_phi = tan(phi)/sqrt(9 + 12 tan^2 phi) applied to P) the
// failure angle would be atan(alpha_phi) = 9.6 degrees: before the change (and the dry pore
// pressure rule of PorePressure.H) a finite 27-degree slope of this sand flattened to 3 degrees
// within 0.5 s.
namespace
{

void infiniteSlopeFailsAtTheFrictionAngle(SandModel model)
{
    const double phi = 32;
    const LayerState below = tiltedLayer(phi - 2, phi, 0.5, model);
    EXPECT_EQ(below.maxYieldedFraction, 0.0);
    EXPECT_EQ(below.meanSpeed, 0.0);
    for (double theta : {phi + 2, phi + 10})
    {
        const LayerState above = tiltedLayer(theta, phi, 0.5, model);
        // At least nine of the layer's ten rows: on the H100 (2026-12-14) the mu(I) sand at
        // phi + 2 kept exactly one row flagged unyielded (0.90; 0.97 on the CPU) while the layer
        // slid at 0.32 m/s: a row riding rigidly on the failed layer, which the speed bound below
        // counts as failing with it.
        EXPECT_GE(above.yieldedFraction, 0.9) << "theta = " << theta;
        EXPECT_GT(above.meanSpeed, 0.1) << "theta = " << theta;
        std::cout << "infinite slope at " << theta << " degrees: " << above.yieldedFraction
                  << " yielded, mean speed " << above.meanSpeed << " m/s at 0.5 s\n";
    }
}

} // namespace

TEST(SedimentBed, InfiniteSlopeFailsAtTheFrictionAngle)
{
    infiniteSlopeFailsAtTheFrictionAngle(SandModel::HbpViscousWall);
}

// The same criteria and set-up (DBC floor, muMax = 100 Pa s) with the sediment model and base
// law of the collapses (mu(I) sand on the static Coulomb base, the wall pairs' artificial
// viscosity as the base's impact damping, testGranularCollapse.C): measured at 30 degrees none
// yielded; at 34 degrees 98.9% yielded, mean speed 0.38 m/s; at 42 degrees 100%, 1.09 m/s (4 s
// on one core; session 8's model, no artificial viscosity on the wall pairs: 99%, 0.37 m/s and
// 100%, 1.09 m/s; session 7's, the whole term on the wall pairs: 97%, 0.36 m/s and 100%, 1.07
// m/s).  With the collapses' mDBC
// floor and muMax = 1000 Pa s it does not pass (docs/sedimentModel.md, "Granular collapse (session
// 7)"): with 1000 Pa s 10% of the sand at 30 degrees (one row's worth, presumably the top row,
// where p and so mu(I) p are near 0) is flagged yielded, mean speed 3 mm/s, on either floor; on
// mDBC with 100 Pa s 30 and 34 degrees pass and at 42 degrees only 80% is yielded (two rows' worth
// unyielded, presumably the bottom rows sliding on the base; not inspected), mean speed 0.82 m/s.
TEST(SedimentBed, InfiniteSlopeOfMuISandOnTheStaticCoulombBaseFailsAtTheFrictionAngle)
{
    infiniteSlopeFailsAtTheFrictionAngle(SandModel::MuIStaticCoulombBase);
}

namespace
{

struct Heap
{
    double slopeDegrees = 0; // least-squares slope of the free surface between 20% and 80% of
                             // the heap height
    double height = 0;       // highest particle top
    double toe = 0;          // furthest particle edge along the floor
};

// The free surface of a heap leaning on the wall x = 0: the top of the highest particle in each
// column of width dp, fitted by a straight line where it lies between 20% and 80% of the heap's
// height (the rounded crest and the toe, each about a kernel support wide, are left out).
Heap measureHeap(const ParticleSet& ps, double dp)
{
    Heap heap;
    std::vector<double> top;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (!isFluid(ps.type[i]))
        {
            continue;
        }
        const std::size_t column = std::size_t(std::max(0.0, ps.position[i].x / dp));
        top.resize(std::max(top.size(), column + 1), 0.0);
        top[column] = std::max(top[column], ps.position[i].z + 0.5 * dp);
        heap.toe = std::max(heap.toe, ps.position[i].x + 0.5 * dp);
    }
    heap.height = *std::max_element(top.begin(), top.end());
    double n = 0, sx = 0, sz = 0, sxx = 0, sxz = 0;
    for (std::size_t k = 0; k < top.size(); ++k)
    {
        if (top[k] > 0.2 * heap.height && top[k] < 0.8 * heap.height)
        {
            const double x = (double(k) + 0.5) * dp;
            n += 1;
            sx += x;
            sz += top[k];
            sxx += x * x;
            sxz += x * top[k];
        }
    }
    const double slope = (n * sxz - sx * sz) / (n * sxx - sx * sx);
    heap.slopeDegrees = -std::atan(slope) * 180.0 / pi;
    return heap;
}

} // namespace

// Slopes, the finite case (issue 5: "one 10 degrees steeper fails and comes to rest within 3
// degrees of the friction angle"): a dry sand wedge (phi = 32 degrees, no cohesion) 0.1 m high
// (20 dp) leaning on a wall, its free face at theta0 = phi + 10 = 42 degrees, on a floor, from a
// lithostatic start (the weight of the sand above each particle, vertical depth below the face).
// It must fail (the crest drops below 80% of its height) and come to rest with a face within 3
// degrees of phi: the angle of repose of a Coulomb material, what phi means (the infinite slope
// above).  At rest: between 6 and 8 T (T = sqrt(H0/g) = 0.1 s; Lube et al. 2004 give about 3 T for
// collapsing columns to stop) the face angle changes by less than 1 degree and the toe by
// less than 1 dp.  Walls: mDBC (English et al. 2022): on DBC walls the sand floats about 1.8 dp
// above the floor, out of reach of most wall particles, and the basal friction is lost (measured:
// a column of aspect ratio 2 ran out twice as far as on mDBC).  muMax = 1000 Pa s, the engine's
// default: a capped viscosity lets sediment below yield creep at a strain rate up to
// tau_y/muMax (about 10 s^-1 at the floor with the 100 Pa s of the beds above, 1 s^-1 here), and
// with 100 Pa s this wedge crept on to 15 degrees, as did one at 30 degrees (below phi), without
// ever stopping.  Measured: the face at 30.4 degrees at 6 T and at 8 T, the crest at 65% of its
// height, the toe advanced 3.1 dp; 37 s on one core (the time step is the viscous limit
// 0.125 h^2 rho/muMax = 1.1e-5 s).  The collapse of columns (issue 5) is not reached: see "Known
// gaps" in docs/sedimentModel.md.
namespace
{

void steeperWedgeComesToRestAtTheFrictionAngle(SandModel model)
{
    const double phi = 32, theta0 = phi + 10, dp = 0.005, H0 = 20 * dp;
    const double L0 = H0 / std::tan(radians(theta0)), Lf = 3 * L0;
    Case c;
    c.params = drySand(dp, 10 * std::sqrt(g * H0), phi, 1000);
    useSandModel(c.params, model);
    Parameters<double>& p = c.params;
    p.boundary = BoundaryModel::Mdbc;
    const int layers = 3;
    p.domainMin = {-(layers + 1) * dp, 0, -(layers + 1) * dp};
    p.domainMax = {Lf + (layers + 1) * dp, 0, 1.5 * H0};
    HydrostaticLayers dry;
    dry.dry = true;
    dry.bedTop = H0;
    ParticleSet box;
    fillBox(box, {0, 0, 0}, {L0, 0, H0}, dp, 2, 1000, fluidCode(1));
    for (std::size_t i = 0; i < box.size(); ++i)
    {
        const Vec3<double>& x = box.position[i];
        const double face = H0 - x.x * std::tan(radians(theta0));
        if (x.z <= face)
        {
            // The lithostatic density at the depth face - z below the face.
            const double rho = layeredDensity(x.z + H0 - face, 1, dry, p);
            c.particles.add(x, {0, 0, 0}, rho, rho * dp * dp, fluidCode(1));
        }
    }
    const std::size_t nSand = c.particles.size();
    TankWalls floor;
    floor.xMax = false;
    addTankWalls(c.particles, {0, 0, 0}, {Lf, 0, H0}, dp, layers, 2, 1000, kindFixedBoundary,
                 floor);
    for (std::size_t i = nSand; i < c.particles.size(); ++i)
    {
        c.particles.density[i] = layeredDensity(c.particles.position[i].z, 0, dry, p);
    }
    setMassesFromDensity(c.particles, nSand, c.particles.size(), dp, 2);
    const Heap initial = measureHeap(c.particles, dp);
    EXPECT_NEAR(initial.slopeDegrees, theta0, 2.0); // the set-up: the lattice staircase of the face

    const auto t0 = std::chrono::steady_clock::now();
    auto solver = makeSolver({testBackend(), false}, c.params, c.particles);
    const double T = std::sqrt(H0 / g);
    solver->advanceTo(6 * T);
    const Heap six = measureHeap(solver->particles(), dp);
    solver->advanceTo(8 * T);
    const Heap eight = measureHeap(solver->particles(), dp);
    EXPECT_LT(eight.height, 0.8 * initial.height);
    EXPECT_NEAR(eight.slopeDegrees, phi, 3.0);
    EXPECT_NEAR(eight.slopeDegrees, six.slopeDegrees, 1.0);
    EXPECT_NEAR(eight.toe, six.toe, dp);
    EXPECT_TRUE(solver->excluded().empty());
    std::cout << "wedge at " << theta0 << " degrees (initial fit " << initial.slopeDegrees
              << "): at 6 T face " << six.slopeDegrees << " degrees, at 8 T face "
              << eight.slopeDegrees << " degrees, crest " << eight.height / initial.height
              << " of its height, toe advanced " << (eight.toe - initial.toe) / dp << " dp ("
              << seconds(t0) << " s)\n";
}

} // namespace

TEST(SedimentBed, SteeperWedgeComesToRestAtTheFrictionAngle)
{
    steeperWedgeComesToRestAtTheFrictionAngle(SandModel::HbpViscousWall);
}

// The wedge with the one model of the collapses (testGranularCollapse.C): mu(I) sand on the
// static Coulomb base with the wall pairs' artificial viscosity as the base's impact damping, the
// same geometry, walls and criteria.  Measured (dp = 5 mm, 20 dp high): the face at 31.13
// degrees at 6 T and 30.51 at 8 T (within 3 degrees of phi = 32, moving 0.62), the crest at 62%
// of its height, the toe advanced 4.5 dp; 97 s on one core at a load average of 3-4 (session 8's
// model, no artificial viscosity on the wall pairs: 29.87 and 30.13; session 7's, the whole term
// on the wall pairs: 29.9 and 30.2; with no artificial viscosity at all, 27.4 and 29.3, moving
// 1.9 degrees: fails).  Not at a finer spacing (session 7, its model; this one not measured
// there): at dp = 3.125 mm (32 dp high) 25.0 and 27.0 degrees, still moving; mu(I) sand on the
// viscous wall 27.2 and 27.7, the default model of the test above 28.1 and 27.9: every model rests
// lower at that spacing (docs/sedimentModel.md, "Granular collapse (session 7)").  The Coulomb base
// (wallFriction coulomb) with the same mu(I) sand gives 26.7 and 28.0 degrees (fails: 5.3 below phi
// at 6 T, moving 1.3): below its bound the base's friction is the viscous wall term of the
// particle's own mu(I) p/|gammaDot|, which vanishes with p in the thin toe (WallFriction.H).
TEST(SedimentBed, SteeperWedgeOfMuISandOnTheStaticCoulombBaseComesToRestAtTheFrictionAngle)
{
    steeperWedgeComesToRestAtTheFrictionAngle(SandModel::MuIStaticCoulombBase);
}
