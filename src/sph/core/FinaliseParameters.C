#include "core/FinaliseParameters.H"

#include "kernels/SmoothingKernel.H"
#include "physics/FreeSurfaceDetection.H"

#include <cmath>
#include <stdexcept>
#include <string>

namespace scour::sph
{

template <class Real> void finaliseParameters(Parameters<Real>& p)
{
    if (p.dimension != 2 && p.dimension != 3)
    {
        throw std::invalid_argument("sph: dimension must be 2 or 3, not " +
                                    std::to_string(p.dimension));
    }
    if (!(p.dp > Real(0)) || !(p.coefh > Real(0)) || !(p.rho0 > Real(0)) || !(p.c0 > Real(0)) ||
        !(p.gamma > Real(0)))
    {
        throw std::invalid_argument("sph: dp, coefh, rho0, c0 and gamma must be positive");
    }
    if (p.numMotions < 0 || p.numMotions > maxPrescribedMotions)
    {
        throw std::invalid_argument("sph: at most " + std::to_string(maxPrescribedMotions) +
                                    " prescribed motions");
    }
    p.h = p.coefh * p.dp;
    p.support = Real(2) * p.h;
    p.B = p.c0 * p.c0 * p.rho0 / p.gamma;
    p.eta2 = Real(0.01) * p.h * p.h;
    p.kernelAlpha = kernelNormalisation(p.kernel, p.dimension, p.h);
    const SmoothingKernel<Real> kernel(p);
    p.wDp = kernel.value(p.dp);
    p.freeSurfaceDivr = p.freeSurfaceThreshold > Real(0)
                            ? p.freeSurfaceThreshold
                            : FreeSurfaceDetection::defaultThreshold<Real>(p.dimension);
    if (p.dimension == 2)
    {
        p.gravity.y = 0;
        p.bodyForce.y = 0;
        p.periodic[1] = 0;
    }
}

template <class To, class From> Parameters<To> convertParameters(const Parameters<From>& s)
{
    Parameters<To> d;
    d.dimension = s.dimension;
    d.kernel = s.kernel;
    d.dp = To(s.dp);
    d.coefh = To(s.coefh);
    d.cellSizeMode = s.cellSizeMode;
    d.rho0 = To(s.rho0);
    d.c0 = To(s.c0);
    d.gamma = To(s.gamma);
    d.pressureGradient = s.pressureGradient;
    d.viscosity = s.viscosity;
    d.alpha = To(s.alpha);
    d.nu = To(s.nu);
    d.viscosityBoundaryFactor = To(s.viscosityBoundaryFactor);
    d.smagorinsky = To(s.smagorinsky);
    d.blin = To(s.blin);
    d.diffusion = s.diffusion;
    d.delta = To(s.delta);
    d.gravity = {To(s.gravity.x), To(s.gravity.y), To(s.gravity.z)};
    d.bodyForce = {To(s.bodyForce.x), To(s.bodyForce.y), To(s.bodyForce.z)};
    d.shifting = s.shifting;
    d.shiftingA = To(s.shiftingA);
    d.shiftingMaxFraction = To(s.shiftingMaxFraction);
    d.shiftingTensileR = To(s.shiftingTensileR);
    d.shiftingTensileN = To(s.shiftingTensileN);
    d.freeSurfaceThreshold = To(s.freeSurfaceThreshold);
    d.boundary = s.boundary;
    d.mdbcNoSlip = s.mdbcNoSlip;
    d.numMotions = s.numMotions;
    for (int k = 0; k < maxPrescribedMotions; ++k)
    {
        d.motion[k].velocity = {To(s.motion[k].velocity.x), To(s.motion[k].velocity.y),
                                To(s.motion[k].velocity.z)};
        d.motion[k].tStart = s.motion[k].tStart;
        d.motion[k].tEnd = s.motion[k].tEnd;
    }
    d.integrator = s.integrator;
    d.verletEulerEvery = s.verletEulerEvery;
    d.cfl = To(s.cfl);
    d.dtMin = To(s.dtMin);
    d.dtFixed = To(s.dtFixed);
    d.rhoMinFactor = To(s.rhoMinFactor);
    d.rhoMaxFactor = To(s.rhoMaxFactor);
    d.speedMax = To(s.speedMax);
    d.domainMin = s.domainMin;
    d.domainMax = s.domainMax;
    for (int k = 0; k < 3; ++k)
    {
        d.periodic[k] = s.periodic[k];
    }
    d.h = To(s.h);
    d.support = To(s.support);
    d.B = To(s.B);
    d.eta2 = To(s.eta2);
    d.kernelAlpha = To(s.kernelAlpha);
    d.wDp = To(s.wDp);
    d.freeSurfaceDivr = To(s.freeSurfaceDivr);
    return d;
}

template void finaliseParameters(Parameters<float>&);
template void finaliseParameters(Parameters<double>&);
template Parameters<float> convertParameters(const Parameters<float>&);
template Parameters<float> convertParameters(const Parameters<double>&);
template Parameters<double> convertParameters(const Parameters<float>&);
template Parameters<double> convertParameters(const Parameters<double>&);

} // namespace scour::sph
