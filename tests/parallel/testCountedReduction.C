// The two backend phases the parallel runs add, on the backend SCOUR_TEST_BACKEND: "cpu" here
// (label unit), "cuda" in testCountedReductionCuda (label cuda, a GPU machine; no MPI needed).
// Backend::reduceCounted (src/parallel: a rank's time step maxima over the particles it owns, not
// its ghosts): the marks are by particle id, and the sort has moved the particles away from their
// upload order, so a mask read by array index fails the single-particle checks.
// Backend::restrictToCells (the overlap of the interior with the exchange): the interaction and
// the integration done in two parts, a set of cells and then the others, give bitwise what one
// pass over all particles gives, and a part leaves the other cells' particles untouched.
#include "../sph/SedimentTestCase.H"
#include "../sph/SphTestCases.H"

#include "backends/BackendFactory.H"
#include "core/FinaliseParameters.H"
#include "neighbours/CellGrid.H"
#include "physics/TaitEquationOfState.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

using namespace scour::sph;
using namespace scour::sph::test;

namespace
{

// The dam break of SphTestCases with deterministic random velocities and densities (distinct
// speeds and sound speeds, so that each maximum belongs to one particle), after one force
// evaluation.
struct Evaluated
{
    Parameters<float> p;
    ParticleSet particles;
    std::unique_ptr<Backend<float>> backend;
};

// The dam break of SphTestCases with deterministic random velocities and densities, uploaded
// and sorted (no force evaluation yet).
Evaluated evaluated(bool evaluate = true)
{
    Case c = damBreak(0.1, 0.01, 0.5, BoundaryModel::Dbc);
    std::uint64_t s = 2026;
    const auto next = [&]
    {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return double(s >> 11) / double(1ull << 52) - 1.0; // [-1, 1)
    };
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        c.particles.id[i] = std::uint32_t(i);
        if (isFluid(c.particles.type[i]))
        {
            c.particles.velocity[i] = {0.2 * next(), 0.0, 0.2 * next()};
            c.particles.density[i] *= 1 + 0.003 * next();
        }
    }
    Evaluated e;
    e.p = convertParameters<float>(c.params);
    finaliseParameters(e.p);
    e.particles = c.particles;
    e.backend = makeBackend<float>(testBackend());
    e.backend->setParameters(e.p, makeCellGrid(e.p));
    e.backend->uploadParticles(c.particles);
    e.backend->sortParticles();
    if (evaluate)
    {
        e.backend->computeInteraction();
    }
    return e;
}

void expectEqual(const StepReductions<float>& a, const StepReductions<float>& b, const char* what)
{
    EXPECT_EQ(a.maxAcceleration, b.maxAcceleration) << what;
    EXPECT_EQ(a.maxSoundSpeed, b.maxSoundSpeed) << what;
    EXPECT_EQ(a.maxViscousTerm, b.maxViscousTerm) << what;
    EXPECT_EQ(a.maxSpeed, b.maxSpeed) << what;
    EXPECT_EQ(a.maxViscosity, b.maxViscosity) << what;
}

// A selection of cells (one flag a cell): the columns of cells whose x index has the parity
// given (0: the even columns, 1: the odd ones).
std::vector<std::uint8_t> columnsOfCells(const CellGridView<float>& g, int parity)
{
    std::vector<std::uint8_t> cells(g.numCells, 0);
    for (std::uint32_t key = 0; key < g.numCells; ++key)
    {
        int cx = 0, cy = 0, cz = 0;
        cellCoordinates(key, g, cx, cy, cz);
        cells[key] = cx % 2 == parity ? 1 : 0;
    }
    return cells;
}

} // namespace

