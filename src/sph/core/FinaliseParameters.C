#include "core/FinaliseParameters.H"

#include "kernels/SmoothingKernel.H"
#include "physics/DruckerPragerYield.H"
#include "physics/FreeSurfaceDetection.H"
#include "physics/MuIRheology.H"
#include "physics/SaturatedSediment.H"

#include <cmath>
#include <stdexcept>
#include <string>

namespace scour::sph
{

namespace
{

// mu(I) (physics/MuIRheology.H): mu_s defaults to tan(phi), mu_2 to mu_s plus the friction
// increment of Jop et al.'s (2006) glass beads, tan(32.76 deg) - tan(20.9 deg); rho_s to the
// phase's grain density.  mu_s is the static friction of the shear plane, so it is the yield
// cone's alpha_phi (the shear-plane match; the planeStrain constants belong to another stress).
template <class Real> void finaliseMuI(PhaseParameters<Real>& ph, int k)
{
    const std::string name = "sph: mu(I) rheology of phase " + std::to_string(k) + ": ";
    if (ph.yieldMatch != YieldMatch::ShearPlane)
    {
        throw std::invalid_argument(name + "needs the shearPlane yield match (mu_s is the "
                                           "friction of the plane of shear)");
    }
    if (!(ph.muS > Real(0)))
    {
        ph.muS = std::tan(ph.frictionAngle);
    }
    if (!(ph.mu2 > Real(0)))
    {
        ph.mu2 = ph.muS + Real(muIDefaultFrictionIncrement());
    }
    if (!(ph.muIGrainDensity > Real(0)))
    {
        ph.muIGrainDensity = ph.grainDensity;
    }
    if (!(ph.muS > Real(0)) || !(ph.mu2 >= ph.muS))
    {
        throw std::invalid_argument(name + "needs 0 < mu_s <= mu_2");
    }
    if (!(ph.muI0 > Real(0)) || !(ph.muIGrainDiameter > Real(0)) || !(ph.muIGrainDensity > Real(0)))
    {
        throw std::invalid_argument(name + "I0, the grain diameter and the grain density must be "
                                           "positive");
    }
    ph.yieldAlpha = ph.muS;
}

// The phases: one liquid from rho0/c0/gamma/nu when none are given; otherwise phase 0 is the
// reference of the walls (rho0, c0, gamma copied from it).  Sediment phases get their saturated
// density, the Drucker-Prager constants and the Darcy coefficient.
template <class Real> void finalisePhases(Parameters<Real>& p)
{
    if (p.numPhases == 0)
    {
        p.numPhases = 1;
        p.phase[0] = PhaseParameters<Real>{};
        p.phase[0].rho0 = p.rho0;
        p.phase[0].c0 = p.c0;
        p.phase[0].gamma = p.gamma;
        p.phase[0].nu = p.nu;
    }
    if (p.numPhases < 0 || p.numPhases > maxPhases)
    {
        throw std::invalid_argument("sph: between 1 and " + std::to_string(maxPhases) +
                                    " phases, not " + std::to_string(p.numPhases));
    }
    p.liquidPhase = -1;
    for (int k = 0; k < p.numPhases; ++k)
    {
        if (p.phase[k].kind == PhaseKind::Liquid && p.liquidPhase < 0)
        {
            p.liquidPhase = k;
        }
    }
    bool sediment = false;
    for (int k = 0; k < p.numPhases; ++k)
    {
        PhaseParameters<Real>& ph = p.phase[k];
        if (ph.kind == PhaseKind::Sediment)
        {
            sediment = true;
            if (p.liquidPhase < 0)
            {
                throw std::invalid_argument(
                    "sph: a sediment phase needs a liquid phase (its pore water)");
            }
            if (!(ph.porosity > Real(0) && ph.porosity < Real(1)))
            {
                throw std::invalid_argument("sph: porosity of phase " + std::to_string(k) +
                                            " must lie in (0, 1)");
            }
            if (ph.grainDensity > Real(0))
            {
                ph.rho0 =
                    saturatedDensity(ph.porosity, p.phase[p.liquidPhase].rho0, ph.grainDensity);
            }
        }
        if (!(ph.rho0 > Real(0)) || !(ph.c0 > Real(0)) || !(ph.gamma > Real(0)))
        {
            throw std::invalid_argument("sph: rho0, c0 and gamma of phase " + std::to_string(k) +
                                        " must be positive");
        }
        ph.B = ph.c0 * ph.c0 * ph.rho0 / ph.gamma;
        if (ph.kind != PhaseKind::Sediment || ph.artificialAlpha < Real(0))
        {
            ph.artificialAlpha = p.alpha; // the sediment's own only where given
        }
        if (ph.kind != PhaseKind::Sediment || ph.wallArtificialAlpha < Real(0))
        {
            ph.wallArtificialAlpha = ph.artificialAlpha;
        }
    }
    for (int k = 0; k < p.numPhases; ++k)
    {
        PhaseParameters<Real>& ph = p.phase[k];
        if (ph.kind != PhaseKind::Sediment)
        {
            continue;
        }
        const DruckerPragerYield<Real> dp(ph.frictionAngle, ph.cohesion, ph.yieldMatch);
        ph.yieldAlpha = dp.alpha;
        ph.yieldKappa = dp.kappa;
        if (ph.rheology == RheologyModel::MuI)
        {
            finaliseMuI(ph, k);
        }
        const Real gmag = std::sqrt(p.gravity.x * p.gravity.x + p.gravity.y * p.gravity.y +
                                    p.gravity.z * p.gravity.z);
        ph.seepageCoefficient =
            ph.permeability > Real(0)
                ? darcyCoefficient(ph.porosity, p.phase[p.liquidPhase].rho0, gmag, ph.permeability)
                : Real(0);
    }
    if (p.liquidPhase < 0)
    {
        p.liquidPhase = 0;
    }
    p.rho0 = p.phase[0].rho0;
    p.c0 = p.phase[0].c0;
    p.gamma = p.phase[0].gamma;
    p.multiphase = (p.numPhases > 1 || sediment) ? 1 : 0;
    if (p.multiphase && p.viscosity == ViscosityModel::LaminarSps)
    {
        throw std::invalid_argument(
            "sph: the laminarSPS viscosity is not available with sediment or several phases "
            "(use laminar or artificial)");
    }
    if (p.viscosity != ViscosityModel::Artificial)
    {
        p.nu = p.phase[p.liquidPhase].nu;
    }
}

} // namespace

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
    finalisePhases(p);
    p.h = p.coefh * p.dp;
    p.support = Real(2) * p.h;
    p.support2 = p.support * p.support;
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
    // The pore-pressure sweep's wetting ramp p_wet = rho_w |g| dp (PorePressure.H); without
    // gravity standard gravity sets its scale.
    const Real g = norm(p.gravity) > Real(0) ? norm(p.gravity) : Real(9.81);
    p.invWettingPressure = Real(1) / (p.phase[p.liquidPhase].rho0 * g * p.dp);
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
    d.numPhases = s.numPhases;
    for (int k = 0; k < maxPhases; ++k)
    {
        const PhaseParameters<From>& a = s.phase[k];
        PhaseParameters<To>& b = d.phase[k];
        b.kind = a.kind;
        b.rho0 = To(a.rho0);
        b.c0 = To(a.c0);
        b.gamma = To(a.gamma);
        b.nu = To(a.nu);
        b.porosity = To(a.porosity);
        b.grainDensity = To(a.grainDensity);
        b.frictionAngle = To(a.frictionAngle);
        b.cohesion = To(a.cohesion);
        b.yieldMatch = a.yieldMatch;
        b.rheology = a.rheology;
        b.consistency = To(a.consistency);
        b.powerIndex = To(a.powerIndex);
        b.papanastasiouM = To(a.papanastasiouM);
        b.muMax = To(a.muMax);
        b.muS = To(a.muS);
        b.mu2 = To(a.mu2);
        b.muI0 = To(a.muI0);
        b.muIGrainDiameter = To(a.muIGrainDiameter);
        b.muIGrainDensity = To(a.muIGrainDensity);
        b.permeability = To(a.permeability);
        b.suspension = a.suspension;
        b.cvMax = To(a.cvMax);
        b.holdUnyielded = a.holdUnyielded;
        b.wallFriction = a.wallFriction;
        b.artificialAlpha = To(a.artificialAlpha);
        b.wallArtificialAlpha = To(a.wallArtificialAlpha);
        b.baseImpactDamping = a.baseImpactDamping;
        b.B = To(a.B);
        b.yieldAlpha = To(a.yieldAlpha);
        b.yieldKappa = To(a.yieldKappa);
        b.seepageCoefficient = To(a.seepageCoefficient);
    }
    d.porePressure = s.porePressure;
    d.pressureGradient = s.pressureGradient;
    d.viscosity = s.viscosity;
    d.alpha = To(s.alpha);
    d.nu = To(s.nu);
    d.viscosityBoundaryFactor = To(s.viscosityBoundaryFactor);
    d.sedimentPairs = s.sedimentPairs;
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
    d.mdbcScaledSystem = s.mdbcScaledSystem;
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
    d.support2 = d.support * d.support; // the product in To, as finaliseParameters forms it
    d.B = To(s.B);
    d.eta2 = To(s.eta2);
    d.kernelAlpha = To(s.kernelAlpha);
    d.wDp = To(s.wDp);
    d.freeSurfaceDivr = To(s.freeSurfaceDivr);
    d.invWettingPressure = To(s.invWettingPressure);
    d.multiphase = s.multiphase;
    d.liquidPhase = s.liquidPhase;
    return d;
}

template void finaliseParameters(Parameters<float>&);
template void finaliseParameters(Parameters<double>&);
template Parameters<float> convertParameters(const Parameters<float>&);
template Parameters<float> convertParameters(const Parameters<double>&);
template Parameters<double> convertParameters(const Parameters<float>&);
template Parameters<double> convertParameters(const Parameters<double>&);

} // namespace scour::sph
