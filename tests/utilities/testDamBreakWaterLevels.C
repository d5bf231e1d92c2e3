// Water levels of the interFoam damBreak tutorial computed two ways, in one case folder:
// Debian's interFoam (VOF, its tutorial mesh) and scourSphFoam (SPH, particles from the same
// blockMeshDict and setFieldsDict), both writing their time directories side by side.  The
// Eulerian water level comes from OpenFOAM's own sampling (postProcess -func with the sets
// dictionary foamInterfaceHeight writes, cellPoint interpolation) integrated by
// foamInterfaceHeight; the SPH one from sphProbes, as a function object inside scourSphFoam and
// as a utility on the written times, and from the SPH run mapped onto the mesh by sphToFoam and
// sampled by OpenFOAM like interFoam's.  sphCompare aligns the two series and gives the RMS and
// maximum differences per gauge, which must stay within the resolution of the two methods.
//
// A first test checks foamInterfaceHeight on the interFoam fields alone against exact values:
// the initial column of setFields and the water volume of OpenFOAM's volFieldValue.

#include "../preProcessing/CaseFiles.H"
#include "FoamInterfaceHeight.H"
#include "PostProcessingFiles.H"
#include "SeriesComparison.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace scour;
using namespace scour::functionObjects;
using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

const fs::path tutorial =
    "/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/damBreak/damBreak";

// The damBreak geometry (blockMeshDict vertices times scale 0.146): the lower blocks have 8 cells
// over 0.048 m, the upper ones 42 over 0.536 m.
constexpr double lowerTop = 0.146 * 0.32876;
constexpr double upperCell = (0.146 * 4 - lowerTop) / 42;
constexpr double depth = 0.146 * 0.1; // the one cell across z

int runIn(const fs::path& dir, const std::string& command, const std::string& log)
{
    const std::string cmd = "cd '" + dir.string() +
                            "' && WM_PROJECT_DIR=/usr/share/openfoam OMP_NUM_THREADS=2 "
                            "OMP_WAIT_POLICY=passive " +
                            command + " > log." + log + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// The tutorial unpacked (Debian gzips some of its files), without its `sampling` include (a sets
// function writing VTK files at every step), ending at "endTime" and writing every
// "writeInterval" with "writePrecision" digits.
fs::path interFoamCase(const std::string& name, double endTime, double writeInterval,
                       int writePrecision = 6)
{
    const fs::path c =
        fs::temp_directory_path() / ("scourWaterLevels_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(c);
    fs::copy(tutorial, c, fs::copy_options::recursive);
    for (const auto& e : fs::recursive_directory_iterator(c))
    {
        if (e.is_regular_file() && e.path().extension() == ".gz")
        {
            const std::string cmd = "gunzip -f '" + e.path().string() + "'";
            EXPECT_EQ(std::system(cmd.c_str()), 0);
        }
    }
    fs::remove(c / "system" / "sampling");
    std::string cd = readText(c / "system" / "controlDict");
    cd = std::regex_replace(cd, std::regex("\\nendTime\\s+[^;]*;"),
                            "\nendTime " + std::to_string(endTime) + ";");
    cd = std::regex_replace(cd, std::regex("\\nwriteInterval\\s+[^;]*;"),
                            "\nwriteInterval " + std::to_string(writeInterval) + ";");
    cd = std::regex_replace(cd, std::regex("\\nwritePrecision\\s+[^;]*;"),
                            "\nwritePrecision " + std::to_string(writePrecision) + ";");
    writeText(c / "system" / "controlDict", cd);
    return c;
}

std::string locationList(const std::vector<Point>& p)
{
    std::ostringstream os;
    os.precision(10);
    os << '(';
    for (const Point& x : p)
    {
        os << " (" << x[0] << ' ' << x[1] << ' ' << x[2] << ')';
    }
    os << " )";
    return os.str();
}

// The data rows of a postProcessing file (comment lines dropped).
std::vector<std::string> dataRows(const fs::path& file)
{
    std::istringstream in(readText(file));
    std::vector<std::string> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (!line.empty() && line[0] != '#')
        {
            rows.push_back(line);
        }
    }
    return rows;
}

} // namespace

