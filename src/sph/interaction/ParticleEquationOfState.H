#pragma once
// The pressure and sound speed of each particle, once per force evaluation (issue 7, session 11,
// "lever B": docs/performance.md, "Session 11: lever B, the per-particle EOS").  The force loop
// (ComputeInteraction.H) needs P_j and c_j of every neighbour; the densities do not change during
// an evaluation, so the values a pair would compute from rho_j are those of particle j alone.
// computeParticleEos evaluates them with the evaluator the pair uses (TaitEquationOfState.H: the
// phase's constants in multiphase runs, phase 0's for the walls, whose type code carries phase 0;
// the same operations on the same values, so the same bits) into ParticleView::pressureSound,
// and computeInteraction with ParticleEos = true reads them there: one 8-byte load a pair (float)
// instead of the EOS (12 SASS instructions a fluid pair for gamma = 7 on the reciprocal lean
// kernel; the pow branches for gamma != 7 on the general paths).  Cost: 8 B a particle in float.
//
// Run over every particle of the view (not restrictToCells' subset: a neighbour outside the
// active cells is read too), after the mDBC wall densities (computeMdbcDensity), before
// computeInteraction.

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "physics/TaitEquationOfState.H"

#include <cstdint>

namespace scour::sph
{

// Multiphase and Lean as computeInteraction's: each phase its own EOS (the lean multiphase path
// holds two phases, a neighbour's selected by "phase index != 0", as the pair does); the single
// phase the sphDict EOS.  The sound speed is written also where the pair does not use it (no
// artificial viscosity).
template <bool Multiphase, bool Lean = false, class Real>
SPH_HD void computeParticleEos(unsigned i, const ParticleView<Real>& v, const Parameters<Real>& p)
{
    const Real rho = v.velRho[i].w;
    std::uint32_t phase = 0;
    if constexpr (Multiphase)
    {
        const std::uint32_t index = phaseIndex(v.type[i]);
        phase = Lean ? (index != 0 ? 1u : 0u) : index;
    }
    const TaitEquationOfState<Real> eos =
        Multiphase ? TaitEquationOfState<Real>(p.phase[phase]) : TaitEquationOfState<Real>(p);
    v.pressureSound[i] = Real2<Real>{eos.pressure(rho), eos.soundSpeed(rho)};
}

} // namespace scour::sph
