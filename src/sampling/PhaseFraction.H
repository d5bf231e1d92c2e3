#pragma once
// The SPH phase fraction ("alpha") of a point, what sphToFoam writes as alpha.water and
// alpha.sediment.
//
// Particles are sorted into three groups: the liquid phases (water), the sediment phases and the
// boundary (wall) particles.  With the kernel sums S_k = sum_{j in k} V_j W(|x - x_j|) of
// ParticleSampler and the reference S_ref = referenceKernelSum(kernel), the kernel sum of a
// complete support filled with an unperturbed lattice of spacing dp (the bulk value),
//
//   alpha_k(x) = 0                                                  where S_boundary >= S_ref/2,
//   alpha_k(x) = clip( S_k / max(S_water + S_sediment, S_ref - S_boundary), 0, 1 )  elsewhere.
//
// Why:
//  * In the bulk of phase k the support is full: S_k = S_water + S_sediment ~ S_ref and
//    alpha_k = 1 (V_j = m_j/rho_j keeps the sum at S_ref under compression to first order; the
//    lattice ripple above S_ref is clipped).
//  * At a free surface half the support is empty: S_k ~ S_ref/2 and alpha_k ~ 0.5, going
//    smoothly from 1 to 0 over 2h across it; cells cut by the surface get a fractional alpha
//    as interFoam's do, and alpha = 0.5 is the surface (the kernel sum of a half-space is half
//    the full one).  A point of the empty part of the mesh gets 0.
//  * At a wall the part of the support the fluid cannot fill is filled by the boundary particles
//    (DBC/mDBC layers): S_ref - S_boundary is what the fluid can at most fill there, so a wetted
//    wall cell stays at alpha = 1 instead of dropping to ~0.5 as at a free surface, and at the
//    contact line of a free surface with a wall (S_fluid ~ S_ref/4, S_boundary ~ S_ref/2)
//    alpha ~ 0.5.
//  * S_boundary >= S_ref/2 means the point lies beyond the wall surface (halfway between the
//    wall particles and the fluid, where the boundary sum is half the bulk one): inside the
//    solid, so no fluid.  Without this cut both terms of the ratio go to 0 there and alpha
//    would stay ~1 up to 2h into the wall, adding ~h of water along every wetted wall when
//    the wall layers lie inside the mesh.  The cut also removes alpha from mesh cells within
//    ~0.3 h of both walls of a concave corner (where S_boundary ~ 3/4 S_ref): a corner cell or
//    none.  Without wall particles near a mesh wall alpha drops towards 0.5 there, as at a
//    surface.
//  * Where two phases meet (the bed under water) the denominator is the sum of both, so
//    alpha_water + alpha_sediment = 1 across the interface and each is ~0.5 on it.
// alpha_water + alpha_sediment <= 1 everywhere; isolated particles (splashes) give small
// alphas (one particle: V W(0) / S_ref = 0.25 in 2-D with Wendland, coefh 1.5).

#include "SamplingKernel.H"

namespace scour::sampling
{

// The phase groups of a cloud sampled for alphas.
enum PhaseGroup : int
{
    waterGroup = 0,
    sedimentGroup = 1,
    boundaryGroup = 2,
    nPhaseGroups = 3
};

// The Shepard mask of the fluid groups (water and sediment).
inline constexpr unsigned fluidGroupsMask = (1u << waterGroup) | (1u << sedimentGroup);

// S_ref: the smallest of the kernel sums sum_k dp^d W(|x0 - k dp|) over the infinite cubic
// (square) lattice, taken at a lattice node, an edge midpoint, a face centre and (3-D) a cell
// centre: the bulk kernel sum of an unperturbed lattice wherever the point lies in it, so that
// alpha is exactly 1 in the bulk of an unperturbed cloud.
double referenceKernelSum(const SamplingKernel& kernel);

// alpha_k from the sums, as defined above (0 where the denominator vanishes).
double phaseFraction(double phaseSum, double fluidSum, double boundarySum, double reference);

} // namespace scour::sampling
