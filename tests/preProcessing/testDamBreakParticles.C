// The interFoam damBreak tutorial folder (blockMeshDict + setFieldsDict) also defines the SPH run:
// blockMesh builds the mesh, sphCreateParticles lines the wall patches with 3 layers and fills
// setFields' water column; the 0/ cloud goes through the real foamToVTK.

#include "CaseFiles.H"
#include "CreateParticles.H"

#include "SphCloud.H"
#include "core/ParticleType.H"
#include "errors/FatalError.H"
#include "mesh/CellLocator.H"
#include "mesh/PolyMesh.H"
#include "streams/FoamListReader.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <unistd.h>

using namespace scour;
using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

const fs::path tutorial =
    "/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/damBreak/damBreak";

int run(const fs::path& caseDir, const std::string& command)
{
    const std::string cmd = "cd " + caseDir.string() + " && WM_PROJECT_DIR=/usr/share/openfoam " +
                            command + " > log." + command.substr(0, command.find(' ')) + " 2>&1";
    return std::system(cmd.c_str());
}

// Distance in the x-y plane to the damBreak wall patches: leftWall x = 0, rightWall x = 0.584,
// lowerWall y = 0 with the obstacle x in [0.292, 0.316], y <= 0.048 (blockMeshDict vertices
// times scale 0.146).
double wallDistance(double x, double y)
{
    const double x0 = 0.146 * 2, x1 = 0.146 * 2.16438, h = 0.146 * 0.32876, L = 0.584;
    auto segment = [](double px, double py, double ax, double ay, double bx, double by)
    {
        const double dx = bx - ax, dy = by - ay;
        const double t =
            std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        return std::hypot(px - ax - t * dx, py - ay - t * dy);
    };
    return std::min({segment(x, y, 0, 0, 0, L), segment(x, y, L, 0, L, L),
                     segment(x, y, 0, 0, x0, 0), segment(x, y, x1, 0, L, 0),
                     segment(x, y, x0, 0, x0, h), segment(x, y, x1, 0, x1, h),
                     segment(x, y, x0, h, x1, h)});
}

} // namespace

