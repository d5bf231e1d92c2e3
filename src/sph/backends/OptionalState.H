#pragma once
// The optional part of ParticleSet that downloadParticles fills, shared by the backends (the
// CUDA backend copies the device arrays to the host first): Verlet's previous step, the lagged
// stress (SPS or multiphase), the pore pressure and the multiphase outputs.  Arrays of a model
// that is off are left empty.

#include "core/Parameters.H"
#include "core/ParticleSet.H"
#include "core/Real4.H"
#include "core/SymTensor.H"

#include <cstdint>

namespace scour::sph
{

template <class Real>
void fillOptionalState(ParticleSet& ps, const Parameters<Real>& p, unsigned n,
                       const Real4<Real>* velRho0, const SymTensor<Real>* stress,
                       const Real* porePressure, const Real4<Real>* sediment,
                       const std::uint8_t* yielded)
{
    ps.previousVelocity.clear();
    ps.previousDensity.clear();
    ps.stress.clear();
    ps.porePressure.clear();
    ps.skeletonPressure.clear();
    ps.apparentViscosity.clear();
    ps.volumeFraction.clear();
    ps.strainRate.clear();
    ps.yielded.clear();
    if (p.integrator == TimeIntegrator::Verlet && velRho0 != nullptr)
    {
        ps.previousVelocity.resize(n);
        ps.previousDensity.resize(n);
        for (unsigned i = 0; i < n; ++i)
        {
            const Real4<Real>& a = velRho0[i];
            ps.previousVelocity[i] = {double(a.x), double(a.y), double(a.z)};
            ps.previousDensity[i] = double(a.w);
        }
    }
    if ((p.viscosity == ViscosityModel::LaminarSps || p.multiphase) && stress != nullptr)
    {
        ps.stress.resize(n);
        for (unsigned i = 0; i < n; ++i)
        {
            ps.stress[i] = convertSymTensor<double>(stress[i]);
        }
    }
    if (!p.multiphase || porePressure == nullptr || sediment == nullptr || yielded == nullptr)
    {
        return;
    }
    ps.porePressure.resize(n);
    ps.skeletonPressure.resize(n);
    ps.apparentViscosity.resize(n);
    ps.volumeFraction.resize(n);
    ps.strainRate.resize(n);
    ps.yielded.resize(n);
    for (unsigned i = 0; i < n; ++i)
    {
        ps.porePressure[i] = double(porePressure[i]);
        ps.skeletonPressure[i] = double(sediment[i].x);
        ps.apparentViscosity[i] = double(sediment[i].y);
        ps.volumeFraction[i] = double(sediment[i].z);
        ps.strainRate[i] = double(sediment[i].w);
        ps.yielded[i] = yielded[i];
    }
}

} // namespace scour::sph
