#include "ParticleGenerator.H"

#include "core/ParticleType.H"
#include "errors/FatalError.H"
#include "surface/PatchSurface.H"
#include "surface/SurfaceDistance.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace scour::particles
{

using geometry::Point;

namespace
{

enum Mark : std::int32_t
{
    markFree = -1,
    markSolid = -2
    // >= 0: the wall index
};

bool intersects(const BoundBox& a, const BoundBox& b, int skipAxis)
{
    for (int k = 0; k < 3; ++k)
    {
        if (k == skipAxis)
        {
            continue;
        }
        if (a.max[k] < b.min[k] || a.min[k] > b.max[k])
        {
            return false;
        }
    }
    return true;
}

std::string boxText(const BoundBox& b)
{
    std::ostringstream s;
    s << "(" << b.min.transpose() << ") (" << b.max.transpose() << ")";
    return s.str();
}

// The nearest surface point of a shape from the gradient of its distance.
Point shapeSurfacePoint(const geometry::Shape& shape, const Point& x, double d, double step)
{
    Point grad;
    for (int k = 0; k < 3; ++k)
    {
        Point a = x, b = x;
        a[k] += step;
        b[k] -= step;
        grad[k] = (shape.distanceToSurface(a) - shape.distanceToSurface(b)) / (2 * step);
    }
    const double g = grad.norm();
    if (!(g > 0))
    {
        return x;
    }
    // Distance grows away from the surface: the surface is at x - d grad/|grad|.
    return x - d * grad / g;
}

} // namespace

GeneratedParticles generateParticles(const ParticlesSpec& spec, const geometry::Lattice& lattice,
                                     const BoundBox& domain, const PolyMesh* mesh,
                                     const CellLocator* locator, double wallReach)
{
    const std::size_t n = lattice.size();
    const double dp = lattice.dp();
    const int skip = lattice.normalAxis();

    // 1. owner cells
    std::vector<std::int32_t> cells(n, -1);
    if (locator)
    {
        std::vector<Point> pts(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            pts[i] = lattice.point(i);
        }
        const std::vector<FoamLabel> found = locator->findCells(pts);
        for (std::size_t i = 0; i < n; ++i)
        {
            cells[i] = std::int32_t(found[i]);
        }
    }

    // 2. walls
    std::vector<std::int32_t> mark(n, markFree);
    std::vector<Point> ghost(n, Point::Zero());
    GeneratedParticles out;
    out.wallCount.assign(spec.walls.size(), 0);
    for (std::size_t w = 0; w < spec.walls.size(); ++w)
    {
        const WallSpec& wall = spec.walls[w];
        const double thickness = wall.layers * dp;
        if (wall.type == "polyMeshPatches")
        {
            if (!mesh)
            {
                throw FatalIOError("wall " + wall.name +
                                       " of type polyMeshPatches needs a mesh in constant/polyMesh",
                                   wall.file, wall.line, wall.name);
            }
            if (!geometry::surfacesSupported())
            {
                // The distance to the patches is VTK's vtkCellLocator (geometry/surface).
                throw FatalIOError("wall " + wall.name +
                                       " of type polyMeshPatches needs VTK, and this ScourSPH was "
                                       "built without it (VTK not found or SCOUR_ENABLE_VTK=OFF "
                                       "at configure time): describe the walls with the primitive "
                                       "shapes, or rebuild with VTK (Debian: libvtk9-dev)",
                                   wall.file, wall.line, wall.name);
            }
            std::vector<std::string> patches = wall.patches;
            if (patches.empty())
            {
                patches = geometry::wallPatches(*mesh);
            }
            geometry::TriangleSurface surface;
            try
            {
                surface = geometry::patchSurface(*mesh, patches);
            }
            catch (const FatalIOError&)
            {
                throw;
            }
            catch (const FatalError& e)
            {
                throw FatalIOError(e.message(), wall.file, wall.line, "patches");
            }
            if (surface.triangles().empty())
            {
                throw FatalIOError("wall " + wall.name + ": the patches have no face", wall.file,
                                   wall.line, "patches");
            }
            const geometry::SurfaceDistance distance(surface);
            for (std::size_t i = 0; i < n; ++i)
            {
                if (cells[i] < 0 || mark[i] != markFree)
                {
                    continue;
                }
                const Point x = lattice.point(i);
                const geometry::SurfaceDistance::Nearest near =
                    distance.nearestWithin(x, thickness);
                // Strictly closer than layers*dp: exactly "layers" lattice layers along a wall
                // aligned with the lattice (points at dp/2, 3dp/2, ...).
                if (near.triangle < 0 || !(near.distance < thickness * (1 - 1e-9)))
                {
                    continue;
                }
                mark[i] = std::int32_t(w);
                if (near.distance > 0)
                {
                    const Point inward = (x - near.point) / near.distance;
                    ghost[i] = 2 * (thickness - near.distance) * inward;
                }
                ++out.wallCount[w];
            }
        }
        else
        {
            const std::vector<char> inside = wall.shape->classify(lattice);
            for (std::size_t i = 0; i < n; ++i)
            {
                const bool solidSide = wall.fluidInside ? !inside[i] : inside[i];
                if (!solidSide || mark[i] != markFree)
                {
                    continue;
                }
                const Point x = lattice.point(i);
                const double d = wall.shape->distanceToSurface(x);
                if (d < thickness * (1 - 1e-9))
                {
                    mark[i] = std::int32_t(w);
                    ghost[i] = 2 * (shapeSurfacePoint(*wall.shape, x, d, 1e-4 * dp) - x);
                    ++out.wallCount[w];
                }
                else
                {
                    mark[i] = markSolid;
                }
            }
        }
        if (out.wallCount[w] == 0)
        {
            throw FatalIOError("wall " + wall.name + " has no particle in the domain " +
                                   boxText(domain) + " at dp = " + std::to_string(dp),
                               wall.file, wall.line, wall.name);
        }
    }

    // 2b. walls out of every fluid particle's reach: a wall particle no lattice point open to
    // the fluid (free, inside the mesh when there is one) comes within wallReach of can never
    // enter a fluid particle's support (the fluid fills and flows through open points only, and
    // wall-wall pairs have no terms), e.g. a flume's floor under a fixed bed built on it.  Such
    // particles would cost a place in every sort and every pass for nothing: marked solid.
    out.wallUnreachable.assign(spec.walls.size(), 0);
    if (wallReach > 0)
    {
        const std::array<std::size_t, 3> counts = lattice.counts();
        const int steps = int(std::ceil(wallReach / dp - 1e-9));
        const double reach2 = (wallReach / dp) * (wallReach / dp) * (1 + 1e-9); // lattice units
        const auto open = [&](std::size_t i)
        { return mark[i] == markFree && (!locator || cells[i] >= 0); };
        const auto reachesOpenPoint = [&](std::size_t i)
        {
            const std::array<std::size_t, 3> c = lattice.ijk(i);
            int lo[3], hi[3];
            for (int k = 0; k < 3; ++k)
            {
                const int span = k == skip ? 0 : steps;
                lo[k] = std::max(0, int(c[k]) - span);
                hi[k] = std::min(int(counts[k]) - 1, int(c[k]) + span);
            }
            for (int a = lo[0]; a <= hi[0]; ++a)
            {
                for (int b = lo[1]; b <= hi[1]; ++b)
                {
                    for (int e = lo[2]; e <= hi[2]; ++e)
                    {
                        const double da = a - int(c[0]), db = b - int(c[1]), de = e - int(c[2]);
                        if (da * da + db * db + de * de <= reach2 &&
                            open(lattice.index(std::size_t(a), std::size_t(b), std::size_t(e))))
                        {
                            return true;
                        }
                    }
                }
            }
            return false;
        };
        std::vector<std::size_t> unreachable;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (mark[i] >= 0 && !reachesOpenPoint(i))
            {
                unreachable.push_back(i);
            }
        }
        // Marked after the scan, so that the order of the walls does not matter.
        for (std::size_t i : unreachable)
        {
            const auto w = std::size_t(mark[i]);
            ++out.wallUnreachable[w];
            --out.wallCount[w];
            mark[i] = markSolid;
        }
    }

    // 3. regions
    const std::size_t nr = spec.regions.size();
    std::vector<std::int32_t> region(n, -1);
    out.regionOnWalls.assign(nr, 0);
    out.regionInSolids.assign(nr, 0);
    out.regionOutsideMesh.assign(nr, 0);
    out.regionCount.assign(nr, 0);
    for (std::size_t r = 0; r < nr; ++r)
    {
        const RegionSpec& reg = spec.regions[r];
        if (!intersects(reg.shape->bounds(), domain, skip))
        {
            throw FatalIOError("region " + reg.name + " (" + reg.shape->type() + ", bounds " +
                                   boxText(reg.shape->bounds()) + ") lies outside the domain " +
                                   boxText(domain),
                               reg.file, reg.line, reg.name);
        }
        const std::vector<char> inside = reg.shape->classify(lattice);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!inside[i])
            {
                continue;
            }
            if (mark[i] >= 0)
            {
                ++out.regionOnWalls[r];
            }
            else if (mark[i] == markSolid)
            {
                ++out.regionInSolids[r];
            }
            else if (locator && cells[i] < 0)
            {
                ++out.regionOutsideMesh[r];
            }
            else
            {
                region[i] = std::int32_t(r);
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (region[i] >= 0)
        {
            ++out.regionCount[std::size_t(region[i])];
        }
    }
    for (std::size_t r = 0; r < nr; ++r)
    {
        if (out.regionCount[r] == 0)
        {
            const RegionSpec& reg = spec.regions[r];
            std::ostringstream m;
            m << "region " << reg.name << " has no particle at dp = " << dp << " ("
              << out.regionOnWalls[r] << " of its lattice points lie in wall layers, "
              << out.regionInSolids[r] << " inside wall solids, " << out.regionOutsideMesh[r]
              << " outside the mesh" << (nr > 1 ? ", the rest overridden by later regions" : "")
              << "); domain " << boxText(domain);
            throw FatalIOError(m.str(), reg.file, reg.line, reg.name);
        }
    }

    // Collect: walls first, then fluid, each in lattice order.
    auto add = [&](std::size_t i, std::uint32_t type, std::int32_t phase, const Point& u,
                   const Point& g, int source)
    {
        out.position.push_back(lattice.point(i));
        out.velocity.push_back(u);
        out.ghostOffset.push_back(g);
        out.phase.push_back(phase);
        out.type.push_back(type);
        out.cell.push_back(cells[i]);
        out.lattice.push_back(i);
        out.source.push_back(source);
    };
    for (std::size_t i = 0; i < n; ++i)
    {
        if (mark[i] >= 0)
        {
            add(i, spec.walls[std::size_t(mark[i])].typeCode, 0, Point::Zero(), ghost[i], mark[i]);
        }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (region[i] >= 0)
        {
            const RegionSpec& reg = spec.regions[std::size_t(region[i])];
            // The phase index rides in the type code (core/ParticleType.H): the engine reads it
            // from there, the cloud's phase field repeats it.
            add(i, sph::fluidCode(std::uint32_t(reg.phase)), reg.phase, reg.velocity, Point::Zero(),
                region[i]);
        }
    }
    return out;
}

} // namespace scour::particles
