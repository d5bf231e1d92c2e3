// Steady plane Poiseuille flow of a viscoplastic fluid (Bingham, Herschel-Bulkley) between walls
// at y = +-h, driven by a body force, against the closed form of analytic_formulas.md section 4
// (label physics; the same source runs on the CUDA backend in testSedimentRheologyCuda).
#include "SphTestCases.H"

#include "core/FinaliseParameters.H"
#include "physics/ApparentViscosityTerm.H"
#include "physics/MuIRheology.H"
#include "solver/Solver.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <vector>

using namespace scour::sph;
using namespace scour::sph::test;

namespace
{

struct ChannelFlow
{
    RheologyModel rheology;
    double xi;              // y0 / h, the plug half-width relative to the half-width
    double n = 1;           // power index (1: Bingham)
    double m = 0;           // Papanastasiou m [s] (HBP only)
    double muMaxFactor = 0; // muMax / K (the cap)
    // The engine's default operator and wall (false), or the sediment pairs' Series form
    // (ApparentViscosityTerm.H) with the scaled ghost system of the mDBC wall (true).
    bool series = false;
};

// Channel constants: half-width h, density, consistency K and driving gradient G = rho F.
constexpr double halfWidth = 0.01, density = 1000, consistency = 1, gradient = 200;
constexpr double pi = 3.14159265358979323846;

// Closed form (analytic_formulas.md section 4): HB velocity at |y|, y0 = xi h.
double exactVelocity(double y, double xi, double n)
{
    const double y0 = xi * halfWidth, a = std::fabs(y), e = (n + 1) / n;
    const double c = n / (n + 1) * std::pow(gradient / consistency, 1 / n);
    return c * (std::pow(halfWidth - y0, e) - std::pow(std::max(a - y0, 0.0), e));
}

// Channel of width 2h (z in [0, 2h], y = z - h), one sediment phase with frictionAngle 0 and
// cohesion tau_y (Drucker-Prager k_c = c: a constant yield stress), mDBC no-slip walls of three
// layers, periodic along x over `periodicCells` spacings, starting with the closed-form profile
// (see the tests below for why).
Case viscoplasticChannel(const ChannelFlow& f, int across, int periodicCells)
{
    Case c;
    Parameters<double>& p = c.params;
    const double L = 2 * halfWidth, dp = L / across, Lx = periodicCells * dp;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = 1.5;
    p.numPhases = 2;
    // Phase 0: the liquid the engine requires as pore water (no particle of it here); the walls
    // use its EOS.  c0 = 1 m/s is 100 times the largest speed (0.01 m/s).
    for (int k = 0; k < 2; ++k)
    {
        p.phase[k].rho0 = density;
        p.phase[k].c0 = 1;
        p.phase[k].nu = consistency / density;
    }
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.grainDensity = 0;
    s.frictionAngle = 0;
    s.cohesion = f.xi * gradient * halfWidth; // tau_y = G y0
    s.rheology = f.rheology;
    s.consistency = consistency;
    s.powerIndex = f.n;
    s.papanastasiouM = f.m;
    s.muMax = f.muMaxFactor * consistency;
    // The unyielded plug translates with the flow (the default holds unyielded sediment still,
    // as a bed on a fixed bottom: here that would leave the plug behind).
    s.holdUnyielded = 0;
    p.viscosity = ViscosityModel::Laminar;
    p.diffusion = DensityDiffusionModel::MolteniColagrossi;
    p.boundary = BoundaryModel::Mdbc;
    p.mdbcNoSlip = 1;
    if (f.series)
    {
        p.sedimentPairs = SedimentViscousPairs::Series;
        p.mdbcScaledSystem = 1;
    }
    p.gravity = {0, 0, 0};
    p.bodyForce = {gradient / density, 0, 0};
    const int layers = 3;
    p.periodic[0] = 1;
    p.domainMin = {0, 0, -(layers + 1) * dp};
    p.domainMax = {Lx, 0, L + (layers + 1) * dp};
    fillBox(c.particles, {0, 0, 0}, {Lx, 0, L}, dp, 2, density, fluidCode(1));
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        c.particles.velocity[i].x = exactVelocity(c.particles.position[i].z - halfWidth, f.xi, f.n);
    }
    TankWalls walls;
    walls.xMin = walls.xMax = false;
    walls.zMin = walls.zMax = true;
    addTankWalls(c.particles, {0, 0, 0}, {Lx, 0, L}, dp, layers, 2, density, kindFixedBoundary,
                 walls);
    return c;
}

