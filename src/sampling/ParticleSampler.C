#include "ParticleSampler.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scour::sampling
{

ParticleField ParticleField::scalar(std::string name, std::vector<double> values)
{
    ParticleField f;
    f.name = std::move(name);
    f.nComponents = 1;
    f.values = std::move(values);
    return f;
}

ParticleField ParticleField::vector(std::string name,
                                    const std::vector<std::array<double, 3>>& values)
{
    ParticleField f;
    f.name = std::move(name);
    f.nComponents = 3;
    f.values.reserve(3 * values.size());
    for (const auto& v : values)
    {
        f.values.insert(f.values.end(), v.begin(), v.end());
    }
    return f;
}

double Interpolation::kernelSum(std::size_t point) const
{
    double s = 0;
    for (int g = 0; g < nGroups; ++g)
    {
        s += kernelSum(point, g);
    }
    return s;
}

ParticleSampler::ParticleSampler(const std::vector<std::array<double, 3>>& positions,
                                 const std::vector<double>& volumes, const SamplingKernel& kernel,
                                 const std::vector<int>& groups, int nGroups)
    : kernel_(kernel), nGroups_(nGroups)
{
    const std::size_t n = positions.size();
    if (nGroups < 1 || nGroups > 32)
    {
        throw FatalError("particle sampler: the number of groups must be in [1, 32], not " +
                         std::to_string(nGroups));
    }
    if (volumes.size() != n || (!groups.empty() && groups.size() != n))
    {
        throw FatalError("particle sampler: " + std::to_string(n) + " positions but " +
                         std::to_string(volumes.size()) + " volumes and " +
                         std::to_string(groups.size()) + " group indices");
    }
    std::vector<Eigen::Vector3d> x(n);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector3d hi = -lo;
    for (std::size_t i = 0; i < n; ++i)
    {
        x[i] = kernel_.project({positions[i][0], positions[i][1], positions[i][2]});
        const int g = groups.empty() ? 0 : groups[i];
        if (!x[i].allFinite() || !(volumes[i] > 0) || !std::isfinite(volumes[i]) || g < 0 ||
            g >= nGroups)
        {
            throw FatalError("particle sampler: particle " + std::to_string(i) +
                             " has a non-finite position, a volume that is not positive and "
                             "finite (" +
                             std::to_string(volumes[i]) + ") or a group out of [0, " +
                             std::to_string(nGroups) + ") (" + std::to_string(g) + ")");
        }
        lo = lo.cwiseMin(x[i]);
        hi = hi.cwiseMax(x[i]);
    }
    if (n == 0)
    {
        lo.setZero();
        hi.setZero();
    }

    // Cells of size 2h; a sparse cloud spread far (a few stray particles) gets larger cells so
    // that the grid stays within max(8 n, 2^20) cells: the search stays correct (cells only grow
    // beyond the support), it merely looks at more candidates.
    // The cells are those of the lattice of cell size through the coordinate origin (the grid
    // is the range of them that the particles occupy), so that a particle's cell, and with it
    // the order of the sums at a point, does not depend on the other particles: a cloud that
    // holds only the particles near the points (scourSphFoam's region downloads) gives the
    // same sums bit for bit, as long as the cell size is the same (not enlarged).
    cellSize_ = kernel_.support();
    const double maxCells = std::max(8.0 * double(n), double(1 << 20));
    for (;;)
    {
        double total = 1;
        for (int a = 0; a < 3; ++a)
        {
            total *= std::floor(hi[a] / cellSize_) - std::floor(lo[a] / cellSize_) + 1;
        }
        if (total <= maxCells)
        {
            break;
        }
        cellSize_ *= 2;
    }
    for (int a = 0; a < 3; ++a)
    {
        origin_[a] = std::floor(lo[a] / cellSize_);
        nCells_[a] = int(std::floor(hi[a] / cellSize_) - origin_[a]) + 1;
    }
    const std::size_t nc =
        std::size_t(nCells_[0]) * std::size_t(nCells_[1]) * std::size_t(nCells_[2]);

    // Counting sort by linear cell index (x fastest, so that a row of cells is one range).
    std::vector<std::size_t> cellIndex(n);
    cellStart_.assign(nc + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::array<int, 3> c = cellOf(x[i]);
        cellIndex[i] = (std::size_t(c[2]) * std::size_t(nCells_[1]) + std::size_t(c[1])) *
                           std::size_t(nCells_[0]) +
                       std::size_t(c[0]);
        ++cellStart_[cellIndex[i] + 1];
    }
    for (std::size_t c = 0; c < nc; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    std::vector<std::size_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        order_[fill[cellIndex[i]]++] = i;
    }
    sortedPosition_.resize(n);
    sortedVolume_.resize(n);
    sortedGroup_.resize(n);
    for (std::size_t s = 0; s < n; ++s)
    {
        const std::size_t i = order_[s];
        sortedPosition_[s] = x[i];
        sortedVolume_[s] = volumes[i];
        sortedGroup_[s] = groups.empty() ? 0 : groups[i];
    }
}

std::array<int, 3> ParticleSampler::cellOf(const Eigen::Vector3d& x) const
{
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a)
    {
        // Clamped: points outside the grid search the border cells, which is exact since every
        // particle is inside the grid and a point beyond the border by more than 2h finds nothing.
        const double q = std::floor(x[a] / cellSize_) - origin_[a];
        c[std::size_t(a)] = int(std::clamp(q, -1.0, double(nCells_[std::size_t(a)])));
    }
    return c;
}

