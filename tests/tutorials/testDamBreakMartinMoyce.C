// tutorials/damBreakMartinMoyce at its coarse resolution (Allrun -coarse: 20 particles across
// the column width a), run as a user runs it, against the surge front and the residual column
// height measured by Martin & Moyce (1952), n^2 = 2, a = 2.25 in
// (../shared/data/validation/martin_moyce_1952_*_n2_a2.25in.csv; label physics).
#include "TutorialCase.H"

using namespace scour::testing;

namespace
{

double interpolate(const std::vector<double>& X, const std::vector<double>& Y, double x)
{
    if (x <= X.front())
    {
        return Y.front();
    }
    for (std::size_t k = 0; k + 1 < X.size(); ++k)
    {
        if (x <= X[k + 1])
        {
            return Y[k] + (Y[k + 1] - Y[k]) * (x - X[k]) / (X[k + 1] - X[k]);
        }
    }
    return Y.back();
}

} // namespace

// From the particles of every written time (every 2.5 ms): the front Z = (the foremost fluid
// particle centre + dp/2) / a (so Z(0) = 1) against T = t sqrt(2 g / a), and the residual height
// H = (the highest fluid particle centre within dp of the back wall + dp/2) / (2a) against
// tau = t sqrt(g / a).  The measured time origin is uncertain (the gate took a finite time to
// clear the column): the simulation is compared dT = 0.15 earlier than the measurement, the
// middle of the 0.1-0.2 shift the data file's note gives, not fitted.
// Tolerances, those of the engine's test of the same set-up (tests/sph/testSphPhysics.C,
// DamBreakMartinMoyce1952): front within 5% at the 14 stations 1.22 <= Z <= 4.11 (the first
// station, Z = 1.11, is 2 particle spacings from the start, within the front's resolution);
// residual height within 10% for tau <= 1.66 (the 7 stations with H >= 0.61).
// Measured 2026-12-13 at 20 across: front max 3.6%, RMS 1.9% (unshifted: max 12.8%);
// residual max 7.7%, RMS 4.5% (unshifted: max 2.6%).  The coarse SPH front runs ahead of the
// measured one for 0.8 < T < 2 and the column top falls a little early: with the shift the
// front agrees and the residual height comes out high by up to 8%.
TEST(DamBreakMartinMoyceTutorial, SurgeFrontAndResidualHeight)
{
    const std::filesystem::path dir = copyTutorial("damBreakMartinMoyce");
    ASSERT_EQ(runAllrun(dir, "-coarse -noValidation"), 0);
    EXPECT_EQ(excludedParticles(dir), 0);
    const auto times = readWrittenTimes(dir);
    ASSERT_EQ(times.size(), 81u); // 0 and every 2.5 ms to 0.2 s
    const double a = 0.05715, dp = a / 20, g = 9.81;
    EXPECT_EQ(fluidCount(times.front().second), 20u * 40u);
    std::vector<double> T, Z, tau, H;
    for (const auto& [t, c] : times)
    {
        double front = 0, eta = 0;
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            if (!scour::sph::isFluid(std::uint32_t(c.type[i])))
            {
                continue;
            }
            front = std::max(front, c.position[i][0] + 0.5 * dp);
            if (c.position[i][0] < dp)
            {
                eta = std::max(eta, c.position[i][1] + 0.5 * dp);
            }
        }
        T.push_back(t * std::sqrt(2 * g / a));
        Z.push_back(front / a);
        tau.push_back(t * std::sqrt(g / a));
        H.push_back(eta / (2 * a));
    }
    const double shiftT = 0.15;
    using scour::sph::test::Csv;
    const Csv front =
        scour::sph::test::readValidationCsv("martin_moyce_1952_surge_front_n2_a2.25in.csv");
    int compared = 0;
    for (const std::vector<double>& r : front.rows)
    {
        const double Te = r[front.column("T")], Ze = r[front.column("Z")];
        if (Ze < 1.2 || Ze > 4.2)
        {
            continue;
        }
        EXPECT_NEAR(interpolate(T, Z, Te - shiftT), Ze, 0.05 * Ze) << "surge front at T = " << Te;
        ++compared;
    }
    EXPECT_EQ(compared, 14);
    const Csv height =
        scour::sph::test::readValidationCsv("martin_moyce_1952_residual_height_n2_a2.25in.csv");
    compared = 0;
    for (const std::vector<double>& r : height.rows)
    {
        const double te = r[height.column("tau")], He = r[height.column("H")];
        if (te <= 0 || te > 1.7)
        {
            continue;
        }
        EXPECT_NEAR(interpolate(tau, H, te - shiftT / std::sqrt(2.0)), He, 0.10 * He)
            << "residual height at tau = " << te;
        ++compared;
    }
    EXPECT_EQ(compared, 7);
    removeTutorialCopy(dir);
}