struct Row
{
    double y = 0, u = 0, gammaDot = 0;
    int count = 0;
};

// Mean y = z - h, u_x and |gammaDot| of each row of fluid particles (rows of the initial lattice).
std::vector<Row> rows(const ParticleSet& ps, double dp)
{
    std::map<long, Row> byRow;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (!isFluid(ps.type[i]))
        {
            continue;
        }
        Row& r = byRow[std::lround(ps.position[i].z / dp - 0.5)];
        r.y += ps.position[i].z - halfWidth;
        r.u += ps.velocity[i].x;
        r.gammaDot += ps.strainRate[i];
        ++r.count;
    }
    std::vector<Row> out;
    for (auto& [k, r] : byRow)
    {
        r.y /= r.count;
        r.u /= r.count;
        r.gammaDot /= r.count;
        out.push_back(r);
    }
    return out;
}

// Plug half-width from the shear rate: in the yielded layers gammaDot^n = (G/K)(|y| - y0)
// exactly, so y0 is the zero of the straight line fitted (least squares) to the rows' gammaDot^n
// against |y|.  Fitted rows: gammaDot^n between 30% and 90% of the largest row value, which leaves
// out the wall rows (the no-slip boundary) and the plug edge, where the kernel smooths the kink
// of the profile over a support.
double plugHalfWidth(const std::vector<Row>& r, double n)
{
    double top = 0;
    for (const Row& row : r)
    {
        top = std::max(top, std::pow(row.gammaDot, n));
    }
    double s1 = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const Row& row : r)
    {
        const double g = std::pow(row.gammaDot, n), x = std::fabs(row.y);
        if (g >= 0.3 * top && g <= 0.9 * top)
        {
            s1 += 1;
            sx += x;
            sy += g;
            sxx += x * x;
            sxy += x * g;
        }
    }
    const double slope = (s1 * sxy - sx * sy) / (s1 * sxx - sx * sx);
    const double intercept = (sy - slope * sx) / s1;
    return -intercept / slope;
}

struct ChannelResult
{
    double profileError = 0; // max over the rows of |u - u_exact| / u_max
    double drift = 0;        // max over the rows of |u(t2) - u(t1)| / u_max
    double steadyBound = 0;  // max over the rows of the bound on |u_steady - u_exact| / u_max
    double plugHalfWidth = 0;
};

