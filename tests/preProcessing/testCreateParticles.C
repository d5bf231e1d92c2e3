// sphCreateParticles on case folders without a mesh: a 2-D tank built from shapes (exact counts,
// hydrostatic state, mDBC ghost offsets, the 0/ cloud read back), STL surfaces in 3-D (an exact
// cube region, an inverted obstacle, a surface with a hole), and the bad inputs, each of which
// must name the file, line and keyword, exit non-zero and leave an existing 0/ untouched; a
// layered water-over-sediment tank (particlesDict and setFieldsDict routes) with the hydrostatic
// total stress of each layer, run a few steps by scourSphFoam.

#include "CaseFiles.H"
#include "CreateParticles.H"

#include "SphCloud.H"
#include "core/ParticleType.H"
#include "errors/FatalError.H"
#include "streams/FoamListReader.H"

#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkIdList.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace scour;
using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

const std::string gravityXY = "FoamFile { version 2.0; format ascii; class "
                              "uniformDimensionedVectorField; object g; }\n"
                              "dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);\n";
const std::string gravityZ = "FoamFile { version 2.0; format ascii; class "
                             "uniformDimensionedVectorField; object g; }\n"
                             "dimensions [0 1 -2 0 0 0 0]; value (0 0 -9.81);\n";

const std::string tankParticlesDict = R"(
domain { min (-0.03 -0.03 0); max (1.03 0.63 0.02); }
walls ( tank { type box; min (0 0 -1); max (1 0.6 1); fluidSide inside; } );
regions
(
    water
    {
        type    box;
        min     (0 0 -1);
        max     (0.4 0.3 1);
        phase   water;
    }
);
)";

// A 2-D tank of 1 x 0.6 with a water column 0.4 x 0.3, dp 0.01, in the x-y plane.
fs::path tankCase(const std::string& name, const std::string& particlesDict = tankParticlesDict)
{
    const fs::path c = freshCase(name);
    writeText(c / "system" / "sphDict", header("sphDict") + "dimension 2; plane xy; dp 0.01;\n");
    writeText(c / "constant" / "sphProperties",
              header("sphProperties") + "phases (water); water { type liquid; rho0 1000; }\n");
    writeText(c / "constant" / "g", gravityXY);
    writeText(c / "system" / "particlesDict", header("particlesDict") + particlesDict);
    return c;
}

void writeStl(vtkAlgorithm* source, const fs::path& file, bool removeTop = false, bool flip = false)
{
    auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
    tri->SetInputConnection(source->GetOutputPort());
    tri->Update();
    vtkPolyData* poly = tri->GetOutput();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(poly->GetPoints());
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    auto ids = vtkSmartPointer<vtkIdList>::New();
    vtkCellArray* polys = poly->GetPolys();
    polys->InitTraversal();
    while (polys->GetNextCell(ids))
    {
        double zc = 0;
        for (vtkIdType k = 0; k < 3; ++k)
        {
            zc += poly->GetPoint(ids->GetId(k))[2] / 3;
        }
        if (removeTop && zc > 0.33)
        {
            continue;
        }
        const vtkIdType tri3[3] = {ids->GetId(0), ids->GetId(flip ? 2 : 1),
                                   ids->GetId(flip ? 1 : 2)};
        cells->InsertNextCell(3, tri3);
    }
    out->SetPolys(cells);
    fs::create_directories(file.parent_path());
    auto w = vtkSmartPointer<vtkSTLWriter>::New();
    w->SetInputData(out);
    w->SetFileName(file.string().c_str());
    ASSERT_EQ(w->Write(), 1);
}

void writeCube(const fs::path& file, double x0, double x1, double y0, double y1, double z0,
               double z1, bool flip = false)
{
    auto s = vtkSmartPointer<vtkCubeSource>::New();
    s->SetBounds(x0, x1, y0, y1, z0, z1);
    writeStl(s, file, false, flip);
}

// A 3-D case of 0.4^3 at dp 0.02 with a cube of water from an STL file (0.04..0.24)^3 and
// an obstacle cube (0.28..0.36) x (0.04..0.12) x (0..0.08) as a wall.
fs::path stlCase(const std::string& name, bool invertObstacle, const std::string& regionFile)
{
    const fs::path c = freshCase(name);
    writeText(c / "system" / "sphDict", header("sphDict") + "dimension 3; dp 0.02;\n");
    writeText(c / "constant" / "sphProperties",
              header("sphProperties") + "phases (water); water { type liquid; }\n");
    writeText(c / "constant" / "g", gravityZ);
    writeCube(c / "constant" / "triSurface" / "water.stl", 0.04, 0.24, 0.04, 0.24, 0.04, 0.24);
    writeCube(c / "constant" / "triSurface" / "obstacle.stl", 0.28, 0.36, 0.04, 0.12, 0, 0.08,
              invertObstacle);
    writeText(c / "system" / "particlesDict", header("particlesDict") +
                                                  "domain { min (0 0 0); max (0.4 0.4 0.4); }\n"
                                                  "walls ( obstacle { type stl; file "
                                                  "\"constant/triSurface/obstacle.stl\"; } );\n"
                                                  "regions ( water { type stl; file \"" +
                                                  regionFile + "\"; phase water; } );\n");
    return c;
}

