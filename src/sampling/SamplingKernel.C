#include "SamplingKernel.H"

#include "errors/FatalError.H"

#include <cmath>
#include <string>

namespace scour::sampling
{

sph::Parameters<double> SamplingKernel::makeParameters(int dimension, sph::KernelType type,
                                                       double dp, double coefh)
{
    if (dimension != 2 && dimension != 3)
    {
        throw FatalError("sampling kernel: dimension must be 2 or 3, not " +
                         std::to_string(dimension));
    }
    if (!(dp > 0) || !(coefh > 0) || !std::isfinite(dp * coefh))
    {
        throw FatalError("sampling kernel: dp and coefh must be positive (dp " +
                         std::to_string(dp) + ", coefh " + std::to_string(coefh) + ")");
    }
    // The derived kernel members exactly as sph::finaliseParameters sets them (that function
    // also checks the equation of state, which sampling does not need).
    sph::Parameters<double> p;
    p.dimension = dimension;
    p.kernel = type;
    p.dp = dp;
    p.coefh = coefh;
    p.h = coefh * dp;
    p.support = 2 * p.h;
    p.kernelAlpha = sph::kernelNormalisation(type, dimension, p.h);
    return p;
}

SamplingKernel::SamplingKernel(int dimension, sph::KernelType type, double dp, double coefh,
                               int normalAxis)
    : parameters_(makeParameters(dimension, type, dp, coefh)),
      normalAxis_(dimension == 2 ? normalAxis : -1), kernel_(parameters_)
{
    if (dimension == 2 && (normalAxis < 0 || normalAxis > 2))
    {
        throw FatalError("sampling kernel: a 2-D kernel needs the axis normal to its plane (0, 1 "
                         "or 2), not " +
                         std::to_string(normalAxis));
    }
}

} // namespace scour::sampling