TEST(FoamInterfaceHeight, SampledLinesAcrossAHoleInTheMesh)
{
    // A raw `axis distance` set of a line from y = 0 (start) to 1 through a location at y = 0.5,
    // sampled every 0.01 m: alpha = 1 below 0.3, 0 above, and OpenFOAM dropped the samples of
    // [0.1, 0.2] (an obstacle's hole in the mesh).  The trapezoid rule between consecutive
    // samples, not across the gap: 0.1 (up to the gap) + 0.1 (0.2 to 0.3) + 0.005 (the jump
    // between 0.3 and 0.31, halfway) = 0.205.
    std::vector<std::vector<double>> rows;
    for (int k = 0; k <= 100; ++k)
    {
        const double y = 0.01 * k;
        if (k > 10 && k < 20)
        {
            continue;
        }
        rows.push_back({y, y <= 0.3 + 1e-12 ? 1.0 : 0.0});
    }
    const interfaceHeight::GaugeLine line{{0.1, 0, 0}, {0.1, 1, 0}};
    const interfaceHeight::LineIntegral r =
        interfaceHeight::integrateSamples(rows, line, {0.1, 0.5, 0});
    EXPECT_NEAR(r.lengthAlpha, 0.205, 1e-12);
    EXPECT_NEAR(r.length, 0.9, 1e-12);
    EXPECT_NEAR(r.hLB, 0.5, 1e-12);
    const InterfaceHeight h =
        interfaceHeight::toInterfaceHeight(r, true, {0.1, 0.5, 0}, {0, -1, 0});
    EXPECT_NEAR(h.hB, 0.205, 1e-12);
    EXPECT_NEAR(h.hL, 0.205 - 0.5, 1e-12);
    EXPECT_NEAR(h.position[1], 0.205, 1e-12);
    // liquid false: alpha is the gas's, the liquid height is the length less the integral.
    EXPECT_NEAR(interfaceHeight::toInterfaceHeight(r, false, {0.1, 0.5, 0}, {0, -1, 0}).hB,
                0.9 - 0.205, 1e-12);
}

