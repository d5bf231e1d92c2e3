// PolyMesh: reading ascii/binary/gzipped polyMesh folders written in OpenFOAM's layouts,
// derived geometry against exact values, and the validation of inconsistent files.
#include "errors/FatalError.H"
#include "mesh/PolyMesh.H"

#include "MeshTestTools.H"

#include <gtest/gtest.h>

#include <fstream>

using namespace scour;
using namespace scour::test;

namespace
{

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    std::string text(static_cast<std::size_t>(in.tellg()), '\0');
    in.seekg(0);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    return text;
}

void writeText(const fs::path& file, const std::string& text)
{
    std::ofstream(file, std::ios::binary) << text;
}

// Replaces the first occurrence of "from" in "file" by "to".
void edit(const fs::path& file, const std::string& from, const std::string& to)
{
    std::string text = readText(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    writeText(file, text);
}

FatalIOError meshError(const fs::path& dir)
{
    try
    {
        PolyMesh mesh(dir);
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    ADD_FAILURE() << "no FatalIOError for " << dir;
    return FatalIOError("", "", 0);
}

void expectSameMesh(const PolyMesh& a, const MeshArrays& m)
{
    ASSERT_EQ(a.points().size(), m.points.size());
    for (std::size_t i = 0; i < m.points.size(); ++i)
    {
        ASSERT_EQ(a.points()[i], m.points[i]) << i; // exact: 17 digits or raw binary
    }
    EXPECT_EQ(a.faces().offsets, m.faces.offsets);
    EXPECT_EQ(a.faces().labels, m.faces.labels);
    EXPECT_EQ(a.owner(), m.owner);
    EXPECT_EQ(a.neighbour(), m.neighbour);
    ASSERT_EQ(a.patches().size(), m.patches.size());
    for (std::size_t i = 0; i < m.patches.size(); ++i)
    {
        EXPECT_EQ(a.patches()[i].name, m.patches[i].name);
        EXPECT_EQ(a.patches()[i].type, m.patches[i].type);
        EXPECT_EQ(a.patches()[i].inGroups, m.patches[i].inGroups);
        EXPECT_EQ(a.patches()[i].physicalType, m.patches[i].physicalType);
        EXPECT_EQ(a.patches()[i].nFaces, m.patches[i].nFaces);
        EXPECT_EQ(a.patches()[i].startFace, m.patches[i].startFace);
    }
}

} // namespace

TEST(PolyMesh, ReadsAsciiBinaryAndGzipped)
{
    const fs::path dir = freshDir("polyRead");
    BoxMeshSpec spec;
    spec.nx = 5;
    spec.ny = 4;
    spec.nz = 3;
    spec.perturb = 0.2;
    MeshArrays m = boxMeshArrays(spec);
    m.patches[0].physicalType = "inlet";
    using Form = std::pair<bool, bool>; // binary, gzipped
    for (const auto& [binary, gz] :
         {Form{false, false}, Form{true, false}, Form{false, true}, Form{true, true}})
    {
        const fs::path meshDir = dir / ("m" + std::to_string(binary) + std::to_string(gz));
        writePolyMesh(m, meshDir, binary, gz);
        const PolyMesh mesh(meshDir);
        expectSameMesh(mesh, m);
        EXPECT_EQ(mesh.nCells(), 60);
        EXPECT_EQ(mesh.nInternalFaces(), 4 * 4 * 3 + 5 * 3 * 3 + 5 * 4 * 2);
        EXPECT_EQ(mesh.findPatch("zMax"), 5);
        EXPECT_EQ(mesh.findPatch("nowhere"), -1);
    }
    // <time>/polyMesh is used when it exists, else constant/polyMesh.
    writePolyMesh(m, dir / "case/constant/polyMesh", false);
    EXPECT_EQ(PolyMesh::polyMeshDir(dir / "case", "0.5"), dir / "case/constant/polyMesh");
    writePolyMesh(m, dir / "case/0.5/polyMesh", true);
    EXPECT_EQ(PolyMesh::polyMeshDir(dir / "case", "0.5"), dir / "case/0.5/polyMesh");
    fs::remove_all(dir);
}

TEST(PolyMesh, GeometryOfAGradedBoxIsExact)
{
    // Unperturbed graded hexahedra are boxes: volume, centre and face areas are exact products.
    BoxMeshSpec spec;
    spec.nx = 6;
    spec.ny = 2;
    spec.nz = 3;
    spec.lo = {-1, 0, 2};
    spec.hi = {2, 0.5, 3.5};
    spec.gradingX = 5;
    const PolyMesh mesh = boxMesh(spec);
    const MeshArrays m = boxMeshArrays(spec);
    double total = 0;
    for (FoamLabel c = 0; c < mesh.nCells(); ++c)
    {
        const int i = c % spec.nx;
        const int j = (c / spec.nx) % spec.ny;
        const int k = c / (spec.nx * spec.ny);
        const auto& lo = m.points[i + (spec.nx + 1) * (j + (spec.ny + 1) * k)];
        const auto& hi = m.points[(i + 1) + (spec.nx + 1) * ((j + 1) + (spec.ny + 1) * (k + 1))];
        const Eigen::Vector3d size = hi - lo;
        // Round-off only: a few ulps of the coordinates (relative 1e-13 is ~500 ulps).
        EXPECT_NEAR(mesh.cellVolumes()[c], size.prod(), 1e-13 * size.prod());
        EXPECT_LT((mesh.cellCentres()[c] - 0.5 * (lo + hi)).norm(), 1e-13);
        total += mesh.cellVolumes()[c];
    }
    EXPECT_NEAR(total, 3 * 0.5 * 1.5, 1e-13);
    // Boundary face area vectors sum to zero over a closed surface (Gauss), and point outward:
    // on xMax they are +x with the area of the face.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (FoamLabel f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f)
    {
        sum += mesh.faceAreas()[f];
    }
    EXPECT_LT(sum.norm(), 1e-14);
    const PolyPatch& xMax = mesh.patches()[1];
    for (FoamLabel f = xMax.startFace; f < xMax.startFace + xMax.nFaces; ++f)
    {
        EXPECT_NEAR(mesh.faceAreas()[f].x(), 0.25 * 0.5, 1e-15);
        EXPECT_NEAR(mesh.faceCentres()[f].x(), 2.0, 1e-15);
    }
    EXPECT_EQ(mesh.bounds().min, Eigen::Vector3d(-1, 0, 2));
    EXPECT_EQ(mesh.bounds().max, Eigen::Vector3d(2, 0.5, 3.5));
}

TEST(PolyMesh, PerturbedMeshConservesVolume)
{
    // Warped faces: each face enters its two cells with the same area vector and centre, so
    // the internal faces cancel in the sum of the pyramid volumes and the total is the
    // divergence-theorem volume of the (planar) boundary, the box, to round-off.
    BoxMeshSpec spec;
    spec.nx = 7;
    spec.ny = 6;
    spec.nz = 5;
    spec.perturb = 0.3;
    const PolyMesh mesh = boxMesh(spec);
    double total = 0;
    for (FoamLabel c = 0; c < mesh.nCells(); ++c)
    {
        EXPECT_GT(mesh.cellVolumes()[c], 0);
        total += mesh.cellVolumes()[c];
    }
    EXPECT_NEAR(total, 1.0, 1e-13);
}

TEST(PolyMesh, BoundaryFileEntries)
{
    FoamListReader r(
        foamHeader("ascii", "polyBoundaryMesh", "boundary") +
            "3\n(\n    inlet\n    {\n        type patch;\n        physicalType inlet;\n"
            "        nFaces 2;\n        startFace 10;\n    }\n"
            "    walls { type wall; inGroups List<word> 2(wall \"other\"); nFaces 3; "
            "startFace 12; }\n"
            "    cyc { type cyclic; inGroups 1(cyclic); nFaces 0; startFace 15; "
            "transform { type none; } neighbourPatch walls; }\n)\n",
        "boundary");
    const std::vector<PolyPatch> p = readPolyBoundary(r);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p[0].name, "inlet");
    EXPECT_EQ(p[0].physicalType, "inlet");
    EXPECT_TRUE(p[0].inGroups.empty());
    EXPECT_EQ(p[1].inGroups, (std::vector<std::string>{"wall", "other"}));
    EXPECT_EQ(p[1].startFace, 12);
    EXPECT_EQ(p[2].type, "cyclic");
    EXPECT_EQ(p[2].nFaces, 0);
}