TEST(CountedReduction, AllNoneHalvesAndSingleParticles)
{
    const Evaluated e = evaluated();
    const ParticleSet& ps = e.particles;
    const std::size_t n = ps.size();
    const StepReductions<float> all = e.backend->reduce();
    ASSERT_GT(all.maxSpeed, 0.0f);
    ASSERT_GT(all.maxAcceleration, 0.0f);

    // Every id marked: reduce() itself (the same terms; max does not depend on the order).
    expectEqual(e.backend->reduceCounted(std::vector<std::uint8_t>(n, 1)), all, "all marked");
    // None marked, or no marks at all (ids beyond the marks are not counted): zeros.
    expectEqual(e.backend->reduceCounted(std::vector<std::uint8_t>(n, 0)), StepReductions<float>{},
                "none marked");
    expectEqual(e.backend->reduceCounted({}), StepReductions<float>{}, "no marks");

    // Even and odd ids: the maxima of the two halves combine to the whole, exactly.
    std::vector<std::uint8_t> even(n, 0), odd(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        (i % 2 == 0 ? even : odd)[i] = 1;
    }
    const StepReductions<float> re = e.backend->reduceCounted(even);
    const StepReductions<float> ro = e.backend->reduceCounted(odd);
    expectEqual(combineReductions(re, ro), all, "even + odd");
    // The mask matters: the half without the fastest particle is strictly slower.
    EXPECT_LT(std::fmin(re.maxSpeed, ro.maxSpeed), all.maxSpeed);

    // One fluid particle marked (with the marks ending at its id): its own speed and sound
    // speed, from its uploaded state.  Tolerance 1e-6 relative: the backend's float sum of
    // squares may be fused (FMA) on the GPU, about 1 ulp of float (6e-8) per operation.
    std::vector<std::size_t> fluid;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (isFluid(ps.type[i]))
        {
            fluid.push_back(i);
        }
    }
    ASSERT_GE(fluid.size(), 5u);
    int checked = 0;
    for (std::size_t j = 0; j < 5; ++j)
    {
        const std::size_t k = fluid[j * (fluid.size() - 1) / 4];
        std::vector<std::uint8_t> one(k + 1, 0);
        one[k] = 1;
        const StepReductions<float> r = e.backend->reduceCounted(one);
        const Vec3<double>& u = ps.velocity[k];
        const double speed = std::sqrt(double(float(u.x)) * double(float(u.x)) +
                                       double(float(u.z)) * double(float(u.z)));
        const TaitEquationOfState<float> eos(e.p.phase[phaseIndex(ps.type[k])]);
        const double c = double(eos.soundSpeed(float(ps.density[k])));
        EXPECT_NEAR(double(r.maxSpeed), speed, 1e-6 * speed) << "particle " << k;
        EXPECT_NEAR(double(r.maxSoundSpeed), c, 1e-6 * c) << "particle " << k;
        EXPECT_LE(r.maxAcceleration, all.maxAcceleration);
        ++checked;
    }
    EXPECT_EQ(checked, 5);
}