TEST(DamBreakParticles, WallLayersWaterColumnHydrostaticsAndFoamToVTK)
{
    const fs::path c =
        fs::temp_directory_path() / ("scourParticles_damBreak_" + std::to_string(getpid()));
    fs::remove_all(c);
    fs::copy(tutorial, c, fs::copy_options::recursive);
    ASSERT_EQ(run(c, "blockMesh"), 0) << readText(c / "log.blockMesh");
    const double dp = 0.005;
    writeText(c / "system" / "sphDict", header("sphDict") + "dimension 2;\nplane xy;\ndp 0.005;\n");
    writeText(c / "constant" / "sphProperties",
              header("sphProperties") + "phases (water);\nwater { type liquid; rho0 1000; }\n");
    writeText(c / "system" / "particlesDict", header("particlesDict") +
                                                  "layers 3;\n"
                                                  "walls ( tank { type polyMeshPatches; } );\n"
                                                  "setFields yes;\n");
    const auto interFoamZero = snapshot(c / "0");

    std::ostringstream log;
    const particles::CreateSummary s = particles::createParticles(c, log);
    SCOPED_TRACE(log.str());

    // Water column: setFields' box (0 0) (0.1461 0.292) less the 3 wall layers on the left and
    // bottom.  Lattice centres (k + 1/2) dp inside [3 dp, 0.1461]: 29 - 3 = 26; inside
    // [3 dp, 0.292]: 58 - 3 = 55.  Against the analytic area A = (0.1461 - 3dp)(0.292 - 3dp):
    // each row/column count is within 1 of its length/dp, so |N - A/dp^2| <= (a + b)/dp + 1.
    ASSERT_EQ(s.phaseCount.size(), 1u);
    EXPECT_EQ(s.phaseCount[0], 26u * 55u);
    const double a = 0.1461 - 3 * dp, b = 0.292 - 3 * dp;
    EXPECT_NEAR(double(s.phaseCount[0]), a * b / (dp * dp), (a + b) / dp + 1);
    // The 29 x 58 lattice points of the setFields box less the 26 x 55 water particles fall on
    // the wall layers: reported as fluid overlapping walls, but for the corner point
    // (dp/2, dp/2), which sphCreateParticles leaves out of the walls (the nearest point open to
    // the fluid, (3.5 dp, 3.5 dp), is 4.24 dp away, beyond 2h + dp = 4 dp): inside wall solids.
    EXPECT_NE(log.str().find("fluid overlapping walls: " + std::to_string(29 * 58 - 26 * 55 - 1) +
                             " of its lattice points are wall particles, 1 inside wall solids"),
              std::string::npos);
    // Such corners of the wall layers (the tank's and the obstacle's foot's, where two walls
    // meet at a right angle on the fluid's side): three on this lattice.
    EXPECT_NE(log.str().find("(3 more left out: no fluid can come within 0.02 m"),
              std::string::npos);

    const PolyMesh mesh(c / "constant" / "polyMesh");
    const CellLocator locator(mesh);
    const sphCase::SphCloudData cloud = sphCase::readSphCloud(c / "0", "sph");
    ASSERT_EQ(cloud.size(), s.total);
    const std::vector<double> pressure =
        FoamListReader(c / "0" / "lagrangian" / "sph" / "p").readScalarList();
    ASSERT_EQ(pressure.size(), cloud.size()); // every particle is in the lagrangian cloud
    EXPECT_EQ(s.inCloud, s.total);            // the wall layers are inside the mesh
    const double H = 0.29;                    // 57.5 dp (top centre) + dp/2
    const double rho0 = 1000, g = 9.81;
    const double B = s.c0 * s.c0 * rho0 / 7;
    std::size_t walls = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        const auto& x = cloud.position[i];
        ASSERT_NEAR(x[2], 0.0073, 1e-12); // mid-depth of the one-cell 2-D mesh
        ASSERT_GE(locator.findCell({x[0], x[1], x[2]}), 0) << x[0] << " " << x[1];
        const double d = wallDistance(x[0], x[1]);
        if (!sph::isFluid(std::uint32_t(cloud.type[i])))
        {
            ++walls;
            ASSERT_LT(d, 3 * dp) << x[0] << " " << x[1];
        }
        else
        {
            ASSERT_GE(d, 3 * dp * (1 - 1e-9)) << x[0] << " " << x[1];
            // Hydrostatic pressure rho0 g (H - y) and the Tait EOS at every fluid particle
            // (round-off: 1e-9 and 1e-7 relative to rho0 g H).
            EXPECT_NEAR(pressure[i], rho0 * g * (H - x[1]), 1e-9 * rho0 * g * H);
            EXPECT_NEAR(B * (std::pow(cloud.density[i] / rho0, 7) - 1), pressure[i],
                        1e-7 * rho0 * g * H);
        }
    }
    EXPECT_EQ(walls, s.wallCount[0]);
    // The wall layers fill the 3 dp band along each wall: left and right walls at least
    // 3 x 116 points each, so the band is not empty or thin.
    EXPECT_GT(walls, 2u * 3u * 116u);

    // interFoam's fields are untouched; the cloud converts with the real foamToVTK.
    auto after = snapshot(c / "0");
    for (const auto& [file, bytes] : interFoamZero)
    {
        EXPECT_EQ(after[file], bytes) << file;
    }
    ASSERT_EQ(run(c, "foamToVTK -time 0 -no-internal -no-boundary"), 0)
        << readText(c / "log.foamToVTK");
    const std::string vtp = readText(c / "VTK" / "lagrangian" / "sph" / "sph_0.vtp");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(vtp, m, std::regex("NumberOfPoints='([0-9]+)'")));
    EXPECT_EQ(std::stoul(m[1].str()), s.total);
}

TEST(DamBreakParticles, PlaneMustMatchTheTwoDMesh)
{
    // The damBreak mesh is one cell thick along z (empty patch defaultFaces): plane xz (normal y)
    // contradicts it.  Gravity along -z keeps sphDict's own gravity check (in-plane) satisfied.
    const fs::path c =
        fs::temp_directory_path() / ("scourParticles_damBreakPlane_" + std::to_string(getpid()));
    fs::remove_all(c);
    fs::copy(tutorial, c, fs::copy_options::recursive);
    ASSERT_EQ(run(c, "blockMesh"), 0) << readText(c / "log.blockMesh");
    writeText(c / "system" / "sphDict", header("sphDict") + "dimension 2;\nplane xz;\ndp 0.005;\n");
    writeText(c / "constant" / "sphProperties",
              header("sphProperties") + "phases (water);\nwater { type liquid; }\n");
    writeText(c / "constant" / "g",
              "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; "
              "object g; }\ndimensions [0 1 -2 0 0 0 0]; value (0 0 -9.81);\n");
    writeText(c / "system" / "particlesDict",
              header("particlesDict") +
                  "walls ( tank { type polyMeshPatches; } );\nsetFields yes;\n");
    const auto before = snapshot(c / "0");
    std::ostringstream log;
    try
    {
        particles::createParticles(c, log);
        FAIL() << "plane xz accepted on an x-y mesh";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "plane");
        EXPECT_EQ(e.file(), (c / "system" / "sphDict").string());
        EXPECT_EQ(e.line(), 3);
        EXPECT_NE(std::string(e.what()).find("normal to z"), std::string::npos) << e.what();
    }
    EXPECT_EQ(snapshot(c / "0"), before);
}
