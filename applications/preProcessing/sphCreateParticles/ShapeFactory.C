#include "ShapeFactory.H"

#include "errors/FatalError.H"
#include "shapes/BoxShape.H"
#include "shapes/CylinderShape.H"
#include "shapes/ExtrudedPolygonShape.H"
#include "shapes/HalfSpaceShape.H"
#include "shapes/SphereShape.H"
#include "surface/SurfaceShape.H"

#include <algorithm>
#include <cctype>

namespace scour::particles
{

using geometry::Point;

const std::vector<std::string>& shapeTypes()
{
    static const std::vector<std::string> types{
        "box", "cylinder", "sphere", "halfSpace", "extrudedPolygon", "stl", "obj"};
    return types;
}

std::vector<std::string> shapeKeywords(const std::string& type)
{
    if (type == "box")
    {
        return {"min", "max"};
    }
    if (type == "cylinder")
    {
        return {"p1", "p2", "radius"};
    }
    if (type == "sphere")
    {
        return {"centre", "radius"};
    }
    if (type == "halfSpace")
    {
        return {"point", "normal"};
    }
    if (type == "extrudedPolygon")
    {
        return {"points", "extrusion"};
    }
    return {"file"};
}

namespace
{

// Runs "make", turning a shape's FatalError into a FatalIOError at the dictionary naming "key".
template <class Make>
geometry::ShapePtr guarded(const Dictionary& d, const std::string& key, Make make)
{
    try
    {
        return make();
    }
    catch (const FatalIOError&)
    {
        throw;
    }
    catch (const FatalError& e)
    {
        const Entry* entry = d.findEntry(key);
        throw FatalIOError(e.message() + " (in dictionary \"" + d.name() + "\")",
                           entry ? entry->file() : d.file(), entry ? entry->line() : d.startLine(),
                           key);
    }
}

} // namespace

std::string shapeType(const Dictionary& d)
{
    const std::vector<std::string>& types = shapeTypes();
    return d.getCheck<std::string>(
        "type",
        [&](const std::string& t)
        { return std::find(types.begin(), types.end(), t) != types.end(); },
        "box, cylinder, sphere, halfSpace, extrudedPolygon, stl or obj");
}

geometry::ShapePtr makeShape(const Dictionary& d, const std::filesystem::path& caseDir,
                             std::string& log)
{
    const std::string type = shapeType(d);
    if (type == "box")
    {
        const Point lo = d.get<Eigen::Vector3d>("min"), hi = d.get<Eigen::Vector3d>("max");
        return guarded(d, "max", [&] { return std::make_unique<geometry::BoxShape>(lo, hi); });
    }
    if (type == "cylinder")
    {
        const Point p1 = d.get<Eigen::Vector3d>("p1"), p2 = d.get<Eigen::Vector3d>("p2");
        const double r = d.getCheck<double>("radius", positive(), "> 0");
        return guarded(d, "p2",
                       [&] { return std::make_unique<geometry::CylinderShape>(p1, p2, r); });
    }
    if (type == "sphere")
    {
        const Point c = d.get<Eigen::Vector3d>("centre");
        const double r = d.getCheck<double>("radius", positive(), "> 0");
        return guarded(d, "radius", [&] { return std::make_unique<geometry::SphereShape>(c, r); });
    }
    if (type == "halfSpace")
    {
        const Point p = d.get<Eigen::Vector3d>("point"), n = d.get<Eigen::Vector3d>("normal");
        return guarded(d, "normal",
                       [&] { return std::make_unique<geometry::HalfSpaceShape>(p, n); });
    }
    if (type == "extrudedPolygon")
    {
        const std::vector<Eigen::Vector3d> pts = d.get<std::vector<Eigen::Vector3d>>("points");
        const Point e = d.get<Eigen::Vector3d>("extrusion");
        return guarded(d, "points",
                       [&]
                       {
                           return std::make_unique<geometry::ExtrudedPolygonShape>(
                               std::vector<Point>(pts.begin(), pts.end()), e);
                       });
    }
    // stl, obj
    const std::string fileName = d.get<std::string>("file");
    std::filesystem::path file(fileName);
    if (file.is_relative())
    {
        file = caseDir / file;
    }
    return guarded(
        d, "file",
        [&]() -> geometry::ShapePtr
        {
            std::string ext = file.extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(),
                           [](unsigned char ch) { return char(std::tolower(ch)); });
            if (ext != "." + type)
            {
                throw FatalError("file \"" + file.string() + "\" is not an ." + type + " file");
            }
            geometry::TriangleSurface surface = geometry::TriangleSurface::read(file);
            const geometry::SurfaceCheck check = surface.check();
            log += "    surface " + file.string() + ": " + check.describe() + "\n";
            if (check.watertight() && !check.consistent())
            {
                log += "    Warning: surface " + file.string() + " has " +
                       std::to_string(check.inconsistentEdges) +
                       " edges whose two triangles are oriented inconsistently (normals flipped "
                       "locally); the inside test does not use the orientation, so the fill is "
                       "unaffected\n";
            }
            if (check.inverted())
            {
                log += "    Warning: the normals of surface " + file.string() +
                       " point inwards (enclosed volume " + std::to_string(check.signedVolume) +
                       " < 0); the triangles are flipped\n";
                surface.flip();
            }
            return std::make_unique<geometry::SurfaceShape>(std::move(surface));
        });
}

} // namespace scour::particles