// Runs the channel to t1 and t2 = 2 t1 and compares the rows' velocities at t2 with the closed
// form at the rows' mean heights.  The steady state is estimated from the relaxation that is
// left: by t1 what remains is the slowest mode of the channel, which decays by q = exp(-t1/tau)
// over each t1, so the rest of the way from u(t2) is at most |u(t2) - u(t1)| q / (1 - q) (q^k
// summed over k >= 1).  tau: the slowest viscous relaxation time of the channel, 4 h^2 rho /
// (pi^2 mu_p) = 0.041 s for the Newtonian channel (xi = 0); a rigid plug of half-width y0 on
// sheared layers of h - y0 relaxes faster, L^2 rho / (mu_p k^2) with (k y0/L) tan k = 1, L = h -
// y0: 0.040 s at xi = 0.25, 0.034 s at xi = 0.5 (the layer's lowest mode with the plug's inertia
// at its end).  So q = exp(-0.01 / 0.041) = 0.78 and q / (1 - q) = 3.6 at t1 = 0.01 s.  (Bingham
// only: for Herschel-Bulkley the tangent viscosity n K gammaDot^(n-1) vanishes at the plug edge
// and no such bound on tau is derived here.)
ChannelResult runChannel(const ChannelFlow& f, int across, double t1)
{
    const Case c = viscoplasticChannel(f, across, 10);
    auto solver = makeSolver({testBackend(), false}, c.params, c.particles);
    solver->advanceTo(t1);
    const std::vector<Row> r1 = rows(solver->particles(), c.params.dp);
    solver->advanceTo(2 * t1);
    const std::vector<Row> r2 = rows(solver->particles(), c.params.dp);
    EXPECT_TRUE(solver->excluded().empty());
    EXPECT_EQ(r1.size(), std::size_t(across));
    EXPECT_EQ(r2.size(), std::size_t(across));
    const double umax = exactVelocity(0, f.xi, f.n);
    const double tau = 4 * halfWidth * halfWidth * density / (pi * pi * consistency);
    const double q = std::exp(-t1 / tau);
    ChannelResult res;
    for (std::size_t k = 0; k < r2.size() && k < r1.size(); ++k)
    {
        const double error = std::fabs(r2[k].u - exactVelocity(r2[k].y, f.xi, f.n)) / umax;
        const double drift = std::fabs(r2[k].u - r1[k].u) / umax;
        res.profileError = std::max(res.profileError, error);
        res.drift = std::max(res.drift, drift);
        res.steadyBound = std::max(res.steadyBound, error + drift * q / (1 - q));
    }
    res.plugHalfWidth = plugHalfWidth(r2, f.n);
    std::printf("xi = %g, n = %g, %d across, %s: profile error %.2f%%, drift %.2f%%, steady "
                "state within %.2f%%, y0 %+.1f%%\n",
                f.xi, f.n, across, f.series ? "series pairs, scaled wall" : "default",
                100 * res.profileError, 100 * res.drift, 100 * res.steadyBound,
                100 * (res.plugHalfWidth / (f.xi * halfWidth) - 1));
    return res;
}

} // namespace

// The closed form used here is the one tabulated in analytic_bingham_herschel_bulkley_channel.csv
// (u scaled by G h^2 / (2 mu_p) for Bingham, by n/(n+1) (G/K)^(1/n) h^((n+1)/n) for HB): every
// tabulated value within 1e-6 (the table's digits).
TEST(SedimentRheology, ClosedFormMatchesValidationTable)
{
    const Csv csv = readValidationCsv("analytic_bingham_herschel_bulkley_channel.csv");
    const double h = halfWidth;
    const double binghamScale = gradient * h * h / (2 * consistency);
    const double hbScale =
        1.5 / 2.5 * std::pow(gradient / consistency, 1 / 1.5) * std::pow(h, 2.5 / 1.5);
    for (const std::vector<double>& r : csv.rows)
    {
        const double y = r[csv.column("eta")] * h;
        EXPECT_NEAR(exactVelocity(y, 0, 1) / binghamScale, r[csv.column("bingham_xi0")], 1e-6);
        EXPECT_NEAR(exactVelocity(y, 0.25, 1) / binghamScale, r[csv.column("bingham_xi0.25")],
                    1e-6);
        EXPECT_NEAR(exactVelocity(y, 0.5, 1) / binghamScale, r[csv.column("bingham_xi0.5")], 1e-6);
        EXPECT_NEAR(exactVelocity(y, 0.25, 1.5) / hbScale, r[csv.column("hb_n1.5_xi0.25")], 1e-6);
    }
    EXPECT_EQ(csv.rows.size(), 21u);
}

