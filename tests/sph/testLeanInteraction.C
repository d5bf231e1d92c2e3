// The lean interaction path (ComputeInteraction.H: computeInteraction with the options of the
// common single-phase run, artificial viscosity without SPS or shifting, fixed at compile time)
// against the general path, on the CPU backend: the SPHERIC #2 dam break (bench/SphericDamBreak.H)
// at dp = 0.05 m with a swirling velocity field (so that the artificial viscosity and the density
// diffusion act on every pair), three Symplectic steps and a force evaluation.  The two paths do
// the same operations on the same values, so every output must be bit-identical; and the lean
// path must be chosen exactly when those options hold.

#include "SphericDamBreak.H"
#include "backends/cpu/CpuBackend.H"
#include "core/FinaliseParameters.H"
#include "interaction/ComputeInteraction.H"
#include "neighbours/CellGrid.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace
{

using namespace scour::sph;

bool sameBits(const Real4<float>& a, const Real4<float>& b)
{
    return std::memcmp(&a, &b, sizeof(a)) == 0;
}

TEST(LeanInteraction, AppliesOnlyToSinglePhaseArtificialViscosityWithoutShifting)
{
    Parameters<float> p = convertParameters<float>(bench::makeSphericDamBreak(0.05).params);
    finaliseParameters(p);
    EXPECT_TRUE(leanInteractionApplies(p));
    Parameters<float> laminar = p;
    laminar.viscosity = ViscosityModel::Laminar;
    EXPECT_FALSE(leanInteractionApplies(laminar));
    Parameters<float> sps = p;
    sps.viscosity = ViscosityModel::LaminarSps;
    EXPECT_FALSE(leanInteractionApplies(sps));
    Parameters<float> shifted = p;
    shifted.shifting = ShiftingModel::Lind;
    EXPECT_FALSE(leanInteractionApplies(shifted));
    Parameters<float> multiphase = p;
    multiphase.multiphase = 1;
    EXPECT_FALSE(leanInteractionApplies(multiphase));
}

TEST(LeanInteraction, CpuLeanPathIsBitIdenticalToTheGeneralPath)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        if (isFluid(c.particles.type[i]))
        {
            const Vec3<double>& x = c.particles.position[i];
            c.particles.velocity[i] = {0.5 * std::sin(7 * x.z), 0.3 * std::cos(5 * x.x),
                                       0.4 * std::sin(6 * x.y)};
        }
    }
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(leanInteractionApplies(p));
    const CellGridView<float> grid = makeCellGrid(p);
    CpuBackend<float> lean, general;
    lean.setLeanInteraction(true);
    general.setLeanInteraction(false);
    for (CpuBackend<float>* b : {&lean, &general})
    {
        b->setParameters(p, grid);
        b->uploadParticles(c.particles);
        for (int s = 0; s < 3; ++s)
        {
            const float dt = 2e-4f;
            b->sortParticles();
            b->computeInteraction();
            b->integrate(IntegrationStage::SymplecticPredictor, dt, double(dt) * s);
            b->sortParticles();
            b->computeInteraction();
            b->integrate(IntegrationStage::SymplecticCorrector, dt, double(dt) * s);
        }
        b->sortParticles();
        b->computeInteraction();
    }
    std::vector<Real4<float>> accA, shiftA, accB, shiftB;
    lean.downloadDerivatives(accA, shiftA);
    general.downloadDerivatives(accB, shiftB);
    ASSERT_EQ(accA.size(), accB.size());
    ASSERT_GT(accA.size(), 20000u);
    std::size_t differing = 0;
    double maxDensityRate = 0; // the outputs are not trivially equal: the flow moves
    for (std::size_t i = 0; i < accA.size(); ++i)
    {
        differing += sameBits(accA[i], accB[i]) && sameBits(shiftA[i], shiftB[i]) ? 0 : 1;
        maxDensityRate = std::max(maxDensityRate, double(std::fabs(accA[i].w)));
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(maxDensityRate, 1.0); // |drho/dt| [kg m^-3 s^-1] of a moving, compressing flow
    ParticleSet a, b;
    lean.downloadParticles(a);
    general.downloadParticles(b);
    ASSERT_EQ(a.size(), b.size());
    std::size_t moved = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        moved += a.position[i].x == b.position[i].x && a.position[i].y == b.position[i].y &&
                         a.position[i].z == b.position[i].z && a.velocity[i].x == b.velocity[i].x &&
                         a.density[i] == b.density[i]
                     ? 0
                     : 1;
    }
    EXPECT_EQ(moved, 0u);
}

} // namespace
