#include "mesh/CellLocator.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace scour
{

namespace
{

// Points closer than this fraction of the mesh diagonal to a face plane count as on it.
constexpr double relativeTolerance = 1e-9;
// A cell is convex when its points are within this fraction of its size inside every face plane.
constexpr double convexTolerance = 1e-8;
// Bins per mean cell extent along each axis (see CellLocator.H).
constexpr double binsPerCell = 1.5;
// At most this many bins per cell in all.
constexpr double maxBinsPerCell = 4.0;

using Point = PolyMesh::Point;

// True when p is inside the tetrahedron (a, b, c, d), or within tol of it; degenerate
// (flat) tetrahedra contain nothing.
bool insideTet(const Point& a, const Point& b, const Point& c, const Point& d, const Point& p,
               double tol, double minVol6)
{
    const double vol6 = (b - a).dot((c - a).cross(d - a));
    if (std::abs(vol6) <= minVol6)
    {
        return false;
    }
    // Each face, with the vertex opposite it: p must be on that vertex's side of the face plane.
    const Point* v[4] = {&a, &b, &c, &d};
    for (int k = 0; k < 4; ++k)
    {
        const Point& o = *v[k];
        const Point& q0 = *v[(k + 1) % 4];
        const Point& q1 = *v[(k + 2) % 4];
        const Point& q2 = *v[(k + 3) % 4];
        const Point n = (q1 - q0).cross(q2 - q0);
        const double side = n.dot(o - q0);
        const double s = n.dot(p - q0);
        // side != 0 since the tetrahedron has volume; scale the tolerance by |n| (a distance).
        if ((side > 0 ? -s : s) > tol * n.norm())
        {
            return false;
        }
    }
    return true;
}

// The bin of the scaled coordinate x in [0, n), clamped; also for x infinite or NaN (meshes
// whose coordinates span more than a double's range), where a plain cast is undefined.
int binOf(double x, int n)
{
    if (!(x >= 0))
    {
        return 0;
    }
    return x < n ? static_cast<int>(x) : n - 1;
}

} // namespace

CellLocator::CellLocator(const PolyMesh& mesh) : mesh_(mesh)
{
    const FoamLabel nCells = mesh.nCells();
    const BoundBox& bounds = mesh.bounds();
    const double diagonal = (bounds.max - bounds.min).norm();
    tol_ = relativeTolerance * std::max(diagonal, 1e-300);

    const std::vector<FoamLabel>& cellFaceOffsets = mesh.cellFaceOffsets();
    const std::vector<FoamLabel>& cellFaces = mesh.cellFaces();
    const std::vector<Point>& points = mesh.points();
    boxes_.resize(nCells);
    planes_.resize(cellFaces.size());
    convex_.assign(nCells, 0);

#pragma omp parallel for schedule(static)
    for (FoamLabel c = 0; c < nCells; ++c)
    {
        Point lo = Point::Constant(1e300);
        Point hi = Point::Constant(-1e300);
        for (FoamLabel i = cellFaceOffsets[c]; i < cellFaceOffsets[c + 1]; ++i)
        {
            const FoamLabel f = cellFaces[i];
            const FoamLabel* fp = mesh.facePoints(f);
            for (FoamLabel k = 0; k < mesh.faceSize(f); ++k)
            {
                lo = lo.cwiseMin(points[fp[k]]);
                hi = hi.cwiseMax(points[fp[k]]);
            }
            // Outward normal: the area vector points out of the owner.
            Point n = mesh.faceAreas()[f];
            const double area = n.norm();
            n = area > 0 ? Point(n / area) : Point::Zero();
            if (mesh.owner()[f] != c)
            {
                n = -n;
            }
            planes_[i] = {n.x(), n.y(), n.z(), n.dot(mesh.faceCentres()[f])};
        }
        boxes_[c] = {lo.x() - tol_, lo.y() - tol_, lo.z() - tol_,
                     hi.x() + tol_, hi.y() + tol_, hi.z() + tol_};

        // Convex when no point of the cell is outside any face plane (and no face is degenerate).
        const double cellTol = convexTolerance * (hi - lo).norm();
        bool isConvex = true;
        for (FoamLabel i = cellFaceOffsets[c]; isConvex && i < cellFaceOffsets[c + 1]; ++i)
        {
            const std::array<double, 4>& pl = planes_[i];
            if (pl[0] == 0 && pl[1] == 0 && pl[2] == 0)
            {
                isConvex = false;
                break;
            }
            for (FoamLabel j = cellFaceOffsets[c]; isConvex && j < cellFaceOffsets[c + 1]; ++j)
            {
                const FoamLabel g = cellFaces[j];
                const FoamLabel* gp = mesh.facePoints(g);
                for (FoamLabel k = 0; k < mesh.faceSize(g); ++k)
                {
                    const Point& x = points[gp[k]];
                    if (pl[0] * x.x() + pl[1] * x.y() + pl[2] * x.z() - pl[3] > cellTol)
                    {
                        isConvex = false;
                        break;
                    }
                }
            }
        }
        convex_[c] = isConvex ? 1 : 0;
    }

    // The bin grid: about binsPerCell bins per mean cell extent along each axis.
    const Point extent = (bounds.max - bounds.min).cwiseMax(Point::Constant(tol_));
    Point meanCell = Point::Zero();
    for (FoamLabel c = 0; c < nCells; ++c)
    {
        for (int d = 0; d < 3; ++d)
        {
            meanCell[d] += boxes_[c][d + 3] - boxes_[c][d];
        }
    }
    meanCell /= std::max<double>(nCells, 1);
    std::array<double, 3> wanted{};
    double total = 1;
    for (int d = 0; d < 3; ++d)
    {
        wanted[d] =
            std::max(1.0, std::floor(binsPerCell * extent[d] / std::max(meanCell[d], tol_)));
        total *= wanted[d];
    }
    const double cap = std::max(1.0, maxBinsPerCell * nCells);
    const double shrink = total > cap ? std::cbrt(cap / total) : 1.0;
    for (int d = 0; d < 3; ++d)
    {
        nBins_[d] = static_cast<int>(std::max(1.0, std::floor(wanted[d] * shrink)));
        origin_[d] = bounds.min[d] - 2 * tol_;
        invBinSize_[d] = nBins_[d] / (extent[d] + 4 * tol_);
    }

    const auto binRange = [&](FoamLabel c, std::array<int, 3>& from, std::array<int, 3>& to)
    {
        for (int d = 0; d < 3; ++d)
        {
            from[d] = binOf((boxes_[c][d] - origin_[d]) * invBinSize_[d], nBins_[d]);
            to[d] = binOf((boxes_[c][d + 3] - origin_[d]) * invBinSize_[d], nBins_[d]);
        }
    };
    const std::size_t nBinsTotal =
        static_cast<std::size_t>(nBins_[0]) * nBins_[1] * static_cast<std::size_t>(nBins_[2]);
    std::vector<std::int64_t> counts(nBinsTotal + 1, 0);
    std::array<int, 3> from{};
    std::array<int, 3> to{};
    for (int pass = 0; pass < 2; ++pass)
    {
        for (FoamLabel c = 0; c < nCells; ++c)
        {
            binRange(c, from, to);
            for (int k = from[2]; k <= to[2]; ++k)
            {
                for (int j = from[1]; j <= to[1]; ++j)
                {
                    for (int i = from[0]; i <= to[0]; ++i)
                    {
                        const std::size_t b =
                            (static_cast<std::size_t>(k) * nBins_[1] + j) * nBins_[0] + i;
                        if (pass == 0)
                        {
                            ++counts[b + 1];
                        }
                        else
                        {
                            binCells_[counts[b]++] = c;
                        }
                    }
                }
            }
        }
        if (pass == 0)
        {
            for (std::size_t b = 0; b < nBinsTotal; ++b)
            {
                counts[b + 1] += counts[b];
            }
            if (counts.back() > INT32_MAX)
            {
                // Only cells spanning most of the mesh (a broken mesh) get here.
                throw FatalError("the cells of mesh \"" + mesh.name() + "\" overlap " +
                                 std::to_string(counts.back()) +
                                 " bins of the cell locator: more than 32-bit offsets hold");
            }
            binOffsets_.assign(counts.begin(), counts.end());
            binCells_.resize(static_cast<std::size_t>(counts.back()));
        }
    }
}

bool CellLocator::insideTets(FoamLabel c, const Point& p) const
{
    const std::vector<FoamLabel>& cellFaces = mesh_.cellFaces();
    const Point& cc = mesh_.cellCentres()[c];
    const std::array<double, 6>& b = boxes_[c];
    const double size = std::max({b[3] - b[0], b[4] - b[1], b[5] - b[2]});
    const double minVol6 = 1e-15 * size * size * size;
    for (FoamLabel i = mesh_.cellFaceOffsets()[c]; i < mesh_.cellFaceOffsets()[c + 1]; ++i)
    {
        const FoamLabel f = cellFaces[i];
        const FoamLabel* fp = mesh_.facePoints(f);
        const FoamLabel n = mesh_.faceSize(f);
        const Point& fc = mesh_.faceCentres()[f];
        for (FoamLabel k = 0; k < n; ++k)
        {
            if (insideTet(cc, fc, mesh_.points()[fp[k]], mesh_.points()[fp[(k + 1) % n]], p, tol_,
                          minVol6))
            {
                return true;
            }
        }
    }
    return false;
}

bool CellLocator::cellContains(FoamLabel c, const Point& p) const
{
    if (!insideBox(c, p))
    {
        return false;
    }
    if (!convex_[c])
    {
        return insideTets(c, p);
    }
    const std::vector<FoamLabel>& offsets = mesh_.cellFaceOffsets();
    for (FoamLabel i = offsets[c]; i < offsets[c + 1]; ++i)
    {
        const std::array<double, 4>& pl = planes_[i];
        if (pl[0] * p.x() + pl[1] * p.y() + pl[2] * p.z() - pl[3] > tol_)
        {
            return false;
        }
    }
    return true;
}

FoamLabel CellLocator::findCell(const Point& p) const
{
    int index[3];
    for (int d = 0; d < 3; ++d)
    {
        const double x = (p[d] - origin_[d]) * invBinSize_[d];
        // Also rejects NaN coordinates (every comparison with NaN is false).
        if (!(x >= 0 && x < nBins_[d]))
        {
            return -1;
        }
        index[d] = static_cast<int>(x);
    }
    const std::size_t b =
        (static_cast<std::size_t>(index[2]) * nBins_[1] + index[1]) * nBins_[0] + index[0];
    for (FoamLabel k = binOffsets_[b]; k < binOffsets_[b + 1]; ++k)
    {
        const FoamLabel c = binCells_[k];
        if (cellContains(c, p))
        {
            return c;
        }
    }
    return -1;
}

FoamLabel CellLocator::findCell(const Point& p, FoamLabel hint) const
{
    if (hint >= 0 && hint < mesh_.nCells())
    {
        if (cellContains(hint, p))
        {
            return hint;
        }
        const std::vector<FoamLabel>& offsets = mesh_.cellFaceOffsets();
        for (FoamLabel i = offsets[hint]; i < offsets[hint + 1]; ++i)
        {
            const FoamLabel f = mesh_.cellFaces()[i];
            if (f < mesh_.nInternalFaces())
            {
                const FoamLabel other =
                    mesh_.owner()[f] == hint ? mesh_.neighbour()[f] : mesh_.owner()[f];
                if (cellContains(other, p))
                {
                    return other;
                }
            }
        }
    }
    return findCell(p);
}

std::vector<FoamLabel> CellLocator::findCells(const std::vector<Point>& points) const
{
    std::vector<FoamLabel> cells(points.size());
    const std::int64_t n = static_cast<std::int64_t>(points.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
    {
        cells[i] = findCell(points[i]);
    }
    return cells;
}

std::vector<FoamLabel> CellLocator::findCells(const std::vector<Point>& points,
                                              const std::vector<FoamLabel>& hints) const
{
    std::vector<FoamLabel> cells(points.size());
    const std::int64_t n = static_cast<std::int64_t>(points.size());
    const std::int64_t nHints = static_cast<std::int64_t>(hints.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
    {
        cells[i] = i < nHints ? findCell(points[i], hints[i]) : findCell(points[i]);
    }
    return cells;
}

FoamLabel CellLocator::findCellBruteForce(const Point& p) const
{
    for (FoamLabel c = 0; c < mesh_.nCells(); ++c)
    {
        if (cellContains(c, p))
        {
            return c;
        }
    }
    return -1;
}

CellLocator::OutsideReport CellLocator::outside(const std::vector<Point>& points,
                                                const std::vector<FoamLabel>& cells,
                                                std::size_t nFirst) const
{
    OutsideReport report;
    const std::size_t n = std::min(points.size(), cells.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cells[i] < 0)
        {
            if (report.first.size() < nFirst)
            {
                report.first.push_back(i);
            }
            ++report.count;
        }
    }
    std::ostringstream os;
    os.precision(10);
    os << report.count << " of " << n << " points are outside the mesh \"" << mesh_.name() << "\"";
    if (report.count > 0)
    {
        os << (report.count > report.first.size() ? "; the first: " : ": ");
        for (std::size_t k = 0; k < report.first.size(); ++k)
        {
            const Point& p = points[report.first[k]];
            os << (k ? ", " : "") << "#" << report.first[k] << " (" << p.x() << " " << p.y() << " "
               << p.z() << ")";
        }
    }
    report.message = os.str();
    return report;
}

} // namespace scour
