// The hydrostatic pore-pressure sweep (physics/PorePressure.H, HydrostaticPorePressure) on
// neighbourhoods written by hand (label unit): the hydrostatic field is its fixed point, a dry
// neighbourhood gives no pore pressure and a cut-off particle's decays, and the result is
// continuous in a sediment neighbour's pore pressure at the wetting front (p_j = 0), where until
// session 10 a rounding of p_j could move it by tens of pascals.
#include "physics/PorePressure.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace scour::sph;

namespace
{

constexpr double rhoWater = 1000, g = 9.81, dp = 0.01;
constexpr double wettingPressure = rhoWater * g * dp; // p_wet of finaliseParameters: 98.1 Pa

struct Neighbour
{
    Vec3<double> rij; // x_i - x_j
    double weight;    // V_j W_ij
    double p;         // water: EOS pressure; sediment: pore pressure
    bool water;
};

// A 2-D neighbourhood of lattice offsets within 2h = 3 dp, with weights drawn at random (the
// sweep must not depend on them where its terms agree) and p from the given field.
template <class Field>
std::vector<Neighbour> neighbourhood(Field field, const Vec3<double>& xi, unsigned seed,
                                     bool allWater = false)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> weight(0.1, 1.0);
    std::vector<Neighbour> n;
    for (int a = -3; a <= 3; ++a)
    {
        for (int b = -3; b <= 3; ++b)
        {
            if ((a == 0 && b == 0) || a * a + b * b > 9)
            {
                continue;
            }
            const Vec3<double> xj{xi.x + a * dp, 0, xi.z + b * dp};
            n.push_back({xi - xj, weight(rng), field(xj), allWater || (a + b) % 3 == 0});
        }
    }
    return n;
}

double sweep(const std::vector<Neighbour>& n, double selfPressure, double selfWeight)
{
    HydrostaticPorePressure<double> pore{rhoWater, {0, 0, -g}, 1 / wettingPressure};
    pore.addSelf(selfPressure, selfWeight);
    for (const Neighbour& k : n)
    {
        pore.add(k.p, k.weight, k.rij, k.water);
    }
    return pore.value();
}

} // namespace

// Under at least dp of water every neighbour's pore pressure exceeds p_wet, so every term of the
// average is the hydrostatic field at x_i: the sweep returns it to round-off (1e-9 relative:
// double, ~40 terms), whatever the weights and the mix of water and sediment neighbours.
TEST(PorePressureSweep, HydrostaticFieldIsAFixedPoint)
{
    const double surface = 0.5; // the free water surface z
    const auto hydrostatic = [&](const Vec3<double>& x) { return rhoWater * g * (surface - x.z); };
    for (unsigned seed = 1; seed <= 5; ++seed)
    {
        const Vec3<double> xi{0.1, 0, 0.2 + 0.01 * seed};
        const double expected = hydrostatic(xi);
        const double p = sweep(neighbourhood(hydrostatic, xi, seed), expected, 1.3);
        EXPECT_NEAR(p, expected, 1e-9 * expected) << "seed " << seed;
    }
}

// A dry neighbourhood (sediment neighbours at p = 0, no water) keeps p = 0 exactly, and a
// particle cut off from the water with a leftover p_i decays to p_i w_i / sum w (its own weight
// against all): the anchors at p = 0 (no pore pressure invented in a dry heap).
TEST(PorePressureSweep, DryNeighbourhoodGivesNoPorePressure)
{
    const Vec3<double> xi{0, 0, 0.05};
    std::vector<Neighbour> dry = neighbourhood([](const Vec3<double>&) { return 0.0; }, xi, 7);
    for (Neighbour& k : dry)
    {
        k.water = false;
    }
    EXPECT_EQ(sweep(dry, 0.0, 1.0), 0.0);
    double total = 1.0;
    for (const Neighbour& k : dry)
    {
        total += k.weight;
    }
    EXPECT_NEAR(sweep(dry, 500.0, 1.0), 500.0 / total, 1e-12 * 500.0);
}

// The wetting front: one sediment neighbour's pore pressure p_j moved from 0 to +-dp_j changes the
// result by at most its Lipschitz bound w_j / W (1 + |p_j + rho_w g.r_ij| / p_wet) dp_j (the ramp
// s = p_j / p_wet), i.e. by micro-pascals for a micro-pascal change: no step.  (The former gate,
// a neighbour counted only where p_j > 0, moved it here by w_j/W (p_j + rho_w g.r_ij - p) ~ 10 Pa.)
// Also: the ramp's ends, s = 0 at p_j <= 0 (the same result as p_j = 0) and s = 1 above p_wet
// (the full continuation, the result linear in p_j there).
TEST(PorePressureSweep, ContinuousAtTheWettingFront)
{
    const Vec3<double> xi{0, 0, 0.05};
    // Water above the front (z > 0.05), dry sediment below.
    std::vector<Neighbour> n = neighbourhood(
        [](const Vec3<double>& x) { return x.z > 0.05 ? rhoWater * g * (0.08 - x.z) : 0.0; }, xi,
        3);
    for (Neighbour& k : n)
    {
        k.water = -k.rij.z > 0; // x_j above x_i
    }
    const double self = 200.0, selfWeight = 1.0;
    double total = selfWeight;
    for (const Neighbour& k : n)
    {
        total += k.weight;
    }
    // The sediment neighbour straight below, at the front.
    std::size_t front = 0;
    for (std::size_t k = 0; k < n.size(); ++k)
    {
        if (!n[k].water && n[k].rij.x == 0 && n[k].rij.z > 0)
        {
            front = k;
        }
    }
    ASSERT_FALSE(n[front].water);
    const auto withFront = [&](double pj)
    {
        std::vector<Neighbour> m = n;
        m[front].p = pj;
        return sweep(m, self, selfWeight);
    };
    const double at0 = withFront(0.0);
    ASSERT_GT(at0, 0.0);
    const double continuation = rhoWater * (-g) * n[front].rij.z; // rho_w g.r_ij
    for (double step : {1e-6, 1e-3, 1.0})
    {
        const double bound =
            n[front].weight / total * (1 + std::fabs(step + continuation) / wettingPressure) * step;
        EXPECT_LE(std::fabs(withFront(step) - at0), bound * (1 + 1e-9)) << "step " << step;
        EXPECT_EQ(withFront(-step), at0) << "step " << step;
    }
    // Above p_wet the neighbour counts fully: the result linear in p_j with slope w_j / W.
    const double a = withFront(2 * wettingPressure), b = withFront(3 * wettingPressure);
    EXPECT_NEAR(b - a, n[front].weight / total * wettingPressure, 1e-9 * wettingPressure);
    // And the ramp is not a step: half-way it is half the continuation's weight.
    const double half = withFront(0.5 * wettingPressure);
    const double full = n[front].weight / total * (0.5 * wettingPressure + continuation);
    EXPECT_NEAR(half - at0, 0.5 * full, 1e-9 * std::fabs(full));
}
