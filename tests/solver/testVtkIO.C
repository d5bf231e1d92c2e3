// vtkIO: the .vtp read back by VTK's own reader (points exact, one vertex per point, arrays and
// TimeValue), and the .vtp.series index across a restart.  The SPH cloud of a multiphase run (a
// short engine run of water over a sediment bed): its outputs in the .vtp, and the whole engine
// state through the time directory's sphParticles and back.

#include "PointCloudVtp.H"
#include "SedimentTestCase.H"
#include "SphCloud.H"
#include "SphCloudVtp.H"
#include "VtpSeries.H"
#include "errors/FatalError.H"
#include "output/TimeDirectoryWriter.H"
#include "solver/Solver.H"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <unistd.h>

using namespace scour::vtkIO;
namespace fs = std::filesystem;

TEST(VtkIO, PointCloudReadsBackExactly)
{
    const fs::path d = fs::temp_directory_path() / ("scourVtkIO_" + std::to_string(getpid()));
    fs::remove_all(d);
    PointCloud pc;
    pc.points = {{0.1, 0.2, 0.3}, {1.0 / 3.0, -2.5, 1e-9}};
    pc.time = 0.05;
    pc.addScalar("rho", {1000.25, 999.0 + 1.0 / 7.0});
    pc.addVector("U", {{1, 2, 3}, {4, 5, 6}});
    pc.addLabel("origId", {11, 12});
    EXPECT_THROW(pc.addScalar("p", {1.0}), scour::FatalError); // length checked
    writeVtp(d / "c_3.vtp", pc);
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName((d / "c_3.vtp").string().c_str());
    r->Update();
    vtkPolyData* out = r->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), 2);
    EXPECT_EQ(out->GetNumberOfVerts(), 2);
    double x[3];
    out->GetPoint(1, x);
    EXPECT_EQ(x[0], 1.0 / 3.0); // Float64: exact
    EXPECT_EQ(x[2], 1e-9);
    EXPECT_EQ(out->GetPointData()->GetArray("rho")->GetTuple1(1), 999.0 + 1.0 / 7.0);
    EXPECT_EQ(out->GetPointData()->GetArray("U")->GetComponent(1, 2), 6.0);
    EXPECT_EQ(out->GetPointData()->GetArray("origId")->GetTuple1(0), 11.0);
    EXPECT_EQ(out->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 0.05);
    fs::remove_all(d);
}

TEST(VtkIO, SeriesKeepsTimesUpToARestartAndReplacesLaterOnes)
{
    const fs::path d = fs::temp_directory_path() / ("scourVtkIOSeries_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    {
        VtpSeries s(d / "sph.vtp.series");
        s.add("sph_0.vtp", 0);
        s.add("sph_10.vtp", 0.1);
        s.add("sph_20.vtp", 0.2);
        s.write();
    }
    VtpSeries s(d / "sph.vtp.series");
    ASSERT_EQ(s.items().size(), 3u);
    EXPECT_EQ(s.items()[1].name, "sph_10.vtp");
    EXPECT_EQ(s.items()[1].time, 0.1);
    s.truncateAfter(0.1); // restart from 0.1
    s.add("sph_21.vtp", 0.2);
    ASSERT_EQ(s.items().size(), 3u);
    EXPECT_EQ(s.items()[2].name, "sph_21.vtp");
    EXPECT_EQ(VtpSeries::text({{"a_1.vtp", 0.5}}),
              "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n"
              "    { \"name\" : \"a_1.vtp\", \"time\" : 0.5 }\n  ]\n}\n");
    fs::remove_all(d);
}

namespace
{

// 15 float steps of the water-over-bed case (tests/sph/SedimentTestCase.H): the state and the
// multiphase outputs of ~1000 particles, liquid, sediment and walls.
std::unique_ptr<scour::sph::Solver> multiphaseRun()
{
    const scour::sph::test::Case c = scour::sph::test::waterOverBed();
    auto s = scour::sph::makeSolver({"cpu", false}, c.params, c.particles);
    for (int k = 0; k < 15; ++k)
    {
        s->step();
    }
    return s;
}

} // namespace