Interpolation ParticleSampler::interpolate(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<const ParticleField*>& fields,
                                           std::uint32_t shepardGroups, double emptyValue) const
{
    const std::size_t n = nParticles();
    const std::size_t nFields = fields.size();
    Interpolation r;
    r.nPoints = points.size();
    r.nGroups = nGroups_;
    r.kernelSums.assign(points.size() * std::size_t(nGroups_), 0.0);

    // The fields in sorted order, contiguous per field; offsets of each field's accumulators.
    std::vector<std::vector<double>> sorted(nFields);
    std::vector<std::size_t> offset(nFields + 1, 0);
    for (std::size_t f = 0; f < nFields; ++f)
    {
        const ParticleField& pf = *fields[f];
        if (pf.nComponents < 1 || pf.values.size() != n * std::size_t(pf.nComponents))
        {
            throw FatalError("particle sampler: field " + pf.name + " has " +
                             std::to_string(pf.values.size()) + " values for " + std::to_string(n) +
                             " particles of " + std::to_string(pf.nComponents) + " components");
        }
        const std::size_t nc = std::size_t(pf.nComponents);
        sorted[f].resize(n * nc);
        for (std::size_t s = 0; s < n; ++s)
        {
            std::copy_n(pf.values.data() + order_[s] * nc, nc, sorted[f].data() + s * nc);
        }
        offset[f + 1] = offset[f] + nc;
        r.nComponents.push_back(pf.nComponents);
        r.fields.emplace_back(points.size() * nc, emptyValue);
    }

    const double support2 = kernel_.support() * kernel_.support();
    const long nPoints = long(points.size());
#pragma omp parallel
    {
        std::vector<double> groupSum(static_cast<std::size_t>(nGroups_));
        std::vector<double> num(offset[nFields]);
        std::vector<double> den(nFields);
#pragma omp for schedule(dynamic, 256)
        for (long pi = 0; pi < nPoints; ++pi)
        {
            const std::size_t p = std::size_t(pi);
            const Eigen::Vector3d x = kernel_.project(points[p]);
            std::fill(groupSum.begin(), groupSum.end(), 0.0);
            std::fill(num.begin(), num.end(), 0.0);
            std::fill(den.begin(), den.end(), 0.0);
            if (x.allFinite() && n > 0)
            {
                const std::array<int, 3> c = cellOf(x);
                const int i0 = std::max(c[0] - 1, 0), i1 = std::min(c[0] + 1, nCells_[0] - 1);
                const int j0 = std::max(c[1] - 1, 0), j1 = std::min(c[1] + 1, nCells_[1] - 1);
                const int k0 = std::max(c[2] - 1, 0), k1 = std::min(c[2] + 1, nCells_[2] - 1);
                for (int k = k0; k <= k1 && i0 <= i1; ++k)
                {
                    for (int j = j0; j <= j1; ++j)
                    {
                        const std::size_t row =
                            (std::size_t(k) * std::size_t(nCells_[1]) + std::size_t(j)) *
                            std::size_t(nCells_[0]);
                        const std::size_t sEnd = cellStart_[row + std::size_t(i1) + 1];
                        for (std::size_t s = cellStart_[row + std::size_t(i0)]; s < sEnd; ++s)
                        {
                            const double r2 = (sortedPosition_[s] - x).squaredNorm();
                            if (r2 >= support2)
                            {
                                continue;
                            }
                            const double vw = sortedVolume_[s] * kernel_.value(std::sqrt(r2));
                            const int g = sortedGroup_[s];
                            groupSum[std::size_t(g)] += vw;
                            if (!((shepardGroups >> g) & 1u))
                            {
                                continue;
                            }
                            for (std::size_t f = 0; f < nFields; ++f)
                            {
                                const std::size_t nc = offset[f + 1] - offset[f];
                                const double* v = sorted[f].data() + s * nc;
                                if (!std::isfinite(v[0]))
                                {
                                    continue;
                                }
                                den[f] += vw;
                                for (std::size_t a = 0; a < nc; ++a)
                                {
                                    num[offset[f] + a] += vw * v[a];
                                }
                            }
                        }
                    }
                }
            }
            std::copy(groupSum.begin(), groupSum.end(),
                      r.kernelSums.begin() + long(p * std::size_t(nGroups_)));
            for (std::size_t f = 0; f < nFields; ++f)
            {
                if (den[f] > 0)
                {
                    const std::size_t nc = offset[f + 1] - offset[f];
                    for (std::size_t a = 0; a < nc; ++a)
                    {
                        r.fields[f][p * nc + a] = num[offset[f] + a] / den[f];
                    }
                }
            }
        }
    }
    return r;
}

} // namespace scour::sampling
