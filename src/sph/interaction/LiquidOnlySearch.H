#pragma once
// The liquid-only search blocks of a multiphase run (neighbour search only, no physics): where no
// cell of a particle's search block holds a fluid particle of another phase than the liquid
// (p.liquidPhase: the pore water of a saturated bed), every pair of the particle is a liquid or a
// liquid-wall pair, and computeInteraction's LiquidOnly variant gives its sums without the
// sediment's terms (ComputeInteraction.H).  In the erodible dam breaks most of the water lies
// more than a support above the bed: on the SPHERIC #2 tank with a 0.1 m bed at dp 0.02, 60.8% of
// the GPU's warps of 32 particles meet no sediment in their cells, and the model of the kernel's
// instructions gives -14% for the bed's interaction (docs/performance.md, sessions 13 and 14).
//
// The backends flag each cell that holds a non-liquid fluid particle (nonLiquidCell, one byte a
// cell, written with the cell table) and test a particle's block with the cells of
// forEachSearchCell, periodic axes wrapped the same way.

#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/ParticleType.H"
#include "neighbours/CellGrid.H"
#include "neighbours/NeighbourIteration.H"

#include <cstdint>

namespace scour::sph
{

// A fluid particle of another phase than the liquid (the cells that hold one are flagged).
SPH_HD bool nonLiquidFluid(std::uint32_t type, int liquidPhase)
{
    return isFluid(type) && phaseIndex(type) != std::uint32_t(liquidPhase);
}

// Whether no cell of the search block of the cell `key` is flagged in nonLiquidCell.
template <class Real>
SPH_HD bool searchBlockHoldsOnlyLiquid(std::uint32_t key, const CellGridView<Real>& g,
                                       const std::uint8_t* nonLiquidCell)
{
    int cx, cy, cz;
    cellCoordinates(key, g, cx, cy, cz);
    // The walk stops (returns false) at the first flagged cell.
    return forEachSearchCell(
        cx, cy, cz, g, [&](std::uint32_t cell, int, int, int) { return nonLiquidCell[cell] == 0; });
}

} // namespace scour::sph
