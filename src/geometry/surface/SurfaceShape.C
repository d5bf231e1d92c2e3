#include "surface/SurfaceShape.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>
#include <utility>

namespace scour::geometry
{

namespace
{

struct Projected
{
    double x, y;
};

// Orientation of s relative to the directed edge a->b (twice the signed area of (a, b, s)),
// resolved when zero by perturbing s to s + (eps, eps^2): the sign of the first non-zero term
// of  -(b.y - a.y) eps + (b.x - a.x) eps^2.  Only zero for a degenerate (zero-length) edge.
double perturbedOrientation(const Projected& a, const Projected& b, const Projected& s)
{
    const double o = (b.x - a.x) * (s.y - a.y) - (b.y - a.y) * (s.x - a.x);
    if (o != 0)
    {
        return o;
    }
    if (b.y != a.y)
    {
        return -(b.y - a.y);
    }
    return b.x - a.x;
}

// The same, always evaluated with the lower-numbered vertex first so that both triangles of an
// edge get bit-identical answers.
double edgeSide(int ia, const Projected& a, int ib, const Projected& b, const Projected& s)
{
    return ia < ib ? perturbedOrientation(a, b, s) : -perturbedOrientation(b, a, s);
}

// Whether the perturbed point s is inside the projected triangle, and the ray coordinate of
// the crossing.
bool crossing(const TriangleSurface& surf, std::size_t t, int axis, const Projected& s,
              double& along)
{
    const auto& tri = surf.triangles()[t];
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    Projected q[3];
    for (int k = 0; k < 3; ++k)
    {
        const Point& v = surf.points()[std::size_t(tri[std::size_t(k)])];
        q[k] = {v[b], v[c]};
    }
    const double area =
        (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[1].y - q[0].y) * (q[2].x - q[0].x);
    if (area == 0)
    {
        return false; // parallel to the ray: its neighbours' edges decide
    }
    for (int k = 0; k < 3; ++k)
    {
        const int k1 = (k + 1) % 3;
        const double side = edgeSide(tri[std::size_t(k)], q[k], tri[std::size_t(k1)], q[k1], s);
        if ((side > 0) != (area > 0))
        {
            return false;
        }
    }
    // Plane through v0 with normal n: n.(x - v0) = 0, solved for the ray coordinate.
    const Point& v0 = surf.points()[std::size_t(tri[0])];
    const Point& v1 = surf.points()[std::size_t(tri[1])];
    const Point& v2 = surf.points()[std::size_t(tri[2])];
    const Point n = (v1 - v0).cross(v2 - v0);
    along = v0[axis] - (n[b] * (s.x - v0[b]) + n[c] * (s.y - v0[c])) / n[axis];
    return true;
}

} // namespace

SurfaceShape::SurfaceShape(TriangleSurface surface)
    : surface_(std::move(surface)), check_(surface_.check()), bounds_(surface_.bounds()),
      distance_(surface_)
{
    if (!check_.watertight())
    {
        throw FatalError(
            "surface \"" + surface_.name() +
            "\" is not watertight, so it does not enclose a solid: " + check_.describe());
    }
}

bool SurfaceShape::rayParity(const Point& p, int axis) const
{
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const Projected s{p[b], p[c]};
    bool odd = false;
    for (std::size_t t = 0; t < surface_.triangles().size(); ++t)
    {
        double along = 0;
        if (crossing(surface_, t, axis, s, along) && along >= p[axis])
        {
            odd = !odd;
        }
    }
    return odd;
}

bool SurfaceShape::contains(const Point& p) const
{
    if (!(p.array() >= bounds_.min.array()).all() || !(p.array() <= bounds_.max.array()).all())
    {
        return false;
    }
    const int votes = int(rayParity(p, 0)) + int(rayParity(p, 1)) + int(rayParity(p, 2));
    return votes >= 2;
}

double SurfaceShape::distanceToSurface(const Point& p) const
{
    return distance_.nearest(p).distance;
}

void SurfaceShape::scanLines(const Lattice& lattice, int axis,
                             std::vector<unsigned char>& votes) const
{
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const auto& n = lattice.counts();
    const Point& o = lattice.origin();
    const double dp = lattice.dp();
    // Index range of the lattice lines (along b, c) inside [lo, hi].
    auto lineRange = [&](int a, double lo, double hi, long& first, long& last)
    {
        if (n[std::size_t(a)] == 1) // the normal axis of a 2-D lattice: one line or none
        {
            const bool hit = o[a] >= lo && o[a] <= hi;
            first = hit ? 0 : 1;
            last = 0;
            return;
        }
        first = std::max(0L, long(std::ceil((lo - o[a]) / dp)));
        last = std::min(long(n[std::size_t(a)]) - 1, long(std::floor((hi - o[a]) / dp)));
    };
    // (line, crossing coordinate) for every crossing.
    std::vector<std::pair<std::size_t, double>> hits;
    for (std::size_t t = 0; t < surface_.triangles().size(); ++t)
    {
        const auto& tri = surface_.triangles()[t];
        Point lo = surface_.points()[std::size_t(tri[0])], hi = lo;
        for (int k = 1; k < 3; ++k)
        {
            lo = lo.cwiseMin(surface_.points()[std::size_t(tri[std::size_t(k)])]);
            hi = hi.cwiseMax(surface_.points()[std::size_t(tri[std::size_t(k)])]);
        }
        long jb0, jb1, jc0, jc1;
        lineRange(b, lo[b], hi[b], jb0, jb1);
        lineRange(c, lo[c], hi[c], jc0, jc1);
        for (long jc = jc0; jc <= jc1; ++jc)
        {
            for (long jb = jb0; jb <= jb1; ++jb)
            {
                const Projected s{o[b] + double(jb) * dp, o[c] + double(jc) * dp};
                double along = 0;
                if (crossing(surface_, t, axis, s, along))
                {
                    hits.emplace_back(std::size_t(jb) + n[std::size_t(b)] * std::size_t(jc), along);
                }
            }
        }
    }
    std::sort(hits.begin(), hits.end());
    // Walk each line from its far end: the parity of the crossings at or beyond each point.
    std::size_t h = hits.size();
    while (h > 0)
    {
        const std::size_t line = hits[h - 1].first;
        std::size_t begin = h - 1;
        while (begin > 0 && hits[begin - 1].first == line)
        {
            --begin;
        }
        const std::size_t jb = line % n[std::size_t(b)], jc = line / n[std::size_t(b)];
        std::size_t next = h; // crossings [next, h) are beyond the current point
        bool odd = false;
        for (long ia = long(n[std::size_t(axis)]) - 1; ia >= 0; --ia)
        {
            const double x = o[axis] + double(ia) * dp;
            while (next > begin && hits[next - 1].second >= x)
            {
                --next;
                odd = !odd;
            }
            if (odd)
            {
                std::size_t ijk[3];
                ijk[axis] = std::size_t(ia);
                ijk[b] = jb;
                ijk[c] = jc;
                ++votes[lattice.index(ijk[0], ijk[1], ijk[2])];
            }
        }
        h = begin;
    }
}

std::vector<char> SurfaceShape::classify(const Lattice& lattice) const
{
    std::vector<unsigned char> votes(lattice.size(), 0);
    for (int axis = 0; axis < 3; ++axis)
    {
        scanLines(lattice, axis, votes);
    }
    std::vector<char> inside(lattice.size(), 0);
    for (std::size_t i = 0; i < votes.size(); ++i)
    {
        inside[i] = votes[i] >= 2 ? 1 : 0;
    }
    return inside;
}

} // namespace scour::geometry
