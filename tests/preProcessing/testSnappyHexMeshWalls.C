// sphCreateParticles on a real snappyHexMesh mesh (Debian's OpenFOAM v1912): a 0.3 m box
// (blockMesh, 15^3 cells, patch "box" of type wall) around a floating cylinder (an STL written
// here: radius 0.05 m, axis along z through (0.15, 0.15), z from 0.1 to 0.2), surfaceFeatureExtract
// for its rim edges, then snappyHexMesh -overwrite with castellation (surface level 1) and snapping
// (explicit feature snapping): split-hex cells with triangle, pentagon and hexagon faces.  The
// walls are the wall patches of that mesh, the box and the cylinder patch "cylinder"; the water
// fills the rest.  Checked against the analytic cylinder: where the obstacle's wall particles are,
// that no fluid particle is inside the obstacle, within its wall layers or outside the box, and
// the fluid count against the exact volume.
#include "CaseFiles.H"
#include "CreateParticles.H"

#include "SphCloud.H"
#include "core/ParticleType.H"
#include "mesh/PolyMesh.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <tuple>

using namespace scour;
using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

constexpr double L = 0.3;                                // box side
constexpr double R = 0.05, z0 = 0.1, z1 = 0.2, c = 0.15; // cylinder
constexpr int segments = 96;                             // of the STL's circles
constexpr double dp = 0.01;
constexpr int layers = 3;

int run(const fs::path& caseDir, const std::string& command)
{
    const std::string cmd = "cd " + caseDir.string() + " && WM_PROJECT_DIR=/usr/share/openfoam " +
                            command + " > log." + command.substr(0, command.find(' ')) + " 2>&1";
    return std::system(cmd.c_str());
}

// Signed distance to the cylinder (negative inside).
double cylinderDistance(double x, double y, double z)
{
    const double qx = std::hypot(x - c, y - c) - R;
    const double qz = std::fabs(z - 0.5 * (z0 + z1)) - 0.5 * (z1 - z0);
    return std::hypot(std::max(qx, 0.0), std::max(qz, 0.0)) + std::min(std::max(qx, qz), 0.0);
}

// Distance to the box's faces (negative outside).
double boxDistance(double x, double y, double z)
{
    return std::min({x, y, z, L - x, L - y, L - z});
}

void writeCylinderStl(const fs::path& file)
{
    std::ostringstream s;
    s.precision(17);
    s << "solid cylinder\n";
    const auto facet = [&](const std::array<double, 3>& a, const std::array<double, 3>& b,
                           const std::array<double, 3>& d)
    {
        s << " facet normal 0 0 0\n  outer loop\n";
        for (const auto& v : {a, b, d})
        {
            s << "   vertex " << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
        }
        s << "  endloop\n endfacet\n";
    };
    const double pi = std::acos(-1.0);
    for (int k = 0; k < segments; ++k)
    {
        const double t0 = 2 * pi * k / segments, t1 = 2 * pi * (k + 1) / segments;
        const double ax = c + R * std::cos(t0), ay = c + R * std::sin(t0);
        const double bx = c + R * std::cos(t1), by = c + R * std::sin(t1);
        // Outward normals by the right-hand rule: side, bottom (-z), top (+z).
        facet({ax, ay, z0}, {bx, by, z1}, {ax, ay, z1});
        facet({ax, ay, z0}, {bx, by, z0}, {bx, by, z1});
        facet({c, c, z0}, {bx, by, z0}, {ax, ay, z0});
        facet({c, c, z1}, {ax, ay, z1}, {bx, by, z1});
    }
    s << "endsolid cylinder\n";
    writeText(file, s.str());
}