// Steady viscoplastic Poiseuille flow (analytic_formulas.md section 4), periodic over 10 dp,
// mDBC no-slip walls, float.  h = 10 mm, rho = 1000 kg/m3, K = mu_p = 1 Pa s^n, G = rho F = 200
// Pa/m; tau_y = xi G h.
//
// Start: the closed-form profile.  From rest the flow needs about five times its slowest
// relaxation time 4 h^2 rho / (pi^2 mu_p) = 0.04 s to settle, 80000 steps at the viscous step
// limit 0.125 h_sph^2 rho / mu_max of the stiff plug at 30 across: a minute per case.  The steady
// state is unique, so the run starts on the answer and must stay there: a model whose steady
// state differs (the plug held still, a wrong yield stress or viscosity) leaves it on the local
// viscous time scale (n dp)^2 rho / mu_p of a disturbance n rows wide, 4 ms for n = 3 at 30
// across, and the profile is compared after t2 = 2 t1 = 0.02 s.  (The stress-divergence form of
// the first multiphase engine, see ApparentViscosityTerm.H, fails both xi = 0.25 cases so: drift
// 1.6% and 1.2%, profile 5.0% and 3.3%, y0 -5.2% and -5.6%.)  What is left of the relaxation at
// t2 is bounded from the drift between t1 and t2 (runChannel): the steady state is asserted
// within 3% through that bound, not only the profile at t2.
// Steadiness: the profile changes by less than 0.5% of u_max between t1 and t2.
//
// Two forms of the sediment's viscous pairs (ApparentViscosityTerm.H):
// - the default (Harmonic: Morris et al. 1997 with r^2 + 0.01 h^2, the harmonic pair mean) with
//   the default dimensional ghost system of the wall, at 30 across: xi = 0.25 and HB n = 1.5
//   within 3%; xi = 0.5 is not reached at any resolution (docs/sedimentModel.md, "Bingham xi =
//   0.5 (session 7)": 4.46% at 30 across; a row model of the lattice
//   (tutorials/binghamPoiseuille/rowModel.py), which reproduces the runs' transients to 0.02% of
//   u_max, puts the steady state at 4.0-4.4% from 30 to 80 across; the runs' 3.25%, 2.73% and 2.67%
//   at 40, 50 and 60 across at t2 are an unfinished relaxation, drift 0.41-0.58%, growing as dp
//   falls; 3.66% at 40 across by 0.06 s).  The eta^2 guard weakens the lattice Laplacian by 1.5% at
//   every dp, which the plug amplifies to 4.5% of u_max at xi = 0.5, and the Shepard fallback of
//   the dimensional ghost system drags the wall rows by -3.9% (falling with dp): no xi = 0.5 test
//   in this form;
// - Series (r^2 floored at 0.01 h^2, the series mean of an exponential viscosity for pairs of the
//   same phase) with the scaled ghost system, exact for a velocity linear along the wall normal:
//   the error converges (row model, steady state, xi = 0.5: 3.08%, 2.47%, 2.22%, 1.82%, 1.34% at
//   30, 34, 36, 40, 50 across, order 1.6, then 1.4% to 80 across), and 3% needs more than 30
//   across (the run: 2.74% at t2 but drift 0.15%, steady bound about 3.3%; row model 3.08%).  The
//   Series tests run at 40 across: (40/30)^3 = 2.4 times the cost of 30 across (the step falls
//   with dp^2), about 21 s at xi = 0.5 on a quiet core (41-49 s of wall time under load), half of
//   it at xi = 0.25 (mu_max = 50 mu_p).
//
// Measured at t2 (2026-12-14; max over the rows of |u - u_exact| / u_max, plug half-width y0 from
// the shear-rate fit of plugHalfWidth against tau_y / G):
//   default, 30 across: Bingham xi = 0.25: 2.35%, y0 +0.2%; HB n = 1.5, xi = 0.25: 1.93%, y0 +2.0%;
//   Series, 40 across: Bingham xi = 0.25: 0.35%, y0 +2.2%; Bingham xi = 0.5: 1.83%, y0 +1.2%
//   (drift 0.00% in both).
//
// Tolerances: 3% (the issue's) for the profile, for its steady-state bound and for y0.
//
// Regularisation (its error relative to u_max): Bingham capped at mu_max, Newtonian with mu_max
// inside the plug, which then creeps by G y0^2 / (2 mu_max): (mu_p / mu_max) (xi / (1 - xi))^2 =
// 0.2% at xi = 0.25 with mu_max = 50 mu_p, 1% at xi = 0.5 with mu_max = 100 mu_p (the row model
// with mu_max = 1000 mu_p at 40 across: 1.86% against 1.82%, i.e. the creep is not what is left
// there).  HB with the Papanastasiou law, m = 100 s: tau_y exp(-m gammaDot) is below 1% of tau_y
// where gammaDot > 0.05 1/s (all but the 1% of the sheared layer next to the plug), and the plug
// viscosity tau_y m = 50 Pa s (K gammaDot^0.5 vanishes there) makes the plug creep by 0.2% of
// u_max.
TEST(SedimentRheology, BinghamChannelXi0p25)
{
    const ChannelResult r = runChannel({RheologyModel::Bingham, 0.25, 1, 0, 50}, 30, 0.01);
    EXPECT_LT(r.drift, 0.005);
    EXPECT_LT(r.profileError, 0.03);
    EXPECT_LT(r.steadyBound, 0.03);
    EXPECT_NEAR(r.plugHalfWidth, 0.25 * halfWidth, 0.03 * 0.25 * halfWidth);
}

