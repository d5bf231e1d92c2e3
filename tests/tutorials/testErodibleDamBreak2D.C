// The erodibleDamBreak2D tutorial (Spinewine & Zech 2007 set-up: 0.35 m of water over a
// saturated sand bed 0.1 m thick, released at t = 0) run end to end by its own Allrun in a
// temporary copy, at a coarse resolution: dp = 2 cm for SPH (5 particles across the bed), 2 cm
// cells for the interFoam twin over the fixed bed.  The tutorial's validation.py writes the
// numbers asserted here (postProcessing/validation/numbers.dat):
//   - conservation: the water and the sand of the profiles against the initial volumes;
//   - the upstream water surface (x < 0, where the rarefaction wave hardly moves the bed)
//     against Ritter's (1892) analytical solution and against interFoam over the fixed bed;
//   - the erosion Spinewine & Zech report: a scour hole at the gate and the eroded sand carried
//     downstream as a raised bed behind the surge.
// The measured Spinewine & Zech profiles are not available as numbers
// (data/validation/README.md), so no assertion is against them.

#include "../preProcessing/CaseFiles.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

// One row of numbers.dat: the named columns of its second header line.
using Row = std::map<std::string, double>;

std::map<double, Row> readNumbers(const fs::path& file)
{
    std::istringstream in(readText(file));
    std::string line;
    std::vector<std::string> names;
    std::map<double, Row> rows;
    int comments = 0;
    while (std::getline(in, line))
    {
        std::istringstream words(line);
        if (!line.empty() && line[0] == '#')
        {
            if (++comments == 2)
            {
                std::string w;
                words >> w; // '#'
                while (words >> w)
                {
                    names.push_back(w);
                }
            }
            continue;
        }
        Row r;
        double v = 0;
        for (std::size_t k = 0; k < names.size() && (words >> v); ++k)
        {
            r[names[k]] = v;
        }
        if (r.size() == names.size() && !names.empty())
        {
            rows[r["t"]] = r;
        }
    }
    return rows;
}

void replaceIn(const fs::path& file, const std::string& pattern, const std::string& with)
{
    const std::string before = readText(file);
    const std::string after = std::regex_replace(before, std::regex(pattern), with);
    ASSERT_NE(before, after) << file << ": no match for " << pattern;
    writeText(file, after);
}

std::string dirOf(const char* file)
{
    return fs::path(file).parent_path().string();
}

} // namespace

// About 60 s on 2 shared cores (the SPH run 30 s, interFoam 10 s).
TEST(ErodibleDamBreak2D, CoarseRunAgainstRitterInterFoamAndConservation)
{
    const fs::path c =
        fs::temp_directory_path() / ("scourErodibleDamBreak2D_" + std::to_string(getpid()));
    fs::remove_all(c);
    fs::copy(fs::path(SCOUR_SOURCE_DIR) / "tutorials" / "erodibleDamBreak2D", c,
             fs::copy_options::recursive);
    // A clean copy even when the tutorial has been run in the tree.
    ASSERT_EQ(std::system(("'" + (c / "Allclean").string() + "'").c_str()), 0);
    replaceIn(c / "system" / "sphDict", "\\ndp\\s+[^;]*;", "\ndp 0.02;");
    replaceIn(c / "system" / "sphDict", "\\nwriteVTK\\s+[^;]*;", "\nwriteVTK no;");
    replaceIn(c / "interFoam" / "system" / "blockMeshDict", "\\(600 60 1\\)", "(300 30 1)");

    // The build's binaries first on PATH: Allrun then does not source etc/bashrc.
    const std::string path = dirOf(SCOUR_SOLVER) + ":" + dirOf(SCOUR_SPHCREATEPARTICLES) + ":" +
                             dirOf(SCOUR_SPHBEDPROFILE) + ":" + dirOf(SCOUR_SPHTOFOAM) + ":" +
                             dirOf(SCOUR_FOAMINTERFACEHEIGHT) + ":" + dirOf(SCOUR_SPHCOMPARE) +
                             ":" + std::getenv("PATH");
    const std::string cmd = "cd '" + c.string() + "' && PATH='" + path +
                            "' WM_PROJECT_DIR=/usr/share/openfoam OMP_NUM_THREADS=2 "
                            "DISPLAY= WAYLAND_DISPLAY= ./Allrun > log.Allrun 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readText(c / "log.Allrun");
    ASSERT_TRUE(fs::exists(c / "postProcessing" / "validation" / "interfaces.png"));
    ASSERT_TRUE(fs::exists(c / "postProcessing" / "sphCompare" / "differences.dat"));
    EXPECT_NE(readText(c / "log.scourSphFoam").find("particles excluded     = 0"),
              std::string::npos)
        << "particles left the domain";

    const auto rows = readNumbers(c / "postProcessing" / "validation" / "numbers.dat");
    ASSERT_EQ(rows.size(), 4u) << readText(c / "postProcessing" / "validation" / "numbers.dat");
    const double dp = 0.02;
    for (const auto& [t, r] : rows)
    {
        SCOPED_TRACE("t = " + std::to_string(t));
        // Conservation.  Water: the depth between bed and surface integrated along the flume
        // against 0.35 m x 3 m; sand: the bed above the rigid bottom against 0.1 m x 6 m.  Each
        // profile level is a 0.5 crossing of the kernel-smoothed phase fractions, exact to dp/2
        // on flat layers (utilities/sphBedProfile/README.md); a bias of dp/4 over the wetted
        // length would be 0.005/0.35 = 1.4 % of the water, 0.005/0.1 = 5 % of the sand.  The
        // tolerances, 3 % and 5 %, are those biases; measured (2026-12-13) within 0.6 % (water)
        // and 2.5 % (sand, the sand in suspension and the dilated sheet-flow layer above the
        // crossing count as missing).
        EXPECT_NEAR(r.at("waterVolume/initial"), 1.0, 0.03);
        EXPECT_NEAR(r.at("sandVolume/initial"), 1.0, 0.05);
        // The upstream water surface (x < 0) against Ritter: shallow-water theory over a fixed
        // frictionless bed, which upstream differs from the real (non-hydrostatic, frictional)
        // flow mainly in the first 0.25 s near the gate.  interFoam at 2 cm on the same reach
        // is measured 8-13 mm from Ritter; the SPH surface, above a bed scoured at the gate, is
        // held to 20 mm (6 % of h0, one dp), measured 5-11 mm.
        EXPECT_LT(r.at("rmsUp_SPH_Ritter"), 0.02);
        // ... and against interFoam over the same reach: the two numerical solutions of one
        // flow where the bed stays in place; measured 6-11 mm at this resolution, held to one dp.
        EXPECT_LT(r.at("rmsUp_SPH_interFoam"), dp);
        // Spinewine & Zech: the bed is scoured at the gate and the sand is deposited downstream
        // of it.  At least dp/2 down at the gate and dp/2 up downstream (the crossing method
        // resolves dp/2), measured 25-35 mm of scour and 30-50 mm of deposit.
        EXPECT_LT(r.at("bedAtGate_SPH"), -0.5 * dp);
        EXPECT_GT(r.at("bedMax_SPH"), 0.5 * dp);
        EXPECT_GT(r.at("xBedMax_SPH"), 0.0);
        // The surge over the mobile bed lags the fixed-bed one: the SPH front is behind
        // Ritter's 2 sqrt(g h0) t (the ideal-fluid upper bound).
        EXPECT_LT(r.at("front_SPH"), r.at("front_Ritter"));
    }
    fs::remove_all(c);
}
