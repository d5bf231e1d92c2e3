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

fs::path freshDir(const std::string& name)
{
    const fs::path d = fs::temp_directory_path() / ("scourSphCase_" + name);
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
              "viscosity { model laminar; } wallTreatment { model mDBC; noSlip yes; } "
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
    // give exactly what empty dictionaries give.
    const fs::path dir = fs::path(SCOUR_SOURCE_DIR) / "etc" / "caseDicts" / "annotated";
    const SphCase a =
        parseSphCase(Dictionary::read(dir / "sphDict"), Dictionary::read(dir / "sphProperties"),
                     Dictionary::parse("value (0 -9.81 0);", "/case/constant/g"));
    const SphCase e = parse("");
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
    EXPECT_EQ(p.rhoMinFactor, q.rhoMinFactor);
    EXPECT_EQ(p.rhoMaxFactor, q.rhoMaxFactor);
    EXPECT_EQ(p.speedMax, q.speedMax);
    EXPECT_EQ(p.numMotions, q.numMotions);
    EXPECT_EQ(p.rho0, q.rho0);
    EXPECT_EQ(p.gamma, q.gamma);
    EXPECT_EQ(p.nu, q.nu);
    EXPECT_EQ(a.settings.plane, e.settings.plane);
    EXPECT_EQ(a.settings.cloudName, e.settings.cloudName);
    EXPECT_EQ(a.settings.device, e.settings.device);
    EXPECT_EQ(a.settings.doublePrecision, e.settings.doublePrecision);
    EXPECT_EQ(a.settings.writeVTK, e.settings.writeVTK);
    EXPECT_EQ(a.settings.domainGiven, e.settings.domainGiven);
    EXPECT_EQ(a.settings.domainMargin, e.settings.domainMargin);
    EXPECT_EQ(a.settings.liquid().coefSound, e.settings.liquid().coefSound);
    EXPECT_EQ(a.settings.liquid().c0, e.settings.liquid().c0);
    EXPECT_EQ(a.settings.liquid().referenceDepth, e.settings.liquid().referenceDepth);
}
