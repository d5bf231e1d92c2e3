#pragma once
// Periodic boundaries along any axis: a particle leaving through one side re-enters through the
// opposite one, and the neighbour search wraps the cell index (neighbours/NeighbourIteration.H)
// so that pairs across the periodic boundary see each other at their nearest-image distance.
// The cells tile a periodic length exactly (neighbours/CellGrid.C), and positions are cell +
// offset (core/ParticleView.H), so the wrap is that of the cell index alone: the sort re-bins a
// particle that left its cell into cell (k mod n) with the same offset (CellGrid.H:
// splitAlongOnce); no coordinate of the size of the domain is ever rounded to Real.

#include "core/HostDevice.H"

namespace scour::sph
{

// Cell k of an axis of n cells, periodic: k mod n in [0, n) for any k.
SPH_HD int wrapCellIndex(long long k, int n)
{
    const long long m = (long long)n;
    return int(((k % m) + m) % m);
}

} // namespace scour::sph
