#include "surface/PatchSurface.H"

#include "errors/FatalError.H"

#include <cmath>

namespace scour::geometry
{

TriangleSurface patchSurface(const PolyMesh& mesh, const std::vector<std::string>& patches)
{
    std::vector<Point> points = mesh.points();
    std::vector<TriangleSurface::Triangle> tris;
    for (const std::string& name : patches)
    {
        const int pi = mesh.findPatch(name);
        if (pi < 0)
        {
            std::string valid;
            for (const PolyPatch& p : mesh.patches())
            {
                valid += (valid.empty() ? "" : " ") + p.name;
            }
            throw FatalError("patch " + name + " not found in mesh " + mesh.name() +
                             "; valid patches are (" + valid + ")");
        }
        const PolyPatch& patch = mesh.patches()[std::size_t(pi)];
        for (FoamLabel f = patch.startFace; f < patch.startFace + patch.nFaces; ++f)
        {
            const FoamLabel n = mesh.faceSize(f);
            const FoamLabel* fp = mesh.facePoints(f);
            if (n == 3)
            {
                tris.push_back({int(fp[0]), int(fp[1]), int(fp[2])});
                continue;
            }
            const int centre = int(points.size());
            points.push_back(mesh.faceCentres()[std::size_t(f)]);
            for (FoamLabel k = 0; k < n; ++k)
            {
                tris.push_back({int(fp[k]), int(fp[(k + 1) % n]), centre});
            }
        }
    }
    std::string label = mesh.name() + " patches (";
    for (std::size_t i = 0; i < patches.size(); ++i)
    {
        label += (i ? " " : "") + patches[i];
    }
    return TriangleSurface(std::move(points), std::move(tris), label + ")");
}

std::vector<std::string> wallPatches(const PolyMesh& mesh)
{
    std::vector<std::string> names;
    for (const PolyPatch& p : mesh.patches())
    {
        if (p.type == "wall")
        {
            names.push_back(p.name);
        }
    }
    return names;
}

int emptyNormalAxis(const PolyMesh& mesh)
{
    int axis = -1;
    for (const PolyPatch& p : mesh.patches())
    {
        if (p.type != "empty")
        {
            continue;
        }
        for (FoamLabel f = p.startFace; f < p.startFace + p.nFaces; ++f)
        {
            const Point& a = mesh.faceAreas()[std::size_t(f)];
            const double mag = a.norm();
            int best = 0;
            for (int k = 1; k < 3; ++k)
            {
                if (std::abs(a[k]) > std::abs(a[best]))
                {
                    best = k;
                }
            }
            // Normal to the axis to 1e-6 (blockMesh writes points with ~10 digits).
            if (!(std::abs(std::abs(a[best]) - mag) <= 1e-6 * mag) || (axis >= 0 && best != axis))
            {
                throw FatalError("mesh " + mesh.name() + ": the faces of empty patch " + p.name +
                                 " are not all normal to one coordinate axis, so the 2-D plane "
                                 "of the mesh is not defined");
            }
            axis = best;
        }
    }
    return axis;
}

} // namespace scour::geometry
