#pragma once
// The particle arrays as raw pointers (structure of arrays), the argument of every per-particle
// SPH_HD function.  Each backend owns the storage (std::vector on the CPU, device memory on the
// GPU) and fills a view.  Particles are sorted by cell: index i is the sorted position, id[i]
// the original particle number.
//
// "Persistent" arrays carry the state from step to step and are permuted by the sort
// (copyParticle lists them); "scratch" arrays are outputs of one phase, recomputed every step.

#include "core/HostDevice.H"
#include "core/Real4.H"
#include "core/SymTensor.H"
#include "core/Vec3.H"

#include <cstdint>

namespace scour::sph
{

template <class Real> struct ParticleView
{
    unsigned n = 0; // active particles

    // --- persistent
    // The position is the cell (cellKey) and the offset from the cell's origin (relPosMass.xyz,
    // Real): no global position is stored (neighbours/CellGrid.H: cellPosition, splitPosition;
    // a 30 m domain at dp = 1 mm keeps float accuracy, the offset being < one cell).
    Real4<Real>* relPosMass = nullptr; // xyz: offset from the origin of its cell; w: mass
    Real4<Real>* velRho = nullptr;     // xyz: velocity; w: density
    std::uint32_t* type = nullptr;     // ParticleType code
    std::uint32_t* id = nullptr;       // original particle number
    // Symplectic: offset at the start of the step, from the origin of the same cell as relPosMass
    // (the sort between predictor and corrector re-bins both together); Verlet: null.
    Vec3<Real>* pos0 = nullptr;
    Real4<Real>* velRho0 = nullptr;    // Symplectic: start of step; Verlet: previous step (n-1)
    Vec3<Real>* ghostOffset = nullptr; // mDBC: ghost node minus particle position (walls only)
    // The stress of the previous force evaluation: the SPS stress (laminarSPS) or the viscous
    // stress 2 mu D' of the multiphase model (null when neither is on).
    SymTensor<Real>* stress = nullptr;
    Real* porePressure = nullptr; // multiphase: pore-water pressure of sediment (PorePressure.H)
    // multiphase: the apparent viscosity mu [Pa s] of the previous force evaluation (liquid: rho0
    // nu), read by the neighbours in the viscous term of the next one (ComputeInteraction.H).
    Real* viscosity = nullptr;
    int* exclusion = nullptr; // ExclusionReason, 0 while the particle is in

    // --- persistent too, sorted as the sort's keys (not by copyParticle)
    std::uint32_t* cellKey = nullptr; // cell of the particle (numCells: excluded)

    // --- per step
    Real4<Real>* accDrho = nullptr; // xyz: acceleration; w: drho/dt
    // xyz: shifting concentration gradient; w: div(r).  Null when shifting is off (nothing reads
    // it then; computeInteraction writes it only when non-null: 16 B a particle less).
    Real4<Real>* shiftDivr = nullptr;
    SymTensor<Real>* strain = nullptr; // strain rate (laminarSPS and multiphase only)
    Real* viscDt = nullptr;            // max_j |u_ij . r_ij| / (r_ij^2 + eta^2) (time step)
    // multiphase only: computeInteraction writes {next pore pressure, 0, c_v, 0};
    // updateSedimentState turns it into {skeleton pressure, apparent viscosity mu, c_v,
    // strain-rate magnitude |gammaDot|} and sets yielded (1: yielded sediment).
    Real4<Real>* sediment = nullptr;
    std::uint8_t* yielded = nullptr;
    // The (pressure, sound speed) of every particle from its density, written before the force
    // evaluation that reads them (computeParticleEos, interaction/ParticleEquationOfState.H;
    // computeInteraction with ParticleEos = true reads a neighbour's there instead of evaluating
    // its EOS at every pair).  Null where the backend evaluates the EOS a pair.
    Real2<Real>* pressureSound = nullptr;
};

// Copies the persistent state of particle s of view src to slot d of view dst (the permutation
// after the sort; both backends use it so that CPU and GPU keep the same order).
template <class Real>
SPH_HD void copyParticle(const ParticleView<Real>& dst, unsigned d, const ParticleView<Real>& src,
                         unsigned s)
{
    dst.relPosMass[d] = src.relPosMass[s];
    dst.velRho[d] = src.velRho[s];
    dst.type[d] = src.type[s];
    dst.id[d] = src.id[s];
    if (src.pos0 != nullptr)
    {
        dst.pos0[d] = src.pos0[s];
    }
    dst.velRho0[d] = src.velRho0[s];
    dst.ghostOffset[d] = src.ghostOffset[s];
    if (src.stress != nullptr)
    {
        dst.stress[d] = src.stress[s];
    }
    if (src.porePressure != nullptr)
    {
        dst.porePressure[d] = src.porePressure[s];
    }
    if (src.viscosity != nullptr)
    {
        dst.viscosity[d] = src.viscosity[s];
    }
    dst.exclusion[d] = src.exclusion[s];
}

} // namespace scour::sph
