#pragma once
// The artificial viscosity coefficient of a pair with a sediment particle
// (PhaseParameters::artificialAlpha, sphProperties `artificialViscosity <alpha>;` in a sediment
// phase; finaliseParameters sets it to sphDict's alpha when it is not given, so that the default
// is unchanged).  Why a coefficient of its own: the Monaghan (1992) term (ArtificialViscosity.H)
// is a numerical bulk and shear viscosity that stabilises the liquid; in the sediment the
// rheology (HBP or mu(I), SedimentRheology.H, MuIRheology.H) is the material's whole stress, and
// the artificial term adds a dissipation of order alpha c0 h rho on every approaching pair, which
// in the fast spreading of a collapsing column takes energy that the frictional stress alone
// should account for (docs/sedimentModel.md, "Granular collapse (session 8)").
//
// The pair's coefficient: the sediment phase's when one particle of the pair is sediment, the
// smaller of the two when both are, sphDict's alpha otherwise; symmetric in i and j, so the pair
// forces stay equal and opposite.  A wall neighbour of a sediment particle: the phase's wall
// coefficient (PhaseParameters::wallArtificialAlpha, sphProperties `wallArtificialViscosity`;
// default its artificialAlpha): on a Coulomb base the artificial term of the wall pairs is a
// drag beside the base's friction law, of order alpha c0 h / r^2 times the approach speed, which
// scales with the numerical sound speed (measured in docs/sedimentModel.md, "Granular collapse
// (session 8)").

#include "core/HostDevice.H"

namespace scour::sph
{

template <class Real>
SPH_HD Real sedimentPairArtificialAlpha(Real alpha, bool sedimentI, Real alphaI, bool sedimentJ,
                                        Real alphaJ)
{
    if (sedimentI && sedimentJ)
    {
        return alphaI < alphaJ ? alphaI : alphaJ;
    }
    return sedimentI ? alphaI : sedimentJ ? alphaJ : alpha;
}

} // namespace scour::sph