TEST(SedimentRheology, HerschelBulkleyChannelN1p5Xi0p25)
{
    const ChannelResult r =
        runChannel({RheologyModel::HerschelBulkleyPapanastasiou, 0.25, 1.5, 100, 1e4}, 30, 0.01);
    EXPECT_LT(r.drift, 0.005);
    EXPECT_LT(r.profileError, 0.03);
    EXPECT_NEAR(r.plugHalfWidth, 0.25 * halfWidth, 0.03 * 0.25 * halfWidth);
}

TEST(SedimentRheology, BinghamChannelXi0p25SeriesPairs)
{
    const ChannelResult r = runChannel({RheologyModel::Bingham, 0.25, 1, 0, 50, true}, 40, 0.01);
    EXPECT_LT(r.drift, 0.005);
    EXPECT_LT(r.profileError, 0.03);
    EXPECT_LT(r.steadyBound, 0.03);
    EXPECT_NEAR(r.plugHalfWidth, 0.25 * halfWidth, 0.03 * 0.25 * halfWidth);
}

TEST(SedimentRheology, BinghamChannelXi0p5SeriesPairs)
{
    const ChannelResult r = runChannel({RheologyModel::Bingham, 0.5, 1, 0, 100, true}, 40, 0.01);
    EXPECT_LT(r.drift, 0.005);
    EXPECT_LT(r.profileError, 0.03);
    EXPECT_LT(r.steadyBound, 0.03);
    EXPECT_NEAR(r.plugHalfWidth, 0.5 * halfWidth, 0.03 * 0.5 * halfWidth);
}

