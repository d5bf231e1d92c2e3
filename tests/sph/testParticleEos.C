// The per-particle EOS (issue 7, session 11, lever B; interaction/ParticleEquationOfState.H):
// computeParticleEos writes every particle's Tait pressure and sound speed once, and
// computeInteraction with ParticleEos = true reads a neighbour's there instead of evaluating the
// EOS at every pair.  The densities do not change during an evaluation and the pass calls the
// pair's evaluator, so every output must be the per-pair path's bit for bit, on every path that
// reads a neighbour's EOS: the single-phase lean path with and without the reciprocals (the CPU
// backend's and the CUDA backend's default), with the Taylor diffusion, the general path (gamma
// != 7: the pow branch), the lean and the general multiphase paths (each phase its own
// constants, the walls phase 0's), and with mDBC walls (their densities set apart from the
// fluid's).  Asserted on the SPHERIC #2 dam break at dp = 0.05 m (bench/SphericDamBreak.H) with
// a swirl (MixedCellDamBreak.H), single phase and over the saturated bed; and, so that the
// equality is known to come from the array, a change of one ulp of the pressures in it moves the
// outputs.  The values themselves: Tait's P = B ((rho / rho0)^gamma - 1) and c = c0 (rho /
// rho0)^((gamma - 1) / 2), against the formula in double.

#include "MixedCellDamBreak.H"
#include "SortedHostTank.H"
#include "SphericDamBreak.H"
#include "core/FinaliseParameters.H"
#include "interaction/ComputeInteraction.H"
#include "interaction/ParticleEquationOfState.H"
#include "neighbours/CellGrid.H"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

