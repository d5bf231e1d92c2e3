// tutorials/erodibleDamBreak3D at its coarse resolution (12 particles per metre, dp = 83 mm, the
// CPU reach: 2 m of reservoir, 3 m of channel), 0.8 s of the dam break through the 1 m gate of
// Soares-Frazao et al. (2012), test 2 (reservoir 0.425 m and tailwater 0.065 m above the bed),
// run by its Allrun with the shallowWaterFoam twin. What the coarse run can honestly be held to:
//   * the water and the sand keep their particles and masses, and their volumes sum(m / rho)
//     within the weak compressibility;
//   * the bore reaches the gauges on the gate axis no earlier than Stoker's bore, less the
//     kernel's reach, and within the run;
//   * the shallowWaterFoam twin gives Stoker's level h2 at the gate and his bore's arrival.
// The measured water levels and bed profiles of the experiment are not available as numbers
// (shared/data/validation/README.md); tutorials/erodibleDamBreak3D/README.md has the figures.
#include "TutorialCase.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using namespace scour;
using namespace scour::testing;
namespace fs = std::filesystem;

constexpr double g = 9.81;
constexpr double hu = 0.51 - 0.085; // reservoir depth above the bed [m]
constexpr double hd = 0.15 - 0.085; // tailwater depth above the bed [m]
constexpr double endTime = 0.8;

// Stoker's wet-bed dam break (analytic_formulas.md; Delestre et al. 2013, SWASHES): the
// celerity cm = sqrt(g h2) behind the bore is the root of
// -8 g hd cm^2 (cu - cm)^2 + (cm^2 - g hd)^2 (cm^2 + g hd) = 0 between sqrt(g hd) and cu.
struct Stoker
{
    double h2 = 0, bore = 0;
};