// The series mean of ApparentViscosityTerm.H against a hand computation: mu_i = 1, mu_j = e^2
// (x = 2): 1 / int_0^1 e^(-2s) ds = 2 / (1 - e^-2) = 2.31303528549933; symmetric; mu_j = mu_i:
// mu_i, and either side of the series branch at |x| = 1e-3 the closed form to 1e-12; between
// the harmonic and the geometric mean; 0 when either is 0.  Tolerance 1e-12 relative: a few
// roundings of doubles.  The operator's two forms on one pair: Series floors r^2 at eta^2
// (unchanged pair weight F for r^2 > eta^2), Harmonic divides by r^2 + eta^2; the term from j is
// the opposite of the term from i.
TEST(SedimentRheology, SeriesPairViscosityMatchesAHandComputation)
{
    const double e2 = std::exp(2.0);
    EXPECT_NEAR(seriesViscosity(1.0, e2), 2.31303528549933, 1e-12 * 2.31303528549933);
    EXPECT_NEAR(seriesViscosity(e2, 1.0), seriesViscosity(1.0, e2), 1e-12 * 2.31303528549933);
    EXPECT_NEAR(seriesViscosity(3.0, 3.0), 3.0, 1e-15);
    for (const double x : {1e-3 - 1e-9, 1e-3 + 1e-9, -1e-3 + 1e-9, -1e-3 - 1e-9})
    {
        // Either side of the series branch: the closed form e^x x / (e^x - 1) of mu_i = 1.
        EXPECT_NEAR(seriesViscosity(1.0, std::exp(x)), std::exp(x) * x / std::expm1(x), 1e-12);
    }
    for (const double ratio : {1.5, 10.0, 1e3, 1e6})
    {
        const double s = seriesViscosity(2.0, 2.0 * ratio);
        EXPECT_GT(s, pairViscosity(2.0, 2.0 * ratio));
        EXPECT_LT(s, 2.0 * std::sqrt(ratio));
    }
    EXPECT_EQ(seriesViscosity(0.0, 5.0), 0.0);
    EXPECT_EQ(seriesViscosity(5.0, 0.0), 0.0);

    const Vec3<double> u{1, 0, 0};
    const double m = 2, rho = 1000, F = -3, rr = 0.5, eta2 = 0.01;
    const Vec3<double> harmonic = apparentViscosityTerm(m, 1.0, rho, e2, rho, F, rr, eta2, u,
                                                        SedimentViscousPairs::Harmonic, true);
    const Vec3<double> series = apparentViscosityTerm(m, 1.0, rho, e2, rho, F, rr, eta2, u,
                                                      SedimentViscousPairs::Series, true);
    const Vec3<double> otherPhase = apparentViscosityTerm(m, 1.0, rho, e2, rho, F, rr, eta2, u,
                                                          SedimentViscousPairs::Series, false);
    // The pair's term seen from j (mu swapped, u_ji = -u_ij): opposite, momentum is conserved.
    const Vec3<double> seriesJ = apparentViscosityTerm(m, e2, rho, 1.0, rho, F, rr, eta2, u * -1.0,
                                                       SedimentViscousPairs::Series, true);
    EXPECT_NEAR(seriesJ.x, -series.x, 1e-15);
    const double h = pairViscosity(1.0, e2);
    EXPECT_NEAR(harmonic.x, m * 2 * h * F * rr / (rho * rho * (rr + eta2)), 1e-15);
    EXPECT_NEAR(series.x, m * 2 * 2.31303528549933 * F / (rho * rho), 1e-15);
    EXPECT_NEAR(otherPhase.x, m * 2 * h * F / (rho * rho), 1e-15);
    const Vec3<double> close = apparentViscosityTerm(m, 1.0, rho, 1.0, rho, F, 0.004, eta2, u,
                                                     SedimentViscousPairs::Series, true);
    EXPECT_NEAR(close.x, m * 2 * F * 0.004 / (rho * rho * eta2), 1e-15);
}

// PhaseParameters::holdUnyielded in the Bingham channel (xi = 0.5, 30 across, from the closed
// form) over 2 ms: with the default (1, the seed slides' bed) the unyielded plug keeps its
// positions although it carries the plug velocity, while with 0 it translates with it.  Plug
// particles: |y| <= y0 - 2h (their kernel support inside the plug).  Tolerances: velocity and
// displacement of a moving plug particle within 5% of u_plug and u_plug t (the plug runs 3% fast
// with the default operator at this resolution, docs/sedimentModel.md), a held one displaced by
// less than 1e-9 m (round-off).
TEST(SedimentRheology, UnyieldedPlugMovesUnlessHeld)
{
    const ChannelFlow f{RheologyModel::Bingham, 0.5, 1, 0, 100};
    const double t = 0.002, uPlug = exactVelocity(0, f.xi, f.n);
    for (const int hold : {0, 1})
    {
        Case c = viscoplasticChannel(f, 30, 10);
        c.params.phase[1].holdUnyielded = hold;
        auto solver = makeSolver({testBackend(), false}, c.params, c.particles);
        solver->advanceTo(t);
        const ParticleSet ps = solver->particles();
        const double h = c.params.coefh * c.params.dp;
        int plug = 0;
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            const Vec3<double>& x0 = c.particles.position[ps.id[i]];
            if (!isFluid(ps.type[i]) ||
                std::fabs(x0.z - halfWidth) > f.xi * halfWidth - 2 * h + 0.25 * c.params.dp)
            {
                continue;
            }
            // The periodic wrap along x: the displacement modulo the period is below half of it.
            const double Lx = c.params.domainMax.x - c.params.domainMin.x;
            double dx = ps.position[i].x - x0.x;
            dx -= Lx * std::round(dx / Lx);
            if (hold)
            {
                EXPECT_EQ(ps.yielded[i], 0) << ps.id[i];
                EXPECT_LT(std::fabs(dx), 1e-9) << ps.id[i];
            }
            else
            {
                EXPECT_NEAR(dx, uPlug * t, 0.05 * uPlug * t) << ps.id[i];
            }
            EXPECT_NEAR(ps.velocity[i].x, uPlug, 0.05 * uPlug) << ps.id[i];
            ++plug;
        }
        EXPECT_EQ(plug, 10 * 10); // the 10 rows with |y| <= y0 - 2h = 4.5 dp
    }
}

