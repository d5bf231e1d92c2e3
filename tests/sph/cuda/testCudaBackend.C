// The CUDA backend phase by phase against the CPU backend (the reference: the same SPH_HD
// functions in OpenMP loops), on a small SPHERIC #2 dam break (bench/SphericDamBreak.H).
//
// What must agree, and how closely:
//  - the sort: the same particle order (both sorts are stable) and bit-identical positions
//    (the permutation only copies);
//  - the interaction: both sum the same pairs in the same order; only the floating-point
//    contraction (FMA on the GPU) and the pow of the Fourtakas term (CUDA's powf is within 4 ulp,
//    glibc's within 1) differ, a few ulps per term.  An ulp of the Tait pressure (B = 3e5 Pa) is
//    0.02 Pa, i.e. 0.02 / (rho0 h) = 2e-4 m/s^2 in the pressure gradient: against a max |a| of at
//    least g, 2e-4 of max |a| (float) leaves a factor 10.  At rest drho/dt is nothing but that
//    round-off (u = 0, hydrostatic diffusion cancels), so its tolerance adds a floor of
//    1e-6 rho0 c0 / h (0.47 kg/m^3/s here) to 2e-4 of max |drho/dt|: four ulps of rho0 in the
//    Fourtakas term of each pair, summed over the support, stay below it.  Double: 1e-9 and
//    1e-12 rho0 c0 / h;
//  - the reductions: the maxima of those fields, the same relative tolerances;
//  - after 10 full Symplectic steps: positions within 1e-4 dp (float) or 1e-9 dp (double), far
//    below any physical displacement (dt c0 ~ 0.2 dp a step).

#include "../MixedCellDamBreak.H"
#include "SphericDamBreak.H"
#include "backends/BackendFactory.H"
#include "backends/cpu/CpuBackend.H"
#include "backends/cuda/CudaBackend.H"
#include "core/FinaliseParameters.H"
#include "interaction/ComputeInteraction.H"
#include "neighbours/CellGrid.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

namespace
{

using namespace scour::sph;

template <class Real> struct Tolerances;
template <> struct Tolerances<float>
{
    static constexpr double derivative = 2e-4, rateFloor = 1e-6, reduction = 2e-4, position = 1e-4;
};
template <> struct Tolerances<double>
{
    static constexpr double derivative = 1e-9, rateFloor = 1e-12, reduction = 1e-9, position = 1e-9;
};

// The largest magnitude of each component of a set of derivatives: the scale that round-off
// differences are measured against.
std::array<double, 4> componentScales(const std::vector<Real4<float>>& rows)
{
    std::array<double, 4> scale{0, 0, 0, 0};
    for (const Real4<float>& d : rows)
    {
        scale[0] = std::max(scale[0], double(std::abs(d.x)));
        scale[1] = std::max(scale[1], double(std::abs(d.y)));
        scale[2] = std::max(scale[2], double(std::abs(d.z)));
        scale[3] = std::max(scale[3], double(std::abs(d.w)));
    }
    return scale;
}

// The rows of a and b that differ in some component by more than relative x that component's
// scale.
std::size_t rowsBeyondRoundOff(const std::vector<Real4<float>>& a,
                               const std::vector<Real4<float>>& b,
                               const std::array<double, 4>& scale, double relative)
{
    std::size_t beyond = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        beyond += std::abs(double(a[i].x) - double(b[i].x)) <= relative * scale[0] &&
                          std::abs(double(a[i].y) - double(b[i].y)) <= relative * scale[1] &&
                          std::abs(double(a[i].z) - double(b[i].z)) <= relative * scale[2] &&
                          std::abs(double(a[i].w) - double(b[i].w)) <= relative * scale[3]
                      ? 0
                      : 1;
    }
    return beyond;
}

template <class Real> struct Pair
{
    std::unique_ptr<Backend<Real>> cpu, cuda;
    Parameters<Real> params;
};

template <class Real> Pair<Real> makePair(double dp)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(dp);
    Pair<Real> pair;
    pair.params = convertParameters<Real>(c.params);
    finaliseParameters(pair.params);
    const CellGridView<Real> grid = makeCellGrid(pair.params);
    pair.cpu = makeBackend<Real>("cpu");
    pair.cuda = makeBackend<Real>("cuda");
    for (Backend<Real>* b : {pair.cpu.get(), pair.cuda.get()})
    {
        b->setParameters(pair.params, grid);
        b->uploadParticles(c.particles);
    }
    return pair;
}

void expectSameParticles(const ParticleSet& a, const ParticleSet& b, double tolerance)
{
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        ASSERT_EQ(a.id[i], b.id[i]) << "order differs at " << i;
        ASSERT_EQ(a.type[i], b.type[i]);
        worst = std::max({worst, std::abs(a.position[i].x - b.position[i].x),
                          std::abs(a.position[i].y - b.position[i].y),
                          std::abs(a.position[i].z - b.position[i].z)});
    }
    EXPECT_LE(worst, tolerance);
}

// How many particles' derivatives of the last force evaluation differ in any bit between a and
// b (withDivr: the div r slot of shiftDivr too); the lengths must match.
template <class Real>
std::size_t derivativesDiffering(const Backend<Real>& a, const Backend<Real>& b, bool withDivr)
{
    std::vector<Real4<Real>> accA, shiftA, accB, shiftB;
    a.downloadDerivatives(accA, shiftA);
    b.downloadDerivatives(accB, shiftB);
    EXPECT_EQ(accA.size(), accB.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < std::min(accA.size(), accB.size()); ++i)
    {
        const bool same = accA[i].x == accB[i].x && accA[i].y == accB[i].y &&
                          accA[i].z == accB[i].z && accA[i].w == accB[i].w &&
                          (!withDivr || shiftA[i].w == shiftB[i].w);
        differing += same ? 0 : 1;
    }
    return differing;
}

template <class Real>
void expectSameDerivatives(Backend<Real>& cpu, Backend<Real>& cuda, const Parameters<Real>& p)
{
    std::vector<Real4<Real>> aCpu, sCpu, aGpu, sGpu;
    cpu.downloadDerivatives(aCpu, sCpu);
    cuda.downloadDerivatives(aGpu, sGpu);
    ASSERT_EQ(aCpu.size(), aGpu.size());
    double aMax = 0, dMax = 0, aErr = 0, dErr = 0;
    for (std::size_t i = 0; i < aCpu.size(); ++i)
    {
        const double ax = aCpu[i].x, ay = aCpu[i].y, az = aCpu[i].z;
        aMax = std::max(aMax, std::sqrt(ax * ax + ay * ay + az * az));
        dMax = std::max(dMax, std::abs(double(aCpu[i].w)));
        aErr = std::max({aErr, std::abs(ax - double(aGpu[i].x)), std::abs(ay - double(aGpu[i].y)),
                         std::abs(az - double(aGpu[i].z))});
        dErr = std::max(dErr, std::abs(double(aCpu[i].w) - double(aGpu[i].w)));
        ASSERT_TRUE(std::isfinite(double(aGpu[i].x)) && std::isfinite(double(aGpu[i].w)))
            << "particle " << i;
    }
    ASSERT_GT(aMax, 1.0); // gravity at least: the comparison is not between zeros
    EXPECT_LE(aErr, Tolerances<Real>::derivative * aMax) << "max |a| " << aMax;
    const double rateFloor =
        Tolerances<Real>::rateFloor * double(p.rho0) * double(p.c0) / double(p.h);
    EXPECT_LE(dErr, Tolerances<Real>::derivative * dMax + rateFloor) << "max |drho/dt| " << dMax;
}

