// The erodibleDamBreak2D tutorial (Spinewine & Zech 2007 set-up: 0.35 m of water over a
// saturated sand bed 0.1 m thick, released at t = 0) run end to end by its own Allrun in a
// temporary copy, at a coarse resolution: dp = 2 cm for SPH (5 particles across the bed), 2 cm
// cells for the interFoam twin over the fixed bed.  The tutorial's validation.py writes the
// numbers asserted here (postProcessing/validation/numbers.dat):
//   - conservation: the water and the sand of the profiles against those at t = 0;
//   - the upstream water surface (x < 0, where the rarefaction wave hardly moves the bed)
//     against Ritter's (1892) analytical solution and against interFoam over the fixed bed;
//   - the erosion of the seed slides' and Spinewine & Zech's figures: a scour hole at the gate
//     and the eroded sand carried downstream as a raised bed, the surge slower than over the
//     fixed bed.
// The measured Spinewine & Zech profiles are not available as numbers
// (data/validation/README.md), so no assertion is against them.

#include "../preProcessing/CaseFiles.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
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

// 42-55 s of CPU time; 76-150 s of wall time on the 2-core build machine at load average 8-9.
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
                             ":" + (std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
    const std::string cmd = "cd '" + c.string() + "' && PATH='" + path +
                            "' WM_PROJECT_DIR=/usr/share/openfoam OMP_NUM_THREADS=2 "
                            "DISPLAY= WAYLAND_DISPLAY= ./Allrun -noMultiphase > log.Allrun 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readText(c / "log.Allrun");
    ASSERT_TRUE(fs::exists(c / "postProcessing" / "validation" / "interfaces.png"));
    ASSERT_TRUE(fs::exists(c / "postProcessing" / "sphCompare" / "differences.dat"));
    EXPECT_NE(readText(c / "log.scourSphFoam").find("particles excluded     = 0"),
              std::string::npos)
        << "particles left the domain";

    // The numbers, for the test log.
    std::cout << readText(c / "postProcessing" / "validation" / "numbers.dat")
              << readText(c / "postProcessing" / "sphCompare" / "differences.dat");
    const auto rows = readNumbers(c / "postProcessing" / "validation" / "numbers.dat");
    ASSERT_EQ(rows.size(), 4u) << readText(c / "postProcessing" / "validation" / "numbers.dat");
    const double dp = 0.02;
    for (const auto& [t, r] : rows)
    {
        SCOPED_TRACE("t = " + std::to_string(t));
        // Conservation: the water (between bed and surface) and the sand (above the rigid
        // bottom) of the sampled profiles, integrated along the flume, against the same
        // integrals at t = 0, so that the readout bias of the levels (a fraction of dp at a
        // free surface) cancels.  No particle leaves (asserted above), so a change is the
        // sampling's: sand lifted into suspension or dilated above the 0.5 crossing, the bias
        // over a wetted length that grows from 3 to 4.5 m.  2 % of the sand is a 1 cm layer
        // over 1.2 m, the size of the scour hole; measured (2026-12-13) 0.2-0.4 % for both.
        EXPECT_NEAR(r.at("waterVolume/t0"), 1.0, 0.02);
        EXPECT_NEAR(r.at("sandVolume/t0"), 1.0, 0.02);
        // The upstream water surface (x < 0), where the rarefaction wave hardly moves the bed,
        // against interFoam over the fixed bed: two numerical solutions of one flow.  At
        // dp = 2 cm the SPH surface reads up to dp/2 high (measured 7 mm on the resting column:
        // the 0.5 crossing of the kernel-smoothed phase fraction) and interFoam smears its
        // interface over a 2 cm cell: held to one dp; measured (2026-12-13) 9.9-13.1 mm at this
        // resolution, 1.1-2.8 mm at the tutorial's dp = 1 cm.
        EXPECT_LT(r.at("rmsUp_SPH_interFoam"), dp);
        // ... and against Ritter's shallow-water solution, which both numerical solutions
        // miss by the non-hydrostatic start near the gate (interFoam at 2 cm: 12-17 mm): the
        // SPH surface may be no further from Ritter than interFoam is, plus a quarter dp;
        // measured 11.8-17.5 mm against interFoam's 12.2-17.3 mm.
        EXPECT_LT(r.at("rmsUp_SPH_Ritter"), r.at("rmsUp_interFoam_Ritter") + 0.25 * dp);
        // The bed is scoured at the gate and the sand is deposited downstream of it.  At least dp/2
        // down at the gate and dp/2 up downstream (the crossing method resolves dp/2); measured
        // 25-33 mm of scour and 54-74 mm of deposit.
        EXPECT_LT(r.at("bedAtGate_SPH"), -0.5 * dp);
        EXPECT_GT(r.at("bedMax_SPH"), 0.5 * dp);
        EXPECT_GT(r.at("xBedMax_SPH"), 0.0);
        // The surge over the mobile bed lags the one over the fixed bed: it spends momentum
        // on scouring the sand and pushing the deposit ahead of it.  Measured 0.39 / 0.50,
        // 0.82 / 1.28, 1.14 / 2.13, 1.38 / 2.98 m (SPH / interFoam).
        EXPECT_LT(r.at("front_SPH"), r.at("front_interFoam"));
    }
    if (::testing::Test::HasFailure())
    {
        std::cout << "The case is kept for inspection: " << c.string() << "\n";
    }
    else
    {
        fs::remove_all(c);
    }
}
