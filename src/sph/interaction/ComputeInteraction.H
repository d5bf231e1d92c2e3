#pragma once
// The force loop: one gather over the neighbours of particle i, one write per particle, no
// atomics (each pair is evaluated from both sides).  It accumulates
//   drho_i/dt = rho_i sum_j V_j u_ij . grad_i W_ij + D_i       (continuity + delta-SPH),
//   a_i = -sum_j m_j (P_i + P_j)/(rho_i rho_j) grad_i W_ij + viscous terms + g + body force
// (or P_i/rho_i^2 + P_j/rho_j^2, Parameters::pressureGradient: the (P_i + P_j) form is not
// zeroth-order consistent where the density varies, an error of about 2 g H / c0^2 relative in a
// hydrostatic column of depth H; the Monaghan form has none on a regular lattice),
// the shifting concentration gradient and the divergence of position (free surface), the strain
// rate for SPS and the viscous time-step term.  Wall particles (DBC) get drho/dt from the fluid
// only and no acceleration (Crespo et al. 2007); with mDBC their density comes from
// computeMdbcDensity instead and they get nothing here.
//
// Multiphase = true (Parameters::multiphase: several phases or a sediment phase) adds, as
// compile-time code so that the single-phase kernel keeps its registers:
// - each phase's own EOS, density diffusion between particles of the same phase only;
// - pairs with a sediment particle: the viscous term of the apparent viscosities mu_i, mu_j
//   (ApparentViscosityTerm.H: the Morris et al. 1997 operator with the pair viscosity, mu lagged
//   by one force evaluation as the SPS stress is); the artificial viscosity, when selected, stays
//   on every pair as a stabiliser, and liquid-liquid pairs keep the sphDict model;
// - the strain rate D of every fluid particle (all neighbours, walls included: no slip);
// - water-sediment pairs: the Darcy seepage force (SeepageForce.H);
// - sediment: the hydrostatic pore-pressure sweep (PorePressure.H); every fluid particle: the
//   sediment volume fraction c_v (SuspensionViscosity.H).
// updateSedimentState (below) then turns these into the yield state, viscosity and stress.

#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "kernels/ApproximateArithmetic.H"
#include "kernels/SmoothingKernel.H"
#include "kernels/WendlandC2.H"
#include "neighbours/NeighbourIteration.H"
#include "physics/ApparentViscosityTerm.H"
#include "physics/ArtificialViscosity.H"
#include "physics/BaseImpactDamping.H"
#include "physics/BodyForce.H"
#include "physics/DensityDiffusion.H"
#include "physics/DruckerPragerYield.H"
#include "physics/FreeSurfaceDetection.H"
#include "physics/LaminarViscosity.H"
#include "physics/MuIRheology.H"
#include "physics/ParticleShifting.H"
#include "physics/PorePressure.H"
#include "physics/SedimentArtificialViscosity.H"
#include "physics/SedimentRheology.H"
#include "physics/SeepageForce.H"
#include "physics/SpsTurbulence.H"
#include "physics/SuspensionViscosity.H"
#include "physics/TaitEquationOfState.H"
#include "physics/WallFriction.H"

#include <cmath>