template <class Real> void expectSameReductions(Backend<Real>& cpu, Backend<Real>& cuda)
{
    const StepReductions<Real> a = cpu.reduce();
    const StepReductions<Real> b = cuda.reduce();
    const double tol = Tolerances<Real>::reduction;
    EXPECT_NEAR(double(b.maxAcceleration), double(a.maxAcceleration),
                tol * double(a.maxAcceleration));
    EXPECT_NEAR(double(b.maxSoundSpeed), double(a.maxSoundSpeed), tol * double(a.maxSoundSpeed));
    EXPECT_NEAR(double(b.maxViscousTerm), double(a.maxViscousTerm),
                tol * double(a.maxViscousTerm) + 1e-30);
    EXPECT_NEAR(double(b.maxSpeed), double(a.maxSpeed), tol * double(a.maxSpeed) + 1e-30);
}

// One Symplectic step through the backend phases, as Simulation::takeStep runs them.
template <class Real> void symplecticStep(Backend<Real>& b, Real dt, double time)
{
    b.sortParticles();
    b.computeInteraction();
    b.reduce();
    b.integrate(IntegrationStage::SymplecticPredictor, dt, time);
    EXPECT_TRUE(b.collectExcluded().empty());
    b.sortParticles();
    b.computeInteraction();
    b.integrate(IntegrationStage::SymplecticCorrector, dt, time);
    EXPECT_TRUE(b.collectExcluded().empty());
}

template <class Real> void phasesMatchCpu(double dp, int steps)
{
    Pair<Real> pair = makePair<Real>(dp);
    Backend<Real>& cpu = *pair.cpu;
    Backend<Real>& cuda = *pair.cuda;
    EXPECT_EQ(cuda.name(), "cuda");

    cpu.sortParticles();
    cuda.sortParticles();
    ASSERT_EQ(cpu.particleCount(), cuda.particleCount());
    ParticleSet a, b;
    cpu.downloadParticles(a);
    cuda.downloadParticles(b);
    expectSameParticles(a, b, 0.0);

    cpu.computeInteraction();
    cuda.computeInteraction();
    expectSameDerivatives(cpu, cuda, pair.params);
    expectSameReductions(cpu, cuda);

    // A fixed dt from the criteria of the first step keeps both runs on the same time levels.
    const Real dt = timeStepFromCriteria(cpu.reduce(), pair.params);
    double time = 0;
    for (int s = 0; s < steps; ++s)
    {
        symplecticStep(cpu, dt, time);
        symplecticStep(cuda, dt, time);
        time += double(dt);
    }
    cpu.downloadParticles(a);
    cuda.downloadParticles(b);
    expectSameParticles(a, b, Tolerances<Real>::position * dp);
    expectSameDerivatives(cpu, cuda, pair.params);
}

TEST(CudaBackend, SmallDamBreakFloatPhasesMatchCpu)
{
    phasesMatchCpu<float>(0.05, 10);
}

TEST(CudaBackend, SmallDamBreakDoublePhasesMatchCpu)
{
    phasesMatchCpu<double>(0.05, 10);
}

TEST(CudaBackend, FinerDamBreakFloatPhasesMatchCpu)
{
    phasesMatchCpu<float>(0.03, 3);
}

TEST(CudaBackend, SmallExcludedParticlesAreReportedAndRemovedLikeCpu)
{
    // Three fluid particles shot out of the domain (one with NaN density), on both backends.
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    const std::size_t n0 = c.particles.size();
    c.particles.add({3.0, 0.5, 1.0}, {0, 0, 500.0}, 1000.0, 0.125, kindFluid);
    c.particles.add({0.1, 0.5, 0.9}, {-1000.0, 0, 0}, 1000.0, 0.125, kindFluid);
    c.particles.add({1.5, 0.5, 0.5}, {0, 0, 0}, std::nan(""), 0.125, kindFluid);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> grid = makeCellGrid(p);
    std::unique_ptr<Backend<float>> backends[2] = {makeBackend<float>("cpu"),
                                                   makeBackend<float>("cuda")};
    std::vector<ExcludedParticle> excluded[2];
    for (int k = 0; k < 2; ++k)
    {
        Backend<float>& b = *backends[k];
        b.setParameters(p, grid);
        b.uploadParticles(c.particles);
        b.sortParticles();
        b.computeInteraction();
        b.integrate(IntegrationStage::SymplecticPredictor, 1e-3f, 0.0);
        excluded[k] = b.collectExcluded();
        b.sortParticles();
        EXPECT_EQ(b.particleCount(), unsigned(n0)) << b.name();
    }
    ASSERT_EQ(excluded[0].size(), 3u);
    ASSERT_EQ(excluded[1].size(), excluded[0].size());
    for (std::size_t i = 0; i < excluded[0].size(); ++i)
    {
        EXPECT_EQ(excluded[1][i].id, excluded[0][i].id);
        EXPECT_EQ(excluded[1][i].reason, excluded[0][i].reason);
        EXPECT_GE(excluded[1][i].id, std::uint32_t(n0));
    }
}

TEST(CudaBackend, SmallParticleOutsideAtUploadIsDroppedByTheFirstSort)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    const std::size_t n0 = c.particles.size();
    c.particles.add({10.0, 0.5, 0.5}, {0, 0, 0}, 1000.0, 0.125, kindFluid);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    std::unique_ptr<Backend<float>> b = makeBackend<float>("cuda");
    b->setParameters(p, makeCellGrid(p));
    b->uploadParticles(c.particles);
    EXPECT_EQ(b->particleCount(), unsigned(n0 + 1));
    b->sortParticles();
    EXPECT_EQ(b->particleCount(), unsigned(n0));
}

TEST(CudaBackend, SmallWallPruningIsBitIdentical)
{
    // Pruning only skips the search of wall particles that have no fluid in their search block:
    // their sums are empty either way, so every output must be bit-identical.
    Pair<float> on = makePair<float>(0.05);
    Pair<float> off = makePair<float>(0.05);
    dynamic_cast<gpu::CudaBackend<float>&>(*on.cuda).setWallPruning(true);
    dynamic_cast<gpu::CudaBackend<float>&>(*off.cuda).setWallPruning(false);
    for (int s = 0; s < 3; ++s)
    {
        symplecticStep<float>(*on.cuda, 2e-4f, 2e-4 * s);
        symplecticStep<float>(*off.cuda, 2e-4f, 2e-4 * s);
    }
    on.cuda->sortParticles();
    off.cuda->sortParticles();
    on.cuda->computeInteraction();
    off.cuda->computeInteraction();
    std::vector<Real4<float>> aOn, sOn, aOff, sOff;
    on.cuda->downloadDerivatives(aOn, sOn);
    off.cuda->downloadDerivatives(aOff, sOff);
    ASSERT_EQ(aOn.size(), aOff.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < aOn.size(); ++i)
    {
        const bool same = aOn[i].x == aOff[i].x && aOn[i].y == aOff[i].y && aOn[i].z == aOff[i].z &&
                          aOn[i].w == aOff[i].w && sOn[i].w == sOff[i].w;
        differing += same ? 0 : 1;
    }
    EXPECT_EQ(differing, 0u);
    ParticleSet a, b;
    on.cuda->downloadParticles(a);
    off.cuda->downloadParticles(b);
    expectSameParticles(a, b, 0.0);
}