namespace
{

// A dry granular phase with the mu(I) rheology and the glass beads of Jop, Forterre & Pouliquen
// (2006): mu_s = tan(20.9 deg), mu_2 = tan(32.76 deg), I0 = 0.279, d = 0.5 mm, rho_s = 2500
// kg/m^3; the cap far above every viscosity of the tests unless they set it.
Parameters<double> glassBeads()
{
    Parameters<double> p;
    p.dimension = 2;
    p.dp = 0.005;
    p.numPhases = 2;
    p.phase[0].kind = PhaseKind::Liquid;
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.rho0 = 1500;
    s.frictionAngle = 20.9 * 3.14159265358979323846 / 180;
    s.rheology = RheologyModel::MuI;
    s.mu2 = std::tan(32.76 * 3.14159265358979323846 / 180);
    s.muIGrainDensity = 2500;
    s.muMax = 1e30;
    finaliseParameters(p);
    return p;
}

} // namespace

// mu(I) = mu_s + (mu_2 - mu_s)/(I0/I + 1), I = gammaDot d / sqrt(p/rho_s) (MuIRheology.H), and
// the apparent viscosity eta = mu(I) p / gammaDot, against a hand computation at I = 0.01, I0 and
// 1 (mu = 0.39091496144778, 0.51266562613859, 0.58640197409561 with mu_s = 0.38186286741872 and
// mu_2 = 0.64346838485846: I/(I0 + I) = 0.034602, 1/2 and 0.78186).  At p = 1000 Pa the rate of
// I is I sqrt(0.4)/0.5 mm = 1264.9 I 1/s.  The finalised phase: mu_s from the friction angle,
// the yield cone's alpha_phi = mu_s.  Tolerance 1e-12 relative: a few roundings of doubles.
TEST(SedimentRheology, MuIMatchesAHandComputation)
{
    const Parameters<double> p = glassBeads();
    const PhaseParameters<double>& s = p.phase[1];
    EXPECT_NEAR(s.muS, 0.38186286741872, 1e-13);
    EXPECT_EQ(s.yieldAlpha, s.muS);
    const double pressure = 1000;
    const double iHand[3] = {0.01, 0.279, 1.0};
    const double muHand[3] = {0.39091496144778, 0.51266562613859, 0.58640197409561};
    for (int k = 0; k < 3; ++k)
    {
        const double gammaDot = iHand[k] * std::sqrt(pressure / 2500) / 0.5e-3;
        EXPECT_NEAR(inertialNumber(gammaDot, pressure, 0.5e-3, 2500.0), iHand[k], 1e-14);
        EXPECT_NEAR(muIFriction(s, gammaDot, pressure), muHand[k], 1e-12 * muHand[k]);
        const double eta = muIViscosity(s, gammaDot, pressure);
        EXPECT_NEAR(eta, muHand[k] * pressure / gammaDot, 1e-12 * eta);
        EXPECT_TRUE(muIYielded(s, gammaDot, eta));
    }
}

