#pragma once
// The SPHERIC #2 tank (bench/SphericDamBreak.H) sorted by the CPU backend, as the host arrays and
// the views that computeInteraction reads, for the tests that evaluate it particle by particle on
// the host (testReciprocalPath, testParticleEos, testLiquidOnlySearch): the sorted particles'
// cell keys and offsets, the cell table (and the wall split's fluid ends), and arbitrary sediment
// viscosities and pore pressures so that the sediment's terms act.

#include "MixedCellDamBreak.H"
#include "SphericDamBreak.H"
#include "backends/cpu/CpuBackend.H"
#include "core/FinaliseParameters.H"
#include "core/ParticleView.H"
#include "interaction/ParticleEquationOfState.H"
#include "neighbours/CellGrid.H"

#include <array>
#include <vector>

namespace scour::sph
{

struct SortedHostTank
{
    CellGridView<float> g;
    std::vector<std::uint32_t> key, type, begin, end, fluidEnd;
    std::vector<Real4<float>> relPosMass, velRho, acc, sediment, shiftDivr;
    std::vector<float> viscDt, viscosity, porePressure;
    std::vector<SymTensor<float>> strain, stress;
    std::vector<Real2<float>> pressureSound;
    std::vector<Vec3<double>> position;
    ParticleView<float> v;

    // The sediment's apparent viscosities spread over 0.1-50 Pa s (times sedimentMuScale: the
    // sensitivity checks), the water's 1e-3, a hydrostatic pore pressure; wallDensities: the
    // walls' densities set apart (1000 + 3 (i % 5) kg/m^3).
    SortedHostTank(const bench::SphericDamBreak& c, const Parameters<float>& p,
                   const CellGridView<float>& grid, float sedimentMuScale = 1,
                   bool wallDensities = false)
        : g(grid)
    {
        CpuBackend<float> backend;
        backend.setParameters(p, grid);
        backend.uploadParticles(c.particles);
        backend.sortParticles();
        ParticleSet ps;
        backend.downloadParticles(ps);
        const auto n = unsigned(ps.size());
        type = ps.type;
        position = ps.position;
        key.resize(n);
        begin.assign(g.numCells, 0);
        end.assign(g.numCells, 0);
        fluidEnd.assign(g.numCells, 0);
        relPosMass.resize(n);
        velRho.resize(n);
        acc.resize(n);
        sediment.resize(n);
        shiftDivr.resize(n);
        viscDt.resize(n);
        viscosity.resize(n);
        porePressure.resize(n);
        strain.resize(n);
        stress.assign(n, zeroSymTensor<float>());
        pressureSound.resize(n);
        for (unsigned i = 0; i < n; ++i)
        {
            Vec3<float> offset;
            key[i] = splitPosition(ps.position[i], g, offset);
            relPosMass[i] = {offset.x, offset.y, offset.z, float(ps.mass[i])};
            const float rho = wallDensities && !isFluid(type[i]) ? 1000.0f + 3.0f * float(i % 5)
                                                                 : float(ps.density[i]);
            velRho[i] = {float(ps.velocity[i].x), float(ps.velocity[i].y), float(ps.velocity[i].z),
                         rho};
            viscosity[i] =
                sedimentParticle(i) ? sedimentMuScale * (0.1f + 8.3f * float(i % 7)) : 1e-3f;
            porePressure[i] = 9810.0f * float(0.65 - ps.position[i].z);
        }
        for (unsigned i = 0; i < n; ++i)
        {
            markCellRange(i, key.data(), n, g.numCells, begin.data(), end.data());
            markFluidEnd(i, key.data(), type.data(), n, g.numCells, fluidEnd.data());
        }
        g.cellBegin = begin.data();
        g.cellEnd = end.data();
        const bool multiphase = p.multiphase != 0;
        v.n = n;
        v.relPosMass = relPosMass.data();
        v.velRho = velRho.data();
        v.type = type.data();
        v.cellKey = key.data();
        v.accDrho = acc.data();
        v.viscDt = viscDt.data();
        v.shiftDivr = p.shifting != ShiftingModel::None ? shiftDivr.data() : nullptr;
        v.stress = stress.data();
        v.strain = strain.data();
        v.viscosity = multiphase ? viscosity.data() : nullptr;
        v.porePressure = multiphase ? porePressure.data() : nullptr;
        v.sediment = multiphase ? sediment.data() : nullptr;
        v.pressureSound = pressureSound.data();
    }

    // The tank over its bed at dp with the swirl (MixedCellDamBreak.H), cells of `cell`.
    static bench::SphericDamBreak swirledSedimentTank(double dp,
                                                      CellSizeMode cell = CellSizeMode::H)
    {
        bench::SphericDamBreak c = bench::makeSphericSedimentDamBreak(dp, cell);
        mixCellsOfDamBreak(c);
        return c;
    }
    // Its parameters in float, finalised; coefh > 0: h = coefh dp instead of the case's.
    static Parameters<float> finalisedParameters(bench::SphericDamBreak c, double coefh = 0)
    {
        if (coefh > 0)
        {
            c.params.coefh = coefh;
        }
        Parameters<float> q = convertParameters<float>(c.params);
        finaliseParameters(q);
        return q;
    }
    // Every particle's pressure and sound speed (multiphase, lean) for the per-particle EOS.
    void fillParticleEos(const Parameters<float>& p)
    {
        for (unsigned i = 0; i < v.n; ++i)
        {
            computeParticleEos<true, true>(i, v, p);
        }
    }

    // The views point into this object's arrays.
    SortedHostTank(const SortedHostTank&) = delete;
    SortedHostTank& operator=(const SortedHostTank&) = delete;

    // The benchmark's sediment is its phase 1.
    bool sedimentParticle(unsigned i) const { return isFluid(type[i]) && phaseIndex(type[i]) == 1; }

    // Particle i's outputs of the last evaluation: accDrho (4), viscDt, and multiphase the strain
    // rate (6) and the sediment sums (4) (zeros single phase).
    std::array<float, 15> row(unsigned i) const
    {
        if (v.sediment == nullptr)
        {
            return {acc[i].x, acc[i].y, acc[i].z, acc[i].w, viscDt[i], 0, 0, 0,
                    0,        0,        0,        0,        0,         0, 0};
        }
        const SymTensor<float>& s = strain[i];
        return {acc[i].x, acc[i].y,      acc[i].z,      acc[i].w,      viscDt[i],
                s.xx,     s.yy,          s.zz,          s.xy,          s.xz,
                s.yz,     sediment[i].x, sediment[i].y, sediment[i].z, sediment[i].w};
    }
};

} // namespace scour::sph
