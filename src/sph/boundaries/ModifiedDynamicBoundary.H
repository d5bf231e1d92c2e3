#pragma once
// Modified dynamic boundary conditions (mDBC), English et al. (2022), Comp. Part. Mech. 9:1:
// each wall particle b has a ghost node g mirrored into the fluid across the wall surface
// (ParticleView::ghostOffset = x_g - x_b).  The fluid density and its gradient at the ghost node
// come from the first-order corrected kernel interpolation (Liu & Liu 2006), i.e. the Taylor
// expansion rho_j = rho_g + (x_j - x_g) . grad rho_g tested against W_gj and grad W_gj:
//   [ sum V_j W_gj        sum V_j (x_j - x_g)^T W_gj          ] [rho_g     ]   [ sum m_j W_gj ] [
//   sum V_j grad W_gj   sum V_j grad W_gj (x_j - x_g)^T     ] [grad rho_g] = [ sum m_j grad W_gj ]
// (3x3 in 2-D, 4x4 in 3-D, solved by solveSmallSystem); then rho_b = rho_g + (x_b - x_g).grad
// rho_g. Where the matrix is singular (few fluid particles near the ghost: the wall near the free
// surface) the Shepard-filtered value is used (English et al. 2022 sec. 2.3), and rho0 when no
// fluid particle is near.  As in DBC, the result is not allowed below rho0.
// Velocity: by default the wall keeps its prescribed velocity (English et al. 2022); with
// Parameters::mdbcNoSlip the wall particle gets u_b = 2 u_wall - u_g (u_g interpolated at the ghost
// node the same way; NoSlipWall.H), the no-slip variant of DualSPHysics 5.2, which puts the
// no-slip point on the wall surface instead of on the first layer of wall particles.
// The system's units (Parameters::mdbcScaledSystem): its entries mix O(1) (the kernel sums and
// the gradient block), O(h) (sum V W (x_j - x_g)) and O(1/h) (sum V grad W), so with the gradient
// in SI units the last pivot of the elimination is O(h) (0.62 dp / 1 m for the ghost node of the
// first wall layer, dp/2 from the wall, 10.7 dp / 1 m for the second, at h = 1.5 dp in 2-D; a
// hand elimination of the lattice sums, checked by testSphEngine) and the absolute
// tolerance 1e-3 rejects the linear extrapolation of the first layer where dp < 1.6 mm and of
// the second where dp < 0.1 mm: those layers get the Shepard value, for the density and the
// no-slip velocity, and the results depend on the unit of length.  mdbcScaledSystem = 1 solves
// for (value, h grad value) instead, a system of O(1) entries whose pivots the tolerance
// measures in the same way at every resolution; 0 (the default) keeps the SI form of the first
// engine, whose fallback the tests and tutorials were tuned with (docs/sedimentModel.md, "No-slip
// walls").
// Several phases (Parameters::multiphase): the density jumps between phases (water 1000, sand
// 1600-2000 kg/m^3) but the pressure is continuous, so the pressure of each fluid neighbour's own
// EOS is extrapolated in place of the density, and the wall takes the density of the walls' EOS
// (phase 0) at that pressure (never below rho0).  Extrapolating the density would read the sand
// density through the water EOS (25 B_w for sand of 1590 kg/m^3: the bed blows apart).

#include "boundaries/DynamicBoundary.H"
#include "boundaries/NoSlipWall.H"
#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "core/SmallLinearSolve.H"
#include "kernels/SmoothingKernel.H"
#include "neighbours/NeighbourIteration.H"
#include "physics/TaitEquationOfState.H"

#include <cmath>

