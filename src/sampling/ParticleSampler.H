#pragma once
// Kernel interpolation of SPH particle data at arbitrary points (cell centres, probes, points of
// sample lines): for a point x and the particles j within the kernel support 2h,
//
//   kernel sum        S_g(x) = sum_{j in group g} V_j W(|x - x_j|, h)          (per group g)
//   Shepard value     f(x)   = sum_j V_j f_j W(|x - x_j|) / sum_j V_j W(|x - x_j|)
//
// with V_j = m_j / rho_j the particle volume (area per unit depth in 2-D).  The Shepard sums run
// over the particles of the groups selected by a mask (e.g. the fluid phases, not the wall
// particles) whose value of that field is finite: a NaN particle value means "no value" (a field
// known only for some particles) and leaves the particle out of that field's two sums.  Where
// the denominator is zero (no selected particle within 2h) the value is emptyValue (0).
//
// The normalisation (Shepard 1968; Randles & Libersky 1996, "zeroth-order consistency") makes a
// constant field exact wherever one particle is within reach; a linear field is exact only where
// the particle distribution is symmetric about x (the interior of a regular lattice), since the
// error is sum_j V_j W (x_j - x) . grad f / sum_j V_j W, the first moment of the weights.
//
// Neighbour search: the particles are counting-sorted into a uniform grid of cubic cells of size
// 2h (the kernel support), so the particles within 2h of x lie in the 3 x 3 x 3 cells around x's
// cell (3 x 3 in 2-D, whose normal axis has one cell).  The cells are those of the lattice
// through the coordinate origin: a point's sums run over its neighbours in the same order
// whichever other particles the sampler holds.  Points are processed in parallel with
// OpenMP; each point's sums are independent, so the result does not depend on the thread count.
// (The engine's sph/neighbours/CellGrid finds particle-particle pairs on the engine's own
// particle set and coordinates; this grid answers point queries in case coordinates.)
//
//   sampling::ParticleSampler sampler(cloud.position, volumes, kernel);
//   const ParticleField U = ParticleField::vector("U", cloud.velocity);
//   const sampling::Interpolation r = sampler.interpolate(mesh.cellCentres(), {&U});
//   r.value(0, cell, 1);   // U_y at that cell;  r.kernelSum(cell) = sum_j V_j W

#include "SamplingKernel.H"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace scour::sampling
{

// A particle field: nComponents values per particle, in particle order.
struct ParticleField
{
    std::string name;
    int nComponents = 1;
    std::vector<double> values; // size = nParticles * nComponents; NaN: the particle has no value

    static ParticleField scalar(std::string name, std::vector<double> values);
    static ParticleField vector(std::string name, const std::vector<std::array<double, 3>>& values);
    std::size_t size() const { return values.size() / std::size_t(nComponents); }
};

// The result at nPoints points.
struct Interpolation
{
    std::size_t nPoints = 0;
    int nGroups = 1;
    std::vector<std::vector<double>> fields; // per field: nPoints * nComponents values
    std::vector<int> nComponents;            // per field
    std::vector<double> kernelSums;          // nPoints * nGroups: S_g at point i is [i*nGroups+g]

    double value(std::size_t field, std::size_t point, int component = 0) const
    {
        return fields[field][point * std::size_t(nComponents[field]) + std::size_t(component)];
    }
    double kernelSum(std::size_t point, int group) const
    {
        return kernelSums[point * std::size_t(nGroups) + std::size_t(group)];
    }
    // The sum over all groups.
    double kernelSum(std::size_t point) const;
};

class ParticleSampler
{
public:
    // Mask of all groups.
    static constexpr std::uint32_t allGroups = 0xffffffffu;

    // "volumes" V_j = m_j / rho_j (> 0 and finite); "groups" (empty: all particles in group 0)
    // a group index in [0, nGroups) per particle, nGroups <= 32.  FatalError naming the first bad
    // particle on a size mismatch, a non-finite position or volume or a group out of range.
    ParticleSampler(const std::vector<std::array<double, 3>>& positions,
                    const std::vector<double>& volumes, const SamplingKernel& kernel,
                    const std::vector<int>& groups = {}, int nGroups = 1);

    std::size_t nParticles() const { return order_.size(); }
    int nGroups() const { return nGroups_; }
    const SamplingKernel& kernel() const { return kernel_; }
    // The grid's cell size (2h, larger only when a sparse cloud would otherwise need more than
    // max(8 nParticles, 2^20) cells) and cell counts per axis.
    double cellSize() const { return cellSize_; }
    const std::array<int, 3>& gridCells() const { return nCells_; }

    // Kernel sums of every group and the Shepard values of "fields" (each with one value per
    // particle; FatalError naming the field otherwise) over the particles of the groups in
    // "shepardGroups" (bit g: group g) at "points".
    Interpolation interpolate(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<const ParticleField*>& fields,
                              std::uint32_t shepardGroups = allGroups, double emptyValue = 0) const;

private:
    std::array<int, 3> cellOf(const Eigen::Vector3d& x) const;

    SamplingKernel kernel_;
    int nGroups_;
    double cellSize_ = 0;
    Eigen::Vector3d origin_{0, 0, 0}; // the lattice index (floor(x / cellSize)) of cell (0, 0, 0)
    std::array<int, 3> nCells_{1, 1, 1};
    std::vector<std::size_t> cellStart_; // size nCells + 1 (counting sort)
    std::vector<std::size_t> order_;     // sorted slot -> particle index
    std::vector<Eigen::Vector3d> sortedPosition_;
    std::vector<double> sortedVolume_;
    std::vector<int> sortedGroup_;
};

} // namespace scour::sampling