// The plane-shear limits: the shear stress eta gammaDot / p -> mu_s as I -> 0 (the Coulomb yield
// stress mu_s p of DruckerPragerYield.H, the static friction) and -> mu_2 as I -> infinity (at a
// fixed rate as p -> 0, and at p = 0 exactly: an unconfined grain carries no stress, eta = 0, and
// is free, not held); the deviation from the limits is (mu_2 - mu_s) I/I0 at small I and
// (mu_2 - mu_s) I0/I at large I, checked to 1e-6 at I = 1e-7 and 1e7 (the first order of that
// expansion, times 2).  The cap: eta = muMax where mu(I) p > muMax gammaDot (at rest); the
// default mu_2 is mu_s + tan(32.76 deg) - tan(20.9 deg), Jop et al.'s increment.
TEST(SedimentRheology, MuIPlaneShearLimits)
{
    const Parameters<double> p = glassBeads();
    const PhaseParameters<double>& s = p.phase[1];
    const double dmu = s.mu2 - s.muS;
    const double pressure = 1000, rate = std::sqrt(pressure / 2500) / 0.5e-3; // I = 1 at 1000 Pa
    for (double i : {1e-7, 1e-5})
    {
        const double gammaDot = i * rate;
        const double ratio = muIViscosity(s, gammaDot, pressure) * gammaDot / pressure;
        EXPECT_GT(ratio, s.muS);
        EXPECT_LT(ratio - s.muS, 2 * dmu * i / s.muI0);
    }
    for (double i : {1e7, 1e5})
    {
        const double lowPressure = pressure / (i * i); // I = 1/sqrt(p/1000) at the rate of I = 1
        const double ratio = muIViscosity(s, rate, lowPressure) * rate / lowPressure;
        EXPECT_LT(ratio, s.mu2);
        EXPECT_LT(s.mu2 - ratio, 2 * dmu * s.muI0 / i);
    }
    EXPECT_EQ(muIViscosity(s, rate, 0.0), 0.0);
    EXPECT_EQ(muIViscosity(s, rate, -10.0), 0.0);
    EXPECT_TRUE(muIYielded(s, rate, 0.0));
    EXPECT_EQ(muIFriction(s, 0.0, pressure), s.muS);
    EXPECT_EQ(muIFriction(s, rate, 0.0), s.mu2);

    Parameters<double> capped = glassBeads();
    capped.phase[1].muMax = 100;
    const PhaseParameters<double>& c = capped.phase[1];
    EXPECT_EQ(muIViscosity(c, 0.0, pressure), 100.0);
    EXPECT_EQ(muIViscosity(c, 1.0, pressure), 100.0); // mu(I) p > 100 Pa s x 1/s
    EXPECT_FALSE(muIYielded(c, 1.0, muIViscosity(c, 1.0, pressure)));
    EXPECT_LT(muIViscosity(c, 10.0, pressure), 100.0); // 0.38 x 1000 Pa / 10 1/s = 38 Pa s
    EXPECT_TRUE(muIYielded(c, 10.0, muIViscosity(c, 10.0, pressure)));

    Parameters<double> defaults = glassBeads();
    defaults.phase[1].mu2 = 0;
    defaults.phase[1].muS = 0;
    defaults.phase[1].frictionAngle = 32 * 3.14159265358979323846 / 180;
    finaliseParameters(defaults);
    EXPECT_NEAR(defaults.phase[1].muS, 0.62486935190933, 1e-13);
    EXPECT_NEAR(defaults.phase[1].mu2, 0.88647486934907, 1e-13);
    Parameters<double> planeStrain = glassBeads();
    planeStrain.phase[1].yieldMatch = YieldMatch::PlaneStrain;
    EXPECT_THROW(finaliseParameters(planeStrain), std::invalid_argument);
}
