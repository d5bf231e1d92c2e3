// sphToFoam end to end on OpenFOAM's interFoam damBreak case (its blockMeshDict and
// setFieldsDict from the openfoam-examples package, ScourSPH's damBreak tutorial dictionaries):
// blockMesh, sphCreateParticles, a short scourSphFoam run, then sphToFoam, and the real
// OpenFOAM tools on its fields: postProcess -func probes, singleGraph and volFieldValue,
// foamToVTK, and VTK's vtkOpenFOAMReader (the reader behind ParaView's OpenFOAMReader).
// Coarse (dp 0.008 m, ~1100 particles, 0.02 s of flow) so that the whole file runs in seconds.

#include "CaseFiles.H"
#include "SphCloud.H"
#include "mesh/CellLocator.H"
#include "mesh/PolyMesh.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOpenFOAMReader.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace scour;
using scour::testing::readText;
using scour::testing::writeText;
namespace fs = std::filesystem;

namespace
{

const fs::path openfoamDamBreak =
    "/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/damBreak/damBreak";
const double dp = 0.008;
const double g = 9.81;
const double rho0 = 1000;   // tutorials/damBreak/constant/sphProperties
const double zMid = 0.0073; // the mid-plane of the one-cell-thick mesh

int runIn(const fs::path& dir, const std::string& command, const std::string& name)
{
    const std::string cmd = "cd '" + dir.string() +
                            "' && WM_PROJECT_DIR=/usr/share/openfoam OMP_NUM_THREADS=2 " + command +
                            " > log." + name + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

void setEntry(const fs::path& file, const std::string& key, const std::string& value)
{
    std::string t = readText(file);
    const std::regex re("\\n" + key + "\\s+[^;]*;");
    ASSERT_TRUE(std::regex_search(t, re)) << key << " in " << file;
    writeText(file, std::regex_replace(t, re, "\n" + key + " " + value + ";"));
}

// The last row of a probes file: the values of each probe (scalars).
std::vector<double> lastProbeRow(const fs::path& file)
{
    std::istringstream in(readText(file));
    std::string line, last;
    while (std::getline(in, line))
    {
        if (!line.empty() && line[0] != '#')
        {
            last = line;
        }
    }
    std::istringstream row(last);
    double t = 0, v = 0;
    row >> t;
    std::vector<double> values;
    while (row >> v)
    {
        values.push_back(v);
    }
    return values;
}

// The rows of a raw .xy or .dat file (comment lines skipped).
std::vector<std::vector<double>> readXy(const fs::path& file)
{
    std::vector<std::vector<double>> rows;
    std::istringstream in(readText(file));
    std::string line;
    while (std::getline(in, line))
    {
        if (!line.empty() && line[0] == '#')
        {
            continue;
        }
        std::istringstream l(line);
        std::vector<double> r;
        double v = 0;
        while (l >> v)
        {
            r.push_back(v);
        }
        if (!r.empty())
        {
            rows.push_back(r);
        }
    }
    return rows;
}

class SphToFoamDamBreak : public ::testing::Test
{
protected:
    static fs::path root()
    {
        return fs::temp_directory_path() / ("scourSphToFoamTest_" + std::to_string(getpid()));
    }
    static fs::path base() { return root() / "base"; }

    static void SetUpTestSuite()
    {
        const fs::path b = base();
        fs::remove_all(b);
        fs::create_directories(b);
        const fs::path tut = fs::path(SCOUR_SOURCE_DIR) / "tutorials" / "damBreak";
        fs::copy(tut / "system", b / "system", fs::copy_options::recursive);
        fs::copy(tut / "constant", b / "constant", fs::copy_options::recursive);
        for (const char* f : {"blockMeshDict", "setFieldsDict"})
        {
            writeFileAtomically(b / "system" / f,
                                readFileContents(openfoamDamBreak / "system" / f).bytes);
        }
        setEntry(b / "system" / "sphDict", "dp", "0.008");
        setEntry(b / "system" / "controlDict", "endTime", "0.02");
        setEntry(b / "system" / "controlDict", "writeInterval", "0.02");
        ASSERT_EQ(runIn(b, "blockMesh", "blockMesh"), 0) << readText(b / "log.blockMesh");
        ASSERT_EQ(runIn(b, SCOUR_CREATE_PARTICLES, "sphCreateParticles"), 0)
            << readText(b / "log.sphCreateParticles");
        ASSERT_EQ(runIn(b, std::string(SCOUR_SOLVER) + " -threads 2", "scourSphFoam"), 0)
            << readText(b / "log.scourSphFoam");
        ASSERT_TRUE(fs::exists(b / "0.02"));
    }

    static void TearDownTestSuite()
    {
        if (!::testing::UnitTest::GetInstance()->Failed())
        {
            fs::remove_all(root());
        }
    }

    static fs::path copyCase(const std::string& name)
    {
        const fs::path d = root() / name;
        fs::remove_all(d);
        fs::copy(base(), d, fs::copy_options::recursive);
        return d;
    }
};

} // namespace

TEST_F(SphToFoamDamBreak, FieldsOfEveryTimeRunThroughProbesSingleGraphVolIntegrateAndFoamToVTK)
{
    const fs::path d = copyCase("map");
    ASSERT_EQ(runIn(d, std::string(SCOUR_SPHTOFOAM) + " -fields '(rho)'", "sphToFoam"), 0)
        << readText(d / "log.sphToFoam");
    for (const char* t : {"0", "0.02"})
    {
        for (const char* f : {"alpha.water", "alpha.sediment", "U.sph", "p.sph", "rho.sph"})
        {
            EXPECT_TRUE(fs::exists(d / t / f)) << t << "/" << f;
        }
    }

    // The water column at rest (time 0): hydrostatic pressure p = rho0 g (H - y) with the free
    // surface H half a spacing above the highest fluid particle (sphCreateParticles).
    const sphCase::SphCloudData c0 = sphCase::readSphCloud(d / "0", "sph");
    double H = 0, waterVolume0 = 0;
    for (std::size_t i = 0; i < c0.size(); ++i)
    {
        if (c0.type[i] == 0)
        {
            H = std::max(H, c0.position[i][1] + dp / 2);
            waterVolume0 += c0.mass[i] / c0.density[i];
        }
    }
    // Probes: four in the column, more than 2h from the walls' particles and the surface, and two
    // in the air.  A probe takes the value of the cell that contains it (no interpolation), so
    // the expectation is at that cell's centre.
    const std::vector<Eigen::Vector3d> probes{{0.08, 0.06, zMid}, {0.08, 0.12, zMid},
                                              {0.1, 0.2, zMid},   {0.07, 0.24, zMid},
                                              {0.08, 0.4, zMid},  {0.4, 0.1, zMid}};
    {
        std::ostringstream p;
        p << "FoamFile { version 2.0; format ascii; class dictionary; object probes; }\n"
             "type probes;\nlibs (\"libsampling.so\");\nfields (alpha.water p.sph);\n"
             "probeLocations\n(\n";
        for (const auto& x : probes)
        {
            p << "    (" << x.x() << " " << x.y() << " " << x.z() << ")\n";
        }
        p << ");\n";
        writeText(d / "system" / "probes", p.str());
    }
    ASSERT_EQ(runIn(d, "postProcess -func probes -time 0", "probes"), 0)
        << readText(d / "log.probes");
    const std::vector<double> alphaP = lastProbeRow(d / "postProcessing/probes/0/alpha.water");
    const std::vector<double> pP = lastProbeRow(d / "postProcessing/probes/0/p.sph");
    ASSERT_EQ(alphaP.size(), probes.size());
    ASSERT_EQ(pP.size(), probes.size());
    const PolyMesh mesh(d / "constant" / "polyMesh");
    const CellLocator locator(mesh);
    for (std::size_t k = 0; k < 4; ++k)
    {
        const FoamLabel c = locator.findCell(probes[k]);
        ASSERT_GE(c, 0);
        const double yc = mesh.cellCentres()[std::size_t(c)].y();
        // Bulk: 1 (the clip; the lattice sum falls short of S_ref by < 1e-3 at most, see
        // testSampling).
        EXPECT_NEAR(alphaP[k], 1.0, 1e-3) << "probe " << k;
        // The particles' pressure is linear in y and the Shepard value of a linear field on the
        // lattice is off only by the first moment of the weights about the cell centre (not a
        // symmetric lattice point) times |grad p| = 9810 Pa/m: measured below 0.07 Pa; the
        // cloud's p carries 8 digits.  1 Pa is the stated bound (0.25 % of the smallest p).
        EXPECT_NEAR(pP[k], rho0 * g * (H - yc), 1.0) << "probe " << k;
    }
    for (std::size_t k = 4; k < probes.size(); ++k)
    {
        EXPECT_EQ(alphaP[k], 0.0) << "probe " << k;
        EXPECT_EQ(pP[k], 0.0) << "probe " << k;
    }

    // singleGraph up the column at x = 0.08.
    writeText(d / "system" / "singleGraph",
              "FoamFile { version 2.0; format ascii; class dictionary; object singleGraph; }\n"
              "start (0.08 1e-6 0.0073);\nend (0.08 0.583 0.0073);\nfields (alpha.water p.sph);\n"
              "#includeEtc \"caseDicts/postProcessing/graphs/sampleDict.cfg\"\n"
              "setConfig { type uniform; axis y; nPoints 584; }\n"
              "#includeEtc \"caseDicts/postProcessing/graphs/graph.cfg\"\n");
    ASSERT_EQ(runIn(d, "postProcess -func singleGraph -time 0", "singleGraph"), 0)
        << readText(d / "log.singleGraph");
    const auto rows = readXy(d / "postProcessing/singleGraph/0/line_alpha.water_p.sph.xy");
    ASSERT_EQ(rows.size(), 584u);
    double crossing = -1, worstP = 0;
    for (std::size_t k = 0; k + 1 < rows.size(); ++k)
    {
        if (rows[k][1] >= 0.5 && rows[k + 1][1] < 0.5)
        {
            crossing = rows[k][0] + (0.5 - rows[k][1]) / (rows[k + 1][1] - rows[k][1]) *
                                        (rows[k + 1][0] - rows[k][0]);
        }
        if (rows[k][0] > 0.06 && rows[k][0] < 0.25)
        {
            worstP = std::max(worstP, std::abs(rows[k][2] - rho0 * g * (H - rows[k][0])));
        }
    }
    // cellPoint interpolation is linear within a cell: the alpha = 0.5 crossing is within half
    // a cell height (0.0128 m in the upper block) of the SPH surface H, where the cell values
    // cross 0.5 (measured 0.75 mm above H); the pressure, linear in y, is interpolated exactly
    // but for the Shepard error above (measured 0.05 Pa); 1 Pa is the stated bound.
    EXPECT_NEAR(crossing, H, 0.5 * 0.0128);
    EXPECT_LT(worstP, 1.0);

    // surfaces: the alpha.water = 0.5 iso-surface (isoSurfaceCell).  Its points over the
    // middle of the column are the free surface: within half a cell height of H, as the
    // singleGraph crossing.  (It also follows the wetted walls, where alpha drops from 1 to 0 at
    // the wall surface inside this mesh.)
    writeText(d / "system" / "alphaIso",
              "FoamFile { version 2.0; format ascii; class dictionary; object alphaIso; }\n"
              "type surfaces;\nlibs (\"libsampling.so\");\nsurfaceFormat raw;\n"
              "interpolationScheme cellPoint;\nfields (alpha.water);\nsurfaces\n(\n"
              "    freeSurface { type isoSurfaceCell; isoField alpha.water; isoValue 0.5; "
              "interpolate true; }\n);\n");
    ASSERT_EQ(runIn(d, "postProcess -func alphaIso -time 0", "alphaIso"), 0)
        << readText(d / "log.alphaIso");
    int onTop = 0;
    for (const auto& p : readXy(d / "postProcessing/alphaIso/0/alpha.water_freeSurface.raw"))
    {
        ASSERT_EQ(p.size(), 4u);
        if (p[0] > 0.05 && p[0] < 0.12 && p[1] > 0.1)
        {
            ++onTop;
            EXPECT_NEAR(p[1], H, 0.5 * 0.0128) << "x " << p[0];
        }
    }
    EXPECT_GT(onTop, 5);

    // volFieldValue: the integral of alpha.water over the mesh, at both times, against the
    // particles' volume (area times the mesh thickness).
    writeText(d / "system" / "waterVolume",
              "FoamFile { version 2.0; format ascii; class dictionary; object waterVolume; }\n"
              "type volFieldValue;\nlibs (\"libfieldFunctionObjects.so\");\nregionType all;\n"
              "operation volIntegrate;\nwriteFields false;\nfields (alpha.water);\n");
    ASSERT_EQ(runIn(d, "postProcess -func waterVolume", "waterVolume"), 0)
        << readText(d / "log.waterVolume");
    const double thickness = mesh.bounds().max.z() - mesh.bounds().min.z();
    // (postProcess names the output directory after controlDict's start time: startFrom
    // latestTime here.)
    const auto volumes = readXy(d / "postProcessing/waterVolume/0.02/volFieldValue.dat");
    ASSERT_EQ(volumes.size(), 2u) << readText(d / "log.waterVolume");
    for (const auto& row : volumes)
    {
        const std::string t = row[0] == 0 ? "0" : "0.02";
        const sphCase::SphCloudData c = sphCase::readSphCloud(d / t, "sph");
        double water = 0;
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            water += c.type[i] == 0 ? c.mass[i] / c.density[i] : 0.0;
        }
        // The kernel smears the free surface symmetrically about alpha = 0.5 (no net volume);
        // at the walls, whose particle layers lie inside this mesh, a cell takes the alpha of
        // its centre: 1 on the fluid side of the wall surface, 0 beyond it (PhaseFraction.H),
        // so the cells straddling the wall surface add or lose part of a cell.  Measured -1.1 %
        // and -0.8 %; 3 % is the stated bound.
        EXPECT_NEAR(row[1], water * thickness, 0.03 * water * thickness) << "time " << t;
    }