// Runs createParticles expecting a FatalIOError; returns it.
FatalIOError expectIOError(const fs::path& caseDir)
{
    std::ostringstream log;
    try
    {
        particles::createParticles(caseDir, log);
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << "expected a FatalIOError, got: " << e.what();
        return FatalIOError("", "", 0);
    }
    ADD_FAILURE() << "expected a FatalIOError, got success:\n" << log.str();
    return FatalIOError("", "", 0);
}

// Puts a recognisable 0/ into the case (a field and a cloud file), to check it survives.
std::map<std::string, std::string> seedZero(const fs::path& c)
{
    writeText(c / "0" / "alpha.water", "an interFoam field\n");
    writeText(c / "0" / "lagrangian" / "sph" / "positions", "an old cloud\n");
    return snapshot(c / "0");
}

void expectUntouched(const fs::path& c, const std::map<std::string, std::string>& before)
{
    EXPECT_EQ(snapshot(c / "0"), before);
    for (const auto& e : fs::directory_iterator(c))
    {
        EXPECT_EQ(e.path().filename().string().find(".writing"), std::string::npos) << e.path();
    }
}

} // namespace

TEST(CreateParticles, TwoDTankFromShapes)
{
    const fs::path c = tankCase("tank");
    writeText(c / "0" / "U", "kept\n");
    std::ostringstream log;
    const particles::CreateSummary s = particles::createParticles(c, log);
    // Lattice 106 x 66 from -0.025; the tank interior holds 100 x 60 points.  Walls: the 996
    // points outside the tank, less the 4 outer corner points at (25, 25) mm from the corners
    // (distance 35 mm > 3 dp = 30 mm).  Water: 40 x 30 points, none on a wall.
    ASSERT_EQ(s.phaseCount.size(), 1u);
    EXPECT_EQ(s.phaseCount[0], 1200u);
    ASSERT_EQ(s.wallCount.size(), 1u);
    EXPECT_EQ(s.wallCount[0], 992u);
    EXPECT_EQ(s.total, 2192u);
    EXPECT_NE(log.str().find("phase water: 1200"), std::string::npos) << log.str();
    EXPECT_NE(log.str().find("time step at rest"), std::string::npos);
    EXPECT_NE(log.str().find("memory"), std::string::npos);
    EXPECT_EQ(readText(c / "0" / "U"), "kept\n");

    const sphCase::SphCloudData cloud = sphCase::readSphCloud(c / "0", "sph");
    ASSERT_EQ(cloud.size(), 2192u);
    // The pressure is only in the lagrangian cloud (all particles: there is no mesh).
    const std::vector<double> pressure =
        FoamListReader(c / "0" / "lagrangian" / "sph" / "p").readScalarList();
    ASSERT_EQ(pressure.size(), cloud.size());
    // Free surface half a spacing above the top centres (0.295): H = 0.3.  c0 from the summary
    // (coefSound 10, depth 0.3: the fluid centres span 0.005 to 0.295, plus dp); the Tait inverse
    // to round-off (1e-9 relative).
    const double rho0 = 1000, g = 9.81, H = 0.3;
    const double B = s.c0 * s.c0 * rho0 / 7;
    EXPECT_NEAR(s.c0, 10 * std::sqrt(g * 0.3), 1e-9);
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        const auto& x = cloud.position[i];
        EXPECT_DOUBLE_EQ(x[2], 0.01);
        if (sph::isFluid(std::uint32_t(cloud.type[i])))
        {
            ++fluid;
            const double p = rho0 * g * (H - x[1]);
            EXPECT_NEAR(pressure[i], p, 1e-9 * rho0 * g * H);
            EXPECT_NEAR(B * (std::pow(cloud.density[i] / rho0, 7) - 1), p, 1e-7 * rho0 * g * H);
            EXPECT_NEAR(cloud.mass[i], cloud.density[i] * 1e-4, 1e-12);
            EXPECT_EQ(cloud.ghostOffset[i][0], 0.0);
        }
        else
        {
            EXPECT_EQ(cloud.type[i], 1);
            EXPECT_DOUBLE_EQ(cloud.density[i], rho0);
            // mDBC ghost: the mirror image across the nearest tank face, into the tank.
            if (x[0] < 0 && x[1] > 0.05 && x[1] < 0.55)
            {
                EXPECT_NEAR(cloud.ghostOffset[i][0], -2 * x[0], 1e-9);
                EXPECT_NEAR(cloud.ghostOffset[i][1], 0, 1e-9);
            }
        }
    }
    EXPECT_EQ(fluid, 1200u);
}

