#pragma once
// Gaussian elimination with partial pivoting for the 3x3 (2-D) and 4x4 (3-D) systems of the mDBC
// first-order corrected interpolation.  Written by hand because it must run inside GPU kernels:
// Eigen's fixed-size solvers are not usable in device code here (they are not marked
// __host__ __device__ for nvcc in the Debian Eigen 3.4 build, and pull in host-only asserts).

#include "core/HostDevice.H"

#include <cmath>

namespace scour::sph
{

// Solves A x = b in place for n <= 4 (A row-major n x n, overwritten).  Returns false, leaving x
// unspecified, when a pivot is smaller than tolerance (a nearly singular system).
template <class Real>
SPH_HD bool solveSmallSystem(int n, Real (&A)[4][4], Real (&b)[4], Real (&x)[4], Real tolerance)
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
            const Real t = b[k];
            b[k] = b[pivot];
            b[pivot] = t;
        }
        for (int r = k + 1; r < n; ++r)
        {
            const Real f = A[r][k] / A[k][k];
            for (int c = k; c < n; ++c)
            {
                A[r][c] -= f * A[k][c];
            }
            b[r] -= f * b[k];
        }
    }
    for (int k = n - 1; k >= 0; --k)
    {
        Real s = b[k];
        for (int c = k + 1; c < n; ++c)
        {
            s -= A[k][c] * x[c];
        }
        x[k] = s / A[k][k];
    }
    return true;
}

} // namespace scour::sph