Stoker stoker()
{
    const double cu = std::sqrt(g * hu);
    const auto f = [cu](double c)
    {
        return -8 * g * hd * c * c * (cu - c) * (cu - c) +
               (c * c - g * hd) * (c * c - g * hd) * (c * c + g * hd);
    };
    double lo = std::sqrt(g * hd) * (1 + 1e-9), hi = cu;
    for (int i = 0; i < 200; ++i)
    {
        const double mid = 0.5 * (lo + hi);
        (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
    }
    const double cm = 0.5 * (lo + hi);
    return {cm * cm / g, 2 * cm * cm * (cu - cm) / (cm * cm - g * hd)};
}

// The rows of a probes-like file (sphProbes' height.dat, OpenFOAM's probes): '#' lines skipped.
std::vector<std::vector<double>> readRows(const fs::path& file)
{
    std::ifstream in(file);
    EXPECT_TRUE(in.good()) << file;
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream s(line);
        std::vector<double> r;
        double v = 0;
        while (s >> v)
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

// The first time the value of column `col` is 2 cm above its first value.
double arrival(const std::vector<std::vector<double>>& rows, std::size_t col)
{
    for (const auto& r : rows)
    {
        if (r.size() > col && r[col] > rows.front()[col] + 0.02)
        {
            return r[0];
        }
    }
    return INFINITY;
}

// Allrun with the build's applications first on PATH (sphBedProfile and sphCompare too, which
// this case runs besides the solver).
int runCase(const fs::path& dir, const std::string& options)
{
    std::string path;
    for (const char* app : {SCOUR_SOLVER, SCOUR_CREATE_PARTICLES, SCOUR_SPHPROBES, SCOUR_BEDPROFILE,
                            SCOUR_SPHCOMPARE})
    {
        path += fs::path(app).parent_path().string() + ":";
    }
    const std::string cmd = "cd '" + dir.string() + "' && PATH='" + path +
                            "'\"$PATH\" OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive ./Allrun " +
                            options + " > log.Allrun 2>&1";
    const int status = std::system(cmd.c_str());
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    if (rc != 0)
    {
        EXPECT_EQ(std::system(("tail -30 '" + (dir / "log.Allrun").string() + "'").c_str()), 0);
    }
    return rc;
}

TEST(ErodibleDamBreak3D, coarseRunAgainstStokerAndItsShallowWaterTwin)
{
    const fs::path dir = copyTutorial("erodibleDamBreak3D");
    ASSERT_EQ(runCase(dir, "-coarse -endTime 0.8 -noValidation"), 0);
    const Stoker s = stoker();

    // Conservation. Every particle keeps its mass (none may leave the closed flume: an excluded
    // particle would show here; the engine writes masses in single precision, so their sums
    // agree to 1e-6, measured 2e-8); the volume sum(m / rho) of each phase changes only with the
    // mean density, which the weakly compressible model keeps within 1% (c0 = 10 sqrt(g 0.51) is
    // ten times the fastest flow): 0.5% allowed, measured +0.03% (water) and +0.04% (sand) at 1 s.
    const auto times = readWrittenTimes(dir);
    ASSERT_GE(times.size(), 2u);
    EXPECT_NEAR(times.back().first, endTime, 1e-9);
    for (int phase : {0, 1})
    {
        double m[2] = {0, 0}, v[2] = {0, 0};
        std::size_t n[2] = {0, 0};
        for (int k : {0, 1})
        {
            const auto& c = k == 0 ? times.front().second : times.back().second;
            for (std::size_t i = 0; i < c.size(); ++i)
            {
                if (sph::isFluid(std::uint32_t(c.type[i])) && c.phase[i] == phase)
                {
                    m[k] += c.mass[i];
                    v[k] += c.mass[i] / c.density[i];
                    ++n[k];
                }
            }
        }
        EXPECT_GT(n[0], 1000u) << "phase " << phase;
        EXPECT_EQ(n[1], n[0]) << "phase " << phase;
        EXPECT_NEAR(m[1] / m[0], 1.0, 1e-6) << "phase " << phase;
        EXPECT_NEAR(v[1] / v[0], 1.0, 5e-3) << "phase " << phase;
    }

    // The bore at the gauges on the gate axis (x = 0.64 m, y = -0.165 and 0.165 m: columns 3 and
    // 5 of sphProbes' time, hB, hL, ...). Stoker's frictionless 1-D bore (1.963 m/s, at 0.326 s)
    // is the fastest the flow can be: the partial breach spreads it sideways, viscosity and the
    // mobile bed slow it. The kernel's reach 2h = 0.25 m lets the depth rise that much ahead of
    // the bore, so the rise may come no earlier than (0.64 - 0.25) m / 1.963 m/s = 0.20 s; and
    // it must come within the run (0.8 s = 2.45 Stoker's time: at dp = 83 mm the reservoir is
    // five particles deep and the tailwater one layer; measured 0.51 s and 0.50 s).
    const auto sph = readRows(dir / "postProcessing/waterDepth/0/height.dat");
    ASSERT_GT(sph.size(), 50u);
    for (std::size_t col : {3u, 5u})
    {
        const double t = arrival(sph, col);
        EXPECT_GE(t, (0.64 - 0.25) / s.bore) << "column " << col;
        EXPECT_LE(t, endTime) << "column " << col;
    }

    // The shallowWaterFoam twin (5 cm cells, first-order upwind): at the gate (x = 0.025 m,
    // y = 0, the last probe) Stoker's state 2 stands at the gate section (u2 - cm = -0.07 m/s <
    // 0), h2 = 0.196 m, from 0.12 s (before, the jump smeared over the first cells overshoots to
    // 0.225 m at 0.07 s) until the
    // lateral expansion from the block corners, 0.5 m off the axis, reaches it (about 0.35 s at
    // cm = 1.39 m/s): within 5% (the scheme's smearing; measured +1.6% to +3.3%). Its bore at
    // the gauges on the axis: Stoker's arrival 0.326 s within 0.08 s (the 2 cm rise runs ahead
    // of the bore by the three cells the upwind scheme smears it over, 0.15 m / 1.96 m/s;
    // measured 0.29 s).
    const auto swe = readRows(dir / "shallowWaterFoam/postProcessing/gauges/0/h");
    ASSERT_GT(swe.size(), 30u);
    int checked = 0;
    for (const auto& r : swe)
    {
        if (r[0] >= 0.12 - 1e-9 && r[0] <= 0.3 + 1e-9)
        {
            EXPECT_NEAR(r[9] / s.h2, 1.0, 0.05) << "t = " << r[0];
            ++checked;
        }
    }
    EXPECT_GE(checked, 15);
    for (std::size_t col : {2u, 3u})
    {
        EXPECT_NEAR(arrival(swe, col), 0.64 / s.bore, 0.08) << "probe " << col - 1;
    }

    // sphCompare wrote its table of the SPH - shallowWaterFoam differences, one row per gauge.
    std::ifstream table(dir / "postProcessing/sphCompare/differences.dat");
    int gauges = 0;
    for (std::string line; std::getline(table, line);)
    {
        gauges += line.rfind("series\t", 0) == 0 ? 1 : 0;
    }
    EXPECT_EQ(gauges, 8);
    removeTutorialCopy(dir);
}

} // namespace
