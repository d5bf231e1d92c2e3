// Smoothing kernels: normalisation, gradient, and consistency on a regular lattice (label unit).
#include "core/FinaliseParameters.H"
#include "kernels/SmoothingKernel.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace scour::sph;

namespace
{

Parameters<double> kernelParameters(KernelType type, int dimension, double coefh)
{
    Parameters<double> p;
    p.kernel = type;
    p.dimension = dimension;
    p.dp = 0.01;
    p.coefh = coefh;
    finaliseParameters(p);
    return p;
}

const char* kernelName(KernelType t)
{
    return t == KernelType::WendlandC2 ? "Wendland C2" : "cubic spline";
}

} // namespace

// The integral of W over its support is 1: 2 pi int W r dr (2-D), 4 pi int W r^2 dr (3-D) by
// Simpson's rule on 20000 intervals (error ~1e-14 for these piecewise polynomials, except at the
// cubic spline's knot q = 1 which is a grid node).  Tolerance 1e-9.
TEST(SphKernels, NormalisationIntegral)
{
    for (KernelType type : {KernelType::WendlandC2, KernelType::CubicSpline})
    {
        for (int dim : {2, 3})
        {
            const Parameters<double> p = kernelParameters(type, dim, 1.5);
            const SmoothingKernel<double> W(p);
            const int n = 20000;
            const double R = 2 * p.h, dr = R / n;
            double sum = 0;
            for (int k = 0; k <= n; ++k)
            {
                const double r = k * dr;
                const double f = (dim == 2 ? 2 * M_PI * r : 4 * M_PI * r * r) * W.value(r);
                sum += f * ((k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2));
            }
            EXPECT_NEAR(sum * dr / 3, 1.0, 1e-9) << kernelName(type) << " " << dim << "-D";
        }
    }
}

// F = (dW/dr)/r against a central difference of W (step 1e-6 h, truncation error ~1e-12 h^-2
// relative); tolerance 1e-6 relative to max |dW/dr|.  Also W = 0 and F = 0 beyond 2h.
TEST(SphKernels, GradientMatchesDerivative)
{
    for (KernelType type : {KernelType::WendlandC2, KernelType::CubicSpline})
    {
        for (int dim : {2, 3})
        {
            const Parameters<double> p = kernelParameters(type, dim, 1.3);
            const SmoothingKernel<double> W(p);
            const double e = 1e-6 * p.h;
            double scale = 0;
            for (double q = 0.05; q < 2; q += 0.05)
            {
                scale = std::max(scale, std::fabs(W.gradF(q * p.h) * q * p.h));
            }
            for (double q = 0.05; q < 1.999; q += 0.0731)
            {
                const double r = q * p.h;
                const double fd = (W.value(r + e) - W.value(r - e)) / (2 * e);
                EXPECT_NEAR(W.gradF(r) * r, fd, 1e-6 * scale) << kernelName(type) << " q = " << q;
            }
            EXPECT_EQ(W.value(2.0001 * p.h), 0.0);
            EXPECT_EQ(W.gradF(2.0001 * p.h), 0.0);
        }
    }
}

namespace
{

struct LatticeSums
{
    double shepard = 0;             // sum V W
    double gradient[3] = {0, 0, 0}; // sum V grad W
    double moment[3][3] = {};       // sum V (x_j - x_i) (x) grad_i W
};

LatticeSums latticeSums(const Parameters<double>& p)
{
    const SmoothingKernel<double> W(p);
    const double dp = p.dp, V = std::pow(dp, p.dimension);
    const int m = int(std::ceil(2 * p.h / dp)) + 1;
    LatticeSums s;
    const int ym = p.dimension == 3 ? m : 0;
    for (int i = -m; i <= m; ++i)
    {
        for (int j = -ym; j <= ym; ++j)
        {
            for (int k = -m; k <= m; ++k)
            {
                // x_i at the origin, x_j on the lattice; r_ij = x_i - x_j.
                const double xj[3] = {i * dp, j * dp, k * dp};
                const double r = std::sqrt(xj[0] * xj[0] + xj[1] * xj[1] + xj[2] * xj[2]);
                s.shepard += V * W.value(r);
                const double F = W.gradF(r);
                for (int a = 0; a < 3; ++a)
                {
                    const double grad = -F * xj[a]; // F r_ij, r_ij = -x_j
                    s.gradient[a] += V * grad;
                    for (int b = 0; b < 3; ++b)
                    {
                        s.moment[b][a] += V * xj[b] * grad;
                    }
                }
            }
        }
    }
    return s;
}

} // namespace

// On a regular lattice with h = 1.5 dp (the default used by the engine's tests):
//  - sum_j V_j grad W_ij = 0 exactly by symmetry (round-off: 1e-9 of 1/h),
//  - sum_j V_j W_ij = 1 and sum_j V_j (x_j - x_i) (x) grad_i W_ij = I within 1.5%: the lattice
//    quadrature at h/dp = 1.5 is accurate to about 1e-2 (measured: Wendland 2-D 0.5% and 0.26%,
//    the 3-D cubic spline's moment 1.0%, the worst); off-diagonal terms vanish by symmetry.
TEST(SphKernels, LatticeConsistency)
{
    for (KernelType type : {KernelType::WendlandC2, KernelType::CubicSpline})
    {
        for (int dim : {2, 3})
        {
            const Parameters<double> p = kernelParameters(type, dim, 1.5);
            const LatticeSums s = latticeSums(p);
            const std::string what =
                std::string(kernelName(type)) + " " + std::to_string(dim) + "-D";
            EXPECT_NEAR(s.shepard, 1.0, 0.015) << what;
            for (int a = 0; a < 3; ++a)
            {
                EXPECT_NEAR(s.gradient[a], 0.0, 1e-9 / p.h) << what;
                for (int b = 0; b < 3; ++b)
                {
                    if (dim == 2 && (a == 1 || b == 1))
                    {
                        continue;
                    }
                    EXPECT_NEAR(s.moment[a][b], a == b ? 1.0 : 0.0, a == b ? 0.015 : 1e-12) << what;
                }
            }
        }
    }
}
