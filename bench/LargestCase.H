#pragma once
// damBreakBench -largest (issue 7: "show the largest case that runs"): the finest resolution of
// the SPHERIC #2 dam break (SphericDamBreak.H) whose predicted memory fits a budget on the card
// and on the host.  Host code only (the tests check it on the CPU): the prediction is
//   device bytes = bytesPerParticle N(dp) + bytesPerCell C(dp),
// with N the lattice count of the case (sphericDamBreakParticleCount) and C the cells of its
// grid (makeCellGrid), both counted without building anything; the two coefficients come from a
// small run on the card (its peak device memory less its cell tables, over its particles).  The
// per-cell term matters because the tank is mostly air: C/N grows from 0.47 at dp = 0.006 m to
// 0.56 at dp = 0.0011 m (the walls, a growing share of the coarse cases, scale as dp^-2).

#include "SphericDamBreak.H"
#include "core/FinaliseParameters.H"
#include "neighbours/CellGrid.H"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace scour::sph::bench
{

// The cells of the dam break's grid at dp (as the engine makes it, in float).
inline std::uint32_t sphericDamBreakCells(double dp, CellSizeMode cellMode = CellSizeMode::H)
{
    Parameters<float> p = convertParameters<float>(sphericDamBreakParameters(dp, cellMode));
    finaliseParameters(p);
    return makeCellGrid(p).numCells;
}

struct LargestCaseBudget
{
    double bytesPerParticle = 0; // device, measured
    double bytesPerCell = 0;     // device, measured
    double deviceBytes = 0;      // what the card may hold (a fraction of its free memory)
    double hostBytesPerParticle = 0;
    double hostBytes = 0; // what the host may hold (a fraction of its available memory)
};

struct LargestCaseChoice
{
    double dp = 0; // 0: none fits
    std::size_t particles = 0;
    std::uint32_t cells = 0;
    double deviceBytes = 0; // predicted
    double hostBytes = 0;   // predicted
};

// From dpCoarsest down in steps of dpStep: the last dp before the first whose predicted device
// or host bytes exceed the budget (or dpFinest).  Each step counts the lattice and the grid
// only (a few milliseconds at the finest resolutions).
inline LargestCaseChoice largestSphericDamBreak(const LargestCaseBudget& b, bool sediment,
                                                CellSizeMode cellMode = CellSizeMode::H,
                                                double dpCoarsest = 0.006, double dpFinest = 0.0008,
                                                double dpStep = 1e-5)
{
    LargestCaseChoice best;
    for (int k = 0;; ++k)
    {
        // Rounded to the step (0.00106, not 0.0010599999): the dp printed is the dp run.
        const double dp = double(std::llround((dpCoarsest - k * dpStep) / dpStep)) * dpStep;
        if (dp < dpFinest)
        {
            break;
        }
        LargestCaseChoice c;
        c.dp = dp;
        c.particles = sphericDamBreakParticleCount(dp, sediment);
        c.cells = sphericDamBreakCells(dp, cellMode);
        c.deviceBytes = b.bytesPerParticle * double(c.particles) + b.bytesPerCell * double(c.cells);
        c.hostBytes = b.hostBytesPerParticle * double(c.particles);
        if (c.deviceBytes > b.deviceBytes || c.hostBytes > b.hostBytes)
        {
            break;
        }
        best = c;
    }
    return best;
}

} // namespace scour::sph::bench