TEST(CreateParticles, WallsOutOfTheFluidsReachAreLeftOut)
{
    // The 2-D tank with a fixed bed 0.1 high built on the left half of its floor (the 3-D
    // erodible dam break's fixed beds): the tank's floor layers under the bed lie more than
    // 2h + dp = 4 dp from any point open to the fluid and are left out; the bed's own layers
    // and every wall near open space stay.  Expected: the tank's 992 wall points (the test
    // above) less those farther than 0.04 m from every open lattice point, the open points
    // being the lattice points inside the tank and outside the bed (an analytic set here).
    const std::string dict = R"(
domain { min (-0.03 -0.03 0); max (1.03 0.63 0.02); }
walls
(
    tank { type box; min (0 0 -1); max (1 0.6 1); fluidSide inside; }
    bed  { type box; min (-1 -1 -1); max (0.5 0.1 1); }
);
regions ( water { type box; min (0 0 -1); max (0.4 0.3 1); phase water; } );
)";
    const fs::path c = tankCase("bedOnFloor", dict);
    std::ostringstream log;
    const particles::CreateSummary s = particles::createParticles(c, log);
    const double dp = 0.01; // reach 2h + dp = 0.04 m: 4 lattice steps
    const auto open = [](double x, double y)
    { return x > 0 && x < 1 && y > 0 && y < 0.6 && !(x < 0.5 && y < 0.1); };
    std::size_t tankKept = 0;
    for (int i = 0; i < 106; ++i)
    {
        for (int j = 0; j < 66; ++j)
        {
            const double x = -0.025 + dp * i, y = -0.025 + dp * j;
            const double out = std::max({-x, x - 1, -y, y - 0.6}); // beyond the tank's faces
            const double corner = std::hypot(std::max(0.0, std::max(-x, x - 1)),
                                             std::max(0.0, std::max(-y, y - 0.6)));
            if (!(out > 0 && corner < 3 * dp))
            {
                continue; // not a layer point of the tank
            }
            bool reached = false;
            for (int a = -4; a <= 4 && !reached; ++a)
            {
                for (int b = -4; b <= 4 && !reached; ++b)
                {
                    reached = a * a + b * b <= 16 && open(x + dp * a, y + dp * b);
                }
            }
            tankKept += reached ? 1 : 0;
        }
    }
    ASSERT_EQ(s.wallCount.size(), 2u);
    // Among those left out, by hand: the floor's three layers at x = 0.005 .. 0.465 (47 a
    // layer), 0.11 m below the bed's top and at least hypot(0.04, 0.01) from the open corner
    // (0.505, 0.005).
    EXPECT_EQ(s.wallCount[0], tankKept) << log.str();
    EXPECT_GE(992 - s.wallCount[0], 3u * 47u) << log.str();
    // The bed's layers: the points inside the bed within 3 dp of its top or its right face,
    // inside the tank: 47 x 3 along the top (x 0.005..0.465) and 10 x 3 along the right face
    // (y 0.005..0.095), every one within 3 dp of open points.
    EXPECT_EQ(s.wallCount[1], 47u * 3u + 10u * 3u) << log.str();
    EXPECT_NE(log.str().find(std::to_string(992 - tankKept) + " more left out"), std::string::npos)
        << log.str();
    // A run sees the same pairs: the water and every fluid-reachable wall are there.
    EXPECT_EQ(s.phaseCount[0], 1200u - 40u * 10u); // the column less its part in the bed
    EXPECT_EQ(s.total, s.wallCount[0] + s.wallCount[1] + s.phaseCount[0]);
}

TEST(CreateParticles, StlRegionAndInvertedObstacle)
{
    for (bool invert : {false, true})
    {
        const fs::path c =
            stlCase(invert ? "stlInv" : "stl", invert, "constant/triSurface/water.stl");
        std::ostringstream log;
        const particles::CreateSummary s = particles::createParticles(c, log);
        // The cube's faces lie on lattice-cube boundaries: exactly 10^3 water particles; the
        // 4 x 4 x 4 obstacle points are all within 3 dp of its faces.
        EXPECT_EQ(s.phaseCount[0], 1000u) << log.str();
        EXPECT_EQ(s.wallCount[0], 64u) << log.str();
        EXPECT_EQ(log.str().find("point inwards") != std::string::npos, invert) << log.str();
    }
}

