#include "FoamInterfaceHeight.H"

#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "streams/FileContents.H"
#include "streams/FoamListReader.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>

namespace scour::interfaceHeight
{

namespace fs = std::filesystem;

namespace
{

double dot(const Point& a, const Point& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Point along(const Point& p, const Point& d, double s)
{
    return {p[0] + s * d[0], p[1] + s * d[1], p[2] + s * d[2]};
}

Point up(const Point& gHat)
{
    return {-gHat[0], -gHat[1], -gHat[2]};
}

std::string general(double v, int precision = 10)
{
    std::ostringstream os;
    os.precision(precision);
    os << v;
    return os.str();
}

std::string vectorText(const Point& p)
{
    return "(" + general(p[0]) + " " + general(p[1]) + " " + general(p[2]) + ")";
}

Point unit(const Point& v, const std::string& what, const Entry* e)
{
    const double n = std::sqrt(dot(v, v));
    if (!(n > 0) || !std::isfinite(n))
    {
        if (e)
        {
            throw FatalIOError(what + " " + vectorText(v) + " has no direction", e->file(),
                               e->line(), e->keyword());
        }
        throw FatalError(what + " " + vectorText(v) + " has no direction");
    }
    return {v[0] / n, v[1] / n, v[2] / n};
}

} // namespace

double GaugeLine::length() const
{
    const Point d{end[0] - start[0], end[1] - start[1], end[2] - start[2]};
    return std::sqrt(dot(d, d));
}

Spec readSpec(const fs::path& dictFile, const fs::path& caseDir)
{
    const Dictionary dict = Dictionary::read(dictFile);
    dict.checkKeywords({"alpha", "liquid", "locations", "direction", "source", "nPoints", "type",
                        "libs", "interpolationScheme", "writeControl", "writeInterval"});
    Spec s;
    s.name = dictFile.filename().string();
    s.alpha = dict.getOrDefault<std::string>("alpha", s.alpha);
    s.liquid = dict.getOrDefault<bool>("liquid", true);
    s.locations = dict.get<std::vector<Point>>("locations");
    if (s.locations.empty())
    {
        const Entry& e = dict.lookupEntry("locations");
        throw FatalIOError("locations: give at least one location (x y z)", e.file(), e.line(),
                           "locations");
    }
    if (dict.found("direction"))
    {
        s.gHat = unit(dict.get<Point>("direction"), "direction", &dict.lookupEntry("direction"));
    }
    else
    {
        const fs::path gFile = caseDir / "constant" / "g";
        if (!fileOrGzExists(gFile))
        {
            throw FatalError("no direction in \"" + dictFile.string() + "\" and no \"" +
                             gFile.string() + "\": give the gravity direction");
        }
        const Dictionary g = Dictionary::read(gFile);
        s.gHat = unit(g.get<Point>("value"), "gravity", &g.lookupEntry("value"));
    }
    s.source = dict.getCheckOrDefault<std::string>("source", "mesh", oneOf({"mesh", "sets"}),
                                                   "mesh or sets");
    s.nPoints = dict.getCheckOrDefault<int>(
        "nPoints", 1000, [](int n) { return n >= 2; }, ">= 2");
    return s;
}

GaugeLine gaugeLine(const PolyMesh& mesh, const Point& location, const Point& gHat, bool inset)
{
    // Slab clipping of location + t u (u up) against the bounding box.
    const Point u = up(gHat);
    const BoundBox& b = mesh.bounds();
    double tLo = -std::numeric_limits<double>::infinity();
    double tHi = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k)
    {
        const std::size_t i = std::size_t(k);
        if (std::fabs(u[i]) < 1e-14)
        {
            if (location[i] < b.min[k] || location[i] > b.max[k])
            {
                throw FatalError("location " + vectorText(location) +
                                 ": the line along gravity through it misses the mesh");
            }
            continue;
        }
        double t0 = (b.min[k] - location[i]) / u[i];
        double t1 = (b.max[k] - location[i]) / u[i];
        if (t0 > t1)
        {
            std::swap(t0, t1);
        }
        tLo = std::max(tLo, t0);
        tHi = std::min(tHi, t1);
    }
    if (!(tHi > tLo))
    {
        throw FatalError("location " + vectorText(location) +
                         ": the line along gravity through it misses the mesh");
    }
    const double d = inset ? 1e-6 * (b.max - b.min).norm() : 0.0;
    return {along(location, u, tLo + d), along(location, u, tHi - d)};
}

LineIntegral integrateCells(const CellLocator& locator, const std::vector<double>& alpha,
                            const GaugeLine& line, const Point& location)
{
    const double L = line.length();
    const Point u{(line.end[0] - line.start[0]) / L, (line.end[1] - line.start[1]) / L,
                  (line.end[2] - line.start[2]) / L};
    const auto cellAt = [&](double s, FoamLabel hint)
    {
        const Point p = along(line.start, u, s);
        return locator.findCell(PolyMesh::Point(p[0], p[1], p[2]), hint);
    };
    // March in steps much finer than a cell, then bisect each change of cell to 1e-10 L: the
    // integral of the cell-wise constant alpha is then exact but for cells thinner than a step.
    const int n = 4000;
    const double step = L / n;
    LineIntegral r;
    double s0 = 0;
    FoamLabel c0 = cellAt(0, -1);
    bool bedFound = false;
    const auto addSpan = [&](double a, double b, FoamLabel c)
    {
        if (c < 0)
        {
            return;
        }
        if (!bedFound)
        {
            bedFound = true;
            r.hLB = dot({location[0] - line.start[0], location[1] - line.start[1],
                         location[2] - line.start[2]},
                        u) -
                    a;
        }
        r.length += b - a;
        r.lengthAlpha += (b - a) * alpha[std::size_t(c)];
    };
    for (int i = 1; i <= n; ++i)
    {
        const double s1 = i == n ? L : i * step;
        const FoamLabel c1 = cellAt(s1, c0);
        if (c1 != c0)
        {
            double lo = s1 - step, hi = s1;
            while (hi - lo > 1e-10 * L)
            {
                const double mid = 0.5 * (lo + hi);
                (cellAt(mid, c0) == c0 ? lo : hi) = mid;
            }
            addSpan(s0, lo, c0);
            s0 = lo;
            c0 = c1;
        }
    }
    addSpan(s0, L, c0);
    r.found = bedFound;
    return r;
}

LineIntegral integrateSamples(const std::vector<std::vector<double>>& rows, const GaugeLine& line,
                              const Point& location)
{
    LineIntegral r;
    if (rows.empty())
    {
        return r;
    }
    double spacing = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < rows.size(); ++k)
    {
        const double d = rows[k][0] - rows[k - 1][0];
        if (d > 0)
        {
            spacing = std::min(spacing, d);
        }
    }
    for (std::size_t k = 1; k < rows.size(); ++k)
    {
        const double d = rows[k][0] - rows[k - 1][0];
        if (d > 0 && d <= 1.5 * spacing)
        {
            r.length += d;
            r.lengthAlpha += d * 0.5 * (rows[k][1] + rows[k - 1][1]);
        }
    }
    const double L = line.length();
    const Point u{(line.end[0] - line.start[0]) / L, (line.end[1] - line.start[1]) / L,
                  (line.end[2] - line.start[2]) / L};
    r.hLB =
        dot({location[0] - line.start[0], location[1] - line.start[1], location[2] - line.start[2]},
            u) -
        rows.front()[0];
    r.found = true;
    return r;
}