TEST(CudaBackend, SmallLeanPathIsBitIdentical)
{
    // The lean interaction path is the general one with the dam break's options fixed at compile
    // time: the same operations on the same values, so every output must be bit-identical.
    Pair<float> lean = makePair<float>(0.05);
    Pair<float> general = makePair<float>(0.05);
    ASSERT_TRUE(leanInteractionApplies(lean.params));
    auto& a = dynamic_cast<gpu::CudaBackend<float>&>(*lean.cuda);
    auto& b = dynamic_cast<gpu::CudaBackend<float>&>(*general.cuda);
    a.setLeanInteraction(true);
    b.setLeanInteraction(false);
    a.setReciprocal(false); // the reciprocal lean kernels: ReciprocalPathAgrees* below
    EXPECT_TRUE(a.lean());
    EXPECT_FALSE(b.lean());
    for (int s = 0; s < 3; ++s)
    {
        symplecticStep<float>(a, 2e-4f, 2e-4 * s);
        symplecticStep<float>(b, 2e-4f, 2e-4 * s);
    }
    a.sortParticles();
    b.sortParticles();
    a.computeInteraction();
    b.computeInteraction();
    EXPECT_EQ(derivativesDiffering<float>(a, b, true), 0u);
    ParticleSet pa, pb;
    a.downloadParticles(pa);
    b.downloadParticles(pb);
    expectSameParticles(pa, pb, 0.0);
}

TEST(CudaBackend, SmallCellTablePerParticleIsBitIdentical)
{
    // The cell table from one pass over the sorted particles against the per-cell binary
    // searches: the same ranges for every cell that holds particles (empty cells [0, 0) instead
    // of [next, next), both read as empty) and the same fluid flags, so every output of three
    // Symplectic steps must be bit-identical (wall pruning on: the flags are read).
    Pair<float> one = makePair<float>(0.05);
    Pair<float> per = makePair<float>(0.05);
    auto& a = dynamic_cast<gpu::CudaBackend<float>&>(*one.cuda);
    auto& b = dynamic_cast<gpu::CudaBackend<float>&>(*per.cuda);
    a.setCellTablePerParticle(true);
    b.setCellTablePerParticle(false);
    a.setWallPruning(true);
    b.setWallPruning(true);
    for (int s = 0; s < 3; ++s)
    {
        symplecticStep<float>(a, 2e-4f, 2e-4 * s);
        symplecticStep<float>(b, 2e-4f, 2e-4 * s);
    }
    a.sortParticles();
    b.sortParticles();
    a.computeInteraction();
    b.computeInteraction();
    EXPECT_EQ(a.countPairs(), b.countPairs());
    EXPECT_EQ(derivativesDiffering<float>(a, b, false), 0u);
    ParticleSet pa, pb;
    a.downloadParticles(pa);
    b.downloadParticles(pb);
    expectSameParticles(pa, pb, 0.0);
}

TEST(CudaBackend, SmallGatherSwapIsBitIdentical)
{
    // The permutation of the three float4 arrays by gather-and-swap against the gather scratch
    // (there and back): the same copies, so the particles of three Symplectic steps must be
    // bit-identical, in the same order, and match the CPU backend's order.
    Pair<float> swapped = makePair<float>(0.05);
    Pair<float> scratch = makePair<float>(0.05);
    auto& a = dynamic_cast<gpu::CudaBackend<float>&>(*swapped.cuda);
    auto& b = dynamic_cast<gpu::CudaBackend<float>&>(*scratch.cuda);
    a.setGatherSwap(true);
    b.setGatherSwap(false);
    for (int s = 0; s < 3; ++s)
    {
        symplecticStep<float>(a, 2e-4f, 2e-4 * s);
        symplecticStep<float>(b, 2e-4f, 2e-4 * s);
        symplecticStep<float>(*swapped.cpu, 2e-4f, 2e-4 * s);
    }
    a.sortParticles();
    b.sortParticles();
    swapped.cpu->sortParticles();
    a.computeInteraction();
    b.computeInteraction();
    EXPECT_EQ(derivativesDiffering<float>(a, b, false), 0u);
    ParticleSet pa, pb, pc;
    a.downloadParticles(pa);
    b.downloadParticles(pb);
    swapped.cpu->downloadParticles(pc);
    expectSameParticles(pa, pb, 0.0);
    std::size_t other = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        other += pa.velocity[i].x == pb.velocity[i].x && pa.density[i] == pb.density[i] &&
                         pa.mass[i] == pb.mass[i]
                     ? 0
                     : 1;
    }
    EXPECT_EQ(other, 0u);
    // The CPU backend: the same order of ids (expectSameParticles checks them first) and the
    // positions within the agreement tests' float tolerance (1e-4 dp after 10 steps).
    expectSameParticles(pa, pc, 1e-4 * 0.05);
}

// One Symplectic step of motion on both backends of the pair, then their derivatives of the
// state reached, within expectSameDerivatives' CPU-GPU tolerances (the switches of the CUDA
// kernels that change the round-off are held to them).
void expectSameDerivativesAfterAStep(Pair<float>& pair)
{
    symplecticStep<float>(*pair.cpu, 2e-4f, 0.0);
    symplecticStep<float>(*pair.cuda, 2e-4f, 0.0);
    pair.cpu->sortParticles();
    pair.cuda->sortParticles();
    pair.cpu->computeInteraction();
    pair.cuda->computeInteraction();
    expectSameDerivatives<float>(*pair.cpu, *pair.cuda, pair.params);
}

TEST(CudaBackend, SmallFastDivisionAgreesWithTheCpuWithinRoundOff)
{
    // The fast-division experiment (FastInteraction.H: approximate division and square root,
    // within 2 ulp each) must still agree with the CPU backend within the tolerances of the
    // IEEE kernels (2e-4 of max |a|: a few ulps a term over ~270 terms, header), on the dam break
    // after a step of motion.
    Pair<float> pair = makePair<float>(0.05);
    auto& cuda = dynamic_cast<gpu::CudaBackend<float>&>(*pair.cuda);
    cuda.setReciprocal(false); // taken before the fast-division kernels
    cuda.setFastDivision(true);
    EXPECT_TRUE(cuda.fastDivision());
    expectSameDerivativesAfterAStep(pair);
    cuda.setFastDivision(false);
    EXPECT_FALSE(cuda.fastDivision());
}