    // foamToVTK converts the new fields (its own reader of our files).
    ASSERT_EQ(runIn(d, "foamToVTK -fields '(alpha.water alpha.sediment U.sph p.sph rho.sph)'",
                    "foamToVTK"),
              0)
        << readText(d / "log.foamToVTK");
    const std::string vtkLog = readText(d / "log.foamToVTK");
    EXPECT_NE(vtkLog.find("alpha.sediment alpha.water p.sph rho.sph"), std::string::npos) << vtkLog;

    // ParaView's reader: the cell arrays at both times.
    std::ofstream(d / "case.foam").close();
    vtkNew<vtkOpenFOAMReader> r;
    r->SetFileName((d / "case.foam").string().c_str());
    r->UpdateInformation();
    r->EnableAllCellArrays();
    for (const double t : {0.0, 0.02})
    {
        r->UpdateTimeStep(t);
        auto* internal = vtkUnstructuredGrid::SafeDownCast(r->GetOutput()->GetBlock(0));
        ASSERT_NE(internal, nullptr);
        ASSERT_EQ(internal->GetNumberOfCells(), mesh.nCells());
        for (const char* f : {"alpha.water", "alpha.sediment", "U.sph", "p.sph"})
        {
            EXPECT_NE(internal->GetCellData()->GetArray(f), nullptr) << f << " at " << t;
        }
    }
}

