#pragma once
// The per-particle update of one integration stage: fluid particles by the selected scheme
// (Symplectic.H, Verlet.H) plus particle shifting in the last stage of a step; DBC walls only
// their density (kept >= rho0); walls with a prescribed motion move by its exact displacement;
// mDBC walls get their density from computeMdbcDensity.  Then the exclusion check
// (diagnostics/ParticleExclusion.H) at the global position, in double, rebuilt from the cell
// and the offset.
//
// Positions are cell + offset (core/ParticleView.H): the update advances the offset (Real) from
// the origin of the particle's cell and never changes the cell; the next sort re-bins a particle
// that left its cell and wraps periodic axes (neighbours/CellGrid.H: computeCellKey).  In 2-D
// the y offset stays 0.

#include "boundaries/DynamicBoundary.H"
#include "boundaries/PrescribedMotion.H"
#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "diagnostics/ParticleExclusion.H"
#include "integration/IntegrationStage.H"
#include "integration/Symplectic.H"
#include "integration/Verlet.H"
#include "physics/FreeSurfaceDetection.H"
#include "physics/ParticleShifting.H"

#include <cmath>

namespace scour::sph
{

// time: t^n, the start of the step; dt: the step.
template <class Real>
SPH_HD void integrateParticle(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g,
                              const Parameters<Real>& p, IntegrationStage stage, Real dt,
                              double time)
{
    const std::uint32_t type = v.type[i];
    Real4<Real> rm = v.relPosMass[i];
    Vec3<Real> x = rm.xyz(); // offset from the origin of cell v.cellKey[i]
    Real4<Real> vr = v.velRho[i];
    const Real4<Real> ad = v.accDrho[i];
    const bool symplectic = stage == IntegrationStage::SymplecticPredictor ||
                            stage == IntegrationStage::SymplecticCorrector;
    const bool lastStage = stage != IntegrationStage::SymplecticPredictor;

    // Unyielded sediment stays where it is (the seed slides: "below a critical level of sediment
    // deformation sediment particles remain still"): its velocity and density evolve, so the
    // viscous stress of its slow creep builds up and decides the yield, but it does not move.
    // Only where the phase asks for it (PhaseParameters::holdUnyielded, the default): an
    // unyielded region is rigid, which for a bed on a fixed bottom means still, but the plug of a
    // viscoplastic channel flow translates rigidly and must move with its velocity.
    const bool heldStill = p.multiphase && isFluid(type) &&
                           p.phase[phaseIndex(type)].kind == PhaseKind::Sediment &&
                           p.phase[phaseIndex(type)].holdUnyielded != 0 && v.yielded[i] == 0;
    const Vec3<Real> xStart = x;
    if (isFluid(type))
    {
        if (stage == IntegrationStage::SymplecticPredictor)
        {
            v.pos0[i] = x;
            v.velRho0[i] = vr;
            Symplectic::predict(x, vr, ad, dt);
        }
        else if (stage == IntegrationStage::SymplecticCorrector)
        {
            Symplectic::correct(x, vr, v.pos0[i], v.velRho0[i], ad, dt);
        }
        else
        {
            Real4<Real> prev = v.velRho0[i];
            Verlet::step(x, vr, prev, ad, dt, stage == IntegrationStage::VerletEuler);
            v.velRho0[i] = prev;
        }
        if (lastStage && p.shifting != ShiftingModel::None)
        {
            const ParticleShifting<Real> shifting(p);
            const Real4<Real> sd = v.shiftDivr[i];
            const bool surface = FreeSurfaceDetection::isFreeSurface(sd.w, p.freeSurfaceDivr);
            const Real speed = std::sqrt(vr.x * vr.x + vr.y * vr.y + vr.z * vr.z);
            const Vec3<Real> dr = shifting.displacement(sd.xyz(), surface, speed, dt);
            x += dr;
        }
        if (heldStill)
        {
            x = stage == IntegrationStage::SymplecticCorrector ? v.pos0[i] : xStart;
        }
    }
    else
    {
        // Walls: density (DBC only; mDBC sets it from the ghost node before the force loop).
        if (p.boundary == BoundaryModel::Dbc)
        {
            if (stage == IntegrationStage::SymplecticPredictor)
            {
                v.velRho0[i] = vr;
                vr.w = clampWallDensity(vr.w + Real(0.5) * dt * ad.w, p.rho0);
            }
            else if (stage == IntegrationStage::SymplecticCorrector)
            {
                vr.w = clampWallDensity(Symplectic::correctDensity(v.velRho0[i].w, vr.w, ad.w, dt),
                                        p.rho0);
            }
            else
            {
                const Real4<Real> prev = v.velRho0[i];
                const Real base = stage == IntegrationStage::VerletEuler ? vr.w : prev.w;
                const Real f = stage == IntegrationStage::VerletEuler ? dt : Real(2) * dt;
                v.velRho0[i].w = vr.w;
                vr.w = clampWallDensity(base + f * ad.w, p.rho0);
            }
        }
        if (particleKind(type) == kindMovingBoundary)
        {
            const PrescribedMotion<Real> motion = p.motion[motionIndex(type)];
            if (stage == IntegrationStage::SymplecticPredictor)
            {
                v.pos0[i] = x;
                const Vec3<double> d = motion.displacement(time, 0.5 * double(dt));
                x = {Real(double(x.x) + d.x), Real(double(x.y) + d.y), Real(double(x.z) + d.z)};
                const Vec3<Real> u = motion.velocityAt(time + 0.5 * double(dt));
                vr.x = u.x;
                vr.y = u.y;
                vr.z = u.z;
                if (p.boundary == BoundaryModel::Mdbc)
                {
                    // mDBC keeps the wall's own velocity in velRho0 (computeMdbcDensity).
                    v.velRho0[i] = vr;
                }
            }
            else
            {
                const Vec3<Real> base = symplectic ? v.pos0[i] : x;
                const Vec3<double> d = motion.displacement(time, double(dt));
                x = {Real(double(base.x) + d.x), Real(double(base.y) + d.y),
                     Real(double(base.z) + d.z)};
                const Vec3<Real> u = motion.velocityAt(time + double(dt));
                vr.x = u.x;
                vr.y = u.y;
                vr.z = u.z;
                if (p.boundary == BoundaryModel::Mdbc)
                {
                    v.velRho0[i] = vr;
                }
            }
        }
    }

    if (g.dimension == 2)
    {
        x.y = 0; // the plane: r_ij.y stays 0
    }
    rm.x = x.x;
    rm.y = x.y;
    rm.z = x.z;
    v.relPosMass[i] = rm;
    v.velRho[i] = vr;
    // Not wrapped yet along periodic axes (the sort does it): checkExclusion does not bound them.
    // (cellKeyOfPosition there is the sort's split: a particle it keeps is never dropped.)
    const int reason = checkExclusion(type, cellPosition(v.cellKey[i], x, g), vr, g, p);
    if (reason != exclusionNone)
    {
        v.exclusion[i] = reason;
    }
}

} // namespace scour::sph
