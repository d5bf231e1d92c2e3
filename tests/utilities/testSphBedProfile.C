// sphBedProfile on a layered cloud built here (wall particles under y = 0, sediment up to the
// bed, water up to the surface, 2-D x-y), written with sphCase's cloud writer: the bed elevation,
// the water surface and the depth within dp/2 by both methods, in OpenFOAM's raw sets layout
// (checked against the .xy file OpenFOAM v1912's own sets writer produces on the same case,
// postProcess -func singleGraph on sphToFoam's alpha.sediment) and as CSV.

#include "CaseFiles.H"
#include "SphCloud.H"
#include "output/TimeDirectoryWriter.H"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace scour;
using scour::testing::header;
using scour::testing::readText;
using scour::testing::writeText;
namespace fs = std::filesystem;

namespace
{

const double dp = 0.01;
const double surface = 0.25;
const double zMid = 0.005; // the mesh mid-plane (mesh 0.01 thick)

int runIn(const fs::path& dir, const std::string& command, const std::string& name)
{
    const std::string cmd = "cd '" + dir.string() +
                            "' && WM_PROJECT_DIR=/usr/share/openfoam OMP_NUM_THREADS=2 " + command +
                            " > log." + name + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// The bed elevation of the cloud at time index k: flat at 0.1 m at time 0; at time 1 a step
// down to 0.06 m for x > 0.3 m (a scour hole reaching the right end).
double bedAt(int k, double x)
{
    return k == 0 || x < 0.3 ? 0.1 : 0.06;
}

// x in [0, 0.6], walls 3 layers under y = 0 and 3 layers left of x = 0 and right of x = 0.6.
void writeLayeredCloud(const fs::path& caseDir, const std::string& timeName, int k)
{
    sphCase::SphCloudData c;
    const auto add = [&](double x, double y, int phase, int type, double rho)
    {
        c.position.push_back({x, y, zMid});
        c.velocity.push_back({0, 0, 0});
        c.density.push_back(rho);
        c.mass.push_back(rho * dp * dp);
        c.phase.push_back(phase);
        c.origId.push_back(std::int32_t(c.position.size() - 1));
        c.type.push_back(type);
        c.ghostOffset.push_back({0, 0, 0});
    };
    for (int i = -3; i < 63; ++i)
    {
        const double x = (i + 0.5) * dp;
        for (int j = -3; j < 30; ++j)
        {
            const double y = (j + 0.5) * dp;
            if (i < 0 || i >= 60 || j < 0)
            {
                add(x, y, 0, 1, 1000);
            }
            else if (y < bedAt(k, x))
            {
                add(x, y, 1, 0, 2650);
            }
            else if (y < surface)
            {
                add(x, y, 0, 0, 1000);
            }
        }
    }
    TimeDirectoryWriter dir(caseDir, timeName);
    sphCase::writeSphCloud(dir, "sph", c, {}, WriteOptions{});
    dir.commit();
}

std::vector<std::vector<double>> readRows(const std::string& text, char sep)
{
    std::vector<std::vector<double>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
    {
        std::vector<double> r;
        std::istringstream l(line);
        std::string cell;
        while (std::getline(l, cell, sep))
        {
            r.push_back(std::stod(cell));
        }
        rows.push_back(r);
    }
    return rows;
}

class BedProfile : public ::testing::Test
{
protected:
    static fs::path root()
    {
        return fs::temp_directory_path() / ("scourBedProfileTest_" + std::to_string(getpid()));
    }

    static void SetUpTestSuite()
    {
        const fs::path d = root();
        fs::remove_all(d);
        writeText(d / "system" / "controlDict",
                  header("controlDict") +
                      "application scourSphFoam; startFrom startTime; startTime 0; stopAt "
                      "endTime; endTime 1; deltaT 0.001; writeControl timeStep; writeInterval "
                      "100; writeFormat ascii; writePrecision 8;\n");
        writeText(d / "system" / "sphDict",
                  header("sphDict") + "dimension 2; plane xy; dp 0.01; coefh 1.5;\n");
        // The minimal fvSchemes/fvSolution postProcess needs to create the mesh.
        writeText(d / "system" / "fvSchemes", header("fvSchemes") +
                                                  "ddtSchemes {} gradSchemes {} divSchemes {} "
                                                  "laplacianSchemes {} interpolationSchemes {} "
                                                  "snGradSchemes {}\n");
        writeText(d / "system" / "fvSolution", header("fvSolution"));
        writeText(d / "constant" / "g",
                  header("g") + "dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);\n");
        writeText(d / "constant" / "sphProperties",
                  header("sphProperties") +
                      "phases (water sand);\nwater { type liquid; }\nsand { type sediment; "
                      "rho0 2650; }\n");
        // A mesh of the fluid region, for sphToFoam and OpenFOAM's singleGraph.
        writeText(d / "system" / "blockMeshDict",
                  header("blockMeshDict") +
                      "vertices ((0 0 0) (0.6 0 0) (0.6 0.3 0) (0 0.3 0) (0 0 0.01) (0.6 0 0.01) "
                      "(0.6 0.3 0.01) (0 0.3 0.01));\nblocks (hex (0 1 2 3 4 5 6 7) (60 60 1) "
                      "simpleGrading (1 1 1));\nboundary ( walls { type wall; faces ((0 4 7 3) "
                      "(1 2 6 5) (0 1 5 4)); } top { type patch; faces ((3 7 6 2)); } "
                      "frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); } );\n");
        ASSERT_EQ(runIn(d, "blockMesh", "blockMesh"), 0) << readText(d / "log.blockMesh");
        writeLayeredCloud(d, "0", 0);
        writeLayeredCloud(d, "1", 1);
        writeText(d / "system" / "sphBedProfileDict",
                  header("sphBedProfileDict") +
                      "sets\n(\n    line\n    {\n        type uniform;\n        axis x;\n"
                      "        start (0.05 0.5 0.005);\n        end (0.55 0.5 0.005);\n"
                      "        nPoints 11;\n    }\n    gauges { type cloud; axis xyz; points "
                      "((0.15 0 0.005) (0.45 0.2 0.005) (0.9 0.1 0.005)); }\n);\n");
    }

    static void TearDownTestSuite()
    {
        if (!::testing::UnitTest::GetInstance()->Failed())
        {
            fs::remove_all(root());
        }
    }
};

} // namespace

TEST_F(BedProfile, flatAndSteppedBedsByBothMethodsInTheSetsLayout)
{
    const fs::path d = root();
    for (const char* method : {"crossing", "integral"})
    {
        const std::string dict = readText(d / "system" / "sphBedProfileDict");
        writeText(d / "system" / (std::string("bed_") + method),
                  std::regex_replace(dict, std::regex("\\nsets"),
                                     std::string("\nname ") + method + ";\nmethod " + method +
                                         ";\nsets"));
        ASSERT_EQ(runIn(d, std::string(SCOUR_SPHBEDPROFILE) + " -dict system/bed_" + method,
                        std::string("sphBedProfile_") + method),
                  0)
            << readText(d / ("log.sphBedProfile_" + std::string(method)));
        for (int k = 0; k < 2; ++k)
        {
            const fs::path out = d / "postProcessing" / method / (k == 0 ? "0" : "1");
            const std::string xy = readText(out / "line_bedElevation_waterDepth_waterSurface.xy");
            const std::string csv = readText(out / "line_bedElevation_waterDepth_waterSurface.csv");
            // Raw: no header, 4 columns separated by " \t" (OpenFOAM's raw writer, checked in
            // RawLayoutIsOpenFOAMs); CSV: the header, then the same numbers.
            ASSERT_TRUE(std::regex_match(
                xy, std::regex("([-+.0-9e]+ \\t[-+.0-9e]+ \\t[-+.0-9e]+ \\t[-+.0-9e]+\\n){11}")))
                << xy;
            ASSERT_EQ(csv.rfind("x,bedElevation,waterDepth,waterSurface\n", 0), 0u) << csv;
            const auto rows = readRows(xy, '\t');
            const auto csvRows = readRows(csv.substr(csv.find('\n') + 1), ',');
            ASSERT_EQ(rows, csvRows);
            for (const auto& r : rows)
            {
                const double x = r[0];
                if (k == 1 && std::abs(x - 0.3) < 0.03)
                {
                    continue; // the step: the kernel smooths it over 2h = 0.03 m
                }
                // dp/2: the brief's tolerance (the unit tests measure a few percent of dp).
                EXPECT_NEAR(r[1], bedAt(k, x), dp / 2) << method << " t " << k << " x " << x;
                EXPECT_NEAR(r[3], surface, dp / 2) << method << " t " << k << " x " << x;
                // Depth = surface - bed, as printed (8 digits).
                EXPECT_NEAR(r[2], r[3] - r[1], 1e-7) << method << " x " << x;
            }
        }
        // The cloud set with axis xyz: the third point is beside the particles (dry) and is
        // left out, as OpenFOAM's sets leave out points outside the mesh.
        const auto gauges = readRows(readText(d / "postProcessing" / method / "1" /
                                              "gauges_bedElevation_waterDepth_waterSurface.xy"),
                                     '\t');
        ASSERT_EQ(gauges.size(), 2u);
        EXPECT_EQ(gauges[0][0], 0.15);
        EXPECT_EQ(gauges[1][1], 0.2);
        EXPECT_NEAR(gauges[0][3], 0.1, dp / 2);
        EXPECT_NEAR(gauges[1][3], 0.06, dp / 2);
    }
}

TEST_F(BedProfile, RawLayoutIsOpenFOAMsAndTheBedAgreesWithOpenFOAMsSampleOfAlphaSediment)
{
    const fs::path d = root();
    ASSERT_EQ(runIn(d, std::string(SCOUR_SPHTOFOAM) + " -time 1", "sphToFoam"), 0)
        << readText(d / "log.sphToFoam");
    // A vertical line at x = 0.45 (in the hole), 301 points, through alpha.sediment.
    writeText(d / "system" / "singleGraph",
              header("singleGraph") +
                  "start (0.45 1e-6 0.005);\nend (0.45 0.299999 0.005);\n"
                  "fields (alpha.sediment alpha.water);\n"
                  "#includeEtc \"caseDicts/postProcessing/graphs/sampleDict.cfg\"\n"
                  "setConfig { type uniform; axis y; nPoints 301; }\n"
                  "#includeEtc \"caseDicts/postProcessing/graphs/graph.cfg\"\n");
    ASSERT_EQ(runIn(d, "postProcess -func singleGraph -time 1", "singleGraph"), 0)
        << readText(d / "log.singleGraph");
    const std::string xy =
        readText(d / "postProcessing/singleGraph/1/line_alpha.sediment_alpha.water.xy");
    // OpenFOAM's raw layout: the layout sphBedProfile writes (values separated by " \t", no
    // header, one line per point; the scalar fields of a set in one file named after them).
    ASSERT_TRUE(
        std::regex_match(xy, std::regex("([-+.0-9e]+ \\t[-+.0-9e]+ \\t[-+.0-9e]+\\n){301}")))
        << xy.substr(0, 300);
    // The topmost 0.5 crossing of OpenFOAM's cellPoint-interpolated alpha.sediment against
    // sphBedProfile's bed there: within a cell (0.005 m) plus the dp/2 of the bed itself.
    const auto rows = readRows(xy, '\t');
    double crossing = -1;
    for (std::size_t k = 0; k + 1 < rows.size(); ++k)
    {
        if (rows[k][1] >= 0.5 && rows[k + 1][1] < 0.5)
        {
            crossing = rows[k][0] + (0.5 - rows[k][1]) / (rows[k + 1][1] - rows[k][1]) *
                                        (rows[k + 1][0] - rows[k][0]);
        }
    }
    ASSERT_EQ(runIn(d, std::string(SCOUR_SPHBEDPROFILE) + " -time 1", "sphBedProfile"), 0)
        << readText(d / "log.sphBedProfile");
    const auto ours = readRows(readText(d / "postProcessing/sphBedProfile/1/"
                                            "line_bedElevation_waterDepth_waterSurface.xy"),
                               '\t');
    double bed = -1;
    for (const auto& r : ours)
    {
        if (std::abs(r[0] - 0.45) < 1e-9)
        {
            bed = r[1];
        }
    }
    ASSERT_GT(bed, 0) << "x = 0.45 is a point of the line set";
    EXPECT_NEAR(crossing, bed, 0.005 + dp / 2);
}
