#pragma once
// The part of the divergence of the viscoplastic stress tau = 2 mu D' that the Morris pair term
// (ApparentViscosityTerm.H) leaves out where the apparent viscosity varies.  With G = grad u
// (G_ab = d u_a / d x_b) and 2 D' = G + G^T - (2/d) tr(G) I,
//   div(2 mu D') = div(mu G) + G^T . grad mu - (2/d) tr(G) grad mu + (1 - 2/d) mu grad(tr G).
// The Morris term with a pair viscosity is a second-order approximation of div(mu G) (its first
// moment in grad mu is (grad mu . grad) u, the Taylor expansion of the pair sum); this header adds
//   a_i += [G_i^T . grad mu_i - (2/d) tr(G_i) grad mu_i] / rho_i,
// which makes the sum div(2 mu D') exactly in 2-D (where 1 - 2/d = 0); in 3-D the last term,
// mu/3 grad(div u), a second derivative of the divergence of a nearly incompressible flow, is
// left out.  In a shear flow u_x(z) with mu(z) both added terms vanish (G^T . grad mu = 0), so
// the channel flows are unchanged; in the extension and compression of a collapsing column,
// where mu = tau_y / |gammaDot| varies by orders of magnitude across the yield surface, they are
// the normal-stress part of the yield stress acting on the flow.
//
// Gradients: the corrected SPH gradient of Bonet & Lok (1999, Comput. Methods Appl. Mech. Eng.
// 180:97), grad f_i = [sum_j V_j (f_j - f_i) grad_i W_ij] . L_i^{-1} with
// L_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij, exact for linear fields also where the support is
// truncated (free surface, walls); where L is near singular (fewer than a handful of neighbours)
// the uncorrected gradient is kept.  The velocity gradient includes the wall neighbours (their
// mDBC no-slip velocities), the viscosity gradient only the sediment neighbours: a wall or water
// neighbour counts as no jump (the coupling to the wall and to the water is the Morris term).
// The difference mu_j - mu_i is taken as 2 (mu_ij - mu_i), mu_ij the harmonic pair viscosity of
// the Morris term: the same to first order where mu is smooth, and bounded where it jumps (across
// a yield surface mu falls from muMax to tau_y/|gammaDot| within a particle spacing): seen from
// the sheared side the jump is at most 2 mu_i, so G_i^T . grad mu_i stays of the order of the
// stress the particle carries over a spacing.  With the plain difference, a column of aspect ratio
// 2 (testGranularCollapse set-up) gained kinetic energy after the collapse (at 3 T twice its value
// at 1 T) and kept spreading: G_i of the sheared particle times the jump of the stiff neighbour's
// mu, which the product rule only balances where G varies as smoothly as mu.  mu is the lagged
// apparent viscosity, as in the Morris term.
//
// This term is not pairwise antisymmetric (it conserves momentum only to the order of the
// gradients) and adds no dissipation; the Morris term keeps damping every lattice mode.

#include "core/HostDevice.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct VariableViscosityCorrection
{
    // Raw sums: L = sum V_j (x_j - x_i) (x) grad W, Gu = sum V_j (u_j - u_i) (x) grad W,
    // gmu = sum V_j (mu_j - mu_i) grad W (row-major 3x3: [a][b] = a-component (x) b-component).
    Real L[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    Real Gu[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    Vec3<Real> gmu{0, 0, 0};

    // V_j, F = (1/r) dW/dr (grad_i W_ij = F r_ij), r_ij = x_i - x_j, u_ij = u_i - u_j,
    // dmu = mu_j - mu_i (0 for a neighbour that is not sediment).
    SPH_HD void add(Real volumej, Real F, const Vec3<Real>& rij, const Vec3<Real>& uij, Real dmu)
    {
        const Real g[3] = {rij.x * F * volumej, rij.y * F * volumej, rij.z * F * volumej};
        const Real dx[3] = {-rij.x, -rij.y, -rij.z};
        const Real du[3] = {-uij.x, -uij.y, -uij.z};
        for (int a = 0; a < 3; ++a)
        {
            for (int b = 0; b < 3; ++b)
            {
                L[a][b] += dx[a] * g[b];
                Gu[a][b] += du[a] * g[b];
            }
        }
        gmu += Vec3<Real>{g[0], g[1], g[2]} * dmu;
    }

    // The acceleration [G^T . grad mu - (2/d) tr(G) grad mu] / rho_i; dimension 2 is the x-z
    // plane (the y row and column of L are set to identity).
    SPH_HD Vec3<Real> acceleration(Real rhoi, int dimension) const
    {
        Real M[3][3];
        for (int a = 0; a < 3; ++a)
        {
            for (int b = 0; b < 3; ++b)
            {
                M[a][b] = L[a][b];
            }
        }
        if (dimension == 2)
        {
            M[1][0] = M[1][2] = M[0][1] = M[2][1] = 0;
            M[1][1] = 1;
        }
        // Inverse of M by cofactors; the identity (no correction) where M is near singular.
        const Real c00 = M[1][1] * M[2][2] - M[1][2] * M[2][1];
        const Real c01 = M[1][2] * M[2][0] - M[1][0] * M[2][2];
        const Real c02 = M[1][0] * M[2][1] - M[1][1] * M[2][0];
        const Real det = M[0][0] * c00 + M[0][1] * c01 + M[0][2] * c02;
        Real Minv[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        if (std::fabs(det) > Real(0.1))
        {
            const Real s = Real(1) / det;
            Minv[0][0] = c00 * s;
            Minv[1][0] = c01 * s;
            Minv[2][0] = c02 * s;
            Minv[0][1] = (M[0][2] * M[2][1] - M[0][1] * M[2][2]) * s;
            Minv[1][1] = (M[0][0] * M[2][2] - M[0][2] * M[2][0]) * s;
            Minv[2][1] = (M[0][1] * M[2][0] - M[0][0] * M[2][1]) * s;
            Minv[0][2] = (M[0][1] * M[1][2] - M[0][2] * M[1][1]) * s;
            Minv[1][2] = (M[0][2] * M[1][0] - M[0][0] * M[1][2]) * s;
            Minv[2][2] = (M[0][0] * M[1][1] - M[0][1] * M[1][0]) * s;
        }
        // Corrected gradients: G = Gu . M^{-1}, grad mu = gmu . M^{-1} (row vector).
        Real G[3][3];
        Real gm[3];
        const Real graw[3] = {gmu.x, gmu.y, gmu.z};
        for (int b = 0; b < 3; ++b)
        {
            gm[b] = graw[0] * Minv[0][b] + graw[1] * Minv[1][b] + graw[2] * Minv[2][b];
            for (int a = 0; a < 3; ++a)
            {
                G[a][b] = Gu[a][0] * Minv[0][b] + Gu[a][1] * Minv[1][b] + Gu[a][2] * Minv[2][b];
            }
        }
        const Real trace = G[0][0] + G[1][1] + G[2][2];
        const Real k = Real(2) / Real(dimension) * trace;
        Real out[3];
        for (int a = 0; a < 3; ++a)
        {
            // (G^T . grad mu)_a = sum_c G_ca d mu / d x_c ... with G_ca = d u_c / d x_a.
            out[a] = (G[0][a] * gm[0] + G[1][a] * gm[1] + G[2][a] * gm[2] - k * gm[a]) / rhoi;
        }
        return {out[0], out[1], out[2]};
    }
};

} // namespace scour::sph