TEST(CudaBackend, SmallLeanMultiphasePathAgreesWithinRoundOff)
{
    // The multiphase lean path (leanMultiphaseApplies) against the general multiphase path on
    // the dam break over the 0.1 m saturated bed at dp 0.05 m (two bed layers: every phase
    // pairing occurs), with the sediment state updated after each force evaluation: the same
    // operations on the same values (the selected phase constants instead of the indexed ones).
    // On the CPU the two are bit-identical (LeanInteraction tests).  nvcc contracts multiplies and
    // adds into FMAs where the two kernels' code differs, so on the GPU they agree to round-off,
    // not bitwise: measured on an H200 (2026-12-13 20:39 UTC) 18 392 of the particles' derivatives
    // differ in some bit and the positions by at most 7.5e-9 m after three steps.  Asserted:
    // positions within 1e-7 m (2e-6 dp), each derivative component within 1e-3 of that
    // component's largest magnitude, the sediment state within 1e-4 relative: a wrong phase
    // constant, a dropped term or a wrong pairing gives differences of order one.
    bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(leanMultiphaseApplies(p));
    const CellGridView<float> grid = makeCellGrid(p);
    gpu::CudaBackend<float> a, b;
    a.setLeanInteraction(true);
    b.setLeanInteraction(false);
    a.setReciprocal(false); // the reciprocal lean kernels: ReciprocalPathAgrees* below
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        x->setParameters(p, grid);
        x->uploadParticles(c.particles);
        for (int s = 0; s < 3; ++s)
        {
            const float dt = 1e-4f;
            x->sortParticles();
            x->computeInteraction();
            x->updateSedimentState();
            x->integrate(IntegrationStage::SymplecticPredictor, dt, double(dt) * s);
            x->sortParticles();
            x->computeInteraction();
            x->updateSedimentState();
            x->integrate(IntegrationStage::SymplecticCorrector, dt, double(dt) * s);
        }
        x->sortParticles();
        x->computeInteraction();
        x->updateSedimentState();
    }
    EXPECT_TRUE(a.lean());
    EXPECT_FALSE(b.lean());
    std::vector<Real4<float>> accA, shiftA, accB, shiftB;
    a.downloadDerivatives(accA, shiftA);
    b.downloadDerivatives(accB, shiftB);
    ASSERT_EQ(accA.size(), accB.size());
    EXPECT_EQ(rowsBeyondRoundOff(accA, accB, componentScales(accB), 1e-3), 0u)
        << "derivatives beyond round-off";
    ParticleSet pa, pb;
    a.downloadParticles(pa);
    b.downloadParticles(pb);
    expectSameParticles(pa, pb, 1e-7);
    ASSERT_EQ(pa.porePressure.size(), pa.size());
    ASSERT_EQ(pb.apparentViscosity.size(), pb.size());
    std::size_t stateDiffering = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        const auto close = [](double x, double y) {
            return std::abs(x - y) <= 1e-4 * std::max({std::abs(x), std::abs(y), 1.0});
        };
        stateDiffering += close(pa.porePressure[i], pb.porePressure[i]) &&
                                  close(pa.apparentViscosity[i], pb.apparentViscosity[i]) &&
                                  close(pa.density[i], pb.density[i])
                              ? 0
                              : 1;
    }
    EXPECT_EQ(stateDiffering, 0u);
}

TEST(CudaBackend, SmallWallSplitAgreesWithTheCellOrderWithinRoundOff)
{
    // The wall/fluid split of the cell ranges (CudaBackend::setWallSplit, off by default until
    // this test has passed on a GPU; the CPU backend sorts the same way: tests/sph/testWallSplit.C)
    // against the cell-only order of the sessions before, on the dam break with walls and fluid in
    // shared cells, uploaded walls first (MixedCellDamBreak.H), so that the cell-only sort puts the
    // walls of a mixed cell before its fluid.  At the first evaluation (the same state): the walls'
    // drho/dt bit-identical (the same fluid neighbours in the same order; the skipped wall
    // candidates are wall-wall pairs), the fluid's derivatives within 1e-5 of each component's
    // largest magnitude (the same terms summed in another order where a cell holds both kinds: a
    // few ulps of the largest terms, ~30 g, against a net g: ~1e-6; a dropped neighbour gives
    // ~1e-2); the same pair count.  After three Symplectic steps the positions within 1e-6 dp (the
    // round-off of the fluid next to the walls, three steps of it; the agreement tests' float
    // tolerance is 1e-4 dp after ten).  With the split on, the CUDA and the CPU backends hold the
    // particles in the same order (ids compared in order).
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> grid = makeCellGrid(p);
    const ParticleSet ps = wallsFirst(c.particles);
    gpu::CudaBackend<float> split, cellOnly;
    auto cpu = std::make_unique<CpuBackend<float>>();
    split.setWallSplit(true);
    cpu->setWallSplit(true);
    cellOnly.setWallSplit(false);
    for (Backend<float>* b :
         {static_cast<Backend<float>*>(&split), static_cast<Backend<float>*>(&cellOnly),
          static_cast<Backend<float>*>(cpu.get())})
    {
        b->setParameters(p, grid);
        b->uploadParticles(ps);
        b->sortParticles();
        b->computeInteraction();
    }
    EXPECT_TRUE(split.wallSplit());
    EXPECT_FALSE(cellOnly.wallSplit());
    ParticleSet a, b, h;
    split.downloadParticles(a);
    cellOnly.downloadParticles(b);
    cpu->downloadParticles(h);
    expectSameParticles(a, h, 0.0); // the CPU's order (split there too), the same positions
    // By id: the derivatives of both orders.
    const auto byId = [](const Backend<float>& x, const ParticleSet& order)
    {
        std::vector<Real4<float>> acc, shift;
        x.downloadDerivatives(acc, shift);
        std::vector<Real4<float>> out(acc.size());
        for (std::size_t i = 0; i < acc.size(); ++i)
        {
            out[order.id[i]] = acc[i];
        }
        return out;
    };
    ASSERT_EQ(a.size(), b.size());
    std::vector<std::uint8_t> fluidById(a.size(), 0);
    std::size_t wallFirst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        ASSERT_LT(a.id[i], a.size());
        fluidById[a.id[i]] = isFluid(a.type[i]) ? 1 : 0;
        // Without the split: a wall followed by a fluid particle of its cell somewhere.
        wallFirst += i > 0 && !isFluid(b.type[i - 1]) && isFluid(b.type[i]) &&
                             cellKeyOfPosition(b.position[i - 1], grid) ==
                                 cellKeyOfPosition(b.position[i], grid)
                         ? 1
                         : 0;
        // With it, never.
        EXPECT_FALSE(i > 0 && !isFluid(a.type[i - 1]) && isFluid(a.type[i]) &&
                     cellKeyOfPosition(a.position[i - 1], grid) ==
                         cellKeyOfPosition(a.position[i], grid))
            << "wall before fluid at " << i;
    }
    EXPECT_GT(wallFirst, 100u);
    const std::vector<Real4<float>> da = byId(split, a), db = byId(cellOnly, b);
    const std::array<double, 4> scale = componentScales(db);
    ASSERT_GT(scale[2], 9.0);
    std::size_t wallsDiffering = 0, fluidBeyond = 0;
    for (std::size_t id = 0; id < da.size(); ++id)
    {
        const Real4<float>& x = da[id];
        const Real4<float>& y = db[id];
        if (fluidById[id] == 0)
        {
            wallsDiffering += x.x == y.x && x.y == y.y && x.z == y.z && x.w == y.w ? 0 : 1;
            continue;
        }
        fluidBeyond += std::abs(double(x.x) - double(y.x)) <= 1e-5 * scale[0] &&
                               std::abs(double(x.y) - double(y.y)) <= 1e-5 * scale[1] &&
                               std::abs(double(x.z) - double(y.z)) <= 1e-5 * scale[2] &&
                               std::abs(double(x.w) - double(y.w)) <= 1e-5 * scale[3]
                           ? 0
                           : 1;
    }
    EXPECT_EQ(wallsDiffering, 0u);
    EXPECT_EQ(fluidBeyond, 0u);
    EXPECT_EQ(split.countPairs(), cellOnly.countPairs());
    expectSameDerivatives<float>(*cpu, split, p);

    for (int s = 0; s < 3; ++s)
    {
        symplecticStep<float>(split, 2e-4f, 2e-4 * s);
        symplecticStep<float>(cellOnly, 2e-4f, 2e-4 * s);
    }
    split.downloadParticles(a);
    cellOnly.downloadParticles(b);
    std::vector<Vec3<double>> positionById(b.size());
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        positionById[b.id[i]] = b.position[i];
    }
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const Vec3<double>& y = positionById[a.id[i]];
        worst = std::max({worst, std::abs(a.position[i].x - y.x), std::abs(a.position[i].y - y.y),
                          std::abs(a.position[i].z - y.z)});
    }
    EXPECT_LE(worst, 1e-6 * 0.05);
}

