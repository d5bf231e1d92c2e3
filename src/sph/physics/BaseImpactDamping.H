#pragma once
// The artificial viscosity of a Coulomb-friction sediment's wall pairs as an impact damping of
// its base (PhaseParameters::baseImpactDamping, sphProperties `baseImpactDamping yes;` in a
// sediment phase with wallFriction coulomb or staticCoulomb): on the base only the part of the
// wall pairs' artificial acceleration along the base's normal is applied; on a side wall all of
// it (as without the option).
//
// Why.  The Monaghan term of a pair (ArtificialViscosity.H) acts along the pair's separation on
// an approaching pair.  A particle sliding over the wall particles approaches the ones ahead of
// it, so on the base the term has a tangential part, a drag of order alpha c0 h / r^2 times the
// approach speed: it scales with the numerical sound speed c0, not with the grain's weight, and
// it is a friction beside the base's Coulomb law (WallFriction.H), which alone should say how a
// sliding grain is held (taking it away, `wallArtificialViscosity 0`, lengthened the a = 6
// collapse by 0.78 -> 0.92 of Lube et al.'s law: docs/sedimentModel.md, "Granular collapse
// (session 8)").  Its normal part is different: it damps the approach of a particle to the base,
// the inelastic normal contact of grains with a floor (a grain or a dense granular flow that
// hits the floor does not rebound; its normal momentum is lost), which nothing else in the
// model supplies: the walls' pressure term is a spring (the weakly compressible EOS), and the
// viscous wall term's normal part carries the particle's own mu(I) p / |gammaDot|, near zero
// for a grain ahead of the front.  Without it (session 8's model) the particles at the tip of a
// thin front, squeezed between the layer and the floor as it settles, sink into the walls'
// pressure cushion and slide on ahead of the deposit at 0.45 g where Coulomb's law on their
// weight gives tan(32 deg) g = 0.62 g (docs/sedimentModel.md, "Granular collapse (session 9)").
// So on the base the normal part is kept, the tangential part left to the friction law.
//
// And it is counted in the Coulomb law's normal force N: while the damping's push carries part of
// a sinking particle's weight, the walls' pressure term alone is less than that weight, and the
// bound tan(phi) N with it (measured: with the normal part applied but not counted in N the lone
// particles slid at 0.25-0.4 g; counted, they decelerate at 0.6-1 g and stay within about 2 dp of
// the deposit).
//
// The base: walls whose pressure acceleration on the particle is within 45 degrees of -g
// (wallIsBase, WallFriction.H), the same walls as the Coulomb law's.

#include "core/HostDevice.H"
#include "core/Vec3.H"
#include "physics/WallFriction.H"

namespace scour::sph
{

// artificialWall, pressureWall: the sums over the wall neighbours of particle i of the artificial
// viscosity's and the pressure term's accelerations; gravity: the body acceleration g.  Returns
// the wall pairs' artificial acceleration to apply; onBase: whether the walls are its base, where
// that acceleration lies along the base's normal and is part of the base's normal contact force
// (the N of the Coulomb law, WallFriction.H: a grain's friction on a floor is bounded by the
// whole normal force that holds it, the dissipative part of an impact included).
template <class Real>
SPH_HD Vec3<Real> baseImpactDamping(const Vec3<Real>& artificialWall,
                                    const Vec3<Real>& pressureWall, const Vec3<Real>& gravity,
                                    bool& onBase)
{
    Vec3<Real> n{0, 0, 0};
    Real pn = 0;
    onBase = wallIsBase(pressureWall, gravity, n, pn);
    if (!onBase)
    {
        return artificialWall;
    }
    // Only approaching pairs carry the artificial term, each a push away from its wall particle:
    // on a base its normal part is away from the base, the direction of the pressure's n.
    const Real an = dot(artificialWall, n);
    return n * (an > Real(0) ? an : Real(0));
}

} // namespace scour::sph
