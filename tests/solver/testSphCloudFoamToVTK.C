// The SPH cloud of a multiphase run through the real foamToVTK v1912: the lagrangian fields of the
// liquid-sediment model (yielded, pSkeleton, pPore, muApparent, cv, strainRate) written by
// sphCase::writeSphCloud for the particles of a short engine run (water over a sediment bed,
// tests/sph/SedimentTestCase.H) in a blockMesh tank, converted and read back with VTK's reader.
#include "FoamTestCase.H"
#include "SedimentTestCase.H"
#include "SphCloud.H"
#include "mesh/CellLocator.H"
#include "mesh/PolyMesh.H"
#include "output/TimeDirectoryWriter.H"
#include "output/UniformTimeWriter.H"
#include "solver/Solver.H"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>

using namespace scour;
using namespace scour::test;

namespace
{

// foamToVTK writes Float32 (openfoam-interop.md section 2): the stored double rounded to float,
// within half a float32 ulp; one ulp (2^-23 relative, plus 1e-30 for zeros) covers a value that
// foamToVTK's double arithmetic (locating the particle) moves onto the next float.
void expectFloat32Near(double converted, double expected, const std::string& what)
{
    ASSERT_NEAR(converted, expected, std::ldexp(std::fabs(expected), -23) + 1e-30) << what;
}

} // namespace

TEST(SphCloudFoamToVTK, MultiphaseFieldsConvert)
{
    // 15 float steps of the engine: ~1000 particles, liquid, sediment and walls.
    const sph::test::Case setUp = sph::test::waterOverBed();
    auto solver = sph::makeSolver({"cpu", false}, setUp.params, setUp.particles);
    for (int k = 0; k < 15; ++k)
    {
        solver->step();
    }
    // The engine's x-z plane is the case's x-y plane, on the mid-plane z = 0.005 of a one cell
    // thick mesh around the tank (walls from -0.015 to 0.115 in x, -0.015 to 0.15 in y).
    const sphCase::CaseAxes axes(2, sphCase::Plane::xy, 0.005);
    const sphCase::SphCloudData c =
        sphCase::fromEngine(solver->particles(), axes, solver->parameters());
    ASSERT_EQ(c.yielded.size(), c.size());

    const fs::path d = freshDir("sphCloudFoamToVTK");
    writeMinimalSystem(d);
    writeBoxBlockMeshDict(d, {-0.03, -0.03, 0}, {0.13, 0.21, 0.01}, {16, 24, 1},
                          {"walls wall", "walls wall", "walls wall", "walls wall",
                           "frontAndBack empty", "frontAndBack empty"});
    ASSERT_EQ(runInCase(d, "blockMesh"), 0) << logOf(d, "blockMesh");
    const PolyMesh mesh(d / "constant" / "polyMesh");
    const CellLocator locator(mesh);
    std::vector<PolyMesh::Point> points;
    for (const auto& x : c.position)
    {
        points.push_back({x[0], x[1], x[2]});
    }
    const std::vector<FoamLabel> found = locator.findCells(points);
    const std::vector<std::int32_t> cells(found.begin(), found.end());
    ASSERT_EQ(std::count(cells.begin(), cells.end(), -1), 0); // all in the mesh

    WriteOptions o;
    o.format = StreamFormat::binary;
    {
        TimeDirectoryWriter dir(d, "0.01");
        UniformTime t;
        t.value = t.name = "0.01";
        t.index = 15;
        t.deltaT = t.deltaT0 = solver->lastTimeStep();
        writeUniformTime(dir, t, o);
        EXPECT_EQ(sphCase::writeSphCloud(dir, "sph", c, cells, o), 0u);
        dir.commit();
    }
    ASSERT_EQ(runInCase(d, "foamToVTK -time 0.01 -no-internal -no-boundary"), 0)
        << logOf(d, "foamToVTK");
    const fs::path vtp = d / "VTK" / "lagrangian" / "sph" / "sph_15.vtp";
    ASSERT_TRUE(fs::exists(vtp)) << logOf(d, "foamToVTK");
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(vtp.string().c_str());
    r->Update();
    ASSERT_EQ(r->GetOutput()->GetNumberOfPoints(), vtkIdType(c.size()));
    vtkPointData* pd = r->GetOutput()->GetPointData();
    const std::vector<std::pair<const char*, const std::vector<double>*>> scalars{
        {"pSkeleton", &c.skeletonPressure},
        {"pPore", &c.porePressure},
        {"muApparent", &c.apparentViscosity},
        {"cv", &c.volumeFraction},
        {"strainRate", &c.strainRate}};
    for (const auto& [name, values] : scalars)
    {
        vtkDataArray* a = pd->GetArray(name);
        ASSERT_NE(a, nullptr) << name << "\n" << logOf(d, "foamToVTK");
        double largest = 0;
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            expectFloat32Near(a->GetTuple1(vtkIdType(i)), (*values)[i],
                              std::string(name) + " of particle " + std::to_string(i));
            largest = std::max(largest, std::fabs((*values)[i]));
        }
        EXPECT_GT(largest, 0) << name << ": a field of zeros would test little";
    }
    vtkDataArray* y = pd->GetArray("yielded");
    ASSERT_NE(y, nullptr);
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        ASSERT_EQ(y->GetTuple1(vtkIdType(i)), double(c.yielded[i])) << i;
    }
    fs::remove_all(d);
}
