#pragma once
// Particle shifting, Lind et al. (2012), J. Comput. Phys. 231:1499, with the diffusion
// coefficient of Skillen et al. (2013), Comput. Methods Appl. Mech. Engrg. 265:163:
//   dr_i = -D grad C_i,  D = A h |u_i| dt,  A = 2,
//   grad C_i = sum_j V_j [1 + R (W_ij / W(dp))^n] grad_i W_ij   (Lind et al. 2012 eq. 13, R = 0.2,
//   n = 4: the tensile-instability term),
// and at the free surface (FreeSurfaceDetection) only the component tangential to it
// (Lind et al. 2012 sec. 3.3): dr <- (I - n n) dr with n = -grad C / |grad C|.
// The displacement is capped at shiftingMaxFraction * dp so that a large velocity cannot throw a
// particle across its neighbours.

#include "core/HostDevice.H"
#include "core/Parameters.H"
#include "core/Vec3.H"

#include <cmath>

namespace scour::sph
{

template <class Real> struct ParticleShifting
{
    Real A, h, tensileR, tensileN, invWdp, maxDisplacement;

    SPH_HD explicit ParticleShifting(const Parameters<Real>& p)
        : A(p.shiftingA), h(p.h), tensileR(p.shiftingTensileR), tensileN(p.shiftingTensileN),
          invWdp(Real(1) / p.wDp), maxDisplacement(p.shiftingMaxFraction * p.dp)
    {
    }

    // Contribution of neighbour j to grad C_i.
    SPH_HD Vec3<Real> gradientTerm(Real volumej, Real W, Real F, const Vec3<Real>& rij) const
    {
        const Real ratio = W * invWdp;
        const Real ratio2 = ratio * ratio;
        const Real tensile = tensileN == Real(4) ? ratio2 * ratio2 : std::pow(ratio, tensileN);
        return rij * (volumej * (Real(1) + tensileR * tensile) * F);
    }

    // The displacement over a step dt.
    SPH_HD Vec3<Real> displacement(const Vec3<Real>& gradC, bool freeSurface, Real speed,
                                   Real dt) const
    {
        Vec3<Real> dr = gradC * (-A * h * speed * dt);
        if (freeSurface)
        {
            const Real g2 = norm2(gradC);
            if (g2 > Real(0))
            {
                const Vec3<Real> n = gradC * (Real(1) / std::sqrt(g2)); // sign irrelevant
                dr -= n * dot(dr, n);
            }
        }
        const Real len2 = norm2(dr);
        if (len2 > maxDisplacement * maxDisplacement)
        {
            dr *= maxDisplacement / std::sqrt(len2);
        }
        return dr;
    }
};

} // namespace scour::sph