TEST(CreateParticles, BadInputsNameFileAndKeywordAndKeepZero)
{
    struct Bad
    {
        std::string name, particlesDict, keyword, message;
    };
    const std::vector<Bad> cases{
        {"outside",
         "domain { min (0 0 0); max (1 0.6 0.02); }\n"
         "regions ( water { type box; min (2 2 -1); max (3 3 1); phase water; } );\n",
         "water", "lies outside the domain"},
        {"missing",
         "domain { min (0 0 0); max (1 0.6 0.02); }\n"
         "regions ( water { type box; min (0 0 -1); phase water; } );\n",
         "max", "keyword max is undefined"},
        {"negativeDp",
         "dp -0.01;\ndomain { min (0 0 0); max (1 0.6 0.02); }\n"
         "regions ( water { type box; min (0 0 -1); max (0.4 0.3 1); phase water; } );\n",
         "dp", "out of range"},
        {"unknown",
         "layer 3;\ndomain { min (0 0 0); max (1 0.6 0.02); }\n"
         "regions ( water { type box; min (0 0 -1); max (0.4 0.3 1); phase water; } );\n",
         "layer", "did you mean 'layers'?"},
        {"phase",
         "domain { min (0 0 0); max (1 0.6 0.02); }\n"
         "regions ( water { type box; min (0 0 -1); max (0.4 0.3 1); phase oil; } );\n",
         "phase", "phase oil is not one of the phases"},
        {"noDomain",
         "regions ( water { type box; min (0 0 -1); max (0.4 0.3 1); phase water; } );\n", "domain",
         "keyword domain is undefined"},
        {"shapeType",
         "domain { min (0 0 0); max (1 0.6 0.02); }\n"
         "regions ( water { type cube; min (0 0 -1); max (0.4 0.3 1); phase water; } );\n",
         "type", "out of range"},
    };
    for (const Bad& b : cases)
    {
        SCOPED_TRACE(b.name);
        const fs::path c = tankCase("bad_" + b.name, b.particlesDict);
        const auto before = seedZero(c);
        const FatalIOError e = expectIOError(c);
        EXPECT_EQ(e.file(), (c / "system" / "particlesDict").string());
        EXPECT_EQ(e.keyword(), b.keyword);
        EXPECT_GT(e.line(), 0);
        EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
        expectUntouched(c, before);
    }
    // A negative dp in sphDict: sphCase's error, at sphDict.
    const fs::path c = tankCase("bad_sphDictDp");
    writeText(c / "system" / "sphDict", header("sphDict") + "dimension 2;\ndp -0.01;\n");
    const auto before = seedZero(c);
    const FatalIOError e = expectIOError(c);
    EXPECT_EQ(e.keyword(), "dp");
    EXPECT_EQ(e.file(), (c / "system" / "sphDict").string());
    EXPECT_EQ(e.line(), 3); // line 1: FoamFile, 2: dimension, 3: dp
    expectUntouched(c, before);
}

