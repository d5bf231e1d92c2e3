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

#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "kernels/SmoothingKernel.H"
#include "neighbours/NeighbourIteration.H"
#include "physics/ArtificialViscosity.H"
#include "physics/BodyForce.H"
#include "physics/DensityDiffusion.H"
#include "physics/FreeSurfaceDetection.H"
#include "physics/LaminarViscosity.H"
#include "physics/ParticleShifting.H"
#include "physics/SpsTurbulence.H"
#include "physics/TaitEquationOfState.H"

#include <cmath>

namespace scour::sph
{

template <class Real>
SPH_HD void computeInteraction(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g,
                               const Parameters<Real>& p)
{
    const std::uint32_t ti = v.type[i];
    const bool fluidI = isFluid(ti);
    const Real4<Real> vri = v.velRho[i];
    if (!fluidI && p.boundary == BoundaryModel::Mdbc)
    {
        v.accDrho[i] = {0, 0, 0, 0};
        v.shiftDivr[i] = {0, 0, 0, Real(g.dimension)};
        v.viscDt[i] = 0;
        return;
    }

    const SmoothingKernel<Real> kernel(p);
    const TaitEquationOfState<Real> eos(p);
    const DensityDiffusion<Real> diffusion(p);
    const ArtificialViscosity<Real> artificial{p.alpha, p.h, p.eta2};
    const LaminarViscosity<Real> laminar{p.nu, p.eta2};
    const ParticleShifting<Real> shifting(p);
    const bool useDiffusion = p.diffusion != DensityDiffusionModel::None;
    const bool useArtificial = p.viscosity == ViscosityModel::Artificial;
    const bool useSps = p.viscosity == ViscosityModel::LaminarSps;
    const bool useShifting = p.shifting != ShiftingModel::None;
    const bool monaghanForm = p.pressureGradient == PressureGradientForm::Monaghan;

    const Vec3<Real> ui = vri.xyz();
    const Real rhoi = vri.w;
    const Real Pi = eos.pressure(rhoi);
    const Real ci = eos.soundSpeed(rhoi);
    const SymTensor<Real> taui = useSps ? v.spsTau[i] : zeroSymTensor<Real>();

    Vec3<Real> acc{0, 0, 0};
    Real continuity = 0; // sum_j V_j u_ij . grad_i W_ij
    Real diffusionSum = 0;
    Vec3<Real> gradC{0, 0, 0};
    Real divr = 0;
    Real viscMax = 0;
    SymTensor<Real> strain = zeroSymTensor<Real>();

    forEachNeighbour(
        i, v, g, p.support * p.support,
        [&](unsigned j, const Vec3<Real>& rij, Real rr)
        {
            if (j == i)
            {
                return;
            }
            const std::uint32_t tj = v.type[j];
            const bool fluidJ = isFluid(tj);
            if (!fluidI && !fluidJ)
            {
                return; // wall-wall pairs do not interact
            }
            const Real4<Real> vrj = v.velRho[j];
            const Real massj = v.relPosMass[j].w;
            const Real rhoj = vrj.w;
            const Real r = std::sqrt(rr);
            const Real F = kernel.gradF(r);
            const Vec3<Real> uij{ui.x - vrj.x, ui.y - vrj.y, ui.z - vrj.z};
            const Real uDotR = dot(uij, rij);
            const Real volumej = massj / rhoj;
            continuity += volumej * uDotR * F;
            if (!fluidI)
            {
                return;
            }
            const Real vdt = std::fabs(uDotR) / (rr + p.eta2);
            viscMax = vdt > viscMax ? vdt : viscMax;
            if (useDiffusion && fluidJ)
            {
                diffusionSum += diffusion.term(rhoi, rhoj, volumej, F, rij);
            }
            const Real Pj = eos.pressure(rhoj);
            const Real pressureTerm =
                monaghanForm ? Pi / (rhoi * rhoi) + Pj / (rhoj * rhoj) : (Pi + Pj) / (rhoi * rhoj);
            acc += rij * (-massj * pressureTerm * F);
            const Real viscFactor = fluidJ ? Real(1) : p.viscosityBoundaryFactor;
            if (useArtificial)
            {
                const Real piij = artificial.pi(uDotR, rr, ci, eos.soundSpeed(rhoj), rhoi, rhoj);
                acc += artificial.acceleration(massj, piij * viscFactor, F, rij);
            }
            else
            {
                acc += laminar.acceleration(massj, rhoi, rhoj, F, rr, uij) * viscFactor;
                if (useSps)
                {
                    const SymTensor<Real> tauj = fluidJ ? v.spsTau[j] : zeroSymTensor<Real>();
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
        v.accDrho[i] = makeReal4(acc, rhoi * continuity + diffusionSum);
        v.shiftDivr[i] = makeReal4(gradC, useShifting ? divr : Real(g.dimension));
        v.viscDt[i] = viscMax;
        if (useSps)
        {
            v.strain[i] = strain;
        }
    }
    else
    {
        v.accDrho[i] = {0, 0, 0, rhoi * continuity};
        v.shiftDivr[i] = {0, 0, 0, Real(g.dimension)};
        v.viscDt[i] = 0;
        if (useSps)
        {
            v.strain[i] = zeroSymTensor<Real>();
        }
    }
}

// After computeInteraction: the SPS stress for the next force evaluation (LaminarSps only).
template <class Real>
SPH_HD void updateSpsStress(unsigned i, const ParticleView<Real>& v, const Parameters<Real>& p)
{
    if (!isFluid(v.type[i]))
    {
        v.spsTau[i] = zeroSymTensor<Real>();
        return;
    }
    const SpsTurbulence<Real> sps(p.smagorinsky, p.blin, p.dp);
    v.spsTau[i] = sps.stress(v.strain[i], v.velRho[i].w);
}

} // namespace scour::sph