// Three Symplectic steps of dt = 1e-4 s from the uploaded particles, then the derivatives of the
// state they reach (and its sediment state, multiphase): what the comparisons of the walk by
// kind and of the reciprocal path read.
void threeStepsThenEvaluate(Backend<float>& x, const Parameters<float>& p,
                            const CellGridView<float>& grid, const ParticleSet& particles)
{
    x.setParameters(p, grid);
    x.uploadParticles(particles);
    for (int s = 0; s <= 3; ++s)
    {
        const float dt = 1e-4f;
        for (const IntegrationStage stage :
             {IntegrationStage::SymplecticPredictor, IntegrationStage::SymplecticCorrector})
        {
            x.sortParticles();
            x.computeInteraction();
            if (p.multiphase)
            {
                x.updateSedimentState();
            }
            if (s < 3)
            {
                x.integrate(stage, dt, double(dt) * s);
            }
        }
    }
}

// The walk by kind (setKnownKindLoops, SCOUR_CUDA_WALL_SPLIT=2: two loops a cell with the
// neighbour's kind known at compile time) against the split's one loop: the same pairs in the
// same order (bit-identical on the host: tests/sph/testWallSplit.C), but the kernels are compiled
// apart and nvcc may contract multiplies and adds into FMAs differently (as between the lean and
// the general multiphase kernels, SmallLeanMultiphasePathAgreesWithinRoundOff).  Asserted after
// three Symplectic steps (and the sediment state's update, multiphase): each derivative component
// within 1e-5 of its largest magnitude (a few ulps of the largest terms; a dropped or doubled
// neighbour gives ~1e-2) and the positions within 1e-6 dp; the kernel taken is the walk by kind.
void knownKindsAgree(bench::SphericDamBreak c)
{
    mixCellsOfDamBreak(c); // cells with both kinds: both loops of a cell walk something
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> grid = makeCellGrid(p);
    gpu::CudaBackend<float> a, b;
    a.setWallSplit(true);
    b.setWallSplit(true);
    a.setKnownKindLoops(true);
    b.setKnownKindLoops(false);
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        threeStepsThenEvaluate(*x, p, grid, c.particles);
    }
    EXPECT_TRUE(a.knownKinds());
    EXPECT_FALSE(b.knownKinds());
    std::vector<Real4<float>> accA, shiftA, accB, shiftB;
    a.downloadDerivatives(accA, shiftA);
    b.downloadDerivatives(accB, shiftB);
    ASSERT_EQ(accA.size(), accB.size());
    const std::array<double, 4> scale = componentScales(accB);
    ASSERT_GT(scale[2], 9.0);
    EXPECT_EQ(rowsBeyondRoundOff(accA, accB, scale, 1e-5), 0u);
    ParticleSet pa, pb;
    a.downloadParticles(pa);
    b.downloadParticles(pb);
    expectSameParticles(pa, pb, 1e-6 * c.params.dp);
}

// (Not named Small*: bench/deviceCarried runs the Small cases under memcheck, and the walk by kind
// allocates nothing the split's test does not.)
TEST(CudaBackend, KnownKindWalkAgreesWithinRoundOff)
{
    knownKindsAgree(bench::makeSphericDamBreak(0.05));
}

TEST(CudaBackend, KnownKindWalkAgreesWithinRoundOffMultiphase)
{
    knownKindsAgree(bench::makeSphericSedimentDamBreak(0.05));
}

TEST(CudaBackend, SmallProfileMemoryAndPairCount)
{
    Pair<float> pair = makePair<float>(0.05);
    auto& cuda = dynamic_cast<gpu::CudaBackend<float>&>(*pair.cuda);
    cuda.enableProfiling(true);
    cuda.resetProfile();
    symplecticStep<float>(cuda, 1e-4f, 0.0);
    const gpu::CudaProfile prof = cuda.profile();
    EXPECT_EQ(prof.sorts, 2u);
    EXPECT_EQ(prof.interactions, 2u);
    EXPECT_GT(prof.neighbourMs, 0.0);
    EXPECT_GT(prof.interactionMs, 0.0);
    EXPECT_GT(prof.updateMs, 0.0);
    // Float, DBC, Symplectic, no shifting: the persistent arrays once, positions as cell + offset
    // (relPosMass, velRho, velRho0 16 B each, pos0 a float3 offset 12 B, type, id, exclusion,
    // cellKey 4 B each: 76 B) and the evaluation pool 28 B (accDrho, viscDt, the per-particle
    // EOS's pressure and sound speed; no shiftDivr without shifting; the sort's buffers and
    // scratch live in it): 104 B, plus the cell table (13 B a cell with the wall split's fluid
    // ends: about 7 B a particle at this coarse dp) and CUB's storage.  Above 104 (the arrays
    // alone) and below 120 bytes a particle, the target (it was 152 with double
    // positions and shiftDivr, 300 with a second copy of the persistent arrays).
    const double perParticle = double(cuda.deviceBytes()) / cuda.particleCount();
    EXPECT_GT(perParticle, 104.0);
    EXPECT_LT(perParticle, 120.0);
    // Pairs: a fluid particle inside the lattice has about 4/3 pi 4^3 = 268 neighbours within
    // the support 2h = 4 dp (fluid or wall), fewer at the free surface; each fluid-wall pair is
    // also counted from the wall's side, wall-wall pairs never.  So the count per fluid particle
    // lies between 100 (surface-heavy coarse column) and 2 x 268.
    ParticleSet ps;
    cuda.downloadParticles(ps);
    const auto fluid = double(std::count(ps.type.begin(), ps.type.end(), std::uint32_t(kindFluid)));
    const double pairsPerFluid = double(cuda.countPairs()) / fluid;
    EXPECT_GT(pairsPerFluid, 100.0);
    EXPECT_LT(pairsPerFluid, 536.0);
    EXPECT_NE(cuda.kernelReport().find("registers"), std::string::npos);
}