TEST(PolyMesh, InconsistentFilesAreIOErrors)
{
    const fs::path dir = freshDir("polyBad");
    BoxMeshSpec spec;
    const MeshArrays m = boxMeshArrays(spec);
    const auto fresh = [&](const std::string& name, bool binary = false)
    {
        const fs::path d = dir / name;
        writePolyMesh(m, d, binary);
        return d;
    };
    const std::string nF = std::to_string(m.owner.size());
    const std::string nI = std::to_string(m.neighbour.size());
    {
        // A face point label beyond the points.
        const fs::path d = fresh("pointLabel");
        edit(d / "faces", "4(1 ", "4(" + std::to_string(m.points.size()) + " ");
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "faces").string());
        EXPECT_NE(e.message().find("out of the range [0, 59]"), std::string::npos) << e.what();
        EXPECT_GT(e.line(), 0);
    }
    {
        // owner shorter than the faces.
        const fs::path d = fresh("ownerSize");
        edit(d / "owner", nF + "\n(\n0\n", std::to_string(m.owner.size() - 1) + "\n(\n");
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "owner").string());
        EXPECT_NE(e.message().find("owner has"), std::string::npos) << e.what();
    }
    {
        // A neighbour cell beyond the note's nCells.
        const fs::path d = fresh("neighbourLabel");
        edit(d / "neighbour", nI + "\n(\n1\n", nI + "\n(\n24\n");
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "neighbour").string());
        EXPECT_NE(e.message().find("label 24 of entry 0"), std::string::npos) << e.what();
    }
    {
        // A note announcing more cells than owner and neighbour address.
        const fs::path d = fresh("note");
        edit(d / "owner", "nCells:24", "nCells:25");
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "owner").string());
        EXPECT_EQ(e.keyword(), "note");
        EXPECT_NE(e.message().find("the note gives nCells 25 but owner and neighbour address 24"),
                  std::string::npos)
            << e.what();
    }
    {
        // A gap between the patches.
        const fs::path d = fresh("patchGap");
        const std::string start = std::to_string(m.patches[2].startFace);
        edit(d / "boundary", "startFace       " + start,
             "startFace       " + std::to_string(m.patches[2].startFace + 1));
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "boundary").string());
        EXPECT_EQ(e.keyword(), "startFace");
        EXPECT_NE(e.message().find("patch yMin starts at face"), std::string::npos) << e.what();
        EXPECT_GT(e.line(), 0);
    }
    {
        // Patches not covering all boundary faces.
        const fs::path d = fresh("patchShort");
        edit(d / "boundary",
             "nFaces          " + std::to_string(m.patches[5].nFaces) +
                 ";\n        startFace       " + std::to_string(m.patches[5].startFace),
             "nFaces          1;\n        startFace       " +
                 std::to_string(m.patches[5].startFace));
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "boundary").string());
        EXPECT_NE(e.message().find("the patches cover faces"), std::string::npos) << e.what();
    }
    {
        // A patch without nFaces.
        const fs::path d = fresh("patchKeyword");
        edit(d / "boundary", "nFaces          " + std::to_string(m.patches[0].nFaces) + ";", "");
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.keyword(), "nFaces");
        // The Dictionary reader's message, naming the patch as OpenFOAM names sub-dictionaries.
        EXPECT_NE(std::string(e.what()).find("keyword nFaces is undefined in dictionary \"" +
                                             (d / "boundary").string() + ".xMin\""),
                  std::string::npos)
            << e.what();
        EXPECT_GT(e.line(), 0);
    }
    {
        // A truncated binary points file.
        const fs::path d = fresh("truncBinary", true);
        std::string text = readText(d / "points");
        writeText(d / "points", text.substr(0, text.size() - 100));
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "points").string());
        EXPECT_NE(e.message().find("truncated binary list: expected 60 entries of 24 bytes"),
                  std::string::npos)
            << e.what();
    }
    {
        // Truncated binary faces: the labels list is cut.
        const fs::path d = fresh("truncFaces", true);
        std::string text = readText(d / "faces");
        writeText(d / "faces", text.substr(0, text.size() - 30));
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "faces").string());
        EXPECT_NE(e.message().find("entries of 4 bytes"), std::string::npos) << e.what();
    }
    {
        // A missing file.
        const fs::path d = fresh("missing");
        fs::remove(d / "neighbour");
        const FatalIOError e = meshError(d);
        EXPECT_EQ(e.file(), (d / "neighbour").string());
    }
    {
        // Every truncation of an ascii file is an error, never a crash or a silent success
        // (cuts at the body: the header alone holds no list).
        const fs::path d = fresh("truncAscii");
        const std::string text = readText(d / "faces");
        const std::size_t body = text.find("\n(\n");
        for (std::size_t cut = body; cut < text.size() - 3; cut += 37)
        {
            writeText(d / "faces", text.substr(0, cut));
            const FatalIOError e = meshError(d);
            EXPECT_EQ(e.file(), (d / "faces").string()) << cut;
        }
    }
    fs::remove_all(dir);
}