TEST(CreateParticles, PhaseWithoutParticlesIsAnError)
{
    // The water region lies entirely in the tank's bottom wall band: the phase would have no
    // particle (the only region of the only phase).
    const fs::path c =
        tankCase("emptyPhase", "domain { min (-0.03 -0.03 0); max (1.03 0.63 0.02); }\n"
                               "walls ( tank { type box; min (0 0 -1); max (1 0.6 1); "
                               "fluidSide inside; } );\n"
                               "regions ( water { type box; min (0.1 -0.03 -1); "
                               "max (0.5 -0.001 1); phase water; } );\n");
    const auto before = seedZero(c);
    const FatalIOError e = expectIOError(c);
    EXPECT_EQ(e.keyword(), "water");
    EXPECT_EQ(e.file(), (c / "system" / "particlesDict").string());
    EXPECT_EQ(e.line(), 4); // the region's '{' (1: FoamFile, 2: domain, 3: walls)
    // 40 x 3 lattice points of the region, all in the wall layers.
    EXPECT_NE(std::string(e.what()).find("has no particle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("120 of its lattice points lie in wall layers"),
              std::string::npos)
        << e.what();
    expectUntouched(c, before);
}

TEST(CreateParticles, SurfaceWithHoleIsAnError)
{
    const fs::path c = stlCase("holed", false, "constant/triSurface/holed.stl");
    auto s = vtkSmartPointer<vtkSphereSource>::New();
    s->SetCenter(0.2, 0.2, 0.2);
    s->SetRadius(0.15);
    s->SetThetaResolution(24);
    s->SetPhiResolution(24);
    writeStl(s, c / "constant" / "triSurface" / "holed.stl", true);
    const auto before = seedZero(c);
    const FatalIOError e = expectIOError(c);
    EXPECT_EQ(e.keyword(), "file");
    EXPECT_EQ(e.file(), (c / "system" / "particlesDict").string());
    const std::string what = e.what();
    EXPECT_NE(what.find("holed.stl"), std::string::npos) << what;
    EXPECT_NE(what.find("not watertight"), std::string::npos) << what;
    EXPECT_NE(what.find("hole 0"), std::string::npos) << what;
    expectUntouched(c, before);
}

TEST(CreateParticles, ExecutableExitsNonZeroWithAnOpenFoamStyleError)
{
    const fs::path c = tankCase("exe", "domain { min (0 0 0); max (1 0.6 0.02); }\n"
                                       "regions ( water { type box; min (2 2 -1); max (3 3 1); "
                                       "phase water; } );\n");
    const auto before = seedZero(c);
    const std::string cmd = std::string(SCOUR_SPHCREATEPARTICLES) + " -case " + c.string() + " > " +
                            (c / "log").string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    EXPECT_NE(rc, 0);
    const std::string log = readText(c / "log");
    EXPECT_NE(log.find("FOAM FATAL IO ERROR"), std::string::npos) << log;
    EXPECT_NE(log.find("particlesDict"), std::string::npos) << log;
    expectUntouched(c, before);
    // The good case through the executable: exit 0 and the cloud in 0/.
    const fs::path ok = tankCase("exeOk");
    const std::string cmdOk =
        std::string(SCOUR_SPHCREATEPARTICLES) + " -case " + ok.string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmdOk.c_str()), 0);
    EXPECT_TRUE(fs::exists(ok / "0" / "lagrangian" / "sph" / "positions"));
    EXPECT_TRUE(fs::exists(ok / "0" / "uniform" / "time"));
}

namespace
{

// A 2-D tank 0.2 x 0.3 (x-y plane, dp 0.01): water to y = 0.25 over a sediment bed to y = 0.1
// (rho_sat = 0.4 1000 + 0.6 2650 = 1990 kg/m^3).  The bed region comes after the water region and
// takes its points, as a later setFields region does.
const std::string layeredProperties = R"(
phases (water sand);
water { type liquid; rho0 1000; }
sand
{
    type sediment; porosity 0.4; grainDensity 2650; frictionAngle 30; cohesion 0;
    rheology { model HBP; m 100; n 1; mu 10; muMax 50; }
}
)";
const std::string layeredWalls =
    "domain { min (-0.03 -0.03 0); max (0.23 0.33 0.02); }\n"
    "walls ( tank { type box; min (0 0 -1); max (0.2 0.3 1); fluidSide inside; } );\n";

fs::path layeredCase(const std::string& name, bool setFields)
{
    const fs::path c = freshCase(name);
    writeText(c / "system" / "sphDict", header("sphDict") + "dimension 2; plane xy; dp 0.01;\n"
                                                            "viscosity { model laminar; }\n");
    writeText(c / "constant" / "sphProperties", header("sphProperties") + layeredProperties);
    writeText(c / "constant" / "g", gravityXY);
    if (setFields)
    {
        // interFoam's field names: alpha.water fills the phase called water, alpha.sediment the
        // first sediment phase (sand: no phase is called sediment).
        writeText(c / "system" / "setFieldsDict",
                  header("setFieldsDict") +
                      "defaultFieldValues ( volScalarFieldValue alpha.water 0 );\n"
                      "regions\n(\n"
                      "    boxToCell { box (0 0 -1) (0.2 0.25 1); fieldValues ( "
                      "volScalarFieldValue alpha.water 1 ); }\n"
                      "    boxToCell { box (0 0 -1) (0.2 0.1 1); fieldValues ( "
                      "volScalarFieldValue alpha.sediment 1 volScalarFieldValue alpha.water 0 ); "
                      "}\n);\n");
        writeText(c / "system" / "particlesDict",
                  header("particlesDict") + layeredWalls + "setFields yes;\n");
    }
    else
    {
        // No phase entry in the water region: the first liquid phase.
        writeText(c / "system" / "particlesDict",
                  header("particlesDict") + layeredWalls +
                      "regions\n(\n"
                      "    water { type box; min (0 0 -1); max (0.2 0.25 1); }\n"
                      "    bed { type box; min (0 0 -1); max (0.2 0.1 1); phase sand; }\n);\n");
    }
    return c;
}

} // namespace

