// Suspended sediment (physics/SuspensionViscosity.H) against a hand computation: on a regular
// 2-D lattice where every second particle along x and z (a quarter of them) is sediment and the
// rest water, the volume fraction c_v of each particle and the Vand (1948) viscosity of yielded
// sediment are known in closed form (label unit).
#include "SphTestCases.H"

#include "solver/Solver.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <tuple>

using namespace scour::sph;
using namespace scour::sph::test;

namespace
{

constexpr int side = 16;                                        // particles along x and z
constexpr double dp = 0.01, coefh = 1.5, waterViscosity = 1e-3; // [m], -, [Pa s]
constexpr double consistency = 0.05;                            // K of the HBP law [Pa s]

bool isSedimentSite(int ix, int iz)
{
    return ix % 2 == 0 && iz % 2 == 0;
}

// The hand computation: all particles have the volume dp^2 (mass rho0 dp^2 of their phase at
// rho0), so c_v = sum_{sediment j} W_ij / sum_{all j} W_ij over the lattice offsets (a, b) dp with
// |(a, b)| dp < 2h (self included), and the kernel's normalisation cancels: for the Wendland C2
// kernel W ~ (1 - q/2)^4 (2q + 1), q = r/h.
double handVolumeFraction(int ix, int iz)
{
    double sediment = 0, all = 0;
    for (int a = -3; a <= 3; ++a)
    {
        for (int b = -3; b <= 3; ++b)
        {
            const double q = std::hypot(double(a), double(b)) / coefh;
            if (q >= 2)
            {
                continue;
            }
            const double t = 1 - q / 2, w = t * t * t * t * (2 * q + 1);
            all += w;
            if (isSedimentSite(ix + a, iz + b))
            {
                sediment += w;
            }
        }
    }
    return sediment / all;
}

double vand(double cv)
{
    return waterViscosity * std::exp(2.5 * cv / (1 - 39.0 / 64.0 * cv));
}

// The lattice in a uniform shear u_x = shearRate (z - z_c) (the sediment yields: no yield stress,
// frictionAngle = cohesion = 0, and |gammaDot| > 0), no gravity, no walls; one step of 1e-9 s in
// double (the particles move by 1e-10 dp: the lattice values hold to round-off).
ParticleSet oneStep(double shearRate, double cvMax)
{
    Parameters<double> p;
    p.dimension = 2;
    p.dp = dp;
    p.coefh = coefh;
    p.numPhases = 2;
    p.phase[0].rho0 = 1000;
    p.phase[0].c0 = 10;
    p.phase[0].nu = waterViscosity / 1000;
    PhaseParameters<double>& s = p.phase[1];
    s.kind = PhaseKind::Sediment;
    s.rho0 = 1800;
    s.grainDensity = 0;
    s.c0 = 10;
    s.frictionAngle = 0;
    s.cohesion = 0;
    s.consistency = consistency;
    s.suspension = SuspensionModel::Vand;
    s.cvMax = cvMax;
    p.viscosity = ViscosityModel::Laminar;
    p.gravity = {0, 0, 0};
    p.dtFixed = 1e-9;
    p.domainMin = {-dp, 0, -dp};
    p.domainMax = {(side + 1) * dp, 0, (side + 1) * dp};
    ParticleSet ps;
    const double zc = 0.5 * side * dp;
    for (int iz = 0; iz < side; ++iz)
    {
        for (int ix = 0; ix < side; ++ix)
        {
            const bool sed = isSedimentSite(ix, iz);
            const double rho0 = sed ? s.rho0 : p.phase[0].rho0;
            const Vec3<double> x{(ix + 0.5) * dp, 0, (iz + 0.5) * dp};
            ps.add(x, {shearRate * (x.z - zc), 0, 0}, rho0, rho0 * dp * dp, fluidCode(sed ? 1 : 0));
        }
    }
    auto solver = makeSolver({testBackend(), true}, p, ps);
    solver->step();
    return solver->particles();
}

// Lattice indices of a particle and whether its kernel support lies inside the lattice.
bool interior(const Vec3<double>& x, int& ix, int& iz)
{
    ix = int(std::lround(x.x / dp - 0.5));
    iz = int(std::lround(x.z / dp - 0.5));
    return ix >= 3 && ix < side - 3 && iz >= 3 && iz < side - 3;
}

} // namespace

// c_v of every interior particle equals the hand computation (sediment sites 0.29096, water sites
// 0.24354 and 0.22196), and the yielded sediment (c_v <= cvMax = 0.3) has the Vand viscosity of
// its c_v; the water keeps rho0 nu.  Tolerance 1e-9 relative: double arithmetic, the only
// difference being the displacement of 1e-10 dp during the step.
TEST(SedimentSuspension, VolumeFractionAndVandViscosityOnLattice)
{
    const ParticleSet ps = oneStep(1.0, 0.3);
    ASSERT_EQ(ps.volumeFraction.size(), ps.size());
    int checked = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        int ix = 0, iz = 0;
        if (!interior(ps.position[i], ix, iz))
        {
            continue;
        }
        const double cv = handVolumeFraction(ix, iz);
        EXPECT_NEAR(ps.volumeFraction[i], cv, 1e-9 * cv) << ix << " " << iz;
        if (isSedimentSite(ix, iz))
        {
            EXPECT_EQ(ps.yielded[i], 1) << ix << " " << iz;
            EXPECT_NEAR(ps.apparentViscosity[i], vand(cv), 1e-9 * vand(cv)) << ix << " " << iz;
        }
        else
        {
            EXPECT_NEAR(ps.apparentViscosity[i], waterViscosity, 1e-12) << ix << " " << iz;
        }
        ++checked;
    }
    EXPECT_EQ(checked, (side - 6) * (side - 6));
    // The hand values themselves (so that the comparison above is not vacuous): a quarter of the
    // sites is sediment, but the kernel weights the particle's own site most.
    EXPECT_NEAR(handVolumeFraction(4, 4), 0.29096, 1e-5);
    EXPECT_NEAR(handVolumeFraction(5, 4), 0.24354, 1e-5);
    EXPECT_NEAR(handVolumeFraction(5, 5), 0.22196, 1e-5);
}

// The same lattice where the Vand law must not apply: with cvMax = 0.25 below the sediment's
// c_v = 0.29 (dense sediment keeps its rheology), and at rest (unyielded: no strain rate, no
// yield); both keep the HBP viscosity, which for tau_y = 0 and n = 1 is the consistency K.
TEST(SedimentSuspension, VandOnlyForYieldedDiluteSediment)
{
    for (const auto& [shearRate, cvMax, yielded] :
         {std::tuple{1.0, 0.25, 1}, std::tuple{0.0, 0.3, 0}})
    {
        const ParticleSet ps = oneStep(shearRate, cvMax);
        int checked = 0;
        for (std::size_t i = 0; i < ps.size(); ++i)
        {
            int ix = 0, iz = 0;
            if (interior(ps.position[i], ix, iz) && isSedimentSite(ix, iz))
            {
                EXPECT_EQ(ps.yielded[i], yielded) << shearRate << " " << cvMax;
                EXPECT_NEAR(ps.apparentViscosity[i], consistency, 1e-9 * consistency)
                    << shearRate << " " << cvMax;
                ++checked;
            }
        }
        EXPECT_EQ(checked, (side - 6) * (side - 6) / 4);
    }
}