void writeSnappyCase(const fs::path& d)
{
    writeText(d / "system" / "controlDict",
              header("controlDict") +
                  "application snappyHexMesh;\nstartFrom startTime;\nstartTime 0;\n"
                  "stopAt endTime;\nendTime 1;\ndeltaT 1;\nwriteControl timeStep;\n"
                  "writeInterval 1;\nwriteFormat ascii;\nwritePrecision 12;\n");
    writeText(d / "system" / "fvSchemes",
              header("fvSchemes") +
                  "ddtSchemes {} gradSchemes {} divSchemes {} "
                  "laplacianSchemes {} interpolationSchemes {} snGradSchemes {}\n");
    writeText(d / "system" / "fvSolution", header("fvSolution"));
    writeText(d / "system" / "blockMeshDict",
              header("blockMeshDict") +
                  "vertices ((0 0 0) (0.3 0 0) (0.3 0.3 0) (0 0.3 0) (0 0 0.3) (0.3 0 0.3)\n"
                  "    (0.3 0.3 0.3) (0 0.3 0.3));\n"
                  "blocks (hex (0 1 2 3 4 5 6 7) (15 15 15) simpleGrading (1 1 1));\n"
                  "boundary (box { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)\n"
                  "    (0 3 2 1) (4 5 6 7)); });\n");
    writeText(d / "system" / "surfaceFeatureExtractDict",
              header("surfaceFeatureExtractDict") +
                  "cylinder.stl { extractionMethod extractFromSurface; includedAngle 150; "
                  "writeObj no; }\n");
    writeText(
        d / "system" / "snappyHexMeshDict",
        header("snappyHexMeshDict") +
            "castellatedMesh true;\nsnap true;\naddLayers false;\n"
            "geometry { cylinder.stl { type triSurfaceMesh; name cylinder; } }\n"
            "castellatedMeshControls\n{\n"
            "    maxLocalCells 100000; maxGlobalCells 1000000; minRefinementCells 0;\n"
            "    maxLoadUnbalance 0.1; nCellsBetweenLevels 1;\n"
            "    features ({ file \"cylinder.eMesh\"; level 1; });\n"
            "    refinementSurfaces { cylinder { level (1 1); patchInfo { type wall; } } }\n"
            "    resolveFeatureAngle 30;\n    refinementRegions {}\n"
            "    locationInMesh (0.0213 0.0217 0.0231);\n    allowFreeStandingZoneFaces true;\n}\n"
            "snapControls { nSmoothPatch 3; tolerance 2.0; nSolveIter 30; nRelaxIter 5;\n"
            "    nFeatureSnapIter 10; implicitFeatureSnap false; explicitFeatureSnap true;\n"
            "    multiRegionFeatureSnap false; }\n"
            "addLayersControls { relativeSizes true; layers {} expansionRatio 1;\n"
            "    finalLayerThickness 0.3; minThickness 0.1; nGrow 0; featureAngle 60;\n"
            "    nRelaxIter 3; nSmoothSurfaceNormals 1; nSmoothNormals 3; nSmoothThickness 10;\n"
            "    maxFaceThicknessRatio 0.5; maxThicknessToMedialRatio 0.3;\n"
            "    minMedialAxisAngle 90; nBufferCellsNoExtrude 0; nLayerIter 50; }\n"
            "meshQualityControls { #includeEtc \"caseDicts/meshQualityDict\"\n"
            "    relaxed { maxNonOrtho 75; } nSmoothScale 4; errorReduction 0.75; }\n"
            "mergeTolerance 1e-6;\n");
    writeCylinderStl(d / "constant" / "triSurface" / "cylinder.stl");
}

} // namespace

