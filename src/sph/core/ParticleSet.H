#pragma once
// Host-side particle container, in double whatever the engine's Real: what set-up code fills,
// Backend::uploadParticles reads and Backend::downloadParticles writes.  Header-only (the CUDA
// backend uses it without linking the CPU library).

#include "core/SymTensor.H"
#include "core/Vec3.H"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace scour::sph
{

struct ParticleSet
{
    std::vector<Vec3<double>> position;
    std::vector<Vec3<double>> velocity;
    std::vector<double> density;
    std::vector<double> mass;
    std::vector<std::uint32_t> type; // ParticleType code
    std::vector<std::uint32_t> id;
    std::vector<Vec3<double>> ghostOffset; // mDBC ghost node minus position (walls), else 0

    // The rest of the exact state (for restarts).  Each may be empty: uploadParticles then
    // starts it as a fresh run does.
    std::vector<Vec3<double>> previousVelocity; // Verlet: u^{n-1} (Symplectic: unused)
    std::vector<double> previousDensity;        // Verlet: rho^{n-1}
    std::vector<SymTensor<double>> stress;      // lagged stress: SPS or the multiphase 2 mu D'
    std::vector<double> porePressure;           // multiphase: pore-water pressure (sediment)

    // Outputs of the multiphase model (downloadParticles fills them when it is on, else leaves
    // them empty): per particle skeleton pressure [Pa], apparent viscosity mu [Pa s], sediment
    // volume fraction c_v, strain-rate magnitude |gammaDot| [1/s], and the yield flag.  The
    // apparent viscosity is also restart state: the next force evaluation's viscous term uses it
    // (uploadParticles takes it when it has one value per particle).
    std::vector<double> skeletonPressure, apparentViscosity, volumeFraction, strainRate;
    std::vector<std::uint8_t> yielded;

    std::size_t size() const { return position.size(); }

    // Appends one particle; its id is its index unless given.
    void add(const Vec3<double>& x, const Vec3<double>& u, double rho, double m,
             std::uint32_t typeCode, const Vec3<double>& ghost = {0, 0, 0})
    {
        id.push_back(std::uint32_t(position.size()));
        position.push_back(x);
        velocity.push_back(u);
        density.push_back(rho);
        mass.push_back(m);
        type.push_back(typeCode);
        ghostOffset.push_back(ghost);
    }

    void clear()
    {
        position.clear();
        velocity.clear();
        density.clear();
        mass.clear();
        type.clear();
        id.clear();
        ghostOffset.clear();
        previousVelocity.clear();
        previousDensity.clear();
        stress.clear();
        porePressure.clear();
        skeletonPressure.clear();
        apparentViscosity.clear();
        volumeFraction.clear();
        strainRate.clear();
        yielded.clear();
    }

    // Reserves room for n particles in the basic arrays (position to ghostOffset): a large set-up
    // that knows its count then appends without reallocating (each reallocation copies the
    // arrays and holds both copies for a moment).
    void reserve(std::size_t n)
    {
        position.reserve(n);
        velocity.reserve(n);
        density.reserve(n);
        mass.reserve(n);
        type.reserve(n);
        id.reserve(n);
        ghostOffset.reserve(n);
    }

    // Resizes the basic arrays (position to ghostOffset); the optional ones are left to the caller.
    // A large growth takes each array on its own OpenMP thread: the zero fill of resize is the
    // first touch of the memory, whose page faults dominate the set-up and the download of
    // hundreds of millions of particles when one thread takes them all.
    void resize(std::size_t n)
    {
        const bool parallel = n > size() && n - size() >= 16384;
#pragma omp parallel sections if (parallel)
        {
#pragma omp section
            position.resize(n);
#pragma omp section
            velocity.resize(n);
#pragma omp section
            density.resize(n);
#pragma omp section
            mass.resize(n);
#pragma omp section
            type.resize(n);
#pragma omp section
            id.resize(n);
#pragma omp section
            ghostOffset.resize(n);
        }
    }
};

} // namespace scour::sph