InterfaceHeight toInterfaceHeight(const LineIntegral& integral, bool liquid, const Point& location,
                                  const Point& gHat)
{
    if (!integral.found)
    {
        // interfaceHeight's value for a line that misses the mesh: hLB = -GREAT.
        return functionObjects::makeInterfaceHeight(0, -1e300, location, gHat);
    }
    const double hB = liquid ? integral.lengthAlpha : integral.length - integral.lengthAlpha;
    return functionObjects::makeInterfaceHeight(hB, integral.hLB, location, gHat);
}

std::string setsDictionary(const Spec& spec, const PolyMesh& mesh)
{
    std::ostringstream os;
    os << foamFileHeader("dictionary", "system", spec.name + "Sets", StreamFormat::ascii);
    os << "// Written by foamInterfaceHeight: the lines along gravity through the locations of\n"
          "// system/"
       << spec.name << ", sampled by OpenFOAM (postProcess -func " << spec.name
       << "Sets), integrated by\n// foamInterfaceHeight with source sets.\n\n";
    os << foamEntry("type", "sets") << foamEntry("libs", "(\"libsampling.so\")")
       << foamEntry("writeControl", "writeTime") << foamEntry("interpolationScheme", "cellPoint")
       << foamEntry("setFormat", "raw") << foamEntry("fields", "(" + spec.alpha + ")")
       << "\nsets\n(\n";
    for (std::size_t i = 0; i < spec.locations.size(); ++i)
    {
        const GaugeLine l = gaugeLine(mesh, spec.locations[i], spec.gHat, true);
        os << "    location" << i << "\n    {\n"
           << foamEntry("type", "uniform", 8) << foamEntry("axis", "distance", 8)
           << foamEntry("start", vectorText(l.start), 8) << foamEntry("end", vectorText(l.end), 8)
           << foamEntry("nPoints", std::to_string(spec.nPoints), 8) << "    }\n";
    }
    os << ");\n" << foamFileFooter();
    return os.str();
}