// The reciprocal path (setReciprocal, SCOUR_CUDA_RECIPROCAL=1; kernels/ApproximateArithmetic.H):
// the divisions of a pair as multiplies by approximate reciprocals (PTX rcp.approx.ftz, at most
// 1 ulp) and the square root as rr rsqrt(rr) (relative error 2^-22.9), the Wendland constant
// once a particle; multiphase also the sediment pairs' divisions (the apparent-viscosity term,
// the seepage force; session 9), the walk's bound from Parameters::support2, the pair's
// artificial-viscosity coefficient selected from three held once a particle, and no Coulomb
// wall-friction sums.  Each pair term then moves by a few ulps (~5e-7 relative); the sums of a
// particle add ~270 terms whose magnitudes reach ~100 times the sum (the pressure terms cancel
// to g), so a derivative moves by up to ~5e-5 of its component's largest magnitude: asserted
// within 1e-4 after three Symplectic steps (and the sediment state's update, multiphase),
// against the default kernels on the same card; a wrong reciprocal (e.g. 1 / rho_i for
// 1 / rho_j) or a dropped term gives differences of order 1e-2 to 1.  The positions within
// 1e-5 dp (the step's motion is ~1e-3 dp); the kernel taken is the reciprocal one.
// Multiphase, the sediment particles' derivatives are also held against their own largest
// magnitudes (the bed's terms, smaller than the water's impact, are not hidden in its scale),
// and with `sedimentState` (a swirling velocity, MixedCellDamBreak.H: every viscous and seepage
// term acts, the strain rates are physical rather than the round-off of a bed at rest, so the
// viscosity they give is determined): each sediment particle's pore pressure and apparent
// viscosity within 1e-3 of the field's largest magnitude (the state follows the strain sums, held
// to 1e-4, through the rheology, whose d ln mu / d ln gammaDot is at most 1 in magnitude; a
// dropped viscous or seepage term moves the bed's strain by order one) and its density within
// 1e-6 relative (six steps of dt = 1e-4 s move it by ~1e-4 of itself).  On the host (IEEE
// reciprocals) the two paths agree within 1e-5: tests/sph/testReciprocalPath.C.
void reciprocalAgrees(bench::SphericDamBreak c, bool knownKinds, bool sedimentState = false)
{
    if (sedimentState)
    {
        mixCellsOfDamBreak(c);
    }
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(leanPathApplies(p));
    ASSERT_TRUE(reciprocalPathApplies(p));
    const CellGridView<float> grid = makeCellGrid(p);
    gpu::CudaBackend<float> a, b;
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        x->setWallSplit(knownKinds);
        x->setKnownKindLoops(knownKinds);
    }
    a.setReciprocal(true);
    b.setReciprocal(false);
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        threeStepsThenEvaluate(*x, p, grid, c.particles);
    }
    EXPECT_TRUE(a.reciprocal());
    EXPECT_FALSE(b.reciprocal());
    EXPECT_EQ(a.knownKinds(), knownKinds);
    EXPECT_NE(a.kernelReport().find("reciprocals"), std::string::npos);
    std::vector<Real4<float>> accA, shiftA, accB, shiftB;
    a.downloadDerivatives(accA, shiftA);
    b.downloadDerivatives(accB, shiftB);
    ASSERT_EQ(accA.size(), accB.size());
    const std::array<double, 4> scale = componentScales(accB);
    ASSERT_GT(scale[2], 9.0);
    EXPECT_EQ(rowsBeyondRoundOff(accA, accB, scale, 1e-4), 0u);
    // Not bitwise: the approximations do change the sums (else the switch took the old kernel).
    EXPECT_GT(rowsBeyondRoundOff(accA, accB, scale, 0.0), 0u);
    ParticleSet pa, pb;
    a.downloadParticles(pa);
    b.downloadParticles(pb);
    expectSameParticles(pa, pb, 1e-5 * c.params.dp);
    if (!p.multiphase)
    {
        return;
    }
    ASSERT_EQ(pa.size(), accA.size());
    std::vector<Real4<float>> sedA, sedB;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        if (isFluid(pa.type[i]) && phaseIndex(pa.type[i]) == 1)
        {
            sedA.push_back(accA[i]);
            sedB.push_back(accB[i]);
        }
    }
    ASSERT_GT(sedA.size(), 2000u);
    EXPECT_EQ(rowsBeyondRoundOff(sedA, sedB, componentScales(sedB), 1e-4), 0u)
        << "sediment derivatives beyond round-off of their own scale";
    if (!sedimentState)
    {
        return;
    }
    ASSERT_EQ(pa.porePressure.size(), pa.size());
    ASSERT_EQ(pb.apparentViscosity.size(), pb.size());
    double poreScale = 0, muScale = 0;
    for (std::size_t i = 0; i < pb.size(); ++i)
    {
        poreScale = std::max(poreScale, std::abs(pb.porePressure[i]));
        muScale = std::max(muScale, std::abs(pb.apparentViscosity[i]));
    }
    EXPECT_GT(poreScale, 1000.0); // ~rho_w g H under the water column
    EXPECT_GT(muScale, 1.0);
    std::size_t stateBeyond = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        if (!(isFluid(pa.type[i]) && phaseIndex(pa.type[i]) == 1))
        {
            continue;
        }
        stateBeyond +=
            std::abs(pa.porePressure[i] - pb.porePressure[i]) <= 1e-3 * poreScale &&
                    std::abs(pa.apparentViscosity[i] - pb.apparentViscosity[i]) <= 1e-3 * muScale &&
                    std::abs(pa.density[i] - pb.density[i]) <= 1e-6 * pb.density[i]
                ? 0
                : 1;
    }
    EXPECT_EQ(stateBeyond, 0u);
}

TEST(CudaBackend, ReciprocalPathAgreesWithinRoundOff)
{
    reciprocalAgrees(bench::makeSphericDamBreak(0.05), false);
}

TEST(CudaBackend, ReciprocalPathAgreesWithinRoundOffWalkByKind)
{
    reciprocalAgrees(bench::makeSphericDamBreak(0.05), true);
}

TEST(CudaBackend, ReciprocalPathAgreesWithinRoundOffMultiphase)
{
    reciprocalAgrees(bench::makeSphericSedimentDamBreak(0.05), false);
}

// Session 9: the sediment pairs' terms acting (a swirl), on both walks.
TEST(CudaBackend, ReciprocalPathAgreesWithinRoundOffMultiphaseSedimentState)
{
    reciprocalAgrees(bench::makeSphericSedimentDamBreak(0.05), false, true);
}

TEST(CudaBackend, ReciprocalPathAgreesWithinRoundOffMultiphaseWalkByKind)
{
    reciprocalAgrees(bench::makeSphericSedimentDamBreak(0.05), true, true);
}

TEST(CudaBackend, ReciprocalPathIsNotTakenWithACoulombWallFriction)
{
    // The reciprocal multiphase kernels leave out the Coulomb wall friction's sums
    // (reciprocalPathApplies): with it selected the backend keeps the default kernels.
    bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    c.params.phase[1].wallFriction = WallFrictionModel::Coulomb;
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(leanPathApplies(p));
    gpu::CudaBackend<float> a;
    a.setReciprocal(true);
    a.setParameters(p, makeCellGrid(p));
    a.uploadParticles(c.particles);
    EXPECT_TRUE(a.lean());
    EXPECT_FALSE(a.reciprocal());
    a.sortParticles();
    a.computeInteraction();
    EXPECT_EQ(a.kernelReport().find("reciprocals"), std::string::npos);
}

// Two backends after the same steps bit for bit: derivatives, order, positions, densities
// (multiphase with the sediment state: the pore pressures and apparent viscosities as well).
void expectBitwiseSameState(gpu::CudaBackend<float>& a, gpu::CudaBackend<float>& b,
                            const Parameters<float>& p, bool sedimentState)
{
    std::vector<Real4<float>> accA, shiftA, accB, shiftB;
    a.downloadDerivatives(accA, shiftA);
    b.downloadDerivatives(accB, shiftB);
    ASSERT_EQ(accA.size(), accB.size());
    const std::array<double, 4> scale = componentScales(accB);
    ASSERT_GT(scale[3], 0.0); // drho/dt acts
    EXPECT_EQ(rowsBeyondRoundOff(accA, accB, scale, 0.0), 0u);
    ParticleSet pa, pb;
    a.downloadParticles(pa);
    b.downloadParticles(pb);
    expectSameParticles(pa, pb, 0.0);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        differ += pa.density[i] == pb.density[i] ? 0 : 1;
        if (p.multiphase && sedimentState)
        {
            differ += pa.porePressure[i] == pb.porePressure[i] &&
                              pa.apparentViscosity[i] == pb.apparentViscosity[i]
                          ? 0
                          : 1;
        }
    }
    EXPECT_EQ(differ, 0u);
}