// One pass (a) against two (b): the even columns of cells, then the odd ones; for
// computeInteraction, then for Symplectic's predictor.  Bitwise: each particle's outputs depend
// only on the sorted arrays, not on which particles a pass covers.
TEST(RestrictToCells, TwoPartsGiveBitwiseTheSinglePass)
{
    const Evaluated a = evaluated(false);
    const Evaluated b = evaluated(false);
    const CellGridView<float> g = makeCellGrid(a.p);
    const std::vector<std::uint8_t> even = columnsOfCells(g, 0), odd = columnsOfCells(g, 1);
    a.backend->computeInteraction();
    std::vector<Real4<float>> accA, shiftA, accB, shiftB;
    a.backend->downloadDerivatives(accA, shiftA);

    b.backend->restrictToCells(even);
    b.backend->computeInteraction();
    b.backend->downloadDerivatives(accB, shiftB);
    // The even columns only: their particles have the single pass's derivatives, the odd ones
    // whatever the derivative storage held before (zeros on the CPU; on the GPU the same bytes
    // serve the sort as scratch), which is not what the single pass computed.
    ParticleSet sorted;
    b.backend->downloadParticles(sorted);
    ASSERT_EQ(sorted.size(), accA.size());
    std::size_t inEven = 0, untouched = 0;
    for (std::size_t i = 0; i < sorted.size(); ++i)
    {
        const bool isEven = even[cellKeyOfPosition(sorted.position[i], g)] != 0;
        inEven += isEven ? 1 : 0;
        if (isEven)
        {
            EXPECT_EQ(accA[i].z, accB[i].z) << "particle " << i << " inside the restriction";
        }
        else if (isFluid(sorted.type[i]) && accA[i].z != accB[i].z)
        {
            ++untouched;
        }
    }
    EXPECT_GT(inEven, 0u);
    EXPECT_GT(untouched, 0u) << "the restriction to the even columns evaluated the odd ones";
    b.backend->restrictToCells(odd);
    b.backend->computeInteraction();
    b.backend->restrictToCells({});
    b.backend->downloadDerivatives(accB, shiftB);
    ASSERT_EQ(accB.size(), accA.size());
    for (std::size_t i = 0; i < accA.size(); ++i)
    {
        EXPECT_EQ(accA[i].x, accB[i].x) << i;
        EXPECT_EQ(accA[i].y, accB[i].y) << i;
        EXPECT_EQ(accA[i].z, accB[i].z) << i;
        EXPECT_EQ(accA[i].w, accB[i].w) << i;
    }

    const float dt = 1e-4f;
    a.backend->integrate(IntegrationStage::SymplecticPredictor, dt, 0.0);
    b.backend->restrictToCells(odd);
    b.backend->integrate(IntegrationStage::SymplecticPredictor, dt, 0.0);
    b.backend->restrictToCells(even);
    b.backend->integrate(IntegrationStage::SymplecticPredictor, dt, 0.0);
    b.backend->restrictToCells({});
    ParticleSet pa, pb;
    a.backend->downloadParticles(pa);
    b.backend->downloadParticles(pb);
    ASSERT_EQ(pa.size(), pb.size());
    std::size_t moved = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        EXPECT_EQ(pa.id[i], pb.id[i]);
        EXPECT_EQ(pa.position[i].x, pb.position[i].x) << i;
        EXPECT_EQ(pa.position[i].z, pb.position[i].z) << i;
        EXPECT_EQ(pa.velocity[i].x, pb.velocity[i].x) << i;
        EXPECT_EQ(pa.velocity[i].z, pb.velocity[i].z) << i;
        EXPECT_EQ(pa.density[i], pb.density[i]) << i;
        moved += pa.position[i].x != sorted.position[i].x ? 1 : 0;
    }
    EXPECT_GT(moved, 0u); // the predictor moved the fluid
    // The mask has one entry a cell.
    EXPECT_THROW(b.backend->restrictToCells(std::vector<std::uint8_t>(3, 1)), std::logic_error);
}

namespace
{

// Sort, forces and a Symplectic step (predictor, sort, forces, corrector): the engine's step.
void symplecticStep(Backend<float>& b, float dt)
{
    b.sortParticles();
    b.computeInteraction();
    b.integrate(IntegrationStage::SymplecticPredictor, dt, 0.0);
    b.sortParticles();
    b.computeInteraction();
    b.integrate(IntegrationStage::SymplecticCorrector, dt, 0.0);
}

void expectSameParticles(const ParticleSet& a, const ParticleSet& b, const char* what)
{
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        ASSERT_EQ(a.id[i], b.id[i]) << what << ", row " << i;
        EXPECT_EQ(a.type[i], b.type[i]) << what << ", particle " << a.id[i];
        EXPECT_EQ(a.position[i].x, b.position[i].x) << what << ", particle " << a.id[i];
        EXPECT_EQ(a.position[i].y, b.position[i].y) << what << ", particle " << a.id[i];
        EXPECT_EQ(a.position[i].z, b.position[i].z) << what << ", particle " << a.id[i];
        EXPECT_EQ(a.velocity[i].x, b.velocity[i].x) << what << ", particle " << a.id[i];
        EXPECT_EQ(a.velocity[i].z, b.velocity[i].z) << what << ", particle " << a.id[i];
        EXPECT_EQ(a.density[i], b.density[i]) << what << ", particle " << a.id[i];
        EXPECT_EQ(a.mass[i], b.mass[i]) << what << ", particle " << a.id[i];
    }
}

} // namespace