TEST_F(SphToFoamDamBreak, TargetCaseKeepsItsOwnAlphaUnlessToldAndTimeOptionsSelect)
{
    const fs::path d = copyCase("source");
    // An interFoam-like target: the same mesh, its own 0/alpha.water (the tutorial's).
    const fs::path target = root() / "target";
    fs::remove_all(target);
    fs::create_directories(target / "0");
    fs::create_directories(target / "constant");
    fs::copy(d / "system", target / "system", fs::copy_options::recursive);
    fs::copy(d / "constant" / "polyMesh", target / "constant" / "polyMesh",
             fs::copy_options::recursive);
    const std::string interFoamAlpha =
        readFileContents(openfoamDamBreak / "0" / "alpha.water.orig").bytes;
    writeText(target / "0" / "alpha.water", interFoamAlpha);
    const auto sourceBefore = scour::testing::snapshot(d);

    const std::string exe = std::string(SCOUR_SPHTOFOAM) + " -case '" + d.string() +
                            "' -targetCase '" + target.string() + "'";
    // Refused: it would replace the target's alpha.water; nothing is written.
    ASSERT_EQ(runIn(target, exe + " -time 0", "refused"), 1);
    EXPECT_NE(readText(target / "log.refused").find("FOAM FATAL ERROR"), std::string::npos);
    EXPECT_NE(readText(target / "log.refused").find("-suffix"), std::string::npos);
    EXPECT_FALSE(fs::exists(target / "0" / "U.sph"));

    // With -suffix: beside it.
    ASSERT_EQ(runIn(target, exe + " -time 0 -suffix .sph", "suffix"), 0)
        << readText(target / "log.suffix");
    EXPECT_EQ(readText(target / "0" / "alpha.water"), interFoamAlpha);
    for (const char* f : {"alpha.water.sph", "alpha.sediment.sph", "U.sph", "p.sph"})
    {
        EXPECT_TRUE(fs::exists(target / "0" / f)) << f;
    }
    EXPECT_FALSE(fs::exists(target / "0.02"));
    // A rerun replaces sphToFoam's own files (their header note marks them).
    EXPECT_NE(
        readText(target / "0" / "alpha.water.sph").find("note        \"written by sphToFoam\";"),
        std::string::npos);
    ASSERT_EQ(runIn(target, exe + " -time 0 -suffix .sph", "rerun"), 0)
        << readText(target / "log.rerun");

    // -latestTime: only 0.02, created in the target; the source case is untouched.
    ASSERT_EQ(runIn(target, exe + " -latestTime", "latest"), 0) << readText(target / "log.latest");
    EXPECT_TRUE(fs::exists(target / "0.02" / "alpha.water"));
    EXPECT_TRUE(fs::exists(target / "0.02" / "p.sph"));
    EXPECT_EQ(readText(target / "0.02" / "uniform" / "time"),
              readText(d / "0.02" / "uniform" / "time"));
    EXPECT_EQ(scour::testing::snapshot(d), sourceBefore);
    // OpenFOAM reads the target's new time (the fields of both kinds side by side).
    writeText(target / "system" / "probes",
              "FoamFile { version 2.0; format ascii; class dictionary; object probes; }\n"
              "type probes;\nlibs (\"libsampling.so\");\nfields (alpha.water alpha.water.sph);\n"
              "probeLocations ((0.08 0.1 0.0073));\n");
    ASSERT_EQ(runIn(target, "postProcess -func probes -time 0", "probes"), 0)
        << readText(target / "log.probes");
    const std::vector<double> a = lastProbeRow(target / "postProcessing/probes/0/alpha.water");
    const std::vector<double> b = lastProbeRow(target / "postProcessing/probes/0/alpha.water.sph");
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(a[0], 0.0);         // the tutorial's alpha.water.orig: uniform 0 before setFields
    EXPECT_NEAR(b[0], 1.0, 1e-3); // in the SPH water column

    // ParaView's reader shows both side by side: interFoam's alpha.water and the SPH one.
    std::ofstream(target / "target.foam").close();
    vtkNew<vtkOpenFOAMReader> reader;
    reader->SetFileName((target / "target.foam").string().c_str());
    reader->UpdateInformation();
    reader->EnableAllCellArrays();
    reader->UpdateTimeStep(0);
    auto* internal = vtkUnstructuredGrid::SafeDownCast(reader->GetOutput()->GetBlock(0));
    ASSERT_NE(internal, nullptr);
    vtkDataArray* foamAlpha = internal->GetCellData()->GetArray("alpha.water");
    vtkDataArray* sphAlpha = internal->GetCellData()->GetArray("alpha.water.sph");
    ASSERT_NE(foamAlpha, nullptr);
    ASSERT_NE(sphAlpha, nullptr);
    double sphMax = 0;
    for (vtkIdType c = 0; c < internal->GetNumberOfCells(); ++c)
    {
        EXPECT_EQ(foamAlpha->GetTuple1(c), 0.0);
        sphMax = std::max(sphMax, sphAlpha->GetTuple1(c));
    }
    EXPECT_EQ(sphMax, 1.0);

    // The SPH case's own 0/ may hold interFoam's alpha.water too (sphCreateParticles keeps it):
    // refused as well, replaced with -overwrite.
    writeText(d / "0" / "alpha.water", interFoamAlpha);
    ASSERT_EQ(runIn(d, std::string(SCOUR_SPHTOFOAM) + " -time 0", "ownZero"), 1);
    EXPECT_NE(readText(d / "log.ownZero").find("was not written by sphToFoam"), std::string::npos)
        << readText(d / "log.ownZero");
    EXPECT_EQ(readText(d / "0" / "alpha.water"), interFoamAlpha);
    ASSERT_EQ(runIn(d, std::string(SCOUR_SPHTOFOAM) + " -time 0 -overwrite", "overwrite"), 0)
        << readText(d / "log.overwrite");
    EXPECT_NE(readText(d / "0" / "alpha.water"), interFoamAlpha);

    // OpenFOAM-style errors: a malformed -time, an unknown field.
    EXPECT_EQ(runIn(d, std::string(SCOUR_SPHTOFOAM) + " -time 0.1:x", "badTime"), 1);
    EXPECT_NE(readText(d / "log.badTime").find("--> FOAM FATAL ERROR: -time: cannot read '0.1:x'"),
              std::string::npos)
        << readText(d / "log.badTime");
    EXPECT_EQ(runIn(d, std::string(SCOUR_SPHTOFOAM) + " -fields '(vorticity)'", "badField"), 1);
    EXPECT_NE(readText(d / "log.badField").find("particle field vorticity"), std::string::npos)
        << readText(d / "log.badField");
}
