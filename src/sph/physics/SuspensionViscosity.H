#pragma once
// Suspended sediment (Fourtakas & Rogers 2016, section 2.6; the seed slides): the sediment volume
// fraction around particle i (model.md),
//   c_v,i = sum_{j sediment} V_j W_ij / sum_{j fluid} V_j W_ij   (j = i included, walls not),
// and, for yielded sediment entrained into the water (c_v <= cvMax = 0.3), the Vand (1948)
// viscosity of a Newtonian suspension replaces the HBP rheology:
//   mu_susp = mu_w exp(2.5 c_v / (1 - (39/64) c_v)).
// Sediment with c_v > cvMax (the bed and the shear layer above it) keeps the HBP law.

#include "core/HostDevice.H"

#include <cmath>

namespace scour::sph
{

template <class Real> SPH_HD Real vandViscosity(Real muWater, Real cv)
{
    return muWater * std::exp(Real(2.5) * cv / (Real(1) - Real(39.0 / 64.0) * cv));
}

} // namespace scour::sph