TEST(CreateParticles, LayeredWaterOverSedimentHasTheHydrostaticTotalStress)
{
    std::vector<sphCase::SphCloudData> clouds;
    for (bool setFields : {false, true})
    {
        SCOPED_TRACE(setFields ? "setFieldsDict" : "particlesDict");
        const fs::path c = layeredCase(setFields ? "layeredSetFields" : "layered", setFields);
        std::ostringstream log;
        const particles::CreateSummary s = particles::createParticles(c, log);
        // 20 x 25 water points, of which the 20 x 10 of the bed are sand.
        ASSERT_EQ(s.phaseCount.size(), 2u);
        EXPECT_EQ(s.phaseCount[0], 300u) << log.str();
        EXPECT_EQ(s.phaseCount[1], 200u) << log.str();
        const std::string text = log.str();
        EXPECT_NE(text.find("phase sand: 200"), std::string::npos) << text;
        EXPECT_NE(text.find("sand (sediment): rho0 = 1990"), std::string::npos) << text;
        EXPECT_NE(text.find("0.125 h^2 rho0/muMax"), std::string::npos) << text;
        EXPECT_NE(text.find("integrated down the lattice columns"), std::string::npos) << text;
        // The sediment takes the water's c0 (no c0 or coefSound of its own).
        ASSERT_EQ(s.phaseC0.size(), 2u);
        EXPECT_EQ(s.phaseC0[1], s.phaseC0[0]);
        const double rhoW = 1000, rhoSat = 0.4 * 1000 + 0.6 * 2650, g = 9.81;
        EXPECT_EQ(s.phaseRho0[1], rhoSat);
        // The viscous limit 0.125 h^2 rho_sat / muMax = 8.9e-4 s is above the acoustic CFL
        // h / c0 here; the laminar limit h^2/(8 nu) is far above both.
        EXPECT_NEAR(s.dtEstimate, 0.2 * 0.015 / s.phaseC0[0], 1e-15);

        const sphCase::SphCloudData cloud = sphCase::readSphCloud(c / "0", "sph");
        const std::vector<double> pressure =
            FoamListReader(c / "0" / "lagrangian" / "sph" / "p").readScalarList();
        ASSERT_EQ(pressure.size(), cloud.size());
        // Total vertical stress p = rho_w g h_w + rho_sat g d (analytic_formulas.md section 1)
        // with h_w = 0.15 m of water over the bed top y = 0.1 and d = 0.1 - y in the bed.  The
        // phase interfaces and the free surface lie on lattice cell faces (0, 0.1, 0.25 are
        // -0.03 + k dp), so the column sums are exact: round-off of <= 25 terms, 1e-9 of
        // p_max.  (An interface inside a cell row would be off by (rho_sat - rho_w) g dp / 2.)
        const double pMax = rhoW * g * 0.15 + rhoSat * g * 0.1;
        std::size_t sand = 0;
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            const std::uint32_t type = std::uint32_t(cloud.type[i]);
            if (!sph::isFluid(type))
            {
                continue;
            }
            const double y = cloud.position[i][1];
            const bool bed = y < 0.1;
            EXPECT_EQ(sph::phaseIndex(type), bed ? 1u : 0u);
            EXPECT_EQ(cloud.phase[i], bed ? 1 : 0);
            sand += bed ? 1 : 0;
            const double p = bed ? rhoW * g * 0.15 + rhoSat * g * (0.1 - y) : rhoW * g * (0.25 - y);
            EXPECT_NEAR(pressure[i], p, 1e-9 * pMax) << y;
            // Each phase's own Tait equation, B_k = c0_k^2 rho0_k / 7, inverted to round-off.
            const double rho0 = bed ? rhoSat : rhoW;
            const double c0 = s.phaseC0[bed ? 1 : 0];
            const double B = c0 * c0 * rho0 / 7;
            EXPECT_NEAR(B * (std::pow(cloud.density[i] / rho0, 7) - 1), p, 1e-7 * pMax);
            // Mass rho dp^2 (per unit depth) with the phase's hydrostatic density.
            EXPECT_NEAR(cloud.mass[i], cloud.density[i] * 1e-4, 1e-12);
            EXPECT_GT(cloud.mass[i], (bed ? 0.199 : 0.0999));
        }
        EXPECT_EQ(sand, 200u);
        clouds.push_back(cloud);
    }
    // A setFieldsDict region that sets two phase fractions to 1 is an error at that field.
    const fs::path bad = layeredCase("layeredTwoPhasesInOneRegion", true);
    writeText(bad / "system" / "setFieldsDict",
              header("setFieldsDict") +
                  "regions\n(\n    boxToCell { box (0 0 -1) (0.2 0.1 1); fieldValues (\n"
                  "        volScalarFieldValue alpha.water 1\n"
                  "        volScalarFieldValue alpha.sediment 1 ); }\n);\n");
    const auto before = seedZero(bad);
    const FatalIOError e = expectIOError(bad);
    EXPECT_EQ(e.file(), (bad / "system" / "setFieldsDict").string());
    EXPECT_EQ(e.keyword(), "alpha.sediment");
    EXPECT_EQ(e.line(), 6); // 1: FoamFile, 2: regions, 3: (, 4: boxToCell, 5: alpha.water
    EXPECT_NE(std::string(e.what()).find("two phases (water, sand)"), std::string::npos)
        << e.what();
    expectUntouched(bad, before);
    // Both routes give the same particles.
    ASSERT_EQ(clouds[0].size(), clouds[1].size());
    for (std::size_t i = 0; i < clouds[0].size(); ++i)
    {
        EXPECT_EQ(clouds[0].type[i], clouds[1].type[i]);
        EXPECT_EQ(clouds[0].density[i], clouds[1].density[i]);
    }
}