namespace
{

using namespace scour::sph;

// The outputs of one evaluation over every particle, flattened: accDrho (4), viscDt, and
// multiphase the strain rate (6) and the sediment sums (4).
using Row = std::array<float, 15>;

struct Options
{
    bool particleEos = false;
    bool wallDensities = false; // walls' densities set apart (1000 + 3 (i % 5) kg/m^3)
    int pressureUlps = 0;       // the array's pressures moved by this many ulps (sensitivity)
};

// The dam break sorted by the CPU backend, then (with the per-particle EOS) computeParticleEos
// over every particle and computeInteraction<Multiphase, Lean, cell-only walk, Reciprocal,
// Taylor, ParticleEos> for every particle on the host.
template <bool Multiphase, bool Lean, bool Reciprocal, bool Taylor>
std::vector<Row> evaluate(const bench::SphericDamBreak& c, const Parameters<float>& p,
                          const CellGridView<float>& grid, const Options& o)
{
    SortedHostTank t(c, p, grid, 1, o.wallDensities);
    const unsigned n = t.v.n;
    if (o.particleEos)
    {
        for (unsigned i = 0; i < n; ++i)
        {
            computeParticleEos<Multiphase, Lean>(i, t.v, p);
            for (int k = 0; k < o.pressureUlps; ++k)
            {
                t.pressureSound[i].x = std::nextafter(t.pressureSound[i].x, 1e30f);
            }
        }
        for (unsigned i = 0; i < n; ++i)
        {
            computeInteraction<Multiphase, Lean, false, Reciprocal, Taylor, true>(i, t.v, t.g, p);
        }
    }
    else
    {
        for (unsigned i = 0; i < n; ++i)
        {
            computeInteraction<Multiphase, Lean, false, Reciprocal, Taylor, false>(i, t.v, t.g, p);
        }
    }
    std::vector<Row> rows(n);
    for (unsigned i = 0; i < n; ++i)
    {
        rows[i] = t.row(i);
    }
    return rows;
}

// Rows where some output differs in its bits (so -0 and +0 differ, and NaN would be seen).
std::size_t rowsNotBitwise(const std::vector<Row>& a, const std::vector<Row>& b)
{
    EXPECT_EQ(a.size(), b.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    {
        differ += std::memcmp(a[i].data(), b[i].data(), sizeof(Row)) == 0 ? 0 : 1;
    }
    return differ;
}

// The per-particle path against the per-pair path on one configuration: bitwise equal, and the
// array seen (its pressures one ulp higher move some outputs).
template <bool Multiphase, bool Lean, bool Reciprocal, bool Taylor>
void expectBitwise(const bench::SphericDamBreak& c, const Parameters<float>& p,
                   bool wallDensities = false)
{
    const CellGridView<float> grid = makeCellGrid(p);
    Options perPair, perParticle, moved;
    perPair.wallDensities = perParticle.wallDensities = moved.wallDensities = wallDensities;
    perParticle.particleEos = moved.particleEos = true;
    moved.pressureUlps = 1;
    const std::vector<Row> a = evaluate<Multiphase, Lean, Reciprocal, Taylor>(c, p, grid, perPair);
    const std::vector<Row> b =
        evaluate<Multiphase, Lean, Reciprocal, Taylor>(c, p, grid, perParticle);
    ASSERT_GT(a.size(), 20000u);
    EXPECT_EQ(rowsNotBitwise(a, b), 0u);
    const std::vector<Row> m = evaluate<Multiphase, Lean, Reciprocal, Taylor>(c, p, grid, moved);
    EXPECT_GT(rowsNotBitwise(a, m), a.size() / 10); // the pair does read the array
}

Parameters<float> finalised(const bench::SphericDamBreak& c)
{
    Parameters<float> p = convertParameters<float>(c.params);
    finaliseParameters(p);
    return p;
}

TEST(ParticleEos, IsBitwiseThePerPairEosSinglePhase)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    mixCellsOfDamBreak(c);
    const Parameters<float> p = finalised(c);
    ASSERT_TRUE(leanInteractionApplies(p));
    ASSERT_TRUE(taylorDiffusionApplies(p));
    ASSERT_EQ(p.gamma, 7.0f);
    // The CUDA backend's default (lean, reciprocals), with the Taylor branch, the CPU backend's
    // (lean, IEEE).
    expectBitwise<false, true, true, false>(c, p);
    expectBitwise<false, true, true, true>(c, p);
    expectBitwise<false, true, false, false>(c, p);
}

TEST(ParticleEos, IsBitwiseThePerPairEosOnTheGeneralPathAndWithMdbc)
{
    bench::SphericDamBreak c = bench::makeSphericDamBreak(0.05);
    mixCellsOfDamBreak(c);
    Parameters<float> p = finalised(c);
    // gamma != 7: the pow branches of the EOS, once a particle instead of at every pair.
    Parameters<float> pow = p;
    pow.gamma = 6.5f;
    expectBitwise<false, false, false, false>(c, pow);
    // mDBC: the walls' densities (computeMdbcDensity's, here set apart) give their pressures; the
    // walls' own interaction is empty.
    Parameters<float> mdbc = p;
    mdbc.boundary = BoundaryModel::Mdbc;
    expectBitwise<false, true, false, false>(c, mdbc, true);
    expectBitwise<false, true, true, false>(c, mdbc, true);
    // Laminar + SPS (the general path; the sound speed is not read there).
    Parameters<float> sps = p;
    sps.viscosity = ViscosityModel::LaminarSps;
    expectBitwise<false, false, false, false>(c, sps, true);
}

TEST(ParticleEos, IsBitwiseThePerPairEosMultiphase)
{
    bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    mixCellsOfDamBreak(c);
    const Parameters<float> p = finalised(c);
    ASSERT_TRUE(leanMultiphaseApplies(p));
    ASSERT_EQ(p.numPhases, 2);
    // The two phases' EOS differ (else a wrong phase's constants would go unseen).
    ASSERT_TRUE(p.phase[0].rho0 != p.phase[1].rho0 || p.phase[0].B != p.phase[1].B);
    expectBitwise<true, true, true, false>(c, p); // SCOUR_CUDA_RECIPROCAL=1's multiphase kernel
    expectBitwise<true, true, true, true>(c, p);
    expectBitwise<true, true, false, false>(c, p, true); // the CPU backend's lean multiphase
    expectBitwise<true, false, false, false>(c, p);      // the general multiphase path
    Parameters<float> pow = p;
    pow.phase[1].gamma = 6.5f; // not lean: the general path's pow
    expectBitwise<true, false, false, false>(c, pow, true);
}

TEST(ParticleEos, IsTheTaitEquationOfState)
{
    const bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(0.05);
    const Parameters<float> p = finalised(c);
    const std::array<std::uint32_t, 3> types{fluidCode(0), fluidCode(1), kindFixedBoundary};
    for (const float gamma : {7.0f, 6.5f})
    {
        Parameters<float> q = p;
        q.phase[0].gamma = q.phase[1].gamma = gamma;
        for (const std::uint32_t t : types)
        {
            for (const float rho : {990.0f, 1000.0f, 1012.5f, 1650.0f, 1700.0f})
            {
                Real4<float> velRho{0, 0, 0, rho};
                std::uint32_t type = t;
                Real2<float> out{0, 0};
                ParticleView<float> v;
                v.n = 1;
                v.velRho = &velRho;
                v.type = &type;
                v.pressureSound = &out;
                computeParticleEos<true, false>(0, v, q);
                if (gamma == 7.0f)
                {
                    // The lean multiphase path's own expressions (the gamma = 7 branches on
                    // their own): on the host, the same values.
                    Real2<float> lean{0, 0};
                    v.pressureSound = &lean;
                    computeParticleEos<true, true>(0, v, q);
                    EXPECT_EQ(lean.x, out.x);
                    EXPECT_EQ(lean.y, out.y);
                }
                // Walls: phase 0's constants.
                const PhaseParameters<float>& ph = q.phase[isFluid(t) ? phaseIndex(t) : 0];
                const double x = double(rho) / double(ph.rho0);
                const double P = double(ph.B) * (std::pow(x, double(gamma)) - 1);
                const double cs = double(ph.c0) * std::pow(x, 0.5 * (double(gamma) - 1));
                // float round-off: a few ulps of B x^gamma (B x^gamma - B cancels near rho0).
                EXPECT_NEAR(out.x, P, 1e-5 * double(ph.B) * std::pow(x, double(gamma)))
                    << gamma << " " << t << " " << rho;
                EXPECT_NEAR(out.y, cs, 1e-5 * cs) << gamma << " " << t << " " << rho;
            }
        }
    }
}

} // namespace
