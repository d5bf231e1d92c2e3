#pragma once
// Helpers of the mesh tests: structured hex meshes built in memory, a polyMesh writer (ascii or
// binary, the layouts of ../shared/docs/openfoam-interop.md section 5) and fresh temp folders.

#include "mesh/PolyMesh.H"
#include "streams/FileContents.H"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace scour::test
{

namespace fs = std::filesystem;

inline fs::path freshDir(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("scourMesh_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct BoxMeshSpec
{
    int nx = 4, ny = 3, nz = 2;
    Eigen::Vector3d lo{0, 0, 0};
    Eigen::Vector3d hi{1, 1, 1};
    double gradingX = 1; // ratio last/first cell width along x (geometric)
    double perturb = 0;  // random displacement of the interior points, as a fraction of the spacing
    unsigned seed = 1;
};

// The arrays of a structured nx*ny*nz hex mesh: cell (i,j,k) is i + nx*(j + ny*k), internal faces
// first (owner the lower cell, normal along +x, +y or +z), then patches xMin xMax yMin yMax zMin
// zMax with outward normals.  Only interior points are perturbed, so the domain stays the box.
struct MeshArrays
{
    std::vector<PolyMesh::Point> points;
    CompactFaceList faces;
    std::vector<FoamLabel> owner;
    std::vector<FoamLabel> neighbour;
    std::vector<PolyPatch> patches;
};

inline MeshArrays boxMeshArrays(const BoxMeshSpec& s)
{
    MeshArrays m;
    const int nx = s.nx, ny = s.ny, nz = s.nz;
    const auto pt = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    const auto cell = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
    // Geometric spacing along x with the given last/first ratio.
    std::vector<double> xs(nx + 1);
    {
        const double r = nx > 1 ? std::pow(s.gradingX, 1.0 / (nx - 1)) : 1.0;
        double w = 1, total = 0;
        for (int i = 0; i < nx; ++i, w *= r)
        {
            total += w;
        }
        double x = 0;
        w = 1;
        for (int i = 0; i <= nx; ++i, w *= r)
        {
            xs[i] = s.lo.x() + (s.hi.x() - s.lo.x()) * x / total;
            x += w;
        }
        xs[nx] = s.hi.x();
    }
    std::mt19937 gen(s.seed);
    std::uniform_real_distribution<double> u(-1, 1);
    const Eigen::Vector3d h((s.hi.x() - s.lo.x()) / nx, (s.hi.y() - s.lo.y()) / ny,
                            (s.hi.z() - s.lo.z()) / nz);
    m.points.resize(static_cast<std::size_t>((nx + 1) * (ny + 1) * (nz + 1)));
    for (int k = 0; k <= nz; ++k)
    {
        for (int j = 0; j <= ny; ++j)
        {
            for (int i = 0; i <= nx; ++i)
            {
                PolyMesh::Point p(xs[i], s.lo.y() + h.y() * j, s.lo.z() + h.z() * k);
                const bool interior = i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
                if (interior && s.perturb > 0)
                {
                    const double hx = std::min(xs[i] - xs[i - 1], xs[i + 1] - xs[i]);
                    p += s.perturb * Eigen::Vector3d(hx * u(gen), h.y() * u(gen), h.z() * u(gen));
                }
                m.points[pt(i, j, k)] = p;
            }
        }
    }
    const auto addFace = [&](std::initializer_list<int> labels, int own, int nei)
    {
        for (int l : labels)
        {
            m.faces.labels.push_back(l);
        }
        m.faces.offsets.push_back(static_cast<FoamLabel>(m.faces.labels.size()));
        m.owner.push_back(own);
        if (nei >= 0)
        {
            m.neighbour.push_back(nei);
        }
    };
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                const int c = cell(i, j, k);
                if (i + 1 < nx)
                {
                    addFace({pt(i + 1, j, k), pt(i + 1, j + 1, k), pt(i + 1, j + 1, k + 1),
                             pt(i + 1, j, k + 1)},
                            c, cell(i + 1, j, k));
                }
                if (j + 1 < ny)
                {
                    addFace({pt(i, j + 1, k), pt(i, j + 1, k + 1), pt(i + 1, j + 1, k + 1),
                             pt(i + 1, j + 1, k)},
                            c, cell(i, j + 1, k));
                }
                if (k + 1 < nz)
                {
                    addFace({pt(i, j, k + 1), pt(i + 1, j, k + 1), pt(i + 1, j + 1, k + 1),
                             pt(i, j + 1, k + 1)},
                            c, cell(i, j, k + 1));
                }
            }
        }
    }
    const auto patch = [&](const std::string& name)
    {
        PolyPatch p;
        p.name = name;
        p.type = "wall";
        p.inGroups = {"wall"};
        p.startFace = static_cast<FoamLabel>(m.owner.size());
        m.patches.push_back(p);
    };
    const auto endPatch = [&]() {
        m.patches.back().nFaces =
            static_cast<FoamLabel>(m.owner.size()) - m.patches.back().startFace;
    };
    patch("xMin");
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            addFace({pt(0, j, k), pt(0, j, k + 1), pt(0, j + 1, k + 1), pt(0, j + 1, k)},
                    cell(0, j, k), -1);
    endPatch();
    patch("xMax");
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            addFace({pt(nx, j, k), pt(nx, j + 1, k), pt(nx, j + 1, k + 1), pt(nx, j, k + 1)},
                    cell(nx - 1, j, k), -1);
    endPatch();
    patch("yMin");
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i)
            addFace({pt(i, 0, k), pt(i + 1, 0, k), pt(i + 1, 0, k + 1), pt(i, 0, k + 1)},
                    cell(i, 0, k), -1);
    endPatch();
    patch("yMax");
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i)
            addFace({pt(i, ny, k), pt(i, ny, k + 1), pt(i + 1, ny, k + 1), pt(i + 1, ny, k)},
                    cell(i, ny - 1, k), -1);
    endPatch();
    patch("zMin");
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            addFace({pt(i, j, 0), pt(i, j + 1, 0), pt(i + 1, j + 1, 0), pt(i + 1, j, 0)},
                    cell(i, j, 0), -1);
    endPatch();
    patch("zMax");
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            addFace({pt(i, j, nz), pt(i + 1, j, nz), pt(i + 1, j + 1, nz), pt(i, j + 1, nz)},
                    cell(i, j, nz - 1), -1);
    endPatch();
    return m;
}