std::vector<double> readCellField(const fs::path& file, std::size_t nCells)
{
    FoamListReader in(file);
    in.seekKeyword("internalField");
    const std::string kind = in.readWord();
    std::vector<double> values;
    if (kind == "uniform")
    {
        values.assign(nCells, in.readScalar());
    }
    else if (kind == "nonuniform")
    {
        const std::string type = in.readWord();
        if (type != "List<scalar>")
        {
            in.fail("internalField: expected nonuniform List<scalar>, found " + type,
                    "internalField");
        }
        values = in.readScalarList();
    }
    else
    {
        in.fail("internalField: expected uniform or nonuniform, found " + kind, "internalField");
    }
    if (values.size() != nCells)
    {
        in.fail("internalField has " + std::to_string(values.size()) + " values, the mesh has " +
                    std::to_string(nCells) + " cells",
                "internalField");
    }
    return values;
}

std::size_t writeInterfaceHeights(const fs::path& caseDir, const Spec& spec,
                                  const RunOptions& options, std::ostream& log)
{
    const PolyMesh mesh(PolyMesh::polyMeshDir(caseDir));
    const CellLocator locator(mesh);
    std::vector<GaugeLine> lines;
    for (const Point& p : spec.locations)
    {
        lines.push_back(gaugeLine(mesh, p, spec.gHat, spec.source == "sets"));
    }
    std::unique_ptr<functionObjects::InterfaceHeightWriter> writer;
    std::size_t written = 0;
    for (const std::string& t : options.times)
    {
        std::vector<InterfaceHeight> heights;
        if (spec.source == "mesh")
        {
            const fs::path file = caseDir / t / spec.alpha;
            if (!fileOrGzExists(file))
            {
                log << "    Time = " << t << ": no " << spec.alpha << ", skipped\n";
                continue;
            }
            const std::vector<double> alpha = readCellField(file, std::size_t(mesh.nCells()));
            for (std::size_t i = 0; i < lines.size(); ++i)
            {
                heights.push_back(
                    toInterfaceHeight(integrateCells(locator, alpha, lines[i], spec.locations[i]),
                                      spec.liquid, spec.locations[i], spec.gHat));
            }
        }
        else
        {
            const fs::path dir = caseDir / "postProcessing" / (spec.name + "Sets") / t;
            if (!fs::is_directory(dir))
            {
                log << "    Time = " << t << ": no " << dir.string() << ", skipped\n";
                continue;
            }
            for (std::size_t i = 0; i < lines.size(); ++i)
            {
                const fs::path file =
                    dir / ("location" + std::to_string(i) + "_" + spec.alpha + ".xy");
                if (!fileOrGzExists(file))
                {
                    throw FatalError("cannot find \"" + file.string() +
                                     "\" (run postProcess -func " + spec.name +
                                     "Sets first; foamInterfaceHeight -writeSets "
                                     "writes its dictionary)");
                }
                const auto rows = functionObjects::readRawSetFile(file);
                for (const auto& row : rows)
                {
                    if (row.size() != 2)
                    {
                        throw FatalError("\"" + file.string() +
                                         "\": expected the columns distance and " + spec.alpha +
                                         " (axis distance, one field)");
                    }
                }
                heights.push_back(
                    toInterfaceHeight(integrateSamples(rows, lines[i], spec.locations[i]),
                                      spec.liquid, spec.locations[i], spec.gHat));
            }
        }
        if (!writer)
        {
            writer = std::make_unique<functionObjects::InterfaceHeightWriter>(
                caseDir / "postProcessing" / spec.name / t, spec.locations, options.precision);
        }
        writer->write(t, heights);
        log << "    Time = " << t << ":";
        for (const InterfaceHeight& h : heights)
        {
            log << " hB " << h.hB;
        }
        log << '\n';
        ++written;
    }
    return written;
}

} // namespace scour::interfaceHeight