namespace scour::sph
{

template <class Real>
SPH_HD void computeMdbcDensity(unsigned i, const ParticleView<Real>& v, const CellGridView<Real>& g,
                               const Parameters<Real>& p)
{
    if (isFluid(v.type[i]))
    {
        return;
    }
    const Vec3<Real> offset = v.ghostOffset[i];
    // The ghost node relative to the particle's cell, moved into the cell that contains it.
    int cx, cy, cz;
    cellCoordinates(v.cellKey[i], g, cx, cy, cz);
    Vec3<Real> gp = v.relPosMass[i].xyz() + offset;
    const int sx = int(std::floor(gp.x / g.cellSizeReal.x));
    const int sy = g.dimension == 2 ? 0 : int(std::floor(gp.y / g.cellSizeReal.y));
    const int sz = int(std::floor(gp.z / g.cellSizeReal.z));
    gp.x -= Real(sx) * g.cellSizeReal.x;
    gp.y -= Real(sy) * g.cellSizeReal.y;
    gp.z -= Real(sz) * g.cellSizeReal.z;
    cx += sx;
    cy += sy;
    cz += sz;
    if (g.periodicX)
    {
        cx = ((cx % g.nx) + g.nx) % g.nx;
    }
    if (g.periodicY)
    {
        cy = ((cy % g.ny) + g.ny) % g.ny;
    }
    if (g.periodicZ)
    {
        cz = ((cz % g.nz) + g.nz) % g.nz;
    }

    const SmoothingKernel<Real> kernel(p);
    const bool threeD = g.dimension == 3;
    const bool noSlip = p.mdbcNoSlip != 0;
    // Length unit of the gradient unknowns: h (scaled system) or 1 m (the first engine's form).
    const Real unit = p.mdbcScaledSystem != 0 ? p.h : Real(1);
    const Real inverseUnit = Real(1) / unit;
    // Unknowns (rows): the value at the ghost node, then its gradient (x, z) in 2-D or (x, y, z)
    // in 3-D.  Right-hand sides (columns): density, then u_x, u_y, u_z when no-slip.
    Real A[4][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    Real B[4][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    forEachNeighbourOfPoint(
        gp, cx, cy, cz, v, g, p.support * p.support,
        [&](unsigned j, const Vec3<Real>& r, Real rr)
        {
            if (!isFluid(v.type[j]))
            {
                return;
            }
            const Real4<Real> vrj = v.velRho[j];
            const Real massj = v.relPosMass[j].w;
            const Real volumej = massj / vrj.w;
            const Real d = std::sqrt(rr);
            const Real W = kernel.value(d);
            const Real F = kernel.gradF(d);
            // Test functions W_gj and grad_g W_gj = F r; Taylor offsets x_j - x_g = -r; the
            // gradient unknowns in units of `unit` (h grad in the scaled system).
            const Real Fu = F * unit;
            Real t[4] = {W, Fu * r.x, threeD ? Fu * r.y : Fu * r.z, Fu * r.z};
            Real e[4] = {1, -r.x * inverseUnit, threeD ? -r.y * inverseUnit : -r.z * inverseUnit,
                         -r.z * inverseUnit};
            const int n = threeD ? 4 : 3;
            // Multiphase: the pressure of each phase's own EOS is
            // extrapolated (the density jumps between phases, the pressure
            // does not); single phase: the density, as English et al.
            const Real q =
                p.multiphase
                    ? TaitEquationOfState<Real>(p.phase[phaseIndex(v.type[j])]).pressure(vrj.w)
                    : vrj.w;
            const Real f[4] = {q, vrj.x, vrj.y, vrj.z};
            for (int row = 0; row < n; ++row)
            {
                const Real w = volumej * t[row];
                for (int c = 0; c < n; ++c)
                {
                    A[row][c] += w * e[c];
                }
                for (int k = 0; k < 4; ++k)
                {
                    B[row][k] += w * f[k];
                }
            }
        });

    const int n = threeD ? 4 : 3;
    const int nrhs = noSlip ? 4 : 1;
    const Real shepardSum = A[0][0];
    Real rho = p.multiphase ? Real(0) : p.rho0; // multiphase: a pressure until converted below
    Vec3<Real> ug{0, 0, 0};
    Real Ac[4][4], Bc[4][4], X[4][4];
    for (int r = 0; r < 4; ++r)
    {
        for (int c = 0; c < 4; ++c)
        {
            Ac[r][c] = A[r][c];
            Bc[r][c] = B[r][c];
            X[r][c] = 0;
        }
    }
    // With a full support the matrix is O(1) (A00 ~ 1, the gradient block ~ -I); a kernel sum
    // below 1/2 or a pivot below 1e-3 means the linear extrapolation is ill-conditioned.
    if (shepardSum > Real(0.5) && solveSmallSystem(n, nrhs, Ac, Bc, X, Real(1e-3)))
    {
        // rho_b = rho_g + (x_b - x_g) . grad rho_g, x_b - x_g = -offset.
        const Real gx = X[1][0] * inverseUnit;
        const Real gy = threeD ? X[2][0] * inverseUnit : Real(0);
        const Real gz = threeD ? X[3][0] * inverseUnit : X[2][0] * inverseUnit;
        rho = X[0][0] - (offset.x * gx + offset.y * gy + offset.z * gz);
        ug = {X[0][1], X[0][2], X[0][3]};
    }
    else if (shepardSum > Real(0))
    {
        rho = B[0][0] / shepardSum;
        ug = {B[0][1] / shepardSum, B[0][2] / shepardSum, B[0][3] / shepardSum};
    }
    if (p.multiphase)
    {
        // The wall's density is that of the walls' EOS (phase 0) at the extrapolated pressure.
        rho = rho > Real(0) ? TaitEquationOfState<Real>(p).density(rho) : p.rho0;
    }
    Real4<Real> vr = v.velRho[i];
    vr.w = clampWallDensity(rho, p.rho0);
    if (noSlip)
    {
        // velRho0 holds the wall's own (prescribed) velocity for mDBC walls.
        const Vec3<Real> ub = noSlipWallVelocity(v.velRho0[i].xyz(), ug);
        vr.x = ub.x;
        vr.y = ub.y;
        vr.z = ub.z;
    }
    v.velRho[i] = vr;
}

} // namespace scour::sph