inline PolyMesh boxMesh(const BoxMeshSpec& s)
{
    MeshArrays m = boxMeshArrays(s);
    return PolyMesh(std::move(m.points), std::move(m.faces), std::move(m.owner),
                    std::move(m.neighbour), std::move(m.patches), "box");
}

inline std::string foamHeader(const std::string& format, const std::string& className,
                              const std::string& object, const std::string& extra = "")
{
    std::string h = "/* banner comment */\nFoamFile\n{\n    version     2.0;\n    format      " +
                    format + ";\n    class       " + className + ";\n";
    if (format == "binary")
    {
        h += "    arch        \"LSB;label=32;scalar=64\";\n";
    }
    h += extra + "    location    \"constant/polyMesh\";\n    object      " + object +
         ";\n}\n// * * * //\n\n";
    return h;
}

template <class T> void appendRaw(std::string& out, const T& value)
{
    out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Writes points, faces, owner, neighbour and boundary of "m" into "dir" as OpenFOAM does:
// ascii (faceList) or binary (faceCompactList), optionally gzipped.
inline void writePolyMesh(const MeshArrays& m, const fs::path& dir, bool binary,
                          bool compress = false)
{
    fs::create_directories(dir);
    const std::string fmt = binary ? "binary" : "ascii";
    std::ostringstream os;
    os.precision(17);
    // points
    {
        std::string s = foamHeader(fmt, "vectorField", "points");
        s += std::to_string(m.points.size()) + "\n(";
        if (binary)
        {
            for (const auto& p : m.points)
            {
                appendRaw(s, p.x());
                appendRaw(s, p.y());
                appendRaw(s, p.z());
            }
        }
        else
        {
            os.str("");
            os << "\n";
            for (const auto& p : m.points)
            {
                os << "(" << p.x() << " " << p.y() << " " << p.z() << ")\n";
            }
            s += os.str();
        }
        s += ")\n";
        writeFileAtomically(dir / "points", s, compress);
    }
    // faces
    {
        std::string s = foamHeader(fmt, binary ? "faceCompactList" : "faceList", "faces");
        const std::size_t nF = m.faces.size();
        if (binary)
        {
            s += std::to_string(nF + 1) + "\n(";
            for (FoamLabel o : m.faces.offsets)
            {
                appendRaw(s, o);
            }
            s += ")\n" + std::to_string(m.faces.labels.size()) + "\n(";
            for (FoamLabel l : m.faces.labels)
            {
                appendRaw(s, l);
            }
            s += ")\n";
        }
        else
        {
            s += std::to_string(nF) + "\n(\n";
            for (std::size_t f = 0; f < nF; ++f)
            {
                s += std::to_string(m.faces.offsets[f + 1] - m.faces.offsets[f]) + "(";
                for (FoamLabel i = m.faces.offsets[f]; i < m.faces.offsets[f + 1]; ++i)
                {
                    s += (i > m.faces.offsets[f] ? " " : "") + std::to_string(m.faces.labels[i]);
                }
                s += ")\n";
            }
            s += ")\n";
        }
        writeFileAtomically(dir / "faces", s, compress);
    }
    FoamLabel nCells = 0;
    for (FoamLabel c : m.owner)
    {
        nCells = std::max(nCells, c + 1);
    }
    const std::string note = "    note        \"nPoints:" + std::to_string(m.points.size()) +
                             "  nCells:" + std::to_string(nCells) +
                             "  nFaces:" + std::to_string(m.owner.size()) +
                             "  nInternalFaces:" + std::to_string(m.neighbour.size()) + "\";\n";
    const auto labels = [&](const std::vector<FoamLabel>& list, const std::string& object)
    {
        std::string s = foamHeader(fmt, "labelList", object, note);
        s += std::to_string(list.size()) + "\n(";
        if (binary)
        {
            for (FoamLabel l : list)
            {
                appendRaw(s, l);
            }
        }
        else
        {
            s += "\n";
            for (FoamLabel l : list)
            {
                s += std::to_string(l) + "\n";
            }
        }
        s += ")\n";
        writeFileAtomically(dir / object, s, compress);
    };
    labels(m.owner, "owner");
    labels(m.neighbour, "neighbour");
    // boundary (always ascii, as foamFormatConvert leaves it)
    {
        std::string s = foamHeader("ascii", "polyBoundaryMesh", "boundary");
        s += std::to_string(m.patches.size()) + "\n(\n";
        for (const PolyPatch& p : m.patches)
        {
            s += "    " + p.name + "\n    {\n        type            " + p.type + ";\n";
            if (!p.inGroups.empty())
            {
                s += "        inGroups        " + std::to_string(p.inGroups.size()) + "(";
                for (std::size_t i = 0; i < p.inGroups.size(); ++i)
                {
                    s += (i ? " " : "") + p.inGroups[i];
                }
                s += ");\n";
            }
            if (!p.physicalType.empty())
            {
                s += "        physicalType    " + p.physicalType + ";\n";
            }
            s += "        nFaces          " + std::to_string(p.nFaces) +
                 ";\n        startFace       " + std::to_string(p.startFace) + ";\n    }\n";
        }
        s += ")\n\n// ***** //\n";
        writeFileAtomically(dir / "boundary", s, compress);
    }
}

} // namespace scour::test