// A dry granular case (tutorials/soilCollapse): sediment particles only.  The first phase, a
// liquid, has no particle: it only lends the walls its equation of state; the bed carries its
// own weight, p = rho_sat g (0.1 - y).  An empty sediment phase is still an error.
TEST(CreateParticles, DryGranularCaseLeavesTheFirstLiquidPhaseEmpty)
{
    const fs::path c = layeredCase("dryBed", false);
    writeText(c / "system" / "particlesDict",
              header("particlesDict") + layeredWalls +
                  "regions\n(\n"
                  "    bed { type box; min (0 0 -1); max (0.2 0.1 1); phase sand; }\n);\n");
    std::ostringstream log;
    const particles::CreateSummary s = particles::createParticles(c, log);
    ASSERT_EQ(s.phaseCount.size(), 2u);
    EXPECT_EQ(s.phaseCount[0], 0u);
    EXPECT_EQ(s.phaseCount[1], 200u);
    EXPECT_NE(log.str().find("phase water: no particle (the pore water"), std::string::npos)
        << log.str();
    const sphCase::SphCloudData cloud = sphCase::readSphCloud(c / "0", "sph");
    const std::vector<double> pressure =
        FoamListReader(c / "0" / "lagrangian" / "sph" / "p").readScalarList();
    const double rhoSat = 0.4 * 1000 + 0.6 * 2650, g = 9.81;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (sph::isFluid(std::uint32_t(cloud.type[i])))
        {
            // Exact column sums (the bed top lies on a lattice cell face), as above.
            EXPECT_NEAR(pressure[i], rhoSat * g * (0.1 - cloud.position[i][1]), 1e-9 * rhoSat * g)
                << cloud.position[i][1];
        }
    }

    const fs::path wet = layeredCase("waterWithoutSand", false);
    writeText(wet / "system" / "particlesDict",
              header("particlesDict") + layeredWalls +
                  "regions\n(\n"
                  "    water { type box; min (0 0 -1); max (0.2 0.25 1); }\n);\n");
    const FatalIOError e = expectIOError(wet);
    EXPECT_EQ(e.keyword(), "sand");
    EXPECT_NE(std::string(e.what()).find("has no particle"), std::string::npos) << e.what();
}

TEST(CreateParticles, LayeredCaseRunsInScourSphFoam)
{
    const fs::path c = layeredCase("layeredRun", false);
    writeText(c / "system" / "controlDict",
              header("controlDict") +
                  "application scourSphFoam; startFrom latestTime; startTime 0; stopAt endTime;\n"
                  "endTime 0.002; deltaT 1e-4; writeControl adjustableRunTime;\n"
                  "writeInterval 0.002; writeFormat ascii; writePrecision 10;\n");
    // Double precision: in single precision the engine's float time step misses the 1e-9
    // writeInterval tolerance of SphRun's write alignment at writeInterval 0.002, and nothing
    // would be written (a solver issue, reported).
    writeText(c / "system" / "sphDict", readText(c / "system" / "sphDict") + "precision double;\n");
    std::ostringstream log;
    particles::createParticles(c, log);
    const std::string cmd =
        "cd '" + c.string() + "' && OMP_NUM_THREADS=1 " + SCOUR_SOLVER + " > log.scourSphFoam 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readText(c / "log.scourSphFoam");
    // About 10 steps (dt ~ CFL h / c0 = 1.9e-4 s); the phases survive in the cloud's phase field
    // (the type field holds the particle kind only).
    const sphCase::SphCloudData end = sphCase::readSphCloud(c / "0.002", "sph");
    std::size_t sand = 0, water = 0;
    for (std::size_t i = 0; i < end.size(); ++i)
    {
        if (sph::isFluid(std::uint32_t(end.type[i])))
        {
            (end.phase[i] == 1 ? sand : water) += 1;
        }
    }
    EXPECT_EQ(sand, 200u);
    EXPECT_EQ(water, 300u);
    const std::string text = readText(c / "log.scourSphFoam");
    // The solver's summary: the sediment phase with its saturated density.
    EXPECT_NE(text.find("(sediment): rho0 = 1990"), std::string::npos) << text;
    EXPECT_EQ(text.find("excluded at t ="), std::string::npos) << text;
}

