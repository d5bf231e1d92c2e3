#pragma once
// The SPHERIC #2 dam break (bench/SphericDamBreak.H) prepared for the tests of the wall/fluid
// split of the cell ranges (tests/sph/testWallSplit.C on the CPU, tests/sph/cuda/testCudaBackend.C
// on the GPU): in the benchmark the tank's wall planes lie on cell boundaries, so that no cell
// holds both kinds and the split order equals the cell-only one (the GPU test of session 7 found
// exactly that).  Moving the grid by one lattice spacing cuts the wall planes through cells: a
// layer of walls and one of fluid share each cell along them, as in cases whose walls the cells
// do not follow.  A swirling velocity on the fluid makes the walls' drho/dt and every fluid term
// act; the particles in reverse order (walls first) make the cell-only sort, which is stable,
// put the walls of a mixed cell before its fluid.

#include "SphericDamBreak.H"

#include <cmath>
#include <cstddef>

namespace scour::sph
{

inline void mixCellsOfDamBreak(bench::SphericDamBreak& c)
{
    const double dp = c.params.dp;
    c.params.domainMin = {c.params.domainMin.x - dp, c.params.domainMin.y - dp,
                          c.params.domainMin.z - dp};
    ParticleSet& ps = c.particles;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (isFluid(ps.type[i]))
        {
            const Vec3<double>& x = ps.position[i];
            ps.velocity[i] = {0.5 * std::sin(7 * x.z), 0.3 * std::cos(5 * x.x),
                              0.4 * std::sin(6 * x.y)};
        }
    }
}

// The particles in reverse order (the dam break lists its fluid first).
inline ParticleSet wallsFirst(const ParticleSet& ps)
{
    ParticleSet r = ps;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        const std::size_t k = ps.size() - 1 - i;
        r.position[i] = ps.position[k];
        r.velocity[i] = ps.velocity[k];
        r.density[i] = ps.density[k];
        r.mass[i] = ps.mass[k];
        r.type[i] = ps.type[k];
        r.id[i] = ps.id[k];
        r.ghostOffset[i] = ps.ghostOffset[k];
    }
    return r;
}

} // namespace scour::sph
