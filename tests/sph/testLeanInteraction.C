// The lean interaction path (ComputeInteraction.H: computeInteraction with the options of the
// common single-phase run, artificial viscosity without SPS or shifting, fixed at compile time)
// against the general path, on the CPU backend: the SPHERIC #2 dam break (bench/SphericDamBreak.H)
// at dp = 0.05 m with a swirling velocity field (so that the artificial viscosity and the density
// diffusion act on every pair), three Symplectic steps and a force evaluation.  The two paths do
// the same operations on the same values, so every output must be bit-identical; and the lean
// path must be chosen exactly when those options hold.  The same for the multiphase lean path
// (leanMultiphaseApplies) on the dam break over a saturated bed.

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

// A swirling velocity on the fluid, so that every viscous and diffusive term acts.
void addSwirl(ParticleSet& particles)
{
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (isFluid(particles.type[i]))
        {
            const Vec3<double>& x = particles.position[i];
            particles.velocity[i] = {0.5 * std::sin(7 * x.z), 0.3 * std::cos(5 * x.x),
                                     0.4 * std::sin(6 * x.y)};
        }
    }
}

TEST(LeanInteraction, CpuLeanPathIsBitIdenticalToTheGeneralPath)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    addSwirl(c.particles);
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

TEST(LeanInteraction, MultiphasePathAppliesToTwoPhasesOfGammaSevenWithArtificialViscosity)
{
    Parameters<float> p = convertParameters<float>(bench::makeSphericSedimentDamBreak(0.05).params);
    finaliseParameters(p);
    EXPECT_TRUE(leanMultiphaseApplies(p));
    EXPECT_TRUE(leanPathApplies(p));
    EXPECT_FALSE(leanInteractionApplies(p)); // the single-phase lean path is not for phases
    Parameters<float> laminar = p;
    laminar.viscosity = ViscosityModel::Laminar;
    EXPECT_FALSE(leanMultiphaseApplies(laminar));
    Parameters<float> shifted = p;
    shifted.shifting = ShiftingModel::Lind;
    EXPECT_FALSE(leanMultiphaseApplies(shifted));
    Parameters<float> gamma = p;
    gamma.phase[1].gamma = 3; // the pow branch of the EOS: the general path only
    EXPECT_FALSE(leanMultiphaseApplies(gamma));
    Parameters<float> cubic = p;
    cubic.kernel = KernelType::CubicSpline;
    EXPECT_FALSE(leanMultiphaseApplies(cubic));
    Parameters<float> three = p;
    three.numPhases = 3;
    three.phase[2] = p.phase[0];
    EXPECT_FALSE(leanMultiphaseApplies(three));
    Parameters<float> single = convertParameters<float>(bench::makeSphericDamBreak(0.05).params);
    finaliseParameters(single);
    EXPECT_FALSE(leanMultiphaseApplies(single));
    EXPECT_TRUE(leanPathApplies(single));
}

// The multiphase lean path against the general multiphase path: the SPHERIC tank over the
// 0.1 m saturated bed (bench/SphericDamBreak.H, makeSphericSedimentDamBreak: water, HBP sand with
// Darcy seepage, Vand suspension, hydrostatic pore pressure) at dp = 0.05 m, so that the bed is
// two layers thick and most bed particles have water and wall neighbours: every branch of the
// per-pair phase selection (water-water, sand-sand, water-sand both ways, fluid-wall) is taken.
// A swirling velocity field makes the artificial viscosity, the apparent viscosity, the seepage
// and the strain rate act; three Symplectic steps with the sediment state updated after each force
// evaluation (as Simulation::evaluateForces), then a force evaluation.  Bit-identical.
TEST(LeanInteraction, CpuMultiphaseLeanPathIsBitIdenticalToTheGeneralPath)
{
    bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    addSwirl(c.particles);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(leanMultiphaseApplies(p));
    const CellGridView<float> grid = makeCellGrid(p);
    CpuBackend<float> lean, general;
    lean.setLeanInteraction(true);
    general.setLeanInteraction(false);
    for (CpuBackend<float>* b : {&lean, &general})
    {
        b->setParameters(p, grid);
        b->uploadParticles(c.particles);
        const auto evaluate = [b]()
        {
            b->sortParticles();
            b->computeInteraction();
            b->updateSedimentState();
        };
        for (int s = 0; s < 3; ++s)
        {
            const float dt = 1e-4f;
            evaluate();
            b->integrate(IntegrationStage::SymplecticPredictor, dt, double(dt) * s);
            evaluate();
            b->integrate(IntegrationStage::SymplecticCorrector, dt, double(dt) * s);
        }
        evaluate(); // the sediment state of the last evaluation too (it leaves accDrho as is)
    }
    std::vector<Real4<float>> accA, shiftA, accB, shiftB;
    lean.downloadDerivatives(accA, shiftA);
    general.downloadDerivatives(accB, shiftB);
    ASSERT_EQ(accA.size(), accB.size());
    ASSERT_GT(accA.size(), 20000u);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < accA.size(); ++i)
    {
        differing += sameBits(accA[i], accB[i]) && sameBits(shiftA[i], shiftB[i]) ? 0 : 1;
    }
    EXPECT_EQ(differing, 0u);
    ParticleSet a, b;
    lean.downloadParticles(a);
    general.downloadParticles(b);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.porePressure.size(), a.size());
    ASSERT_EQ(b.apparentViscosity.size(), b.size());
    std::size_t moved = 0, sediment = 0;
    double maxPore = 0, maxMu = 0; // the sediment terms are not trivially equal: they act
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        moved += a.position[i].x == b.position[i].x && a.position[i].y == b.position[i].y &&
                         a.position[i].z == b.position[i].z && a.velocity[i].x == b.velocity[i].x &&
                         a.velocity[i].z == b.velocity[i].z && a.density[i] == b.density[i] &&
                         a.porePressure[i] == b.porePressure[i] &&
                         a.apparentViscosity[i] == b.apparentViscosity[i] &&
                         a.stress[i].xz == b.stress[i].xz
                     ? 0
                     : 1;
        sediment += isFluid(a.type[i]) && phaseIndex(a.type[i]) == 1 ? 1 : 0;
        maxPore = std::max(maxPore, a.porePressure[i]);
        maxMu = std::max(maxMu, a.apparentViscosity[i]);
    }
    EXPECT_EQ(moved, 0u);
    // 3.22 x 1 x 0.1 m of bed at dp 0.05 m: 64 x 20 x 2 = 2560 particles, less the obstacle's
    // footprint (3 x 8 x 2 = 48), unless some left the grid (they would be dropped).
    EXPECT_EQ(sediment, 2512u);
    // Pore pressure under 0.55 m of water at the bed: about rho_w g H = 5.4 kPa; the HBP
    // viscosity of the barely sheared bed near its cap muMax = 50 Pa s (SphericDamBreak.H).
    EXPECT_GT(maxPore, 1000.0);
    EXPECT_GT(maxMu, 1.0);
}

} // namespace
