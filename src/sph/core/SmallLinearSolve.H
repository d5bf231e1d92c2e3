#pragma once
// Gaussian elimination with partial pivoting for the 3x3 (2-D) and 4x4 (3-D) systems of the mDBC
// first-order corrected interpolation, with up to 4 right-hand sides (density and the velocity
// components).  Written by hand because it must run inside GPU kernels: Eigen's solvers are
// not usable in CUDA device code (its decompositions are host code, with dynamic checks and
// asserts that nvcc cannot compile for the device).

#include "core/HostDevice.H"

#include <cmath>

namespace scour::sph
{

// Solves A X = B in place for n <= 4 unknowns and nrhs <= 4 right-hand sides (A row-major, B and
// X with one column per right-hand side; A and B are overwritten).  Returns false, leaving X
// unspecified, when a pivot is smaller than tolerance (a nearly singular system).
template <class Real>
SPH_HD bool solveSmallSystem(int n, int nrhs, Real (&A)[4][4], Real (&B)[4][4], Real (&X)[4][4],
                             Real tolerance)
{
    for (int k = 0; k < n; ++k)
    {
        int pivot = k;
        Real best = std::fabs(A[k][k]);
        for (int r = k + 1; r < n; ++r)
        {
            const Real a = std::fabs(A[r][k]);
            if (a > best)
            {
                best = a;
                pivot = r;
            }
        }
        if (!(best > tolerance))
        {
            return false;
        }
        if (pivot != k)
        {
            for (int c = 0; c < n; ++c)
            {
                const Real t = A[k][c];
                A[k][c] = A[pivot][c];
                A[pivot][c] = t;
            }
            for (int c = 0; c < nrhs; ++c)
            {
                const Real t = B[k][c];
                B[k][c] = B[pivot][c];
                B[pivot][c] = t;
            }
        }
        for (int r = k + 1; r < n; ++r)
        {
            const Real f = A[r][k] / A[k][k];
            for (int c = k; c < n; ++c)
            {
                A[r][c] -= f * A[k][c];
            }
            for (int c = 0; c < nrhs; ++c)
            {
                B[r][c] -= f * B[k][c];
            }
        }
    }
    for (int c = 0; c < nrhs; ++c)
    {
        for (int k = n - 1; k >= 0; --k)
        {
            Real s = B[k][c];
            for (int m = k + 1; m < n; ++m)
            {
                s -= A[k][m] * X[m][c];
            }
            X[k][c] = s / A[k][k];
        }
    }
    return true;
}

} // namespace scour::sph
