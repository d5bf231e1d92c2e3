// The soilCollapse tutorial (Bui et al. 2008: a dry cohesionless column of aluminium bars,
// L0 = 0.2 m, H0 = 0.1 m, phi = 19.8 deg, released at t = 0) run end to end by its own Allrun in a
// temporary copy at dp = 1 cm (20 x 10 particles), to its end at 1.5 s.  The tutorial's
// validation.py writes the numbers asserted here (postProcessing/validation/numbers.dat).  Bui et
// al.'s measured surface and failure line are figures only, so the run-out is held to the
// planar collapse laws and the deposit to the friction angle; the known departures (the top
// sinks, the failure line is far flatter than Rankine's) are reported in the tutorial's README and
// docs/validation.md, not asserted.

#include "../preProcessing/CaseFiles.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

// The number after "pattern" (a regex prefix) in "text"; NaN if absent.
double numberAfter(const std::string& text, const std::string& pattern)
{
    std::smatch m;
    if (std::regex_search(text, m, std::regex(pattern + "\\s*([-+0-9.eE]+)")))
    {
        return std::stod(m[1].str());
    }
    ADD_FAILURE() << "no '" << pattern << "' in\n" << text;
    return std::nan("");
}

std::string dirOf(const char* file)
{
    return fs::path(file).parent_path().string();
}

} // namespace

// 10 s of CPU time, 30 s of wall time on the 2-core build machine at load average 8.
TEST(SoilCollapse, RunOutBetweenTheSandAndGlassBeadLawsAndDepositAtRest)
{
    const fs::path c =
        fs::temp_directory_path() / ("scourSoilCollapse_" + std::to_string(getpid()));
    fs::remove_all(c);
    fs::copy(fs::path(SCOUR_SOURCE_DIR) / "tutorials" / "soilCollapse", c,
             fs::copy_options::recursive);
    ASSERT_EQ(std::system(("'" + (c / "Allclean").string() + "'").c_str()), 0);
    const std::string path = dirOf(SCOUR_SOLVER) + ":" + dirOf(SCOUR_SPHCREATEPARTICLES) + ":" +
                             dirOf(SCOUR_SPHBEDPROFILE) + ":" +
                             (std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
    const std::string cmd = "cd '" + c.string() + "' && PATH='" + path +
                            "' WM_PROJECT_DIR=/usr/share/openfoam OMP_NUM_THREADS=2 "
                            "./Allrun -dp 0.01 > log.Allrun 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readText(c / "log.Allrun");
    EXPECT_NE(readText(c / "log.scourSphFoam").find("particles excluded     = 0"),
              std::string::npos);
    const std::string numbers = readText(c / "postProcessing" / "validation" / "numbers.dat");
    std::cout << numbers;

    // Run-out.  Lube et al. (2005) measured (L_inf - L0)/L0 = 1.2 a for sand and Lajeunesse et
    // al. (2005) 1.8 a for glass beads (granular_column_collapse_scaling_laws.csv), a = 0.5
    // here: 0.60 and 0.90.  The bars' friction angle, 19.8 deg, is below both materials' (glass
    // beads about 22 deg), so their run-out cannot be shorter than the sand's; and a model that
    // loses the basal friction runs out twice as far (DBC floors, docs/sedimentModel.md), past
    // the glass beads'.  Measured (2026-12-13) 0.76 at this dp, 0.81 at the tutorial's 5 mm.
    const double runOut = numberAfter(numbers, "\\(L_inf - L0\\)/L0 =");
    EXPECT_GT(runOut, 0.60);
    EXPECT_LT(runOut, 0.90);
    // The deposit's face cannot stand steeper than the friction angle (the yield criterion; a
    // layer stands up to phi, tests/sph/testSedimentBed.C); 1 degree for the line fit over a
    // face 10-20 particles long.  Measured 14.9 deg (14.5 at 5 mm).
    EXPECT_LT(numberAfter(numbers, "faceAngle"), 19.8 + 1.0);
    // At rest: the kinetic energy at 1.5 s below 1 % of its peak (Ghaitanellis et al. 2018:
    // almost no change between 1.5 and 2 s).  With muMax = 100 Pa s the deposits creep on
    // (sedimentModel.md); measured 1.2e-3 of the peak.
    const double energy = numberAfter(numbers, "t=1.5:");
    const double peak = numberAfter(numbers, "peak");
    EXPECT_LT(energy, 0.01 * peak);
    if (::testing::Test::HasFailure())
    {
        std::cout << "The case is kept for inspection: " << c.string() << "\n";
    }
    else
    {
        fs::remove_all(c);
    }
}
