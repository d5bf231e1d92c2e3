// tutorials/couette at its coarse resolution (Allrun -coarse: 20 particles across), run as a
// user runs it, against the start-up series solution of Morris et al. (1997) tabulated in
// ../shared/data/validation/analytic_couette_transient_morris1997.csv (label physics).
#include "TutorialCase.H"

using namespace scour::testing;

// The velocity profile (the rows' mean x velocity at the table's heights, quadratic through the
// three nearest rows) at the four tabulated times: relative L2 error below 4%.  Measured
// 2026-12-13 at 20 across: 2.65%, 2.07%, 1.32%, 0.96% (1.47%, 1.00%, 0.59%, 0.45% at the
// default 40 across, as the engine test at 40: 1.5% to 0.5%).  The first time is the hardest:
// the layer set moving by the plate is sqrt(nu t) = 0.15 mm = 3 dp thick at t = 0.0225 s, and the
// error halves with dp.  4% admits the float/platform spread; a plate that does not move with
// its motion (the profile stays 0), or one moving through the periodic boundary with a jump,
// fails it by far, a plate velocity off by 4% fails at the last time.
TEST(CouetteTutorial, StartUpProfilesMorris1997)
{
    const std::filesystem::path dir = copyTutorial("couette");
    ASSERT_EQ(runAllrun(dir, "-coarse -noValidation"), 0);
    EXPECT_EQ(excludedParticles(dir), 0);
    const auto times = readWrittenTimes(dir);
    ASSERT_EQ(times.size(), 11u);
    const double dp = 1e-3 / 20;
    EXPECT_EQ(fluidCount(times.front().second), 20u * 12u);
    const scour::sph::test::Csv csv =
        scour::sph::test::readValidationCsv("analytic_couette_transient_morris1997.csv");
    for (const char* col : {"u_t0.0225s", "u_t0.045s", "u_t0.1125s", "u_t0.225s"})
    {
        const double t = std::stod(std::string(col).substr(3));
        const auto rows = particleRows(cloudAt(times, t), dp, 1);
        ASSERT_EQ(rows.size(), 20u);
        EXPECT_LT(tableProfileError(rows, csv, col), 0.04) << "t = " << t;
    }
    removeTutorialCopy(dir);
}
