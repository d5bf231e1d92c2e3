#pragma once
// Saturated sediment as one SPH phase (Fourtakas & Rogers 2016, section 2.3): the mixture of
// grains and pore water has the saturated density rho_sat = n rho_w + (1 - n) rho_s (n the
// porosity), and the generalised Darcy law gives the drag between the pore water and the
// skeleton, S = K (u_w - u_s) with K = n gamma_w / k (gamma_w = rho_w |g|, k the permeability).

#include "core/HostDevice.H"

namespace scour::sph
{

template <class Real> SPH_HD Real saturatedDensity(Real porosity, Real rhoWater, Real rhoGrain)
{
    return porosity * rhoWater + (Real(1) - porosity) * rhoGrain;
}

// K = n rho_w |g| / k [kg m^-3 s^-1]: force per unit volume per unit relative velocity.
template <class Real>
SPH_HD Real darcyCoefficient(Real porosity, Real rhoWater, Real gravity, Real permeability)
{
    return porosity * rhoWater * gravity / permeability;
}

} // namespace scour::sph