// Session 10: the density diffusion's Taylor branch only (setTaylorDiffusion,
// SCOUR_CUDA_TAYLOR_DIFFUSION=1) on the reciprocal kernels with the walk by kind.  Where
// taylorDiffusionApplies every pair takes that branch in the reciprocal kernels too, so the
// kernels compute the same values: asserted bitwise against the reciprocal walk-by-kind kernels
// after three Symplectic steps (derivatives, positions, densities; multiphase with the swirl,
// the pore pressures and viscosities as well), and the kernel taken is the Taylor one.
void taylorIsBitwise(bench::SphericDamBreak c, bool sedimentState)
{
    if (sedimentState)
    {
        mixCellsOfDamBreak(c);
    }
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(reciprocalPathApplies(p));
    ASSERT_TRUE(taylorDiffusionApplies(p));
    ASSERT_EQ(p.diffusion, DensityDiffusionModel::Fourtakas);
    const CellGridView<float> grid = makeCellGrid(p);
    gpu::CudaBackend<float> a, b;
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        x->setWallSplit(true);
        x->setKnownKindLoops(true);
        x->setReciprocal(true);
    }
    a.setTaylorDiffusion(true);
    b.setTaylorDiffusion(false);
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        threeStepsThenEvaluate(*x, p, grid, c.particles);
    }
    EXPECT_TRUE(a.taylorDiffusion());
    EXPECT_FALSE(b.taylorDiffusion());
    EXPECT_TRUE(b.reciprocal() && b.knownKinds());
    EXPECT_NE(a.kernelReport().find("Taylor diffusion"), std::string::npos);
    EXPECT_EQ(b.kernelReport().find("Taylor diffusion"), std::string::npos);
    expectBitwiseSameState(a, b, p, sedimentState);
}

TEST(CudaBackend, TaylorDiffusionIsBitwiseTheReciprocalWalkByKind)
{
    taylorIsBitwise(bench::makeSphericDamBreak(0.05), false);
}

TEST(CudaBackend, TaylorDiffusionIsBitwiseTheReciprocalWalkByKindMultiphase)
{
    taylorIsBitwise(bench::makeSphericSedimentDamBreak(0.05), true);
}

TEST(CudaBackend, TaylorDiffusionIsNotTakenWhereItDoesNotApply)
{
    // A sound speed ten times lower: |e| of the hydrostatic term reaches beyond the series'
    // range (taylorDiffusionApplies false): the backend keeps the reciprocal kernels.
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    p.c0 /= 10;
    p.B /= 100;
    ASSERT_FALSE(taylorDiffusionApplies(p));
    gpu::CudaBackend<float> a;
    a.setWallSplit(true);
    a.setKnownKindLoops(true);
    a.setReciprocal(true);
    a.setTaylorDiffusion(true);
    a.setParameters(p, makeCellGrid(p));
    a.uploadParticles(c.particles);
    a.sortParticles();
    a.computeInteraction();
    EXPECT_TRUE(a.reciprocal());
    EXPECT_FALSE(a.taylorDiffusion());
    EXPECT_EQ(a.kernelReport().find("Taylor diffusion"), std::string::npos);
}

// Session 11: the per-particle EOS (setParticleEos, SCOUR_CUDA_PARTICLE_EOS=1; lever B of
// docs/performance.md) on the reciprocal kernels with the walk by kind, with and without the
// Taylor branch: one pass writes every particle's pressure and sound speed with the pair's
// evaluator (interaction/ParticleEquationOfState.H) and the kernels read a neighbour's from
// there.  The values are the ones the pair computes (bitwise on the host: tests/sph/
// testParticleEos.C); asserted bitwise against the per-pair kernels after three Symplectic steps
// (derivatives, positions, densities; multiphase with the swirl, the pore pressures and
// viscosities as well), the kernel taken the per-particle one, and its array in the pool (8 B a
// particle more).
void particleEosIsBitwise(bench::SphericDamBreak c, bool sedimentState, bool taylor)
{
    mixCellsOfDamBreak(c); // a swirl: every term acts (multiphase: the sediment's too)
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    ASSERT_TRUE(reciprocalPathApplies(p));
    const CellGridView<float> grid = makeCellGrid(p);
    gpu::CudaBackend<float> a, b;
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        x->setWallSplit(true);
        x->setKnownKindLoops(true);
        x->setReciprocal(true);
        x->setTaylorDiffusion(taylor);
    }
    a.setParticleEos(true);
    b.setParticleEos(false);
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        threeStepsThenEvaluate(*x, p, grid, c.particles);
    }
    EXPECT_TRUE(a.particleEos());
    EXPECT_FALSE(b.particleEos());
    EXPECT_TRUE(b.reciprocal() && b.knownKinds());
    EXPECT_EQ(a.taylorDiffusion(), taylor);
    EXPECT_NE(a.kernelReport().find("particle EOS"), std::string::npos);
    EXPECT_EQ(b.kernelReport().find("particle EOS"), std::string::npos);
    EXPECT_EQ(a.kernelReport().find("Taylor diffusion") != std::string::npos, taylor);
    // The array: n (float, float) in the pool, regions rounded up.
    EXPECT_GE(a.deviceBytes(), b.deviceBytes() + 8 * c.particles.size());
    EXPECT_LE(a.deviceBytes(), b.deviceBytes() + 8 * c.particles.size() + 4096);
    expectBitwiseSameState(a, b, p, sedimentState);
}

TEST(CudaBackend, ParticleEosIsBitwiseThePerPairEos)
{
    particleEosIsBitwise(bench::makeSphericDamBreak(0.05), false, false);
}

TEST(CudaBackend, ParticleEosIsBitwiseThePerPairEosWithTaylorDiffusion)
{
    particleEosIsBitwise(bench::makeSphericDamBreak(0.05), false, true);
}

TEST(CudaBackend, ParticleEosIsBitwiseThePerPairEosMultiphase)
{
    particleEosIsBitwise(bench::makeSphericSedimentDamBreak(0.05), true, false);
    particleEosIsBitwise(bench::makeSphericSedimentDamBreak(0.05), true, true);
}

// Session 14: the liquid split (setLiquidSplit, SCOUR_CUDA_LIQUID_SPLIT;
// LiquidOnlySearch.H): the warps whose fluid particles' search blocks hold only liquid run the
// LiquidOnly kernel, the others the full multiphase body.  The variant performs the full body's
// operations on such a particle (bitwise on the host: tests/sph/testLiquidOnlySearch.C), so
// asserted bitwise against the kernel without the split after three Symplectic steps under the
// swirl (derivatives, positions, densities, pore pressures, viscosities), with and without the
// Taylor branch; the split taken (the kernel report) and on a share of the warps that is neither
// none nor all (the water column over the bed at dp 0.05: the warps more than a support above the
// bed).
void liquidSplitIsBitwise(bool taylor)
{
    bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> grid = makeCellGrid(p);
    gpu::CudaBackend<float> a, b;
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        x->setWallSplit(true);
        x->setKnownKindLoops(true);
        x->setReciprocal(true);
        x->setTaylorDiffusion(taylor);
        x->setParticleEos(true);
    }
    a.setLiquidSplit(true);
    b.setLiquidSplit(false);
    for (gpu::CudaBackend<float>* x : {&a, &b})
    {
        threeStepsThenEvaluate(*x, p, grid, c.particles);
    }
    EXPECT_TRUE(a.liquidSplit());
    EXPECT_FALSE(b.liquidSplit());
    EXPECT_TRUE(b.particleEos());
    EXPECT_NE(a.kernelReport().find("liquid split"), std::string::npos);
    EXPECT_EQ(b.kernelReport().find("liquid split"), std::string::npos);
    const double share = a.liquidWarpShare();
    EXPECT_GT(share, 0.1);
    EXPECT_LT(share, 0.9);
    EXPECT_EQ(b.liquidWarpShare(), 0.0);
    expectBitwiseSameState(a, b, p, true);
}

TEST(CudaBackend, LiquidSplitIsBitwiseTheFullMultiphaseKernel)
{
    liquidSplitIsBitwise(false);
    liquidSplitIsBitwise(true);
}