TEST(CreateParticles, WaterUnderALidHasThePressureOfItsFreeSurface)
{
    // A lid 0.1 wide and 3 dp thick (y 0.2 to 0.23) in water to y = 0.25: the columns under it
    // are capped by wall particles and continue the pressure of the connected free surface,
    // p = rho g (H - y) with H = 0.25 everywhere (to round-off, 1e-9 of rho g H).
    const fs::path c = tankCase(
        "lid", "domain { min (-0.03 -0.03 0); max (0.23 0.33 0.02); }\n"
               "walls ( tank { type box; min (0 0 -1); max (0.2 0.3 1); fluidSide inside; }\n"
               "        lid { type box; min (0 0.2 -1); max (0.1 0.23 1); } );\n"
               "regions ( water { type box; min (0 0 -1); max (0.2 0.25 1); } );\n");
    std::ostringstream log;
    const particles::CreateSummary s = particles::createParticles(c, log);
    // 20 x 25 points less the 10 x 3 of the lid.
    EXPECT_EQ(s.phaseCount[0], 470u) << log.str();
    const sphCase::SphCloudData cloud = sphCase::readSphCloud(c / "0", "sph");
    const std::vector<double> pressure =
        FoamListReader(c / "0" / "lagrangian" / "sph" / "p").readScalarList();
    std::size_t under = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (sph::isFluid(std::uint32_t(cloud.type[i])))
        {
            const auto& x = cloud.position[i];
            under += (x[0] < 0.1 && x[1] < 0.2) ? 1 : 0;
            EXPECT_NEAR(pressure[i], 1000 * 9.81 * (0.25 - x[1]), 1e-9 * 1000 * 9.81 * 0.25)
                << x[0] << " " << x[1];
        }
    }
    EXPECT_EQ(under, 200u);
}

// A sediment phase alone (a viscoplastic fluid in a channel, tutorials/binghamPoiseuille): the
// first liquid may then have no particle, being only the pore water and the walls' equation of
// state; the log says so.  Without the sediment particles the empty liquid is still an error.
TEST(CreateParticles, SedimentAloneLeavesTheLiquidEmpty)
{
    const std::string mudRegion = "regions ( mud { type box; min (0 0 -1); max (0.4 0.3 1); "
                                  "phase mud; } );\n";
    const std::string walls = "domain { min (-0.03 -0.03 0); max (1.03 0.63 0.02); }\n"
                              "walls ( tank { type box; min (0 0 -1); max (1 0.6 1); "
                              "fluidSide inside; } );\n";
    const std::string props = header("sphProperties") +
                              "phases (water mud); water { type liquid; rho0 1000; }\n"
                              "mud { type sediment; rho0 1250; frictionAngle 0; cohesion 1; }\n";
    const fs::path c = tankCase("sedimentAlone", walls + mudRegion);
    writeText(c / "constant" / "sphProperties", props);
    std::ostringstream log;
    const particles::CreateSummary s = particles::createParticles(c, log);
    ASSERT_EQ(s.phaseCount.size(), 2u);
    EXPECT_EQ(s.phaseCount[0], 0u);
    EXPECT_EQ(s.phaseCount[1], 1200u); // 40 x 30 points, as the water of TwoDTankFromShapes
    EXPECT_NE(log.str().find("phase water: no particle"), std::string::npos) << log.str();

    // The same phases with the region filling the liquid instead: the sediment has no particle.
    const fs::path d = tankCase("liquidWithoutSediment");
    writeText(d / "constant" / "sphProperties", props);
    const FatalIOError e = expectIOError(d);
    EXPECT_EQ(e.keyword(), "mud");
    EXPECT_NE(std::string(e.what()).find("has no particle"), std::string::npos) << e.what();
}
