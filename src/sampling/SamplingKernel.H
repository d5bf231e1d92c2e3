#pragma once
// The smoothing kernel of a case, evaluated in case coordinates: the engine's kernel
// (sph/kernels/SmoothingKernel.H, Wendland C2 or cubic spline with h = coefh dp and support 2h)
// with the distance measured as the engine measures it.  In 3-D that is the Euclidean distance.
// A 2-D case moves in a plane of the case coordinates (sphCase/CaseAxes.H) and its particles all
// have the same normal coordinate (the mid-plane of the one-cell-thick mesh), while cell centres,
// probes and sample lines may lie anywhere across the thickness: the normal component of a
// separation is therefore ignored, and the 2-D normalisation of the kernel is used.

#include "core/Parameters.H"
#include "kernels/SmoothingKernel.H"

#include <Eigen/Core>

namespace scour::sampling
{

class SamplingKernel
{
public:
    // "normalAxis": in 2-D the case axis (0 x, 1 y, 2 z) normal to the plane of motion; ignored
    // (and -1) in 3-D.  FatalError for a dimension other than 2 or 3, dp <= 0 or coefh <= 0.
    SamplingKernel(int dimension, sph::KernelType type, double dp, double coefh,
                   int normalAxis = -1);

    int dimension() const { return parameters_.dimension; }
    int normalAxis() const { return normalAxis_; }
    sph::KernelType type() const { return parameters_.kernel; }
    double dp() const { return parameters_.dp; }
    double h() const { return parameters_.h; }
    double support() const { return parameters_.support; }
    // The engine parameters the kernel was built from (dimension, kernel, dp, coefh, h, support,
    // kernelAlpha; the others keep their defaults).
    const sph::Parameters<double>& parameters() const { return parameters_; }

    // W(r).
    double value(double r) const { return kernel_.value(r); }

    // The point as the sampler sees it: the normal coordinate set to 0 in 2-D.
    Eigen::Vector3d project(const Eigen::Vector3d& x) const
    {
        Eigen::Vector3d y = x;
        if (normalAxis_ >= 0)
        {
            y[normalAxis_] = 0;
        }
        return y;
    }

private:
    static sph::Parameters<double> makeParameters(int dimension, sph::KernelType type, double dp,
                                                  double coefh);
    sph::Parameters<double> parameters_;
    int normalAxis_;
    sph::SmoothingKernel<double> kernel_;
};

} // namespace scour::sampling
