// tutorials/binghamPoiseuille at its coarse resolution (Allrun -coarse: 20 particles across),
// run as a user runs it: a Bingham fluid (the sediment phase with friction angle 0 and cohesion
// tau_y) driven from rest by a body force between plates at y = 0 and 2h, against the steady
// closed form of analytic_formulas.md section 4 (label physics).
#include "TutorialCase.H"

using namespace scour::testing;

namespace
{

// The case's constants (system/sphDict, constant/sphProperties): half-width h, driving gradient
// G = rho F = 1250 x 0.16, plastic viscosity mu_p, yield stress tau_y; the plug half-width
// yPlug = y0 = tau_y / G = h / 4.
constexpr double h = 0.01, G = 200, mu = 1, tauY = 0.5, yPlug = tauY / G;

// Bingham channel velocity at distance y from the centre line.
double exactVelocity(double y)
{
    const double a = std::clamp(std::fabs(y), yPlug, h);
    return G / (2 * mu) * ((h * h - a * a) - 2 * yPlug * (h - a));
}

// The plug half-width from the rows' shear rate: in the sheared layers |du/dy| = (G / mu_p)
// (|y| - y0), so y0 is the zero of the least-squares line through |du/dy| between neighbouring
// rows, those between 30% and 90% of the largest (away from the no-slip wall and from the plug
// edge, where the kernel smooths the kink of the profile over a support).  As validate.py.
double plugHalfWidth(const std::vector<ParticleRow>& r)
{
    std::vector<double> ym, g;
    for (std::size_t k = 0; k + 1 < r.size(); ++k)
    {
        ym.push_back(std::fabs(0.5 * (r[k].y + r[k + 1].y) - h));
        g.push_back(std::fabs((r[k + 1].u - r[k].u) / (r[k + 1].y - r[k].y)));
    }
    const double top = *std::max_element(g.begin(), g.end());
    double s1 = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < g.size(); ++k)
    {
        if (g[k] >= 0.3 * top && g[k] <= 0.9 * top)
        {
            s1 += 1;
            sx += ym[k];
            sy += g[k];
            sxx += ym[k] * ym[k];
            sxy += ym[k] * g[k];
        }
    }
    const double slope = (s1 * sxy - sx * sy) / (s1 * sxx - sx * sx);
    return -(sy - slope * sx) / s1 / slope;
}

} // namespace

// At the last written time t = 0.3 s (six Newtonian relaxation times 4 h^2 rho / (pi^2 mu_p)):
//   steadiness  the rows' velocities change by less than 0.5% of u_plug over the last 0.025 s;
//   profile     max over the rows of |u - u_exact| / u_plug below 5%;
//   plug        y0 from the shear rate within 5% of tau_y / G;
//   flow rate   2h times the mean velocity within 5% of Buckingham-Reiner
//               q = (2 G h^3 / (3 mu_p)) (1 - 1.5 xi + 0.5 xi^3).
// Measured 2026-12-13 at 20 across: drift 0.14%, profile 3.28%, y0 +2.5%, q -3.0%; at the
// default 30 across: drift 0.15%, profile 2.38%, y0 +1.3%, q -1.4% (the engine's test of the
// same channel started on the closed form, 30 across, muMax 50 mu_p: 2.35%, y0 +0.2%).  The SPH
// flow is slow next to the walls (the mDBC no-slip wall leaves the first rows slow by about 0.1 dp
// times the wall shear rate) and the plug with it; the error falls with dp.  The cap muMax = 20
// mu_p lets the plug creep by (mu_p / muMax) (xi / (1 - xi))^2 = 0.6% of u_plug.  A plug held still
// (holdUnyielded yes: u = 0 in the middle), a yield stress off by 10% (y0 with it) or a
// Newtonian fluid (u_max 1.78 u_plug) fail these.
TEST(BinghamPoiseuilleTutorial, SteadyProfileAndPlug)
{
    const std::filesystem::path dir = copyTutorial("binghamPoiseuille");
    ASSERT_EQ(runAllrun(dir, "-coarse -noValidation"), 0);
    EXPECT_EQ(excludedParticles(dir), 0);
    const auto times = readWrittenTimes(dir);
    ASSERT_EQ(times.size(), 13u); // 0 and every 0.025 s to 0.3 s
    EXPECT_NEAR(times.back().first, 0.3, 1e-9);
    const double dp = 2 * h / 20;
    EXPECT_EQ(fluidCount(times.front().second), 20u * 12u);
    const auto last = particleRows(times.back().second, dp, 1);
    const auto before = particleRows(times[times.size() - 2].second, dp, 1);
    ASSERT_EQ(last.size(), 20u);
    ASSERT_EQ(before.size(), 20u);
    const double uPlug = exactVelocity(0);
    double profile = 0, drift = 0, sum = 0;
    for (std::size_t k = 0; k < last.size(); ++k)
    {
        profile = std::max(profile, std::fabs(last[k].u - exactVelocity(last[k].y - h)) / uPlug);
        drift = std::max(drift, std::fabs(last[k].u - before[k].u) / uPlug);
        sum += last[k].u;
    }
    EXPECT_LT(drift, 0.005);
    EXPECT_LT(profile, 0.05);
    EXPECT_NEAR(plugHalfWidth(last), yPlug, 0.05 * yPlug);
    const double xi = yPlug / h;
    const double q = 2 * h * sum / double(last.size());
    const double qExact = 2 * G * h * h * h / (3 * mu) * (1 - 1.5 * xi + 0.5 * xi * xi * xi);
    EXPECT_NEAR(q, qExact, 0.05 * qExact);
    removeTutorialCopy(dir);
}
