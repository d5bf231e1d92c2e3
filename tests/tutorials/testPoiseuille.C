// tutorials/poiseuille at its coarse resolution (Allrun -coarse: 20 particles across), run as a
// user runs it, against the start-up series solution of Morris et al. (1997) tabulated in
// ../shared/data/validation/analytic_poiseuille_transient_morris1997.csv (label physics).
#include "TutorialCase.H"

using namespace scour::testing;

// The velocity profile (the rows' mean x velocity at the table's heights, quadratic through the
// three nearest rows) at the four tabulated times: relative L2 error below 3%.  Measured
// 2026-12-13: 0.61%, 1.04%, 1.49%, 1.82% at 20 across (0.62-0.79% at the default 40 across, as
// the engine test at 40: 0.8-0.9%); the error grows with time as the mDBC wall's slip (about
// 0.1 dp times the wall shear rate, first order in dp) builds up with the wall shear.  3% admits
// the float/platform spread; DBC walls instead of mDBC no-slip (5-8% fast at 40 across), a body
// force or viscosity off by 3% (the profile scales with F / nu), or a wrong period fail it.
TEST(PoiseuilleTutorial, StartUpProfilesMorris1997)
{
    const std::filesystem::path dir = copyTutorial("poiseuille");
    ASSERT_EQ(runAllrun(dir, "-coarse -noValidation"), 0);
    EXPECT_EQ(excludedParticles(dir), 0);
    const auto times = readWrittenTimes(dir);
    ASSERT_EQ(times.size(), 11u); // 0 and every 0.0225 s to 0.225 s
    const double dp = 1e-3 / 20;
    EXPECT_EQ(fluidCount(times.front().second), 20u * 12u); // 20 across, 12 along the period
    const scour::sph::test::Csv csv =
        scour::sph::test::readValidationCsv("analytic_poiseuille_transient_morris1997.csv");
    for (const char* col : {"u_t0.0225s", "u_t0.045s", "u_t0.1125s", "u_t0.225s"})
    {
        const double t = std::stod(std::string(col).substr(3));
        const auto rows = particleRows(cloudAt(times, t), dp, 1);
        ASSERT_EQ(rows.size(), 20u);
        EXPECT_LT(tableProfileError(rows, csv, col), 0.03) << "t = " << t;
    }
    removeTutorialCopy(dir);
}