TEST(FoamInterfaceHeight, InterFoamColumnAndWaterVolumeExactly)
{
    // 12 digits in the fields and in the postProcessing files, for exact comparisons.
    const fs::path c = interFoamCase("interFoam", 0.4, 0.1, 12);
    ASSERT_EQ(runIn(c, "blockMesh", "blockMesh"), 0) << readText(c / "log.blockMesh");
    ASSERT_EQ(runIn(c, "setFields", "setFields"), 0) << readText(c / "log.setFields");
    ASSERT_EQ(runIn(c, "interFoam", "interFoam"), 0) << readText(c / "log.interFoam");

    // One gauge at the centre of every column of cells (46 columns: 23 + 4 + 19 across x).
    const PolyMesh mesh(c / "constant" / "polyMesh");
    // The distinct x of the points (blockMesh writes 10 digits; equal ones are equal in the file).
    std::vector<double> x;
    for (const auto& p : mesh.points())
    {
        x.push_back(p.x());
    }
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end(), [](double a, double b) { return b - a < 1e-9; }),
            x.end());
    ASSERT_EQ(x.size(), 47u);
    std::vector<Point> gauges;
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
    {
        gauges.push_back({0.5 * (x[i] + x[i + 1]), 0.3, 0.5 * depth});
    }
    writeText(c / "system" / "columns",
              header("columns") + "alpha alpha.water;\nlocations " + locationList(gauges) + ";\n");
    ASSERT_EQ(runIn(c, SCOUR_FOAMINTERFACEHEIGHT " -dict system/columns", "columns"), 0)
        << readText(c / "log.columns");
    const TimeSeries h =
        readInterfaceHeightFile(c / "postProcessing" / "columns" / "0" / "height.dat");
    ASSERT_EQ(h.times.size(), 5u); // 0 0.1 0.2 0.3 0.4

    // t = 0: setFields fills the cells whose centre is inside the box (0 0) (0.1461 0.292): the
    // first 12 columns (centre 0.1460 < 0.1461) up to the top of the 19th upper cell, since
    // 0.048 + 18.5 dy < 0.292 < 0.048 + 19.5 dy.  The integral of the cell values is that height
    // exactly: the cell boundaries are bisected to 1e-10 of the line, and blockMesh writes the
    // points with 10 significant digits (0.2904756218 for 0.29047562095...): 2e-9.
    for (std::size_t i = 0; i < gauges.size(); ++i)
    {
        const double expected = i < 12 ? lowerTop + 19 * upperCell : 0.0;
        EXPECT_NEAR(h.values[2 * i][0], expected, 2e-9) << "column " << i;
        // hL = hB - 0.3: the gauges are 0.3 m above the floor, where the lines start.
        if (i < 23 || i >= 27)
        {
            EXPECT_NEAR(h.values[2 * i + 1][0], expected - 0.3, 2e-9) << "column " << i;
        }
    }

    // Water volume: sum over the columns of hB dx dz is the integral of alpha over the mesh,
    // what OpenFOAM's volFieldValue (volIntegrate) gives, at every time.  Over the obstacle the
    // lines start on its top (the mesh has a hole there), and so does the volume.
    writeText(c / "system" / "waterVolume",
              header("waterVolume") +
                  "type volFieldValue;\nlibs (\"libfieldFunctionObjects.so\");\n"
                  "regionType all;\noperation volIntegrate;\nwriteFields false;\n"
                  "fields (alpha.water);\n");
    ASSERT_EQ(runIn(c, "postProcess -func waterVolume", "waterVolume"), 0)
        << readText(c / "log.waterVolume");
    const TimeSeries v =
        readTimeTable(c / "postProcessing" / "waterVolume" / "0" / "volFieldValue.dat");
    ASSERT_EQ(v.times.size(), h.times.size());
    for (std::size_t k = 0; k < v.times.size(); ++k)
    {
        double sum = 0;
        for (std::size_t i = 0; i < gauges.size(); ++i)
        {
            sum += h.values[2 * i][k] * (x[i + 1] - x[i]) * depth;
        }
        // Both written with 12 significant digits; the cell boundaries on the lines are where
        // the point locator stops finding the cell, and it counts points within 1e-9 of the
        // mesh diagonal (8e-10 m) of a face as inside (mesh/CellLocator.H): 3e-9 of the 0.29 m
        // column.  1e-8 relative.
        EXPECT_NEAR(sum, v.values[0][k], 1e-8 * v.values[0][k]) << "t = " << v.times[k];
    }
    if (!HasFailure())
    {
        fs::remove_all(c);
    }
}