TEST(PolyMesh, FromReadersInMemory)
{
    // The same mesh from files in memory, as the fuzzer builds it.
    const fs::path dir = freshDir("polyMemory");
    const MeshArrays m = boxMeshArrays(BoxMeshSpec{});
    writePolyMesh(m, dir, true);
    const PolyMesh mesh("memory", [&](const std::string& name)
                        { return FoamListReader(readText(dir / name), name); });
    expectSameMesh(mesh, m);
    EXPECT_EQ(mesh.name(), "memory");
    fs::remove_all(dir);
}

TEST(PolyMesh, OldNeighbourFormatWithMinusOnes)
{
    // Older meshes give a neighbour for every face, -1 on the boundary faces.
    const fs::path dir = freshDir("polyOldNeighbour");
    const MeshArrays m = boxMeshArrays(BoxMeshSpec{});
    writePolyMesh(m, dir, false);
    std::string padded =
        foamHeader("ascii", "labelList", "neighbour") + std::to_string(m.owner.size()) + "\n(\n";
    for (std::size_t f = 0; f < m.owner.size(); ++f)
    {
        padded += std::to_string(f < m.neighbour.size() ? m.neighbour[f] : -1) + "\n";
    }
    writeText(dir / "neighbour", padded + ")\n");
    expectSameMesh(PolyMesh(dir), m);
    // A cell after a -1: the internal faces are not first.
    edit(dir / "neighbour", "\n-1\n-1\n", "\n-1\n3\n");
    const FatalIOError e = meshError(dir);
    EXPECT_EQ(e.file(), (dir / "neighbour").string());
    EXPECT_NE(e.message().find("after a -1"), std::string::npos) << e.what();
    fs::remove_all(dir);
}

TEST(PolyMesh, CorruptCellLabelIsRefusedBeforeAllocating)
{
    // 98 faces (46 internal) close at most 36 cells of 4 faces: cell 100000000 is corrupt and
    // must not allocate per-cell arrays of that size.
    MeshArrays m = boxMeshArrays(BoxMeshSpec{});
    m.owner.back() = 100000000;
    try
    {
        PolyMesh mesh(m.points, m.faces, m.owner, m.neighbour, m.patches, "corrupt");
        ADD_FAILURE() << "no FatalIOError";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), "corrupt");
        EXPECT_NE(e.message().find("address cell 100000000"), std::string::npos) << e.what();
    }
}
