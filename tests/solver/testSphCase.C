// sphCase: the case dictionaries mapped onto the engine parameters (defaults, range checks,
// unknown keywords, the speed of sound from coefSound), the 2-D plane mapping and the exact
// round trip of the SPH cloud through a time directory.

#include "CaseAxes.H"
#include "DerivedNumbers.H"
#include "RunState.H"
#include "SphCase.H"
#include "SphCloud.H"
#include "core/ParticleType.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

using namespace scour;
using namespace scour::sphCase;
namespace fs = std::filesystem;

namespace
{

SphCase parse(const std::string& sphDict, const std::string& props = "",
              const std::string& g = "value (0 -9.81 0);")
{
    return parseSphCase(Dictionary::parse(sphDict, "/case/system/sphDict"),
                        Dictionary::parse(props, "/case/constant/sphProperties"),
                        Dictionary::parse(g, "/case/constant/g"));
}

std::string ioError(const std::string& sphDict, const std::string& props = "")
{
    try
    {
        parse(sphDict, props);
    }
    catch (const FatalIOError& e)
    {
        return e.what();
    }
    return "no error";
}

// The FatalIOError of a bad sphProperties (an empty FatalIOError when there is none).
FatalIOError propsError(const std::string& props)
{
    try
    {
        parse("", props);
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    return FatalIOError("no error", "", 0);
}

// A water column over a sediment layer on one vertical line (engine coordinates), dp 0.01:
// sediment centres 0.005..0.095, water 0.105..0.295 (fluid depth 0.3 m).
sph::ParticleSet waterOverSediment()
{
    sph::ParticleSet ps;
    for (int k = 0; k < 30; ++k)
    {
        ps.add({0.005, 0, 0.005 + 0.01 * k}, {0, 0, 0}, 1000, 0.1, sph::fluidCode(k < 10 ? 1 : 0));
    }
    ps.add({-0.005, 0, -0.005}, {0, 0, 0}, 1000, 0.1, sph::kindFixedBoundary);
    return ps;
}

fs::path freshDir(const std::string& name)
{
    const fs::path d =
        fs::temp_directory_path() / ("scourSphCase_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

} // namespace

TEST(SphCase, EmptyDictionariesGiveTheDocumentedDefaults)
{
    const SphCase c = parse("");
    EXPECT_EQ(c.parameters.dimension, 2);
    EXPECT_EQ(c.settings.plane, Plane::xy);
    EXPECT_DOUBLE_EQ(c.parameters.dp, 0.01);
    EXPECT_DOUBLE_EQ(c.parameters.coefh, 1.5);
    EXPECT_DOUBLE_EQ(c.parameters.cfl, 0.2);
    EXPECT_EQ(c.parameters.integrator, sph::TimeIntegrator::Symplectic);
    EXPECT_EQ(c.parameters.diffusion, sph::DensityDiffusionModel::Fourtakas);
    EXPECT_EQ(c.parameters.viscosity, sph::ViscosityModel::Artificial);
    EXPECT_EQ(c.parameters.boundary, sph::BoundaryModel::Dbc);
    EXPECT_DOUBLE_EQ(c.parameters.rho0, 1000);
    EXPECT_EQ(c.settings.cloudName, "sph");
    EXPECT_EQ(c.settings.device, "cpu");
    EXPECT_TRUE(c.settings.writeVTK);
    // x-y case gravity (0 -9.81 0) becomes the engine's -z.
    EXPECT_DOUBLE_EQ(c.parameters.gravity.x, 0);
    EXPECT_DOUBLE_EQ(c.parameters.gravity.y, 0);
    EXPECT_DOUBLE_EQ(c.parameters.gravity.z, -9.81);
}

TEST(SphCase, EntriesAreMappedOntoTheEngine)
{
    const SphCase c =
        parse("dimension 3; dp 0.02; kernel cubicSpline; CFL 0.1; timeScheme verlet;"
              "viscosity { model laminar; sedimentPairs series; } "
              "wallTreatment { model mDBC; noSlip yes; ghostSystem scaled; } "
              "pressureGradient monaghan;"
              "densityDiffusion { model MolteniColagrossi; delta 0.05; }"
              "motions { gate { velocity (0 0 1.5); tEnd 0.2; } }"
              "cloud water; precision double;",
              "phases (water); water { rho0 998; nu 1e-5; c0 30; }", "value (0 0 -9.81);");
    EXPECT_EQ(c.parameters.dimension, 3);
    EXPECT_DOUBLE_EQ(c.parameters.dp, 0.02);
    EXPECT_EQ(c.parameters.kernel, sph::KernelType::CubicSpline);
    EXPECT_DOUBLE_EQ(c.parameters.cfl, 0.1);
    EXPECT_EQ(c.parameters.integrator, sph::TimeIntegrator::Verlet);
    EXPECT_EQ(c.parameters.viscosity, sph::ViscosityModel::Laminar);
    EXPECT_EQ(c.parameters.boundary, sph::BoundaryModel::Mdbc);
    EXPECT_EQ(c.parameters.mdbcNoSlip, 1);
    EXPECT_EQ(c.parameters.mdbcScaledSystem, 1);
    EXPECT_EQ(c.parameters.sedimentPairs, sph::SedimentViscousPairs::Series);
    EXPECT_EQ(c.parameters.pressureGradient, sph::PressureGradientForm::Monaghan);
    EXPECT_EQ(c.parameters.diffusion, sph::DensityDiffusionModel::MolteniColagrossi);
    EXPECT_DOUBLE_EQ(c.parameters.delta, 0.05);
    EXPECT_EQ(c.parameters.numMotions, 1);
    EXPECT_DOUBLE_EQ(c.parameters.motion[0].velocity.z, 1.5);
    EXPECT_DOUBLE_EQ(c.parameters.motion[0].tEnd, 0.2);
    EXPECT_DOUBLE_EQ(c.parameters.rho0, 998);
    EXPECT_DOUBLE_EQ(c.parameters.nu, 1e-5);
    EXPECT_EQ(c.settings.cloudName, "water");
    EXPECT_TRUE(c.settings.doublePrecision);
    EXPECT_DOUBLE_EQ(c.settings.liquid().c0, 30);
}

TEST(SphCase, CellSizeAutoFollowsTheDeviceAndAGivenCellSizeStays)
{
    // cellSize auto (the default): cells of 2h on the CPU, of h on the GPU, from sphDict's
    // device or from applyDevice (scourSphFoam's -device); a given cellSize is kept on both.
    SphCase c = parse("");
    EXPECT_TRUE(c.settings.cellSizeAuto);
    EXPECT_EQ(c.parameters.cellSizeMode, sph::CellSizeMode::TwoH);
    applyDevice(c, "cuda");
    EXPECT_EQ(c.settings.device, "cuda");
    EXPECT_EQ(c.parameters.cellSizeMode, sph::CellSizeMode::H);
    applyDevice(c, "cpu");
    EXPECT_EQ(c.parameters.cellSizeMode, sph::CellSizeMode::TwoH);
    EXPECT_EQ(parse("device cuda;").parameters.cellSizeMode, sph::CellSizeMode::H);
    EXPECT_EQ(parse("device cuda; cellSize auto;").parameters.cellSizeMode, sph::CellSizeMode::H);
    for (const char* given : {"twoH", "h"})
    {
        const sph::CellSizeMode mode =
            std::string(given) == "h" ? sph::CellSizeMode::H : sph::CellSizeMode::TwoH;
        for (const char* device : {"cpu", "cuda"})
        {
            SphCase g = parse(std::string("cellSize ") + given + "; device " + device + ";");
            EXPECT_FALSE(g.settings.cellSizeAuto);
            EXPECT_EQ(g.parameters.cellSizeMode, mode) << given << " " << device;
            applyDevice(g, std::string(device) == "cpu" ? "cuda" : "cpu");
            EXPECT_EQ(g.parameters.cellSizeMode, mode) << given << " " << device;
        }
    }
}

TEST(SphCase, BadEntriesNameTheKeywordAndLine)
{
    EXPECT_NE(ioError("dp -0.01;").find("dp"), std::string::npos);
    EXPECT_NE(ioError("\n\nCFL 1.5;").find("line 3"), std::string::npos);
    EXPECT_NE(ioError("CFL 1.5;").find("(0, 1]"), std::string::npos);
    EXPECT_NE(ioError("kernel gaussian;").find("WendlandC2"), std::string::npos);
    EXPECT_NE(ioError("dp abc;").find("dp"), std::string::npos);
    const std::string unknown = ioError("dp 0.01;\nCLF 0.2;");
    EXPECT_NE(unknown.find("'CLF'"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("did you mean 'CFL'"), std::string::npos) << unknown;
    const std::string nested = ioError("viscosity { model artificial; alfa 0.02; }");
    EXPECT_NE(nested.find("did you mean 'alpha'"), std::string::npos) << nested;
    EXPECT_NE(ioError("", "liquid { rho0 1000; c0 20; coefSound 10; }").find("coefSound"),
              std::string::npos);
    EXPECT_NE(ioError("", "phases (liquid); liqiud { rho0 1000; }").find("liqiud"),
              std::string::npos);
    EXPECT_THROW(parse("", "", "value (0 -9.81 1);"), FatalIOError); // normal to the x-y plane
}

TEST(SphCase, SpeedOfSoundFromCoefSoundAndTheFluidDepth)
{
    SphCase c = parse("dp 0.01;", "liquid { coefSound 10; }");
    sph::ParticleSet ps;
    // A fluid column from z = 0.005 to 0.295 (centres): depth 0.29 + dp = 0.3 m.
    for (int k = 0; k < 30; ++k)
    {
        ps.add({0.005, 0, 0.005 + 0.01 * k}, {0, 0, 0}, 1000, 0.1, sph::kindFluid);
    }
    ps.add({-0.005, 0, -0.005}, {0, 0, 0}, 1000, 0.1, sph::kindFixedBoundary);
    completeParameters(c, ps);
    // c0 = coefSound sqrt(g H): 10 sqrt(9.81 * 0.3) (DualSPHysics' coefsound rule).
    EXPECT_NEAR(c.parameters.c0, 10 * std::sqrt(9.81 * 0.3), 1e-12);
    EXPECT_NEAR(c.parameters.B, c.parameters.c0 * c.parameters.c0 * 1000 / 7, 1e-6);
    EXPECT_NEAR(c.parameters.h, 0.015, 1e-15);
    // Default domain: the bounding box grown by max(10 % of the extent, 2h) on every side.
    EXPECT_NEAR(c.parameters.domainMin.x, -0.005 - 0.03, 1e-12);
    EXPECT_NEAR(c.parameters.domainMax.z, 0.295 + 0.03, 1e-12);
    const DerivedNumbers d = derivedNumbers(c.parameters, false);
    // At rest the acoustic criterion h/c0 is the smaller one: dt = CFL h / c0.
    EXPECT_NEAR(d.dtEstimate, 0.2 * 0.015 / c.parameters.c0, 1e-15);
    EXPECT_GT(d.bytesPerParticle, 100u);
}

TEST(SphCase, PlaneMappingIsAnInvolution)
{
    CaseAxes xy(2, Plane::xy, 0.0073);
    const sph::Vec3<double> e = xy.pointToEngine({0.1, 0.2, 0.0073});
    EXPECT_EQ(e.x, 0.1);
    EXPECT_EQ(e.y, 0.0);
    EXPECT_EQ(e.z, 0.2);
    const auto back = xy.pointToCase(e);
    EXPECT_EQ(back[0], 0.1);
    EXPECT_EQ(back[1], 0.2);
    EXPECT_EQ(back[2], 0.0073);
    CaseAxes yz(2, Plane::yz, 1.0);
    EXPECT_EQ(yz.vectorToEngine({5, 6, 7}).x, 6);
    EXPECT_EQ(yz.vectorToEngine({5, 6, 7}).z, 7);
}

TEST(SphCloud, RoundTripIsExactAndLeavesOutsideParticlesOutOfTheLagrangianCloud)
{
    const fs::path dir = freshDir("cloud");
    SphCloudData c;
    for (int i = 0; i < 5; ++i)
    {
        const double x = 0.1 + i / 3.0;
        c.position.push_back({x, x * x / 7.0, 0.0073});
        c.velocity.push_back({std::sqrt(2.0) * i, -1.0 / 3.0, 0});
        c.density.push_back(1000 + i / 9.0);
        c.pressure.push_back(i * 1.5);
        c.mass.push_back(0.1 / 3.0);
        c.phase.push_back(0);
        c.origId.push_back(10 + i);
        c.type.push_back(i < 2 ? 1 : 0);
        c.ghostOffset.push_back({i < 2 ? -0.01 : 0.0, 0, 0});
    }
    {
        TimeDirectoryWriter w(dir, "0");
        const std::size_t out = writeSphCloud(w, "sph", c, {3, -1, 4, 5, -1}, WriteOptions{});
        EXPECT_EQ(out, 2u);
        w.commit();
    }
    const SphCloudData r = readSphCloud(dir / "0", "sph");
    ASSERT_EQ(r.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i)
    {
        EXPECT_EQ(r.position[i], c.position[i]); // bitwise: binary sphParticles
        EXPECT_EQ(r.velocity[i], c.velocity[i]);
        EXPECT_EQ(r.density[i], c.density[i]);
        EXPECT_EQ(r.origId[i], c.origId[i]);
        EXPECT_EQ(r.type[i], c.type[i]);
        EXPECT_EQ(r.ghostOffset[i], c.ghostOffset[i]);
    }
    // The lagrangian cloud alone (what a hand-made 0/ holds): the 3 particles inside the mesh.
    fs::remove_all(dir / "0" / "uniform" / "lagrangian" / "sph" / "sphParticles");
    const SphCloudData l = readSphCloud(dir / "0", "sph");
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l.origId[0], 10);
    EXPECT_EQ(l.origId[1], 12);
    // ascii with writePrecision 6: half a unit in the 6th digit, 5e-6 relative.
    EXPECT_NEAR(l.density[2], c.density[3], 5e-6 * c.density[3]);
    fs::remove_all(dir);
}

TEST(SphCloud, NonPlanarTwoDimensionalCloudIsRefused)
{
    SphCloudData c;
    for (int i = 0; i < 2; ++i)
    {
        c.position.push_back({0.1 * i, 0.1, 0.001 * i});
        c.velocity.push_back({0, 0, 0});
        c.density.push_back(1000);
        c.mass.push_back(0.1);
        c.phase.push_back(0);
        c.origId.push_back(i);
        c.type.push_back(0);
        c.ghostOffset.push_back({0, 0, 0});
    }
    CaseAxes axes(2, Plane::xy);
    EXPECT_THROW(toEngine(c, axes), FatalError);
    c.position[1][2] = 0;
    const sph::ParticleSet ps = toEngine(c, axes);
    EXPECT_EQ(ps.position[1].x, 0.1);
    EXPECT_EQ(ps.position[1].z, 0.1);
}

TEST(RunState, RoundTripIsExact)
{
    const fs::path dir = freshDir("state");
    RunState s;
    s.time = 0.1 + 0.2; // not representable as a short decimal
    s.steps = 1234567;
    s.lastDeltaT = 1.0 / 3.0e4;
    s.normalCoordinate = 0.0073;
    {
        TimeDirectoryWriter w(dir, "0.3");
        writeRunState(w, s);
        w.commit();
    }
    const auto r = readRunState(dir / "0.3");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->time, s.time);
    EXPECT_EQ(r->steps, s.steps);
    EXPECT_EQ(r->lastDeltaT, s.lastDeltaT);
    EXPECT_EQ(r->normalCoordinate, s.normalCoordinate);
    fs::remove_all(dir);
}

TEST(SphCase, AnnotatedReferenceFilesReadAndShowTheDefaults)
{
    // etc/caseDicts/annotated/ documents every entry with its default: reading the files must
    // give exactly what empty dictionaries give, except sphProperties' phases, which names the
    // two phases of its water + sediment example (each with every default).
    const fs::path dir = fs::path(SCOUR_SOURCE_DIR) / "etc" / "caseDicts" / "annotated";
    const SphCase a =
        parseSphCase(Dictionary::read(dir / "sphDict"), Dictionary::read(dir / "sphProperties"),
                     Dictionary::parse("value (0 -9.81 0);", "/case/constant/g"));
    const SphCase e = parse("", "phases (water sediment); sediment { type sediment; }");
    const sph::Parameters<double>& p = a.parameters;
    const sph::Parameters<double>& q = e.parameters;
    EXPECT_EQ(p.dimension, q.dimension);
    EXPECT_EQ(p.kernel, q.kernel);
    EXPECT_EQ(p.dp, q.dp);
    EXPECT_EQ(p.coefh, q.coefh);
    EXPECT_EQ(p.cellSizeMode, q.cellSizeMode);
    EXPECT_EQ(p.pressureGradient, q.pressureGradient);
    EXPECT_EQ(p.integrator, q.integrator);
    EXPECT_EQ(p.verletEulerEvery, q.verletEulerEvery);
    EXPECT_EQ(p.cfl, q.cfl);
    EXPECT_EQ(p.dtMin, q.dtMin);
    EXPECT_EQ(p.dtFixed, q.dtFixed);
    EXPECT_EQ(p.diffusion, q.diffusion);
    EXPECT_EQ(p.delta, q.delta);
    EXPECT_EQ(p.viscosity, q.viscosity);
    EXPECT_EQ(p.alpha, q.alpha);
    EXPECT_EQ(p.viscosityBoundaryFactor, q.viscosityBoundaryFactor);
    EXPECT_EQ(p.sedimentPairs, q.sedimentPairs);
    EXPECT_EQ(p.smagorinsky, q.smagorinsky);
    EXPECT_EQ(p.blin, q.blin);
    EXPECT_EQ(p.shifting, q.shifting);
    EXPECT_EQ(p.shiftingA, q.shiftingA);
    EXPECT_EQ(p.shiftingMaxFraction, q.shiftingMaxFraction);
    EXPECT_EQ(p.shiftingTensileR, q.shiftingTensileR);
    EXPECT_EQ(p.shiftingTensileN, q.shiftingTensileN);
    EXPECT_EQ(p.freeSurfaceThreshold, q.freeSurfaceThreshold);
    EXPECT_EQ(p.boundary, q.boundary);
    EXPECT_EQ(p.mdbcNoSlip, q.mdbcNoSlip);
    EXPECT_EQ(p.mdbcScaledSystem, q.mdbcScaledSystem);
    EXPECT_EQ(p.rhoMinFactor, q.rhoMinFactor);
    EXPECT_EQ(p.rhoMaxFactor, q.rhoMaxFactor);
    EXPECT_EQ(p.speedMax, q.speedMax);
    EXPECT_EQ(p.numMotions, q.numMotions);
    EXPECT_EQ(p.rho0, q.rho0);
    EXPECT_EQ(p.gamma, q.gamma);
    EXPECT_EQ(p.nu, q.nu);
    EXPECT_EQ(p.porePressure, q.porePressure);
    ASSERT_EQ(p.numPhases, 2);
    ASSERT_EQ(q.numPhases, 2);
    for (int k = 0; k < 2; ++k)
    {
        SCOPED_TRACE(k);
        const sph::PhaseParameters<double>& x = p.phase[k];
        const sph::PhaseParameters<double>& y = q.phase[k];
        EXPECT_EQ(x.kind, y.kind);
        EXPECT_EQ(x.rho0, y.rho0);
        EXPECT_EQ(x.gamma, y.gamma);
        EXPECT_EQ(x.nu, y.nu);
        EXPECT_EQ(x.porosity, y.porosity);
        EXPECT_EQ(x.grainDensity, y.grainDensity);
        EXPECT_EQ(x.frictionAngle, y.frictionAngle);
        EXPECT_EQ(x.cohesion, y.cohesion);
        EXPECT_EQ(x.rheology, y.rheology);
        EXPECT_EQ(x.consistency, y.consistency);
        EXPECT_EQ(x.powerIndex, y.powerIndex);
        EXPECT_EQ(x.papanastasiouM, y.papanastasiouM);
        EXPECT_EQ(x.muMax, y.muMax);
        EXPECT_EQ(x.permeability, y.permeability);
        EXPECT_EQ(x.suspension, y.suspension);
        EXPECT_EQ(x.cvMax, y.cvMax);
        const PhaseProperties& u = a.settings.phases[std::size_t(k)];
        const PhaseProperties& v = e.settings.phases[std::size_t(k)];
        EXPECT_EQ(u.name, v.name);
        EXPECT_EQ(u.type, v.type);
        EXPECT_EQ(u.coefSound, v.coefSound);
        EXPECT_EQ(u.c0, v.c0);
        EXPECT_EQ(u.followLiquidC0, v.followLiquidC0);
        EXPECT_EQ(u.referenceDepth, v.referenceDepth);
    }
    EXPECT_EQ(a.settings.plane, e.settings.plane);
    EXPECT_EQ(a.settings.cloudName, e.settings.cloudName);
    EXPECT_EQ(a.settings.device, e.settings.device);
    EXPECT_EQ(a.settings.doublePrecision, e.settings.doublePrecision);
    EXPECT_EQ(a.settings.writeVTK, e.settings.writeVTK);
    EXPECT_EQ(a.settings.domainGiven, e.settings.domainGiven);
    EXPECT_EQ(a.settings.domainMargin, e.settings.domainMargin);
    // The single-phase default is one liquid called "liquid" with the same liquid entries.
    const SphCase one = parse("");
    ASSERT_EQ(one.settings.phases.size(), 1u);
    EXPECT_EQ(one.settings.phases[0].name, "liquid");
    EXPECT_EQ(one.parameters.numPhases, 1);
    EXPECT_EQ(one.parameters.phase[0].rho0, q.phase[0].rho0);
    EXPECT_EQ(one.settings.liquid().coefSound, e.settings.liquid().coefSound);
}

TEST(SphCase, TwoPhaseSedimentMapsOntoTheEngine)
{
    SphCase c = parse("dp 0.01; viscosity { model laminar; }",
                      "phases (water sand);\n"
                      "porePressure equationOfState;\n"
                      "water { rho0 1000; coefSound 10; nu 1e-6; }\n"
                      "sand\n"
                      "{\n"
                      "    type sediment; porosity 0.42; grainDensity 2630;\n"
                      "    frictionAngle 35; cohesion 100; permeability 0.001;\n"
                      "    yieldMatch planeStrain;\n"
                      "    rheology { model HerschelBulkleyPapanastasiou; m 90; n 1.8; mu 150; "
                      "muMax 800; }\n"
                      "    suspension { model Vand; cvMax 0.25; }\n"
                      "}\n");
    const sph::Parameters<double>& p = c.parameters;
    EXPECT_EQ(p.phase[1].yieldMatch, sph::YieldMatch::PlaneStrain);
    ASSERT_EQ(p.numPhases, 2);
    EXPECT_EQ(p.porePressure, sph::PorePressureModel::EquationOfState);
    EXPECT_EQ(p.phase[0].kind, sph::PhaseKind::Liquid);
    const sph::PhaseParameters<double>& s = p.phase[1];
    EXPECT_EQ(s.kind, sph::PhaseKind::Sediment);
    // rho_sat = n rho_w + (1 - n) rho_s (analytic_formulas.md section 1), the same arithmetic:
    // exactly (1945.4 kg/m^3).
    EXPECT_EQ(s.rho0, 0.42 * 1000 + (1 - 0.42) * 2630);
    EXPECT_EQ(c.settings.phases[1].rho0, s.rho0);
    EXPECT_EQ(s.porosity, 0.42);
    EXPECT_EQ(s.cohesion, 100);
    EXPECT_EQ(s.rheology, sph::RheologyModel::HerschelBulkleyPapanastasiou);
    EXPECT_EQ(s.papanastasiouM, 90);
    EXPECT_EQ(s.powerIndex, 1.8);
    EXPECT_EQ(s.consistency, 150);
    EXPECT_EQ(s.muMax, 800);
    EXPECT_EQ(s.permeability, 0.001);
    EXPECT_EQ(s.suspension, sph::SuspensionModel::Vand);
    EXPECT_EQ(s.cvMax, 0.25);
    const double phi = 35 * std::acos(-1.0) / 180;
    EXPECT_NEAR(s.frictionAngle, phi, 1e-15);

    completeParameters(c, waterOverSediment());
    // Drucker-Prager with yieldMatch planeStrain (analytic_formulas.md section 6, Bui et al. 2008):
    // alpha_phi = tan(phi)/sqrt(9 + 12 tan^2 phi), k_c = 3c/sqrt(9 + 12 tan^2 phi); to round-off
    // of a few operations (1e-14 relative).
    const double t = std::tan(phi), root = std::sqrt(9 + 12 * t * t);
    EXPECT_NEAR(p.phase[1].yieldAlpha, t / root, 1e-14 * t / root);
    EXPECT_NEAR(p.phase[1].yieldKappa, 3 * 100 / root, 1e-14 * 300 / root);
    // Hand values of the same formulas for phi = 35 deg (tan = 0.70021), c = 100 Pa:
    // sqrt(9 + 12 tan^2) = 3.8579, alpha_phi = 0.18150, k_c = 77.762 Pa.
    EXPECT_NEAR(p.phase[1].yieldAlpha, 0.18150, 5e-5);
    EXPECT_NEAR(p.phase[1].yieldKappa, 77.762, 5e-3);
    // Darcy: K = n rho_w |g| / k.
    EXPECT_NEAR(p.phase[1].seepageCoefficient, 0.42 * 1000 * 9.81 / 0.001, 1e-9);
    // The default match, shearPlane: Coulomb on the plane of shear, alpha_phi = tan(phi), k_c = c.
    SphCase shear = parse("dp 0.01;", "phases (water sand);\n"
                                      "water { rho0 1000; coefSound 10; }\n"
                                      "sand { type sediment; frictionAngle 35; cohesion 100; }\n");
    completeParameters(shear, waterOverSediment());
    EXPECT_EQ(shear.parameters.phase[1].yieldMatch, sph::YieldMatch::ShearPlane);
    EXPECT_NEAR(shear.parameters.phase[1].yieldAlpha, t, 1e-14 * t);
    EXPECT_EQ(shear.parameters.phase[1].yieldKappa, 100);
    EXPECT_EQ(shear.parameters.phase[1].holdUnyielded, 1);
    EXPECT_EQ(shear.parameters.phase[1].wallFriction, sph::WallFrictionModel::Viscous);
    SphCase plug = parse("dp 0.01;", "phases (water mud);\n"
                                     "water { rho0 1000; coefSound 10; }\n"
                                     "mud { type sediment; frictionAngle 0; cohesion 20; "
                                     "holdUnyielded no; wallFriction coulomb; }\n");
    EXPECT_EQ(plug.parameters.phase[1].holdUnyielded, 0);
    EXPECT_EQ(plug.parameters.phase[1].wallFriction, sph::WallFrictionModel::Coulomb);
    SphCase held = parse("dp 0.01;", "phases (water sand);\n"
                                     "water { rho0 1000; coefSound 10; }\n"
                                     "sand { type sediment; wallFriction staticCoulomb; "
                                     "artificialViscosity 0.02; wallArtificialViscosity 0; "
                                     "baseImpactDamping yes; }\n");
    EXPECT_EQ(held.parameters.phase[1].wallFriction, sph::WallFrictionModel::StaticCoulomb);
    // The sediment's own artificial viscosity (and on its wall pairs); not given: sphDict's alpha
    // (finaliseParameters, which completeParameters ran for `shear`).
    EXPECT_EQ(held.parameters.phase[1].artificialAlpha, 0.02);
    EXPECT_EQ(shear.parameters.phase[1].artificialAlpha, shear.parameters.alpha);
    EXPECT_EQ(held.parameters.phase[1].wallArtificialAlpha, 0);
    EXPECT_EQ(shear.parameters.phase[1].wallArtificialAlpha, shear.parameters.alpha);
    // The base's impact damping (BaseImpactDamping.H): off unless given.
    EXPECT_EQ(held.parameters.phase[1].baseImpactDamping, 1);
    EXPECT_EQ(shear.parameters.phase[1].baseImpactDamping, 0);
    // The sediment without c0 or coefSound takes the water's c0 = 10 sqrt(g 0.3) (fluid depth
    // 0.3 m of both phases), its own B = c0^2 rho_sat / gamma.
    const double c0 = 10 * std::sqrt(9.81 * 0.3);
    EXPECT_NEAR(p.phase[0].c0, c0, 1e-12);
    EXPECT_EQ(p.phase[1].c0, p.phase[0].c0);
    EXPECT_NEAR(p.phase[1].B, c0 * c0 * p.phase[1].rho0 / 7, 1e-9);
    EXPECT_EQ(p.multiphase, 1);
    EXPECT_EQ(p.liquidPhase, 0);
    EXPECT_EQ(p.rho0, 1000); // walls: phase 0

    // The time step at rest includes the sediment's viscous limit 0.125 h^2 rho_sat / muMax
    // (6.8e-5 s), below the acoustic CFL h / c0 (1.7e-4 s) here.
    const DerivedNumbers d = derivedNumbers(p, false, {"water", "sand"});
    const double dtMu = 0.125 * 0.015 * 0.015 * p.phase[1].rho0 / 800;
    EXPECT_LT(dtMu, 0.2 * 0.015 / c0);
    EXPECT_NEAR(d.dtEstimate, dtMu, 1e-18);
    ASSERT_EQ(d.phases.size(), 2u);
    EXPECT_NEAR(d.phases[1].dtViscous, dtMu, 1e-18);
    const std::string text = describe(d, 100);
    EXPECT_NE(text.find("sand (sediment)"), std::string::npos) << text;
    // Multiphase arrays: the lagged stress, pore pressure and the sediment state.
    SphCase water = parse("dp 0.01; viscosity { model laminar; }");
    sph::ParticleSet column = waterOverSediment();
    for (std::uint32_t& code : column.type)
    {
        code = sph::isFluid(code) ? sph::fluidCode(0) : code;
    }
    completeParameters(water, column);
    const DerivedNumbers one = derivedNumbers(water.parameters, false);
    EXPECT_GT(d.bytesPerParticle, one.bytesPerParticle);

    // A sediment with its own coefSound: coefSound sqrt(g H) with the same fluid depth.
    SphCase own = parse("dp 0.01;", "phases (water sand); sand { type sediment; coefSound 14; "
                                    "rho0 1900; rheology { model Bingham; mu 50; } }");
    completeParameters(own, waterOverSediment());
    EXPECT_NEAR(own.parameters.phase[1].c0, 14 * std::sqrt(9.81 * 0.3), 1e-12);
    EXPECT_EQ(own.parameters.phase[1].rho0, 1900);
    EXPECT_EQ(own.parameters.phase[1].grainDensity, 0);
    EXPECT_EQ(own.parameters.phase[1].rheology, sph::RheologyModel::Bingham);
    EXPECT_EQ(own.parameters.porePressure, sph::PorePressureModel::Hydrostatic);

    // A restart keeps phase 0's c0 (uniform/sphState) and recovers the fluid depth from it: the
    // sediment's c0 comes back although the particles have moved (here: half the column left).
    RunState state;
    state.c0 = own.parameters.phase[0].c0;
    sph::ParticleSet moved;
    for (int k = 0; k < 15; ++k)
    {
        moved.add({0.005, 0, 0.005 + 0.01 * k}, {0, 0, 0}, 1000, 0.1,
                  sph::fluidCode(k < 10 ? 1 : 0));
    }
    SphCase again = parse("dp 0.01;", "phases (water sand); sand { type sediment; coefSound 14; "
                                      "rho0 1900; rheology { model Bingham; mu 50; } }");
    completeParameters(again, moved, &state);
    EXPECT_EQ(again.parameters.phase[0].c0, state.c0);
    // sqrt and a square: a few ulps.
    EXPECT_NEAR(again.parameters.phase[1].c0, own.parameters.phase[1].c0,
                1e-14 * own.parameters.phase[1].c0);
}

// The mu(I) rheology (src/sph/physics/MuIRheology.H): the entries and their defaults, mu_s from
// the friction angle and the grain density from the phase (Jop et al. 2006's glass beads for the
// rest), or the rheology's own grain density where the phase gives rho0.
TEST(SphCase, MuIRheologyMapsOntoTheEngine)
{
    const double degree = std::acos(-1.0) / 180;
    SphCase given = parse("dp 0.01;", "phases (water sand); sand { type sediment; grainDensity "
                                      "2500; frictionAngle 25; rheology { model muI; mu2 0.7; I0 "
                                      "0.3; grainDiameter 1e-3; muMax 500; } }");
    const sph::PhaseParameters<double>& s = given.parameters.phase[1];
    EXPECT_EQ(s.rheology, sph::RheologyModel::MuI);
    EXPECT_EQ(s.muS, std::tan(25 * degree));
    EXPECT_EQ(s.mu2, 0.7);
    EXPECT_EQ(s.muI0, 0.3);
    EXPECT_EQ(s.muIGrainDiameter, 1e-3);
    EXPECT_EQ(s.muIGrainDensity, 2500);
    EXPECT_EQ(s.muMax, 500);
    SphCase defaults = parse("dp 0.01;", "phases (water sand); sand { type sediment; rho0 1590; "
                                         "frictionAngle 32; rheology { model muI; muS 0.6; "
                                         "grainDensity 2650; } }");
    const sph::PhaseParameters<double>& d = defaults.parameters.phase[1];
    EXPECT_EQ(d.muS, 0.6);
    EXPECT_EQ(d.mu2, 0.6 + std::tan(32.76 * degree) - std::tan(20.9 * degree));
    EXPECT_EQ(d.muI0, 0.279);
    EXPECT_EQ(d.muIGrainDiameter, 0.5e-3);
    EXPECT_EQ(d.muIGrainDensity, 2650);
}

TEST(SphCase, BadSedimentEntriesNameFileLineKeywordAndRange)
{
    struct Bad
    {
        std::string sediment; // the sand sub-dictionary's body, on line 3 of the file
        std::string keyword, message;
    };
    const std::vector<Bad> cases{
        {"porosity 1.2;", "porosity", "(0, 1)"},
        {"frictionAngle 95;", "frictionAngle", "[0, 90) degrees"},
        {"cohesion -1;", "cohesion", ">= 0 Pa"},
        {"rheology { model Carreau; }", "model",
         "one of (HBP HerschelBulkleyPapanastasiou Bingham muI)"},
        {"porosty 0.4;", "porosty", "did you mean 'porosity'?"},
        {"rho0 1900; grainDensity 2650;", "grainDensity", "not both"},
        {"grainDensity 900;", "grainDensity", "> 1000 (the rho0 of water, the pore water)"},
        {"rheology { model Bingham; n 1.5; }", "n", "not used by the Bingham rheology"},
        {"rheology { model HBP; muS 0.5; }", "muS", "not used by the HBP rheology"},
        {"rheology { model muI; mu 1; }", "mu", "not used by the muI rheology"},
        {"rheology { model muI; mu2 0.1; }", "mu2", ">= muS"},
        {"yieldMatch planeStrain; rheology { model muI; }", "yieldMatch", "yieldMatch shearPlane"},
        {"rho0 1590; rheology { model muI; }", "model", "needs the grain density"},
        {"suspension { model Vand; cvMax 1; }", "cvMax", "(0, 1)"},
        {"permeability -0.1;", "permeability", ">= 0 m/s"},
    };
    for (const Bad& b : cases)
    {
        SCOPED_TRACE(b.sediment);
        const FatalIOError e = propsError("phases (water sand);\nwater { rho0 1000; }\nsand { type "
                                          "sediment; " +
                                          b.sediment + " }\n");
        EXPECT_EQ(e.file(), "/case/constant/sphProperties");
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.keyword(), b.keyword);
        EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    }
    // The list of phases: the first must be a liquid; at most maxPhases; type misspelt.
    const FatalIOError first = propsError("phases (sand water);\nsand { type sediment; }\n");
    EXPECT_EQ(first.keyword(), "phases");
    EXPECT_NE(std::string(first.what()).find("must be of type liquid"), std::string::npos);
    const FatalIOError five = propsError("\nphases (a b c d e);\n");
    EXPECT_EQ(five.line(), 2);
    EXPECT_NE(std::string(five.what()).find("at most 4"), std::string::npos) << five.what();
    const FatalIOError type = propsError("phases (water sand);\nsand { type sand; }\n");
    EXPECT_EQ(type.keyword(), "type");
    EXPECT_NE(std::string(type.what()).find("one of (liquid sediment)"), std::string::npos);
    const FatalIOError pore = propsError("porePressure terzaghi;\n");
    EXPECT_NE(std::string(pore.what()).find("one of (hydrostatic equationOfState)"),
              std::string::npos);
    // A liquid has no sediment keyword: the nearest liquid keyword is named.
    const FatalIOError liquidKey = propsError("phases (water);\nwater { porosity 0.4; }\n");
    EXPECT_EQ(liquidKey.keyword(), "porosity");
    EXPECT_NE(std::string(liquidKey.what()).find("unknown keyword"), std::string::npos);
}

// bodyForce (system/sphDict): a constant acceleration beside gravity, in case coordinates, mapped
// onto the engine's axes as gravity is (x-y case: y is the engine's z); a component normal to
// the plane of a 2-D case is an error naming the keyword.
// Verlet with a sediment phase is refused at the timeScheme entry (SphCase.C,
// refuseVerletWithSediment: the leapfrog update amplifies the sediment's viscous stress); Verlet
// with water alone and symplectic with sediment are accepted.
TEST(SphCase, VerletWithASedimentPhaseIsRefusedAtTheTimeSchemeEntry)
{
    const std::string twoPhase = "phases (water sand); sand { type sediment; }";
    const std::string e = ioError("dp 0.01;\ntimeScheme verlet;", twoPhase);
    EXPECT_NE(e.find("timeScheme verlet with the sediment phase sand"), std::string::npos) << e;
    EXPECT_NE(e.find("\"/case/system/sphDict\" at line 2"), std::string::npos) << e;
    EXPECT_NE(e.find("timeScheme symplectic"), std::string::npos) << e;
    EXPECT_EQ(parse("timeScheme verlet;").parameters.integrator, sph::TimeIntegrator::Verlet);
    EXPECT_EQ(parse("timeScheme symplectic;", twoPhase).parameters.integrator,
              sph::TimeIntegrator::Symplectic);
}

TEST(SphCase, BodyForceIsMappedOntoTheEngineInThePlane)
{
    const SphCase none = parse("");
    EXPECT_DOUBLE_EQ(none.parameters.bodyForce.x, 0);
    EXPECT_DOUBLE_EQ(none.parameters.bodyForce.z, 0);
    const SphCase c = parse("bodyForce (2e-4 0.5 0);", "liquid { c0 1; }", "value (0 0 0);");
    EXPECT_DOUBLE_EQ(c.parameters.bodyForce.x, 2e-4);
    EXPECT_DOUBLE_EQ(c.parameters.bodyForce.y, 0);
    EXPECT_DOUBLE_EQ(c.parameters.bodyForce.z, 0.5);
    const std::string e = ioError("\nbodyForce (0 0 1);");
    EXPECT_NE(e.find("bodyForce"), std::string::npos) << e;
    EXPECT_NE(e.find("line 2"), std::string::npos) << e;
    EXPECT_NE(e.find("normal to the plane"), std::string::npos) << e;
}