TEST(VtkIO, MultiphaseOutputsOfTheSphCloudAreVtpPointArrays)
{
    const auto solver = multiphaseRun();
    const scour::sph::ParticleSet ps = solver->particles();
    const scour::sphCase::CaseAxes axes(2, scour::sphCase::Plane::xy, 0.005);
    const scour::sphCase::SphCloudData c =
        scour::sphCase::fromEngine(ps, axes, solver->parameters());
    ASSERT_EQ(c.yielded.size(), c.size());
    ASSERT_EQ(c.porePressure.size(), c.size());
    // Not a trivial cloud: sediment (phase 1, c_v > 0.5) and liquid particles both present.
    std::size_t sediment = 0, liquid = 0;
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        sediment += c.type[i] == 0 && c.phase[i] == 1 && c.volumeFraction[i] > 0.5 ? 1 : 0;
        liquid += c.type[i] == 0 && c.phase[i] == 0 ? 1 : 0;
    }
    EXPECT_GT(sediment, 100u);
    EXPECT_GT(liquid, 100u);

    const fs::path d =
        fs::temp_directory_path() / ("scourVtkIOMultiphase" + std::to_string(getpid()));
    fs::remove_all(d);
    writeVtp(d / "sph_15.vtp", sphCloudPoints(c, solver->time()));
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName((d / "sph_15.vtp").string().c_str());
    r->Update();
    vtkPointData* pd = r->GetOutput()->GetPointData();
    ASSERT_EQ(r->GetOutput()->GetNumberOfPoints(), vtkIdType(c.size()));
    const std::vector<std::pair<const char*, const std::vector<double>*>> scalars{
        {"pSkeleton", &c.skeletonPressure},   {"pPore", &c.porePressure},
        {"muApparent", &c.apparentViscosity}, {"cv", &c.volumeFraction},
        {"strainRate", &c.strainRate},        {"p", &c.pressure}};
    for (const auto& [name, values] : scalars)
    {
        vtkDataArray* a = pd->GetArray(name);
        ASSERT_NE(a, nullptr) << name;
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            ASSERT_EQ(a->GetTuple1(vtkIdType(i)), (*values)[i]) << name << " " << i; // Float64
        }
    }
    vtkDataArray* y = pd->GetArray("yielded");
    ASSERT_NE(y, nullptr);
    EXPECT_EQ(y->GetDataType(), VTK_INT);
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        ASSERT_EQ(y->GetTuple1(vtkIdType(i)), double(c.yielded[i])) << i;
    }
    fs::remove_all(d);
}

TEST(VtkIO, SphParticlesCarryTheWholeEngineStateExactly)
{
    // Plane yz: the engine's x, y, z are the case's y, x, z, so the stress (with its yy part) is
    // permuted on the way out and back.
    const auto solver = multiphaseRun();
    const scour::sph::ParticleSet ps = solver->particles();
    scour::sphCase::CaseAxes axes(2, scour::sphCase::Plane::yz, 0.25);
    const scour::sphCase::SphCloudData c =
        scour::sphCase::fromEngine(ps, axes, solver->parameters());
    ASSERT_EQ(c.stress.size(), c.size());
    const fs::path d = fs::temp_directory_path() / ("scourVtkIOState" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    {
        scour::TimeDirectoryWriter dir(d, "0.5");
        scour::WriteOptions o; // ascii lagrangian cloud; sphParticles are binary whatever it is
        scour::sphCase::writeSphCloud(dir, "sph", c, {}, o);
        dir.commit();
    }
    for (const char* f : {"yielded", "pSkeleton", "pPore", "muApparent", "cv", "strainRate"})
    {
        EXPECT_TRUE(fs::exists(d / "0.5" / "lagrangian" / "sph" / f)) << f;
    }
    const scour::sphCase::SphCloudData back = scour::sphCase::readSphCloud(d / "0.5", "sph");
    scour::sphCase::CaseAxes axes2(2, scour::sphCase::Plane::yz);
    const scour::sph::ParticleSet again = scour::sphCase::toEngine(back, axes2);
    EXPECT_EQ(axes2.normalCoordinate(), 0.25);
    ASSERT_EQ(again.size(), ps.size());
    const auto same = [](const auto& a, const auto& b, const char* what)
    {
        ASSERT_EQ(a.size(), b.size()) << what;
        using T = typename std::decay_t<decltype(a)>::value_type;
        EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(T)), 0) << what;
    };
    same(again.position, ps.position, "position");
    same(again.velocity, ps.velocity, "velocity");
    same(again.density, ps.density, "density");
    same(again.type, ps.type, "type (with the phase bits)");
    same(again.id, ps.id, "id");
    same(again.stress, ps.stress, "stress");
    same(again.porePressure, ps.porePressure, "porePressure");
    EXPECT_TRUE(again.previousVelocity.empty()); // Symplectic: none
    // Verlet's previous step goes the same way.
    scour::sph::ParticleSet verlet = ps;
    verlet.previousVelocity = ps.velocity;
    verlet.previousDensity = ps.density;
    for (auto& u : verlet.previousVelocity)
    {
        u.x *= 0.5;
    }
    const scour::sphCase::SphCloudData cv =
        scour::sphCase::fromEngine(verlet, axes, solver->parameters());
    {
        scour::TimeDirectoryWriter dir(d, "0.6");
        scour::sphCase::writeSphCloud(dir, "sph", cv, {}, scour::WriteOptions{});
        dir.commit();
    }
    const scour::sph::ParticleSet v2 =
        scour::sphCase::toEngine(scour::sphCase::readSphCloud(d / "0.6", "sph"), axes2);
    same(v2.previousVelocity, verlet.previousVelocity, "previousVelocity");
    same(v2.previousDensity, verlet.previousDensity, "previousDensity");
    fs::remove_all(d);
}