TEST(SnappyHexMeshWalls, CylinderObstacleWallLayersAndFluid)
{
    ASSERT_TRUE(fs::exists("/usr/bin/snappyHexMesh")) << "Debian's openfoam package";
    ASSERT_TRUE(fs::exists("/usr/bin/surfaceFeatureExtract"));
    const fs::path d = freshCase("snappyCylinder");
    writeSnappyCase(d);
    ASSERT_EQ(run(d, "blockMesh"), 0) << readText(d / "log.blockMesh");
    ASSERT_EQ(run(d, "surfaceFeatureExtract"), 0) << readText(d / "log.surfaceFeatureExtract");
    ASSERT_EQ(run(d, "snappyHexMesh -overwrite"), 0) << readText(d / "log.snappyHexMesh");

    // The mesh: snappy's, with its polyhedral faces, and its cylinder patch on the STL.  The
    // snapped vertices lie on the STL, which is within R (1 - cos(pi/96)) = 2.7e-5 m of the
    // cylinder, and the face centres within the sagitta of the 5 mm faces (5e-4 m): the patch
    // surface is within eps = 0.2 dp of the cylinder (0.1 dp for vertices and face centres
    // asserted here, 0.05 dp for the chords of the triangles between them), and the box patch
    // within eps of the box (snapping moves its vertices by up to 4e-5 m).
    const PolyMesh mesh(d / "constant" / "polyMesh");
    const double eps = 0.2 * dp;
    std::size_t polygonFaces = 0;
    for (FoamLabel f = 0; f < mesh.nFaces(); ++f)
    {
        polygonFaces += mesh.faceSize(f) != 4 ? 1 : 0;
    }
    EXPECT_GT(polygonFaces, 100u) << "snappyHexMesh should have split cells";
    const int cylinderPatch = mesh.findPatch("cylinder");
    ASSERT_GE(cylinderPatch, 0);
    const PolyPatch& cp = mesh.patches()[std::size_t(cylinderPatch)];
    EXPECT_EQ(cp.type, "wall");
    ASSERT_GT(cp.nFaces, 100);
    for (FoamLabel f = cp.startFace; f < cp.startFace + cp.nFaces; ++f)
    {
        const auto& fc = mesh.faceCentres()[std::size_t(f)];
        ASSERT_LT(std::fabs(cylinderDistance(fc[0], fc[1], fc[2])), 0.1 * dp) << "face " << f;
        for (FoamLabel k = 0; k < mesh.faceSize(f); ++k)
        {
            const auto& p = mesh.points()[std::size_t(mesh.facePoints(f)[k])];
            ASSERT_LT(std::fabs(cylinderDistance(p[0], p[1], p[2])), 0.1 * dp) << "face " << f;
        }
    }

    writeText(d / "system" / "sphDict", header("sphDict") + "dimension 3;\ndp 0.01;\n");
    writeText(d / "constant" / "sphProperties",
              header("sphProperties") + "phases (water);\nwater { type liquid; rho0 1000; }\n");
    writeText(d / "constant" / "g",
              "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; "
              "object g; }\ndimensions [0 1 -2 0 0 0 0]; value (0 0 -9.81);\n");
    // Default patches: every patch of type wall (box and cylinder), 3 layers.
    writeText(d / "system" / "particlesDict",
              header("particlesDict") +
                  "layers 3;\nwalls ( walls { type polyMeshPatches; } );\n"
                  "regions ( water { type box; min (-1 -1 -1); max (1 1 1); phase water; } );\n");
    std::ostringstream log;
    const particles::CreateSummary s = particles::createParticles(d, log);
    SCOPED_TRACE(log.str());
    ASSERT_EQ(s.wallCount.size(), 1u);
    ASSERT_EQ(s.phaseCount.size(), 1u);

    const sphCase::SphCloudData cloud = sphCase::readSphCloud(d / "0", "sph");
    ASSERT_EQ(cloud.size(), s.total);
    EXPECT_EQ(s.inCloud, s.total); // every particle inside the mesh
    // The lattice: mesh bounding-box minimum + (k + 1/2) dp (particlesDict's domain default).
    std::array<double, 3> lo{1e300, 1e300, 1e300};
    for (const auto& p : mesh.points())
    {
        for (std::size_t k = 0; k < 3; ++k)
        {
            lo[k] = std::min(lo[k], p[k]);
        }
    }
    std::set<std::tuple<int, int, int>> wallPoints;
    std::size_t fluid = 0, obstacleWalls = 0;
    const double band = layers * dp;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        const auto& x = cloud.position[i];
        const double dc = cylinderDistance(x[0], x[1], x[2]);
        const double db = boxDistance(x[0], x[1], x[2]);
        ASSERT_GT(db, 0) << "particle outside the box";
        ASSERT_GT(dc, -eps) << "particle inside the obstacle";
        if (sph::isFluid(std::uint32_t(cloud.type[i])))
        {
            ++fluid;
            // Beyond the wall layers of both walls (eps: the patches' distance from the exact
            // surfaces).
            ASSERT_GE(dc, band - eps) << x[0] << ' ' << x[1] << ' ' << x[2];
            ASSERT_GE(db, band - eps) << x[0] << ' ' << x[1] << ' ' << x[2];
            continue;
        }
        // A wall particle is in the band of one wall; the two bands are 0.04 m apart.
        ASSERT_LT(std::min(dc, db), band + eps) << x[0] << ' ' << x[1] << ' ' << x[2];
        if (dc < db)
        {
            ++obstacleWalls;
            // Within the obstacle's layers*dp of its STL surface.
            ASSERT_LT(dc, band + eps);
        }
        int key[3];
        for (std::size_t k = 0; k < 3; ++k)
        {
            key[k] = int(std::lround((x[k] - lo[k]) / dp - 0.5));
            ASSERT_NEAR(x[k], lo[k] + (key[k] + 0.5) * dp, 1e-9); // a lattice point
        }
        wallPoints.insert({key[0], key[1], key[2]});
    }
    EXPECT_EQ(fluid, s.phaseCount[0]);
    // The obstacle's band is filled: every lattice point from eps to 3 dp - eps off the cylinder
    // is one of its wall particles (none is missing on the polyhedral cells).
    std::size_t band0 = 0;
    const int n = int(L / dp);
    for (int i = 0; i < n; ++i)
    {
        for (int j = 0; j < n; ++j)
        {
            for (int k = 0; k < n; ++k)
            {
                const double x = lo[0] + (i + 0.5) * dp, y = lo[1] + (j + 0.5) * dp,
                             z = lo[2] + (k + 0.5) * dp;
                const double dc = cylinderDistance(x, y, z);
                if (dc > eps && dc < band - eps)
                {
                    ++band0;
                    EXPECT_EQ(wallPoints.count({i, j, k}), 1u) << x << ' ' << y << ' ' << z;
                }
            }
        }
    }
    EXPECT_GT(band0, 1000u);
    EXPECT_GE(obstacleWalls, band0);

    // The fluid count against the exact volume: the box less its 3 wall layers, (L - 6 dp)^3
    // (the box faces lie midway between lattice planes: exact), less the cylinder grown by the
    // 3 dp of its layers, by Steiner's formula V + S t + M t^2 + 4/3 pi t^3 (S = 2 pi R h +
    // 2 pi R^2, M = pi h + pi^2 R for a cylinder of height h).  Tolerance 2% of the count: the
    // lattice discretisation of the curved grown surface (0.08 m^2, 800 dp^2; measured 0.9%)
    // stays well within it, while one layer too many or too few on the obstacle changes the
    // count by ~800 particles (7%), on the box by ~3500.
    const double pi = std::acos(-1.0), t = band, h = z1 - z0;
    const double grown = pi * R * R * h + (2 * pi * R * h + 2 * pi * R * R) * t +
                         (pi * h + pi * pi * R) * t * t + 4.0 / 3.0 * pi * t * t * t;
    const double expected = (std::pow(L - 2 * t, 3) - grown) / (dp * dp * dp);
    EXPECT_NEAR(double(fluid), expected, 0.02 * expected);
    fs::remove_all(d);
}