TEST(CudaBackend, ParticleEosIsNotTakenWithoutTheReciprocalWalkByKind)
{
    // The per-particle kernels are the reciprocal walk-by-kind ones: without the walk by kind
    // (SCOUR_CUDA_WALL_SPLIT=1) the backend keeps the per-pair EOS (the reciprocal kernels).
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    gpu::CudaBackend<float> a;
    a.setWallSplit(true);
    a.setKnownKindLoops(false);
    a.setReciprocal(true);
    a.setParticleEos(true);
    a.setParameters(p, makeCellGrid(p));
    a.uploadParticles(c.particles);
    a.sortParticles();
    a.computeInteraction();
    EXPECT_TRUE(a.reciprocal());
    EXPECT_FALSE(a.particleEos());
    EXPECT_EQ(a.kernelReport().find("particle EOS"), std::string::npos);
}

// The particles whose pore pressure or apparent viscosity lie more than 1e-3 of the case's
// largest apart (the sediment's state after the steps of the swirl cases below).
std::size_t sedimentStateBeyond(const ParticleSet& pc, const ParticleSet& pg)
{
    double poreScale = 0, muScale = 0;
    for (std::size_t i = 0; i < pc.size(); ++i)
    {
        poreScale = std::max(poreScale, std::abs(pc.porePressure[i]));
        muScale = std::max(muScale, std::abs(pc.apparentViscosity[i]));
    }
    std::size_t beyond = 0;
    for (std::size_t i = 0; i < pc.size(); ++i)
    {
        beyond +=
            std::abs(pc.porePressure[i] - pg.porePressure[i]) <= 1e-3 * poreScale &&
                    std::abs(pc.apparentViscosity[i] - pg.apparentViscosity[i]) <= 1e-3 * muScale
                ? 0
                : 1;
    }
    return beyond;
}

// Session 10: which of the two lean multiphase kernels left the other under the swirl
// (ReciprocalPathAgreesWithinRoundOffMultiphaseSedimentState failed on an H100, 2026-12-14, by
// positions 2.2e-5 m apart after three steps, on both walks alike)?  Each against the CPU
// backend on that case, with the tolerances of reciprocalAgrees: on the host a one-ulp change of
// every velocity of this case moves the positions by 7.5e-9 m after the same steps, so round-off
// does not grow to them; a kernel beyond them computes something else than the host's formulas.
void multiphaseKernelAgreesWithTheCpuUnderASwirl(bool reciprocal)
{
    bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> grid = makeCellGrid(p);
    CpuBackend<float> cpu;
    gpu::CudaBackend<float> cuda;
    cpu.setWallSplit(true);
    cuda.setWallSplit(true);
    cuda.setKnownKindLoops(true);
    cuda.setReciprocal(reciprocal);
    threeStepsThenEvaluate(cpu, p, grid, c.particles);
    threeStepsThenEvaluate(cuda, p, grid, c.particles);
    EXPECT_TRUE(cuda.lean());
    EXPECT_EQ(cuda.reciprocal(), reciprocal);
    std::vector<Real4<float>> accC, shiftC, accG, shiftG;
    cpu.downloadDerivatives(accC, shiftC);
    cuda.downloadDerivatives(accG, shiftG);
    ASSERT_EQ(accC.size(), accG.size());
    EXPECT_EQ(rowsBeyondRoundOff(accG, accC, componentScales(accC), 1e-4), 0u);
    ParticleSet pc, pg;
    cpu.downloadParticles(pc);
    cuda.downloadParticles(pg);
    expectSameParticles(pc, pg, 1e-5 * c.params.dp);
    EXPECT_EQ(sedimentStateBeyond(pc, pg), 0u);
}

TEST(CudaBackend, LeanMultiphaseKernelAgreesWithTheCpuUnderASwirl)
{
    multiphaseKernelAgreesWithTheCpuUnderASwirl(false);
}

TEST(CudaBackend, ReciprocalMultiphaseKernelAgreesWithTheCpuUnderASwirl)
{
    multiphaseKernelAgreesWithTheCpuUnderASwirl(true);
}

// Session 15: the row walk by kind (setRowWalk, SCOUR_CUDA_ROW_WALK=1:
// forEachNeighbourByKindRows) against the CPU backend under the swirl, with the tolerances of
// multiphaseKernelAgreesWithTheCpuUnderASwirl: the same pairs with the same r_ij summed in
// another order (testRowWalk on the host: within 1e-5 of each output's scale), so round-off.
// At h = 1.5 dp with cells of h (the tutorials' h, where the row walk is meant to pay), single
// phase and with the bed, the bed with and without the liquid split (its two kernels have their
// own row-walk instances).
void rowWalkAgreesWithTheCpuUnderASwirl(bool sediment, bool liquidSplit)
{
    bench::SphericDamBreak c =
        sediment ? bench::makeSphericSedimentDamBreak(0.05) : bench::makeSphericDamBreak(0.05);
    c.params.coefh = 1.5;
    mixCellsOfDamBreak(c);
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> grid = makeCellGrid(p);
    CpuBackend<float> cpu;
    gpu::CudaBackend<float> cuda;
    cpu.setWallSplit(true);
    cuda.setWallSplit(true);
    cuda.setKnownKindLoops(true);
    cuda.setReciprocal(true);
    cuda.setTaylorDiffusion(true);
    cuda.setParticleEos(true);
    cuda.setLiquidSplit(liquidSplit);
    cuda.setRowWalk(true);
    threeStepsThenEvaluate(cpu, p, grid, c.particles);
    threeStepsThenEvaluate(cuda, p, grid, c.particles);
    ASSERT_TRUE(cuda.rowWalk());
    EXPECT_EQ(cuda.liquidSplit(), sediment && liquidSplit);
    EXPECT_NE(cuda.kernelReport().find(", row walk"), std::string::npos) << cuda.kernelReport();
    std::vector<Real4<float>> accC, shiftC, accG, shiftG;
    cpu.downloadDerivatives(accC, shiftC);
    cuda.downloadDerivatives(accG, shiftG);
    ASSERT_EQ(accC.size(), accG.size());
    EXPECT_EQ(rowsBeyondRoundOff(accG, accC, componentScales(accC), 1e-4), 0u);
    ParticleSet pc, pg;
    cpu.downloadParticles(pc);
    cuda.downloadParticles(pg);
    expectSameParticles(pc, pg, 1e-5 * c.params.dp);
    if (sediment)
    {
        EXPECT_EQ(sedimentStateBeyond(pc, pg), 0u);
    }
}

TEST(CudaBackend, RowWalkAgreesWithTheCpuUnderASwirl)
{
    rowWalkAgreesWithTheCpuUnderASwirl(false, false);
    rowWalkAgreesWithTheCpuUnderASwirl(true, false);
    rowWalkAgreesWithTheCpuUnderASwirl(true, true);
}

TEST(CudaBackend, ReciprocalPathAgreesWithTheCpuWithinRoundOff)
{
    // Against the CPU backend (IEEE divisions) within the CPU-GPU tolerances of the IEEE
    // kernels (expectSameDerivatives: 2e-4 of max |a|), after a step of motion, as the
    // fast-division experiment is held (SmallFastDivisionAgreesWithTheCpuWithinRoundOff).
    Pair<float> pair = makePair<float>(0.05);
    auto& cuda = dynamic_cast<gpu::CudaBackend<float>&>(*pair.cuda);
    cuda.setReciprocal(true);
    EXPECT_TRUE(cuda.reciprocal());
    expectSameDerivativesAfterAStep(pair);
    cuda.setReciprocal(false);
    EXPECT_FALSE(cuda.reciprocal());
}

} // namespace
