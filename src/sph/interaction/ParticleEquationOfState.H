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

// Multiphase and Lean as computeInteraction's, and the same calls as its pair: the single phase
// the sphDict EOS (TaitEquationOfState::pressure, soundSpeed); the general multiphase path the
// phase's; the lean multiphase path (two phases, both gamma = 7: leanMultiphaseApplies) the
// gamma = 7 branches on their own with the constants of phase 0 or 1 by "phase index != 0" and
// 1 / rho0 formed as there.  The same expressions matter beyond the values on the GPU, where nvcc
// contracts a multiply and an add into an FMA within a basic block: the lean pair's
// x^7 - 1 is one FMA (no branch on gamma around it), the single-phase pair's a multiply and an
// add (pressure's branch on gamma7 between them); each call here has the shape of its pair's
// (read off the SASS, docs/performance.md, session 11).  The sound speed is written also where the
// pair does not use it (no artificial viscosity).
template <bool Multiphase, bool Lean = false, class Real>
SPH_HD void computeParticleEos(unsigned i, const ParticleView<Real>& v, const Parameters<Real>& p)
{
    const Real rho = v.velRho[i].w;
    if constexpr (Multiphase && Lean)
    {
        const bool second = phaseIndex(v.type[i]) != 0;
        const PhaseParameters<Real>& ph = second ? p.phase[1] : p.phase[0];
        const Real invRho0 = Real(1) / ph.rho0;
        v.pressureSound[i] =
            Real2<Real>{TaitEquationOfState<Real>::pressureGamma7(ph.B, invRho0, rho),
                        TaitEquationOfState<Real>::soundSpeedGamma7(ph.c0, invRho0, rho)};
    }
    else
    {
        const TaitEquationOfState<Real> eos =
            Multiphase ? TaitEquationOfState<Real>(p.phase[phaseIndex(v.type[i])])
                       : TaitEquationOfState<Real>(p);
        v.pressureSound[i] = Real2<Real>{eos.pressure(rho), eos.soundSpeed(rho)};
    }
}

} // namespace scour::sph