// Backend::downloadCells, countInCells and keepCellsAndAppend (a parallel rank's exchange keeps
// its interior on the backend): after a step, the particles of the even columns of cells are
// downloaded (exactly the rows of a full download in those cells, in its order), and appended
// again to the odd columns' particles, kept.  Each cell's particles are all kept or all
// appended in their order, so the next step gives bitwise what the backend that was left alone
// gives: nothing of the kept particles went through the host, and the appended ones came back
// with the state they had.
TEST(KeepCellsAndAppend, TheExchangeZoneThroughTheHostChangesNothing)
{
    const Evaluated a = evaluated(false);
    const Evaluated b = evaluated(false);
    const float dt = 1e-4f;
    symplecticStep(*a.backend, dt);
    symplecticStep(*b.backend, dt);
    const CellGridView<float> g = makeCellGrid(a.p);
    const std::vector<std::uint8_t> even = columnsOfCells(g, 0), odd = columnsOfCells(g, 1);

    ParticleSet all, zone;
    b.backend->downloadParticles(all);
    b.backend->downloadCells(even, zone);
    ParticleSet expected, kept;
    std::vector<std::size_t> evenRows, oddRows;
    for (std::size_t i = 0; i < all.size(); ++i)
    {
        (even[cellKeyOfPosition(all.position[i], g)] != 0 ? evenRows : oddRows).push_back(i);
    }
    ASSERT_GT(evenRows.size(), 0u);
    ASSERT_GT(oddRows.size(), 0u);
    const auto rowsOf = [&](const std::vector<std::size_t>& rows)
    {
        ParticleSet s;
        s.resize(rows.size());
        for (std::size_t k = 0; k < rows.size(); ++k)
        {
            const std::size_t i = rows[k];
            s.position[k] = all.position[i];
            s.velocity[k] = all.velocity[i];
            s.density[k] = all.density[i];
            s.mass[k] = all.mass[i];
            s.type[k] = all.type[i];
            s.id[k] = all.id[i];
            s.ghostOffset[k] = all.ghostOffset[i];
        }
        return s;
    };
    expectSameParticles(zone, rowsOf(evenRows), "downloadCells against the full download");
    EXPECT_EQ(b.backend->countInCells(even), evenRows.size());
    EXPECT_EQ(b.backend->countInCells(odd), oddRows.size());

    b.backend->keepCellsAndAppend(odd, zone);
    ASSERT_EQ(b.backend->particleCount(), all.size());
    // The kept particles first, in their order, then the appended ones.
    ParticleSet after;
    b.backend->downloadParticles(after);
    std::vector<std::size_t> keptThenAppended = oddRows;
    keptThenAppended.insert(keptThenAppended.end(), evenRows.begin(), evenRows.end());
    expectSameParticles(after, rowsOf(keptThenAppended), "kept, then appended");

    // The next two steps: bitwise those of the backend left alone, and the fluid moved.
    symplecticStep(*a.backend, dt);
    symplecticStep(*b.backend, dt);
    symplecticStep(*a.backend, dt);
    symplecticStep(*b.backend, dt);
    ParticleSet pa, pb;
    a.backend->downloadParticles(pa);
    b.backend->downloadParticles(pb);
    expectSameParticles(pa, pb, "two steps after the exchange against none");
    std::vector<double> xOf(all.size() + pa.size(), 0.0);
    for (std::size_t i = 0; i < all.size(); ++i)
    {
        xOf[all.id[i]] = all.position[i].x;
    }
    std::size_t moved = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        moved += pa.position[i].x != xOf[pa.id[i]] ? 1 : 0;
    }
    EXPECT_GT(moved, 0u);

    // Keeping nothing and appending nothing empties the backend; a selection has one flag a cell.
    b.backend->keepCellsAndAppend(std::vector<std::uint8_t>(g.numCells, 0), ParticleSet{});
    EXPECT_EQ(b.backend->particleCount(), 0u);
    EXPECT_THROW(b.backend->downloadCells(std::vector<std::uint8_t>(3, 1), zone),
                 std::invalid_argument);
}

