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
// Wall velocities stay the prescribed ones (the no-slip variant of later papers is not done).

#include "boundaries/DynamicBoundary.H"
#include "core/CellGridView.H"
#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/ParticleType.H"
#include "core/ParticleView.H"
#include "core/SmallLinearSolve.H"
#include "kernels/SmoothingKernel.H"
#include "neighbours/NeighbourIteration.H"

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
    // Unknowns: rho_g, then the gradient components (x, z) in 2-D or (x, y, z) in 3-D.
    Real A[4][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    Real b[4] = {0, 0, 0, 0};
    forEachNeighbourOfPoint(gp, cx, cy, cz, v, g, p.support * p.support,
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
                                // x_j - x_g = -r; grad_g W_gj = F r.
                                Real dx[3] = {-r.x, -r.y, -r.z};
                                Real gw[3] = {F * r.x, F * r.y, F * r.z};
                                Real e[3], w[3];
                                int m = 0;
                                for (int c = 0; c < 3; ++c)
                                {
                                    if (c == 1 && !threeD)
                                    {
                                        continue;
                                    }
                                    e[m] = dx[c];
                                    w[m] = gw[c];
                                    ++m;
                                }
                                A[0][0] += volumej * W;
                                for (int c = 0; c < m; ++c)
                                {
                                    A[0][c + 1] += volumej * e[c] * W;
                                    A[c + 1][0] += volumej * w[c];
                                    for (int k = 0; k < m; ++k)
                                    {
                                        A[c + 1][k + 1] += volumej * w[c] * e[k];
                                    }
                                    b[c + 1] += massj * w[c];
                                }
                                b[0] += massj * W;
                            });

    const int n = threeD ? 4 : 3;
    Real rho = p.rho0;
    const Real shepardSum = A[0][0];
    const Real shepard = shepardSum > Real(0) ? b[0] / shepardSum : p.rho0;
    Real sol[4] = {0, 0, 0, 0};
    // The matrix is O(1) when the ghost's support is full (A00 ~ 1, the gradient block ~ -I);
    // a pivot below 1e-3 means the linear extrapolation is ill-conditioned.
    Real Acopy[4][4];
    Real bcopy[4];
    for (int r = 0; r < 4; ++r)
    {
        bcopy[r] = b[r];
        for (int c = 0; c < 4; ++c)
        {
            Acopy[r][c] = A[r][c];
        }
    }
    if (shepardSum > Real(0.5) && solveSmallSystem(n, Acopy, bcopy, sol, Real(1e-3)))
    {
        // rho_b = rho_g + (x_b - x_g) . grad rho_g, x_b - x_g = -offset.
        const Real gx = sol[1];
        const Real gy = threeD ? sol[2] : Real(0);
        const Real gz = threeD ? sol[3] : sol[2];
        rho = sol[0] - (offset.x * gx + offset.y * gy + offset.z * gz);
    }
    else if (shepardSum > Real(0))
    {
        rho = shepard;
    }
    v.velRho[i].w = clampWallDensity(rho, p.rho0);
}

} // namespace scour::sph