namespace scour::sph
{

// The lean path: computeInteraction with the options of the common single-phase run fixed at
// compile time (artificial viscosity, no SPS, no shifting), so that the registers of the unused
// accumulators (SPS strain and stress, shifting gradient, laminar terms) are not held: on sm_90
// in float 83 registers instead of 108 uncapped, 40 B of spills instead of 224 at the 64-register
// cap (ptxas -v, 2026-12-13).  The same operations on the same values: the results are those of
// the general path.  Both backends take it when it applies.
template <class Real> SPH_HD bool leanInteractionApplies(const Parameters<Real>& p)
{
    return p.multiphase == 0 && p.viscosity == ViscosityModel::Artificial &&
           p.shifting == ShiftingModel::None;
}

// The lean multiphase path (Multiphase = Lean = true): the options of the erodible runs
// (artificial viscosity, no shifting; SPS is never used with phases; the Wendland kernel) fixed at
// compile time as above, and at most two phases whose Tait exponent is 7, so that a neighbour's EOS
// constants are selected between the two phases' (held once per particle) by its phase bit instead
// of indexed in the phase table at every pair: the general path reads p.phase[phase_j] with a
// per-pair index (on the GPU a divergent index into the kernel's parameter space), divides
// 1 / rho0 again at every pair and carries the pow branches of the EOS for gamma != 7.  The same
// operations on the same values: the results are those of the general multiphase path
// (tests LeanInteraction.*).
template <class Real> SPH_HD bool leanMultiphaseApplies(const Parameters<Real>& p)
{
    return p.multiphase != 0 && p.numPhases >= 1 && p.numPhases <= 2 &&
           p.kernel == KernelType::WendlandC2 && p.viscosity == ViscosityModel::Artificial &&
           p.shifting == ShiftingModel::None && p.phase[0].gamma == Real(7) &&
           (p.numPhases < 2 || p.phase[1].gamma == Real(7));
}

// Whether a backend may take the lean path of the interaction for these parameters (the
// single-phase or the multiphase one, by p.multiphase).
template <class Real> SPH_HD bool leanPathApplies(const Parameters<Real>& p)
{
    return p.multiphase != 0 ? leanMultiphaseApplies(p) : leanInteractionApplies(p);
}

// Whether the reciprocal path (computeInteraction with Reciprocal = true, below) applies: the
// lean paths, and multiphase only where no sediment phase selects a Coulomb wall friction
// (WallFriction.H), whose separate wall sums that path leaves out.
template <class Real> SPH_HD bool reciprocalPathApplies(const Parameters<Real>& p)
{
    if (!leanPathApplies(p))
    {
        return false;
    }
    for (int k = 0; p.multiphase != 0 && k < p.numPhases; ++k)
    {
        if (p.phase[k].kind == PhaseKind::Sediment &&
            p.phase[k].wallFriction != WallFrictionModel::Viscous)
        {
            return false;
        }
    }
    return true;
}

// Whether the Taylor branch of the Fourtakas hydrostatic difference is the one every pair takes
// (taylorHydrostaticHolds for the single phase, or for each phase): computeInteraction's
// TaylorDiffusion then gives the same values.  True where the model is not Fourtakas.
template <class Real> SPH_HD bool taylorDiffusionApplies(const Parameters<Real>& p)
{
    if (p.diffusion != DensityDiffusionModel::Fourtakas)
    {
        return true;
    }
    if (p.multiphase == 0)
    {
        return taylorHydrostaticHolds(p.rho0 / p.B, p.gravity, p.support);
    }
    for (int k = 0; k < p.numPhases; ++k)
    {
        if (!taylorHydrostaticHolds(p.phase[k].rho0 / p.phase[k].B, p.gravity, p.support))
        {
            return false;
        }
    }
    return true;
}

// KnownKinds = true (the CUDA backend's SCOUR_CUDA_WALL_SPLIT=2; the particles sorted by (cell,
// wall), cellFluidEnd the end of each cell's fluid, neighbours/CellGrid.H): a fluid particle
// walks each cell as two loops, its fluid [cellBegin, cellFluidEnd) and its walls
// [cellFluidEnd, cellEnd), with the neighbour's kind known at compile time (no type load or kind
// test a pair in single phase); a DBC wall walks the fluid ranges only.  The same (j, r_ij)
// sequence as the one loop over the split order (forEachNeighbourByKind), so the same sums.
//
// Reciprocal = true (the lean paths only; the CUDA backend's SCOUR_CUDA_RECIPROCAL=1, an A/B
// switch, off by default; docs/performance.md, session 8): the divisions of a pair replaced by
// multiplies with reciprocals, the same formulas otherwise.  In the lean single-phase kernel's
// SASS (sm_90, float) the five IEEE divisions of a fluid pair (Wendland gradient / (h h),
// m_j / rho_j, the pressure term, the viscous time-step term, the artificial viscosity's two)
// are 82 of its 229 instructions and its square root 12: here the Wendland constant
// -5 alpha / h^2 is computed once a particle, 1 / rho_i once a particle, and a pair takes three
// approximate reciprocals (1 / rho_j, 1 / (r^2 + eta^2) shared by the time-step term and the
// artificial viscosity, 1 / (rho_i + rho_j)) and an approximate square root
// (ApproximateArithmetic.H; IEEE on the host).  Results within round-off of the default path's
// (a few ulps a term), not bitwise.  Multiphase (session 9), the same for the sediment pairs'
// divisions (the apparent-viscosity term's pair mean and its 1 / (rho_i rho_j (r^2 + eta^2)),
// the seepage force's 1 / (rho_i rho_j): ApparentViscosityTerm.H, SeepageForce.H, from the
// pair's 1 / rho_i, 1 / rho_j and 1 / (r^2 + eta^2)), and three changes of the code only: the
// walk's bound support^2 read from the parameters (Parameters::support2, the same float: no
// register held for it), the pair's artificial-viscosity coefficient selected from three values
// formed once a particle (the same values), and the Coulomb wall friction's sums (nine
// accumulators held through the walk, the static base's second viscous term) left out, the runs
// that select it kept on the default kernels (reciprocalPathApplies).  In the lean multiphase
// kernel at the 64-register cap (sm_90, float, bench/sassBudget -regions) ptxas's spills fall
// from 270 / 276 B to 180 / 176 B, a candidate from 31 to 24 instructions, the pair's common part
// from 246 to 230 (docs/performance.md, session 9).
//
// TaylorDiffusion = true (the reciprocal lean kernels with the walk by kind, the CUDA backend's
// SCOUR_CUDA_TAYLOR_DIFFUSION=1, where taylorDiffusionApplies; docs/performance.md, session 10):
// the Fourtakas hydrostatic difference without its range test and pow branch
// (DensityDiffusion.H): the branch every pair takes where taylorDiffusionApplies, so the same
// values bit for bit; in the SASS 12 instructions a fluid pair fewer and 16 B fewer spills.
//
// ParticleEos = true (v.pressureSound written by computeParticleEos for every particle before;
// ParticleEquationOfState.H; the CPU backend always, the CUDA backend's SCOUR_CUDA_PARTICLE_EOS=1
// on the reciprocal kernels with the walk by kind; docs/performance.md, session 11): a
// neighbour's pressure and sound speed read from there instead of evaluated at every pair, the
// same evaluator on the same density, so the same values.
//
// LiquidOnly = true (the lean multiphase path with ParticleEos; the caller guarantees that no
// cell of i's search block holds a fluid particle of another phase than p.liquidPhase:
// searchBlockHoldsOnlyLiquid, LiquidOnlySearch.H; docs/performance.md, session 14): every fluid
// neighbour is of the liquid phase and i, if fluid, too, so the sediment's terms (the apparent
// viscosity, the seepage force, the pore-pressure sweep, the sediment volume) have no pair to act
// on; they are left out at compile time, with the neighbour's type load that gives its phase.  The
// same operations on the same values as LiquidOnly = false for such a particle: the same results
// (tests LiquidOnlySearch.*).
//
// RowWalk = true (KnownKinds; the CUDA backend's SCOUR_CUDA_ROW_WALK=1; docs/performance.md,
// session 15): the walk by kind with each row of cells along x one loop a kind
// (forEachNeighbourByKindRows, NeighbourIteration.H): the same pairs with the same r_ij in
// another order, so the sums within round-off of the walk by kind's (testRowWalk).
template <bool Multiphase, bool Lean = false, bool KnownKinds = false, bool Reciprocal = false,
          bool TaylorDiffusion = false, bool ParticleEos = false, bool LiquidOnly = false,
          bool RowWalk = false, class Real>
SPH_HD void computeInteraction(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g,
                               const Parameters<Real>& p,
                               const std::uint32_t* cellFluidEnd = nullptr)
{
    static_assert(!LiquidOnly || (Multiphase && Lean && ParticleEos),
                  "LiquidOnly is a variant of the lean multiphase path with the particle EOS");
    const std::uint32_t ti = v.type[i];
    const bool fluidI = isFluid(ti);
    const Real4<Real> vri = v.velRho[i];
    if (!fluidI && p.boundary == BoundaryModel::Mdbc)
    {
        v.accDrho[i] = {0, 0, 0, 0};
        if (v.shiftDivr != nullptr)
        {
            v.shiftDivr[i] = {0, 0, 0, Real(g.dimension)};
        }
        v.viscDt[i] = 0;
        if constexpr (Multiphase)
        {
            v.strain[i] = zeroSymTensor<Real>();
            v.sediment[i] = {0, 0, 0, 0};
        }
        return;
    }

    const SmoothingKernel<Real> kernel(p);
    constexpr bool fixedWendland = Multiphase && Lean;
    const std::uint32_t phaseI = Multiphase ? phaseIndex(ti) : 0u;
    const PhaseParameters<Real>& phI = p.phase[phaseI];
    const TaitEquationOfState<Real> eos =
        Multiphase ? TaitEquationOfState<Real>(phI) : TaitEquationOfState<Real>(p);
    const DensityDiffusion<Real> diffusion =
        Multiphase ? DensityDiffusion<Real>(p, phI) : DensityDiffusion<Real>(p);
    const bool sedimentI = Multiphase && !LiquidOnly && fluidI && phI.kind == PhaseKind::Sediment;
    const ArtificialViscosity<Real> artificial{p.alpha, p.h, p.eta2};
    const LaminarViscosity<Real> laminar{p.nu, p.eta2};
    const ParticleShifting<Real> shifting(p);
    const bool useDiffusion = p.diffusion != DensityDiffusionModel::None;
    const bool useArtificial = Lean || p.viscosity == ViscosityModel::Artificial;
    const bool useSps = !Lean && p.viscosity == ViscosityModel::LaminarSps;
    const bool useShifting = !Lean && p.shifting != ShiftingModel::None;
    const bool monaghanForm = p.pressureGradient == PressureGradientForm::Monaghan;
    constexpr bool reciprocal = Reciprocal && Lean;
    const bool wendland = fixedWendland || p.kernel == KernelType::WendlandC2;
    const Real wendlandFactor =
        reciprocal ? WendlandC2::gradFactor(kernel.alpha, kernel.h) : Real(0);

    const Vec3<Real> ui = vri.xyz();
    const Real rhoi = vri.w;
    const Real Pi = eos.pressure(rhoi);
    const Real ci = eos.soundSpeed(rhoi);
    const Real invRhoi = reciprocal ? Real(1) / rhoi : Real(0);
    const SymTensor<Real> taui = useSps ? v.stress[i] : zeroSymTensor<Real>();
    const Real muI = Multiphase ? v.viscosity[i] : Real(0);
    // Lean multiphase (leanMultiphaseApplies): 1 / rho0 of the two phases, once per particle;
    // the other constants a neighbour's phase selects are read from p directly.
    const Real invRho0Phase0 = Multiphase && Lean ? Real(1) / p.phase[0].rho0 : Real(0);
    const Real invRho0Phase1 =
        Multiphase && Lean && p.numPhases > 1 ? Real(1) / p.phase[1].rho0 : Real(0);

    // The lean multiphase paths (two phases at most): the pair's artificial-viscosity
    // coefficient (SedimentArtificialViscosity.H) by the neighbour's kind and phase, once a
    // particle (the same values; a select a pair instead of the phase's constants and
    // sedimentPairArtificialAlpha at every pair: ~12 SASS instructions a pair fewer).  The general
    // path, for any number of phases, picks it at the pair.
    [[maybe_unused]] Real alphaWithPhase0 = 0, alphaWithPhase1 = 0, alphaWithWall = 0;
    if constexpr (Multiphase && Lean)
    {
        const auto withPhase = [&](const PhaseParameters<Real>& phJ)
        {
            return sedimentPairArtificialAlpha(p.alpha, sedimentI, phI.artificialAlpha,
                                               phJ.kind == PhaseKind::Sediment,
                                               phJ.artificialAlpha);
        };
        alphaWithPhase0 = withPhase(p.phase[0]);
        alphaWithPhase1 = withPhase(p.phase[1]);
        alphaWithWall = sedimentI ? phI.wallArtificialAlpha : p.alpha;
    }

    Vec3<Real> acc{0, 0, 0};
    Real continuity = 0; // sum_j V_j u_ij . grad_i W_ij
    Real diffusionSum = 0;
    Vec3<Real> gradC{0, 0, 0};
    Real divr = 0;
    Real viscMax = 0;
    SymTensor<Real> strain = zeroSymTensor<Real>();
    // Multiphase sums: c_v (sediment and all fluid kernel volumes) and the pore-pressure sweep,
    // both starting with particle i itself (W(0)).
    const Real selfVolumeKernel = Multiphase ? v.relPosMass[i].w / rhoi * kernel.value(Real(0)) : 0;
    Real fluidVolume = selfVolumeKernel;
    Real sedimentVolume = sedimentI ? selfVolumeKernel : Real(0);
    HydrostaticPorePressure<Real> pore{p.phase[p.liquidPhase].rho0, p.gravity,
                                       p.invWettingPressure};
    // Cohesionless frictional sediment with a Coulomb base: the wall neighbours' viscous and
    // pressure accelerations, kept apart for the bound of WallFriction.H (the static base: also
    // their viscous term at the cap muMax, the force that holds the particle).
    // (Not on the reciprocal multiphase path: reciprocalPathApplies.)
    constexpr bool wallFrictionSums = !(Multiphase && reciprocal);
    const bool wallFriction = wallFrictionSums && sedimentI &&
                              phI.wallFriction != WallFrictionModel::Viscous &&
                              phI.yieldKappa == Real(0) && phI.yieldAlpha > Real(0);
    const bool staticBase = wallFriction && phI.wallFriction == WallFrictionModel::StaticCoulomb;
    Vec3<Real> viscousWall{0, 0, 0};
    Vec3<Real> pressureWall{0, 0, 0};
    Vec3<Real> stickWall{0, 0, 0}; // the wall term at the cap muMax (staticCoulombWallFriction)
    // baseImpactDamping (BaseImpactDamping.H): the wall pairs' artificial viscosity kept apart,
    // its normal part applied on the base.
    const bool impactDamping = wallFriction && phI.baseImpactDamping != 0;
    Vec3<Real> artificialWall{0, 0, 0};
    if (sedimentI)
    {
        pore.addSelf(v.porePressure[i], selfVolumeKernel);
    }

    // kind: NeighbourKind<0> (unknown: the type is read; the one loop of forEachNeighbour), <1>
    // (fluid) or <2> (wall) (KnownKinds: forEachNeighbourByKind).
    forEachNeighbourMaybeByKind<KnownKinds, RowWalk>(
        i, v, g, cellFluidEnd, fluidI, reciprocal ? p.support2 : p.support * p.support,
        [&](unsigned j, const Vec3<Real>& rij, Real rr, auto kind)
        {
            constexpr int knownKind = decltype(kind)::value;
            if (j == i)
            {
                return;
            }
            // Multiphase reads the type for the phase index of every neighbour (LiquidOnly: the
            // liquid's, below).
            const std::uint32_t tj = knownKind == 0 || (Multiphase && !LiquidOnly)
                                         ? v.type[j]
                                         : std::uint32_t(kindFluid);
            const bool fluidJ = knownKind == 0 ? isFluid(tj) : knownKind == 1;
            if (!fluidI && !fluidJ)
            {
                return; // wall-wall pairs do not interact
            }
            const Real4<Real> vrj = v.velRho[j];
            const Real massj = v.relPosMass[j].w;
            const Real rhoj = vrj.w;
            const Real r = reciprocal ? approximateSqrt(rr) : std::sqrt(rr);
            // The lean multiphase path has the Wendland kernel fixed (leanMultiphaseApplies):
            // SmoothingKernel's operations without its branch on the kernel type.
            const Real F =
                reciprocal && wendland ? WendlandC2::gradFScaled(r * kernel.invH, wendlandFactor)
                : fixedWendland        ? WendlandC2::gradF(r * kernel.invH, kernel.alpha, kernel.h)
                                       : kernel.gradF(r);
            const Vec3<Real> uij{ui.x - vrj.x, ui.y - vrj.y, ui.z - vrj.z};
            const Real uDotR = dot(uij, rij);
            const Real invRhoj = reciprocal ? approximateReciprocal(rhoj) : Real(0);
            const Real volumej = reciprocal ? massj * invRhoj : massj / rhoj;
            continuity += volumej * uDotR * F;
            if (!fluidI)
            {
                return;
            }
            const Real invD = reciprocal ? approximateReciprocal(rr + p.eta2) : Real(0);
            const Real vdt =
                reciprocal ? std::fabs(uDotR) * invD : std::fabs(uDotR) / (rr + p.eta2);
            viscMax = vdt > viscMax ? vdt : viscMax;
            std::uint32_t phaseJ = 0;
            [[maybe_unused]] bool sedimentJ = false; // multiphase only
            Real Pj = 0, cj = 0;
            if constexpr (Multiphase && Lean)
            {
                // Phase 0 or 1, both gamma = 7: the same values as the general branch below.
                // LiquidOnly: a fluid neighbour is of the liquid phase; a wall's phase is not
                // read with ParticleEos (its pressure comes from the array, its coefficient is
                // alphaWithWall, the diffusion and the sediment terms need fluidJ).
                phaseJ = LiquidOnly ? std::uint32_t(p.liquidPhase) : phaseIndex(tj);
                const bool second = phaseJ != 0;
                sedimentJ = !LiquidOnly && fluidJ &&
                            (second ? p.phase[1].kind : p.phase[0].kind) == PhaseKind::Sediment;
                if constexpr (!ParticleEos)
                {
                    const Real invRho0J = second ? invRho0Phase1 : invRho0Phase0;
                    Pj = TaitEquationOfState<Real>::pressureGamma7(
                        second ? p.phase[1].B : p.phase[0].B, invRho0J, rhoj);
                    cj = TaitEquationOfState<Real>::soundSpeedGamma7(
                        second ? p.phase[1].c0 : p.phase[0].c0, invRho0J, rhoj);
                }
            }
            else if constexpr (Multiphase)
            {
                phaseJ = phaseIndex(tj);
                const PhaseParameters<Real>& phJ = p.phase[phaseJ];
                sedimentJ = fluidJ && phJ.kind == PhaseKind::Sediment;
                if constexpr (!ParticleEos)
                {
                    const TaitEquationOfState<Real> eosJ(phJ);
                    Pj = eosJ.pressure(rhoj);
                    cj = eosJ.soundSpeed(rhoj);
                }
            }
            else if constexpr (!ParticleEos)
            {
                Pj = eos.pressure(rhoj);
                cj = useArtificial ? eos.soundSpeed(rhoj) : Real(0);
            }
            if constexpr (ParticleEos)
            {
                // computeParticleEos's values for rho_j (ParticleEquationOfState.H): one load.
                const Real2<Real> eosJ = v.pressureSound[j];
                Pj = eosJ.x;
                cj = eosJ.y;
            }
            if (useDiffusion && fluidJ && phaseJ == phaseI)
            {
                diffusionSum +=
                    diffusion.template term<TaylorDiffusion>(rhoi, rhoj, volumej, F, rij);
            }
            // 1 / (rho_i rho_j) on the reciprocal path: the pressure term's, the apparent
            // viscosity's and the seepage force's.
            const Real invRhoiRhoj = reciprocal ? invRhoi * invRhoj : Real(0);
            const Real pressureTerm =
                reciprocal     ? (monaghanForm ? Pi / (rhoi * rhoi) + Pj * (invRhoj * invRhoj)
                                               : (Pi + Pj) * invRhoiRhoj)
                : monaghanForm ? Pi / (rhoi * rhoi) + Pj / (rhoj * rhoj)
                               : (Pi + Pj) / (rhoi * rhoj);
            const Vec3<Real> pressureAcc = rij * (-massj * pressureTerm * F);
            acc += pressureAcc;
            const Real viscFactor = fluidJ ? Real(1) : p.viscosityBoundaryFactor;
            if (useArtificial)
            {
                // Multiphase: a sediment phase's own coefficient on its pairs
                // (SedimentArtificialViscosity.H); sphDict's alpha by default.
                Real piij;
                if constexpr (Multiphase)
                {
                    Real alphaPair;
                    if constexpr (Lean)
                    {
                        alphaPair = !fluidJ       ? alphaWithWall
                                    : phaseJ != 0 ? alphaWithPhase1
                                                  : alphaWithPhase0;
                    }
                    else
                    {
                        const Real alphaJ = sedimentJ ? p.phase[phaseJ].artificialAlpha : p.alpha;
                        alphaPair = sedimentI && !fluidJ
                                        ? phI.wallArtificialAlpha
                                        : sedimentPairArtificialAlpha(p.alpha, sedimentI,
                                                                      phI.artificialAlpha,
                                                                      sedimentJ, alphaJ);
                    }
                    const ArtificialViscosity<Real> pair{alphaPair, p.h, p.eta2};
                    piij = reciprocal ? pair.piFromReciprocals(uDotR, invD, ci, cj,
                                                               approximateReciprocal(rhoi + rhoj))
                                      : pair.pi(uDotR, rr, ci, cj, rhoi, rhoj);
                }
                else
                {
                    piij = reciprocal ? artificial.piFromReciprocals(
                                            uDotR, invD, ci, cj, approximateReciprocal(rhoi + rhoj))
                                      : artificial.pi(uDotR, rr, ci, cj, rhoi, rhoj);
                }
                const Vec3<Real> artificialAcc =
                    artificial.acceleration(massj, piij * viscFactor, F, rij);
                if (Multiphase && impactDamping && !fluidJ)
                {
                    artificialWall += artificialAcc;
                }
                else
                {
                    acc += artificialAcc;
                }
            }
            if constexpr (Multiphase)
            {
                SpsTurbulence<Real>::addStrainRate(strain, volumej, F, rij, -uij);
                if (sedimentI || sedimentJ)
                {
                    // A wall neighbour carries the viscosity of i (ApparentViscosityTerm.H); the
                    // sphDict viscosity boundaryFactor scales it as it does the other wall terms.
                    const Real muj = fluidJ ? v.viscosity[j] : muI;
                    const bool samePhase = fluidJ && phaseJ == phaseI;
                    const Vec3<Real> visc =
                        (reciprocal
                             ? apparentViscosityTermFromReciprocals(massj, muI, muj, F, rr, p.eta2,
                                                                    invD, invRhoiRhoj, uij,
                                                                    p.sedimentPairs, samePhase)
                             : apparentViscosityTerm(massj, muI, rhoi, muj, rhoj, F, rr, p.eta2,
                                                     uij, p.sedimentPairs, samePhase)) *
                        viscFactor;
                    if (wallFriction && !fluidJ)
                    {
                        viscousWall += visc;
                        pressureWall += pressureAcc;
                        if (staticBase)
                        {
                            // The wall term at muMax, with the guard of the wall term above.
                            // (Never on the reciprocal path: wallFrictionSums.)
                            stickWall +=
                                apparentViscosityTerm(massj, phI.muMax, rhoi, phI.muMax, rhoj, F,
                                                      rr, p.eta2, uij, p.sedimentPairs, false) *
                                viscFactor;
                        }
                    }
                    else
                    {
                        acc += visc;
                    }
                }
                else if (!useArtificial)
                {
                    acc += laminar.acceleration(massj, rhoi, rhoj, F, rr, uij) * viscFactor;
                }
                if (fluidJ)
                {
                    const Real W = fixedWendland ? WendlandC2::value(r * kernel.invH, kernel.alpha)
                                                 : kernel.value(r);
                    const Real volumeKernel = volumej * W;
                    fluidVolume += volumeKernel;
                    if (sedimentJ)
                    {
                        sedimentVolume += volumeKernel;
                    }
                    if (sedimentI)
                    {
                        pore.add(sedimentJ ? v.porePressure[j] : Pj, volumeKernel, rij, !sedimentJ);
                    }
                    if (sedimentI != sedimentJ)
                    {
                        const Real K = sedimentI ? phI.seepageCoefficient
                                       : Lean    ? (phaseJ != 0 ? p.phase[1].seepageCoefficient
                                                                : p.phase[0].seepageCoefficient)
                                                 : p.phase[phaseJ].seepageCoefficient;
                        if (K > Real(0))
                        {
                            acc += reciprocal
                                       ? seepageTermFromReciprocal(massj, invRhoiRhoj, K, W, uij)
                                       : seepageTerm(massj, rhoi, rhoj, K, W, uij);
                        }
                    }
                }
            }
            else if (!useArtificial)
            {
                acc += laminar.acceleration(massj, rhoi, rhoj, F, rr, uij) * viscFactor;
                if (useSps)
                {
                    const SymTensor<Real> tauj = fluidJ ? v.stress[j] : zeroSymTensor<Real>();
                    acc += SpsTurbulence<Real>::acceleration(massj, taui, rhoi, tauj, rhoj, F, rij);
                    SpsTurbulence<Real>::addStrainRate(strain, volumej, F, rij, -uij);
                }
            }
            if (useShifting)
            {
                gradC += shifting.gradientTerm(volumej, kernel.value(r), F, rij);
                divr += FreeSurfaceDetection::divergenceTerm(volumej, F, rr);
            }
        });

    if (fluidI)
    {
        acc += bodyAcceleration(p);
        if constexpr (Multiphase)
        {
            if (wallFriction)
            {
                // The base's normal force: its pressure term and, with the impact damping, the
                // damping's normal push (BaseImpactDamping.H).
                Vec3<Real> normalWall = pressureWall;
                if (impactDamping)
                {
                    bool onBase = false;
                    const Vec3<Real> damping =
                        baseImpactDamping(artificialWall, pressureWall, p.gravity, onBase);
                    acc += damping;
                    if (onBase)
                    {
                        normalWall += damping;
                    }
                }
                acc += staticBase ? staticCoulombWallFriction(viscousWall, stickWall, normalWall,
                                                              phI.yieldAlpha, p.gravity)
                                  : coulombWallFriction(viscousWall, normalWall, phI.yieldAlpha,
                                                        p.gravity);
            }
        }
        v.accDrho[i] = makeReal4(acc, rhoi * continuity + diffusionSum);
        if (v.shiftDivr != nullptr)
        {
            v.shiftDivr[i] = makeReal4(gradC, useShifting ? divr : Real(g.dimension));
        }
        v.viscDt[i] = viscMax;
        if (useSps || Multiphase)
        {
            v.strain[i] = strain;
        }
        if constexpr (Multiphase)
        {
            const Real porePressure = sedimentI ? pore.value() : Real(0);
            v.sediment[i] = {porePressure, 0, sedimentVolume / fluidVolume, 0};
        }
    }
    else
    {
        v.accDrho[i] = {0, 0, 0, rhoi * continuity};
        if (v.shiftDivr != nullptr)
        {
            v.shiftDivr[i] = {0, 0, 0, Real(g.dimension)};
        }
        v.viscDt[i] = 0;
        if (useSps || Multiphase)
        {
            v.strain[i] = zeroSymTensor<Real>();
        }
        if constexpr (Multiphase)
        {
            v.sediment[i] = {0, 0, 0, 0};
        }
    }
}

// After computeInteraction: the SPS stress for the next force evaluation (LaminarSps only).
template <class Real>
SPH_HD void updateSpsStress(unsigned i, const ParticleView<Real>& v, const Parameters<Real>& p)
{
    if (!isFluid(v.type[i]))
    {
        v.stress[i] = zeroSymTensor<Real>();
        return;
    }
    const SpsTurbulence<Real> sps(p.smagorinsky, p.blin, p.dp);
    v.stress[i] = sps.stress(v.strain[i], v.velRho[i].w);
}

// After computeInteraction (multiphase only): per fluid particle, from its strain rate D, the
// deviatoric D' and |gammaDot|; for sediment the total pressure (its phase's EOS), the pore
// pressure (PorePressure.H), the skeleton pressure, the Drucker-Prager yield stress, the apparent
// viscosity (SedimentRheology.H; Vand for entrained yielded sediment), the yield flag; for the
// liquid its Newtonian viscosity rho0 nu.  The viscosity mu is used by the next force evaluation;
// the stress tau = 2 mu D' is an output.
template <class Real>
SPH_HD void updateSedimentState(unsigned i, const ParticleView<Real>& v, const Parameters<Real>& p)
{
    const std::uint32_t type = v.type[i];
    if (!isFluid(type))
    {
        v.stress[i] = zeroSymTensor<Real>();
        v.viscosity[i] = 0;
        v.sediment[i] = {0, 0, 0, 0};
        v.yielded[i] = 0;
        return;
    }
    const PhaseParameters<Real>& ph = p.phase[phaseIndex(type)];
    const PhaseParameters<Real>& water = p.phase[p.liquidPhase];
    const SymTensor<Real> d = deviatoric(v.strain[i], p.dimension);
    const Real gammaDot = strainRateMagnitude(d);
    const Real4<Real> s = v.sediment[i];
    const Real cv = s.z;
    const Real rho = v.velRho[i].w;
    Real mu = ph.rho0 * ph.nu;
    Real skeleton = 0;
    std::uint8_t yielded = 0;
    if (ph.kind == PhaseKind::Sediment)
    {
        const Real total = TaitEquationOfState<Real>(ph).pressure(rho);
        const Real pore = p.porePressure == PorePressureModel::Hydrostatic
                              ? s.x
                              : equationOfStatePorePressure(rho, ph.rho0, ph.gamma, water.B);
        v.porePressure[i] = pore;
        skeleton = total - pore;
        const Real tauY =
            DruckerPragerYield<Real>::yieldStress(ph.yieldAlpha, ph.yieldKappa, skeleton);
        const bool muI = ph.rheology == RheologyModel::MuI; // physics/MuIRheology.H
        mu = muI ? muIViscosity(ph, gammaDot, skeleton) : apparentViscosity(ph, gammaDot, tauY);
        yielded = (muI ? muIYielded(ph, gammaDot, mu) : mu * gammaDot > tauY) ? 1 : 0;
        if (yielded && ph.suspension == SuspensionModel::Vand && cv <= ph.cvMax)
        {
            mu = vandViscosity(water.rho0 * water.nu, cv);
        }
    }
    v.stress[i] = scaled(d, Real(2) * mu);
    v.viscosity[i] = mu;
    v.sediment[i] = {skeleton, mu, cv, gammaDot};
    v.yielded[i] = yielded;
}

} // namespace scour::sph
