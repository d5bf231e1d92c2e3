// The one-pass step reductions (max |a|, max |v|, max viscous term, non-finite flag) against the
// same maxima on the host.  Tolerance: the device takes the max of squared norms and one square
// root, the host the same formula in double: a few float ulps (1e-6 relative).

#include "backends/cuda/StepReductions.H"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{

using namespace scour::sph;
using namespace scour::sph::gpu;

template <class Real> double norm2Double(const Vec3<Real>& a)
{
    return double(a.x) * double(a.x) + double(a.y) * double(a.y) + double(a.z) * double(a.z);
}

template <class Real> void checkRandom(std::uint32_t n, bool planNaN)
{
    std::mt19937 random(n);
    std::normal_distribution<double> g(0.0, 3.0);
    std::vector<Vec3<Real>> acc(n), vel(n);
    std::vector<Real> visc(n), rho(n);
    double aMax = 0, vMax = 0, viscMax = 0;
    for (std::uint32_t i = 0; i < n; ++i)
    {
        acc[i] = {Real(g(random)), Real(g(random)), Real(g(random))};
        vel[i] = {Real(g(random)), Real(g(random)), Real(g(random))};
        visc[i] = Real(std::abs(g(random)));
        rho[i] = Real(1000 + g(random));
        const double a2 = norm2Double(acc[i]);
        const double v2 = norm2Double(vel[i]);
        aMax = std::max(aMax, std::sqrt(a2));
        vMax = std::max(vMax, std::sqrt(v2));
        viscMax = std::max(viscMax, double(visc[i]));
    }
    if (planNaN)
    {
        rho[n / 2] = std::numeric_limits<Real>::quiet_NaN();
    }
    DeviceBuffer<Vec3<Real>> dAcc("acc"), dVel("vel");
    DeviceBuffer<Real> dVisc("visc"), dRho("rho");
    dAcc.upload(acc.data(), n);
    dVel.upload(vel.data(), n);
    dVisc.upload(visc.data(), n);
    dRho.upload(rho.data(), n);
    StepReductions<Real> reductions;
    const StepExtremes<Real> e =
        reductions.compute(dAcc.data(), dVel.data(), dVisc.data(), dRho.data(), n, nullptr);
    EXPECT_NEAR(double(e.maxAcceleration), aMax, 1e-6 * aMax);
    EXPECT_NEAR(double(e.maxSpeed), vMax, 1e-6 * vMax);
    EXPECT_EQ(double(e.maxViscous), viscMax);
    EXPECT_EQ(e.nonFinite, planNaN);
}

TEST(CudaStepReductions, SmallFloatMatchesHost)
{
    checkRandom<float>(1000, false);
}
TEST(CudaStepReductions, SmallDoubleFlagsNaNAndKeepsFiniteMaxima)
{
    checkRandom<double>(777, true);
}
TEST(CudaStepReductions, MillionFloatMatchesHost)
{
    checkRandom<float>(1u << 20, false);
}

} // namespace