TEST(DamBreakWaterLevels, ScourSphFoamAgainstInterFoamInOneCaseFolder)
{
    // Gauges: x = 0.05 m in the collapsing column, x = 0.2 and 0.25 m in the surge before the
    // obstacle (0.292 m); not at the column's edge, which is 0.146 m in SPH (20 particles) and
    // 0.152 m in interFoam (12 cells whose centres are inside setFields' box); 0.3 s of the
    // collapse: the surge reaches the obstacle at about 0.15 s and the right wall at about 0.25 s.
    const double endTime = 0.3, writeInterval = 0.02;
    const fs::path c = interFoamCase("damBreak", endTime, writeInterval);
    const std::vector<Point> gauges{{0.05, 0.1, 0.0073}, {0.2, 0.1, 0.0073}, {0.25, 0.1, 0.0073}};

    // --- The SPH case in the same folder.  dp = 0.0073 m (0.146 / 20: the setFields column is
    // 20 x 40 particles, 0.146 x 0.292 m).  The wall particles stand outside the tank (a box
    // container, and the obstacle as a solid box), so that the water fills the same region as
    // interFoam's (polyMeshPatches walls would line the tank inside the mesh and take 3 dp
    // off the floor and the left wall: 10 % less water at this dp).
    const double dp = 0.0073;
    writeText(c / "system" / "sphDict",
              header("sphDict") + "dimension 2;\nplane xy;\ndp " + std::to_string(dp) +
                  ";\nCFL 0.2;\nwriteVTK no;\n"
                  "domain { min (-0.0292 -0.0292 0.0073); max (0.6132 1.2 0.0073); }\n");
    writeText(c / "constant" / "sphProperties",
              header("sphProperties") + "phases (water);\n"
                                        "water { type liquid; rho0 1000; coefSound 10; }\n");
    writeText(c / "system" / "particlesDict",
              header("particlesDict") +
                  "domain { min (-0.0292 -0.0292 0); max (0.6132 0.6132 0.0146); }\n"
                  "layers 3;\n"
                  "walls\n(\n"
                  "    tank { type box; min (0 0 -1); max (0.584 2 1); fluidSide inside; }\n"
                  "    obstacle { type box; min (0.292 -1 -1); max (0.316 0.048 1); }\n"
                  ");\nsetFields yes;\n");
    // sphProbes as function objects of scourSphFoam (interFoam warns "Unknown function type
    // sphProbes" and goes on): every 10th step, and at the write times.
    const std::string probes =
        "fields (p U alpha.water);\nprobeLocations " + locationList(gauges) + ";\n";
    std::string cd = readText(c / "system" / "controlDict");
    cd += "\nfunctions\n{\n"
          "    levels { type sphProbes; writeControl timeStep; writeInterval 10; " +
          probes +
          " }\n"
          "    levelsAtWrites { type sphProbes; writeControl writeTime; " +
          probes + " }\n}\n";
    writeText(c / "system" / "controlDict", cd);
    writeText(c / "system" / "sphProbes", header("sphProbes") + probes);
    writeText(c / "system" / "foamInterfaceHeight",
              header("foamInterfaceHeight") + "alpha alpha.water;\nsource sets;\nlocations " +
                  locationList(gauges) + ";\n");

    ASSERT_EQ(runIn(c, "blockMesh", "blockMesh"), 0) << readText(c / "log.blockMesh");
    ASSERT_EQ(runIn(c, "setFields", "setFields"), 0) << readText(c / "log.setFields");
    ASSERT_EQ(runIn(c, SCOUR_SPHCREATEPARTICLES, "sphCreateParticles"), 0)
        << readText(c / "log.sphCreateParticles");
    ASSERT_EQ(runIn(c, SCOUR_SOLVER, "scourSphFoam"), 0) << readText(c / "log.scourSphFoam");
    // interFoam after scourSphFoam: it adds its fields to the time directories the SPH run wrote
    // (scourSphFoam replaces a time directory as a whole when it writes one).
    ASSERT_EQ(runIn(c, "interFoam", "interFoam"), 0) << readText(c / "log.interFoam");
    EXPECT_NE(readText(c / "log.interFoam").find("Unknown function type sphProbes"),
              std::string::npos);
    const fs::path last = c / "0.3";
    ASSERT_TRUE(fs::exists(last / "alpha.water"));
    ASSERT_TRUE(fs::exists(last / "uniform" / "lagrangian" / "sph" / "sphParticles"));

    // --- Eulerian water levels: OpenFOAM samples its lines, foamInterfaceHeight integrates.
    ASSERT_EQ(runIn(c, SCOUR_FOAMINTERFACEHEIGHT " -writeSets", "writeSets"), 0)
        << readText(c / "log.writeSets");
    ASSERT_EQ(runIn(c, "postProcess -func foamInterfaceHeightSets", "postProcess"), 0)
        << readText(c / "log.postProcess");
    ASSERT_EQ(runIn(c, SCOUR_FOAMINTERFACEHEIGHT, "foamInterfaceHeight"), 0)
        << readText(c / "log.foamInterfaceHeight");
    // --- SPH water levels of the written times.
    ASSERT_EQ(runIn(c, SCOUR_SPHPROBES, "sphProbes"), 0) << readText(c / "log.sphProbes");

    // The function object at the write times saw the particles the utility reads back (exact
    // doubles in sphParticles): the same rows.  The step-interval one has many more rows.
    const fs::path pp = c / "postProcessing";
    const auto atWrites = dataRows(pp / "levelsAtWrites" / "0" / "height.dat");
    const auto utility = dataRows(pp / "sphProbes" / "0" / "height.dat");
    ASSERT_EQ(utility.size(), 16u);  // 0, 0.02, ..., 0.3
    ASSERT_EQ(atWrites.size(), 15u); // the write times after the start
    for (std::size_t k = 0; k < atWrites.size(); ++k)
    {
        EXPECT_EQ(atWrites[k], utility[k + 1]);
    }
    const auto pUtility = dataRows(pp / "sphProbes" / "0" / "p");
    ASSERT_EQ(pUtility.size(), utility.size());
    EXPECT_EQ(dataRows(pp / "levelsAtWrites" / "0" / "p"),
              std::vector<std::string>(pUtility.begin() + 1, pUtility.end()));
    const TimeSeries fine = readInterfaceHeightFile(pp / "levels" / "0" / "height.dat");
    EXPECT_GT(fine.times.size(), 5 * utility.size());

    // t = 0: the SPH column is 40 particles high, 0.292 m.  hB integrates the phase fraction,
    // which falls from 1 to 0 over the 2h around the surface symmetrically about it up to the
    // lattice's discreteness: dp / 10.
    const TimeSeries sph = readInterfaceHeightFile(pp / "sphProbes" / "0" / "height.dat");
    EXPECT_NEAR(sph.values[0][0], 0.292, dp / 10);

    // --- The SPH run mapped onto the mesh (sphToFoam: alpha.water.sph beside interFoam's
    // alpha.water in the same time directories) and sampled by OpenFOAM the same way.
    ASSERT_EQ(runIn(c, SCOUR_SPHTOFOAM " -suffix .sph", "sphToFoam"), 0)
        << readText(c / "log.sphToFoam");
    ASSERT_TRUE(fs::exists(last / "alpha.water.sph"));
    writeText(c / "system" / "sphMapped", header("sphMapped") +
                                              "alpha alpha.water.sph;\nsource sets;\nlocations " +
                                              locationList(gauges) + ";\n");
    ASSERT_EQ(
        runIn(c, SCOUR_FOAMINTERFACEHEIGHT " -dict system/sphMapped -writeSets", "writeSetsMapped"),
        0)
        << readText(c / "log.writeSetsMapped");
    ASSERT_EQ(runIn(c, "postProcess -func sphMappedSets", "postProcessMapped"), 0)
        << readText(c / "log.postProcessMapped");
    ASSERT_EQ(runIn(c, SCOUR_FOAMINTERFACEHEIGHT " -dict system/sphMapped", "sphMapped"), 0)
        << readText(c / "log.sphMapped");

    // --- sphCompare: the SPH series (every 10th step, and mapped at the write times) at
    // interFoam's write times.
    writeText(c / "system" / "sphCompare",
              header("sphCompare") +
                  "series\n{\n"
                  "    interFoam { file \"postProcessing/foamInterfaceHeight/0/height.dat\"; }\n"
                  "    scourSphFoam { file \"postProcessing/levels/0/height.dat\"; }\n"
                  "    sphToFoam { file \"postProcessing/sphMapped/0/height.dat\"; }\n"
                  "}\nreference interFoam;\n"
                  "profiles\n{\n    alphaAt0.05\n    {\n        reference interFoam;\n"
                  "        xlabel \"height above the floor at x = 0.05 m, t = 0.3 s [m]\";\n"
                  "        ylabel \"alpha.water\";\n"
                  "        interFoam { file "
                  "\"postProcessing/foamInterfaceHeightSets/0.3/location0_alpha.water.xy\"; }\n"
                  "        sphToFoam { file "
                  "\"postProcessing/sphMappedSets/0.3/location0_alpha.water.sph.xy\"; }\n"
                  "    }\n}\n"
                  "probeNames (\"x = 0.05 m\" \"x = 0.2 m\" \"x = 0.25 m\");\n"
                  "ylabel \"water level hB [m]\";\n");
    ASSERT_EQ(runIn(c, SCOUR_SPHCOMPARE, "sphCompare"), 0) << readText(c / "log.sphCompare");
    const std::string log = readText(c / "log.sphCompare");
    std::istringstream table(readText(pp / "sphCompare" / "differences.dat"));
    std::string line;
    int rows = 0;
    while (std::getline(table, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream ls(line);
        std::vector<std::string> f;
        std::string s;
        while (std::getline(ls, s, '\t'))
        {
            f.push_back(s);
        }
        ASSERT_EQ(f.size(), 8u) << line;
        const double rms = std::stod(f[5]), max = std::stod(f[6]);
        if (f[0] == "alphaAt0.05")
        {
            // The alpha profiles at t = 0.3 along the line at x = 0.05 m (OpenFOAM's raw sets of
            // both, 1000 points over 0.584 m): they differ only where either is between 0 and 1
            // or the surfaces are apart, a band of at most 8.4 mm (the largest level difference
            // of the mapped series, below) + 22 mm (2h) + 12.8 mm (a cell) = 43 mm; |difference|
            // <= 1 there, so RMS <= sqrt(43 / 584) = 0.27.
            EXPECT_EQ(f[4], "1000") << line;
            EXPECT_LT(rms, 0.27) << line;
            continue;
        }
        // interFoam's 16 times, but the first and perhaps the last for the step-interval series
        // (it starts at step 10 and ends at the last multiple of 10 steps).
        EXPECT_GE(std::stoi(f[4]), f[2] == "sphToFoam" ? 16 : 14) << line;
        // Tolerance, from the resolution of the two methods: interFoam's cells are 12.8 mm
        // high (dy of the upper blocks) and its interface is smeared over about one cell; the
        // SPH surface is smeared over 2h = 22 mm (h = 1.5 dp), and its column holds 3.7 % less
        // water (0.146 m wide against 12 cells, 0.152 m).  RMS within half a cell (6.4 mm,
        // 2.2 % of the initial column height 0.292 m), and no single time further apart than
        // one cell (12.8 mm): the surge front is steep, a few milliseconds of arrival time
        // between the two models are several millimetres of height at x = 0.2 and 0.25 m.
        // (Measured at dp 0.0073, sphProbes: RMS 1.1, 3.8, 3.1 mm, max 1.9, 6.8, 7.5 mm;
        // sphToFoam + OpenFOAM's sets: RMS 1.4, 3.2, 3.8 mm, max 2.6, 6.7, 8.4 mm.)
        EXPECT_LT(rms, 0.5 * upperCell) << line << "\n" << log;
        EXPECT_LT(max, upperCell) << line << "\n" << log;
        ++rows;
    }
    EXPECT_EQ(rows, 6); // 3 gauges, 2 SPH series
    const std::string png = readText(pp / "sphCompare" / "sphCompare.png");
    EXPECT_GT(png.size(), 10000u);

    // Pressure at the gauges: OpenFOAM's probes on interFoam's p (v1912's layout, read by
    // sphCompare's probes reader) against sphProbes' p.  interFoam writes no p at time 0, so
    // postProcess writes into postProcessing/probes/0.02, the first time with p, and the 15
    // later write times are compared.  (Not asserted beyond that: weakly compressible SPH
    // carries acoustic pressure waves, period 4 H0 / c0 = 0.07 s, that the write times alias.)
    writeText(c / "system" / "probes", header("probes") +
                                           "type probes;\nlibs (\"libsampling.so\");\n"
                                           "fields (p);\nprobeLocations " +
                                           locationList(gauges) + ";\n");
    ASSERT_EQ(runIn(c, "postProcess -func probes", "probes"), 0) << readText(c / "log.probes");
    writeText(c / "system" / "sphComparePressure",
              header("sphComparePressure") +
                  "series\n{\n"
                  "    interFoam { file \"postProcessing/probes/0.02/p\"; }\n"
                  "    scourSphFoam { file \"postProcessing/sphProbes/0/p\"; }\n"
                  "}\nylabel \"p [Pa]\";\n");
    ASSERT_EQ(runIn(c, SCOUR_SPHCOMPARE " -dict system/sphComparePressure", "sphComparePressure"),
              0)
        << readText(c / "log.sphComparePressure");
    const auto pRows = dataRows(pp / "sphComparePressure" / "differences.dat");
    ASSERT_EQ(pRows.size(), 3u);
    for (const std::string& r : pRows)
    {
        std::istringstream ls(r);
        std::vector<std::string> f;
        std::string s;
        while (std::getline(ls, s, '\t'))
        {
            f.push_back(s);
        }
        ASSERT_EQ(f.size(), 8u) << r;
        // Gauge 0 is wet throughout; the surge gauges are dry (no SPH value) before it arrives.
        EXPECT_LE(std::stoi(f[4]), 15) << r;
        EXPECT_GE(std::stoi(f[4]), f[1] == "0" ? 15 : 5) << r;
    }
    std::cout << log.substr(log.find("group")) << std::flush;
    if (!HasFailure())
    {
        fs::remove_all(c);
    }
}