namespace
{

// One Verlet step as Simulation takes it (the lagged stress and the sediment state after the
// forces).
void verletStep(Backend<float>& b, float dt, IntegrationStage stage)
{
    b.sortParticles();
    b.computeBoundaryDensity();
    b.computeInteraction();
    b.updateSpsStress();
    b.updateSedimentState();
    b.integrate(stage, dt, 0.0);
}

} // namespace

// Backend::downloadCells gives its rows the optional state a full download gives them, bitwise:
// Verlet's previous step, the lagged stress, the pore pressure and the multiphase outputs (the
// liquid-sediment case of SedimentTestCase.H under Verlet, after three steps).
TEST(DownloadCells, TheRowsCarryTheirOptionalState)
{
    Case c = waterOverBed();
    c.params.integrator = TimeIntegrator::Verlet;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        c.particles.id[i] = std::uint32_t(i);
    }
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    const CellGridView<float> g = makeCellGrid(p);
    const std::unique_ptr<Backend<float>> b = makeBackend<float>(testBackend());
    b->setParameters(p, g);
    b->uploadParticles(c.particles);
    const float dt = 1e-4f; // below the CFL limit 0.2 h / c0 = 1.5e-4 s of the case
    verletStep(*b, dt, IntegrationStage::VerletEuler);
    verletStep(*b, dt, IntegrationStage::Verlet);
    verletStep(*b, dt, IntegrationStage::Verlet);

    ParticleSet all, zone;
    b->downloadParticles(all);
    const std::vector<std::uint8_t> even = columnsOfCells(g, 0);
    b->downloadCells(even, zone);
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < all.size(); ++i)
    {
        if (even[cellKeyOfPosition(all.position[i], g)] != 0)
        {
            rows.push_back(i);
        }
    }
    ASSERT_GT(rows.size(), 0u);
    ASSERT_EQ(zone.size(), rows.size());
    for (const std::size_t size :
         {zone.previousVelocity.size(), zone.previousDensity.size(), zone.stress.size(),
          zone.porePressure.size(), zone.skeletonPressure.size(), zone.apparentViscosity.size(),
          zone.volumeFraction.size(), zone.strainRate.size(), zone.yielded.size()})
    {
        ASSERT_EQ(size, zone.size());
    }
    std::size_t stressed = 0, pressured = 0;
    for (std::size_t k = 0; k < rows.size(); ++k)
    {
        const std::size_t i = rows[k];
        ASSERT_EQ(zone.id[k], all.id[i]) << "row " << k;
        EXPECT_EQ(zone.previousVelocity[k].x, all.previousVelocity[i].x) << zone.id[k];
        EXPECT_EQ(zone.previousVelocity[k].z, all.previousVelocity[i].z) << zone.id[k];
        EXPECT_EQ(zone.previousDensity[k], all.previousDensity[i]) << zone.id[k];
        EXPECT_EQ(zone.stress[k].xx, all.stress[i].xx) << zone.id[k];
        EXPECT_EQ(zone.stress[k].xz, all.stress[i].xz) << zone.id[k];
        EXPECT_EQ(zone.stress[k].zz, all.stress[i].zz) << zone.id[k];
        EXPECT_EQ(zone.porePressure[k], all.porePressure[i]) << zone.id[k];
        EXPECT_EQ(zone.skeletonPressure[k], all.skeletonPressure[i]) << zone.id[k];
        EXPECT_EQ(zone.apparentViscosity[k], all.apparentViscosity[i]) << zone.id[k];
        EXPECT_EQ(zone.volumeFraction[k], all.volumeFraction[i]) << zone.id[k];
        EXPECT_EQ(zone.strainRate[k], all.strainRate[i]) << zone.id[k];
        EXPECT_EQ(zone.yielded[k], all.yielded[i]) << zone.id[k];
        stressed += zone.stress[k].xz != 0 ? 1 : 0;
        pressured += zone.porePressure[k] != 0 ? 1 : 0;
    }
    // The state compared is not all zeros.
    EXPECT_GT(stressed, 0u);
    EXPECT_GT(pressured, 0u);
}
