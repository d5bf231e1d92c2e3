// Round trips through Debian's OpenFOAM v1912: meshes made by blockMesh, converted by
// foamFormatConvert (binary, gzipped), checked by checkMesh, cell centres and volumes written by
// postProcess; PolyMesh and CellLocator must agree with all of them.
#include "errors/FatalError.H"
#include "mesh/CellLocator.H"
#include "mesh/PolyMesh.H"
#include "streams/FoamListReader.H"

#include "MeshTestTools.H"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

using namespace scour;
using namespace scour::test;
using Point = PolyMesh::Point;

namespace
{

const fs::path damBreakTutorial =
    "/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/damBreak/damBreak";

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    std::string text(static_cast<std::size_t>(in.tellg()), '\0');
    in.seekg(0);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    return text;
}

// Runs an OpenFOAM utility in "caseDir", its output in "caseDir/log.<name>"; returns the log.
std::string runFoam(const fs::path& caseDir, const std::string& command, const std::string& name)
{
    const std::string line = "cd '" + caseDir.string() +
                             "' && WM_PROJECT_DIR=/usr/share/openfoam " + command + " > log." +
                             name + " 2>&1";
    const int rc = std::system(line.c_str());
    const std::string log = readText(caseDir / ("log." + name));
    EXPECT_EQ(rc, 0) << line << "\n" << log;
    return log;
}

// The damBreak tutorial meshed by blockMesh in a fresh folder (gzipped tutorial files unpacked).
fs::path damBreakCase(const std::string& name)
{
    const fs::path dir = freshDir(name) / "damBreak";
    fs::copy(damBreakTutorial, dir, fs::copy_options::recursive);
    runFoam(dir, "find . -name '*.gz' -exec gunzip -f {} +", "gunzip");
    runFoam(dir, "blockMesh", "blockMesh");
    return dir;
}

// A case with system/ files from damBreak and the given blockMeshDict, meshed by blockMesh.
fs::path blockMeshCase(const std::string& name, const std::string& blockMeshDict)
{
    const fs::path dir = freshDir(name) / "case";
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    fs::create_directories(dir / "0");
    for (const char* f : {"controlDict", "fvSchemes", "fvSolution"})
    {
        fs::path from = damBreakTutorial / "system" / f;
        if (!fs::exists(from))
        {
            from += ".gz";
        }
        fs::copy(from, dir / "system" / from.filename());
    }
    runFoam(dir, "find . -name '*.gz' -exec gunzip -f {} +", "gunzip");
    std::ofstream(dir / "system/blockMeshDict") << blockMeshDict;
    runFoam(dir, "blockMesh", "blockMesh");
    return dir;
}

// What checkMesh reports.
struct CheckMesh
{
    long points = -1, faces = -1, internalFaces = -1, cells = -1, patches = -1;
    std::vector<std::pair<std::string, long>> patchFaces; // name, faces
    Point boundsMin, boundsMax;
    double totalVolume = -1;
};

CheckMesh checkMesh(const fs::path& caseDir)
{
    const std::string log = runFoam(caseDir, "checkMesh", "checkMesh");
    CheckMesh c;
    std::smatch m;
    const auto number = [&](const std::string& label)
    {
        const std::regex re("\\n\\s*" + label + ":\\s+([0-9]+)");
        return std::regex_search(log, m, re) ? std::stol(m[1]) : -1L;
    };
    c.points = number("points");
    c.faces = number("faces");
    c.internalFaces = number("internal faces");
    c.cells = number("cells");
    c.patches = number("boundary patches");
    const std::string num = "([-+0-9.eE]+)";
    if (std::regex_search(log, m,
                          std::regex("Overall domain bounding box \\(" + num + " " + num + " " +
                                     num + "\\) \\(" + num + " " + num + " " + num + "\\)")))
    {
        c.boundsMin = Point(std::stod(m[1]), std::stod(m[2]), std::stod(m[3]));
        c.boundsMax = Point(std::stod(m[4]), std::stod(m[5]), std::stod(m[6]));
    }
    if (std::regex_search(log, m, std::regex("Total volume = " + num + "\\.\\s")))
    {
        c.totalVolume = std::stod(m[1]);
    }
    // The patch table: "Patch Faces Points Surface topology", one line per patch.
    const std::size_t table = log.find("    Patch ");
    if (table != std::string::npos)
    {
        std::istringstream lines(log.substr(log.find('\n', table) + 1));
        std::string line;
        while (std::getline(lines, line) && line.find_first_not_of(' ') != std::string::npos)
        {
            std::istringstream words(line);
            std::string name;
            long faces = -1;
            words >> name >> faces;
            c.patchFaces.emplace_back(name, faces);
        }
    }
    return c;
}

// startFace of each patch from blockMesh's log: "patch 3 (start: 4594 size: 46) name: atmosphere".
std::map<std::string, long> patchStarts(const fs::path& caseDir)
{
    const std::string log = readText(caseDir / "log.blockMesh");
    std::map<std::string, long> starts;
    const std::regex re("patch [0-9]+ \\(start: ([0-9]+) size: [0-9]+\\) name: (\\w+)");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator();
         ++it)
    {
        starts[(*it)[2]] = std::stol((*it)[1]);
    }
    return starts;
}

// The internalField of a volVectorField or volScalarField file written by postProcess.
std::vector<FoamVector> internalVectors(const fs::path& file)
{
    FoamListReader r(file);
    r.seekKeyword("internalField");
    EXPECT_EQ(r.readWord(), "nonuniform");
    EXPECT_EQ(r.readWord(), "List<vector>");
    return r.readVectorList();
}

std::vector<double> internalScalars(const fs::path& file)
{
    FoamListReader r(file);
    r.seekKeyword("internalField");
    EXPECT_EQ(r.readWord(), "nonuniform");
    EXPECT_EQ(r.readWord(), "List<scalar>");
    return r.readScalarList();
}

void expectIdentical(const PolyMesh& a, const PolyMesh& b)
{
    EXPECT_EQ(a.points(), b.points()); // bit-identical: ascii digits read with correct rounding
    EXPECT_EQ(a.faces().offsets, b.faces().offsets);
    EXPECT_EQ(a.faces().labels, b.faces().labels);
    EXPECT_EQ(a.owner(), b.owner());
    EXPECT_EQ(a.neighbour(), b.neighbour());
    EXPECT_EQ(a.nCells(), b.nCells());
    ASSERT_EQ(a.patches().size(), b.patches().size());
    for (std::size_t i = 0; i < a.patches().size(); ++i)
    {
        EXPECT_EQ(a.patches()[i].name, b.patches()[i].name);
        EXPECT_EQ(a.patches()[i].type, b.patches()[i].type);
        EXPECT_EQ(a.patches()[i].inGroups, b.patches()[i].inGroups);
        EXPECT_EQ(a.patches()[i].startFace, b.patches()[i].startFace);
        EXPECT_EQ(a.patches()[i].nFaces, b.patches()[i].nFaces);
    }
    EXPECT_EQ(a.cellCentres(), b.cellCentres());
    EXPECT_EQ(a.cellVolumes(), b.cellVolumes());
}

void expectMatchesCheckMesh(const PolyMesh& mesh, const CheckMesh& c)
{
    EXPECT_EQ(mesh.nPoints(), c.points);
    EXPECT_EQ(mesh.nFaces(), c.faces);
    EXPECT_EQ(mesh.nInternalFaces(), c.internalFaces);
    EXPECT_EQ(mesh.nCells(), c.cells);
    ASSERT_EQ(static_cast<long>(mesh.patches().size()), c.patches);
    ASSERT_EQ(c.patchFaces.size(), mesh.patches().size());
    for (std::size_t i = 0; i < mesh.patches().size(); ++i)
    {
        EXPECT_EQ(mesh.patches()[i].name, c.patchFaces[i].first);
        EXPECT_EQ(mesh.patches()[i].nFaces, c.patchFaces[i].second);
    }
    // checkMesh prints 6 significant digits: relative 5e-6 covers the rounding.
    double total = 0;
    for (double v : mesh.cellVolumes())
    {
        total += v;
    }
    EXPECT_NEAR(total, c.totalVolume, 5e-6 * c.totalVolume);
    const double size = (c.boundsMax - c.boundsMin).norm();
    EXPECT_LT((mesh.bounds().min - c.boundsMin).norm(), 5e-6 * size);
    EXPECT_LT((mesh.bounds().max - c.boundsMax).norm(), 5e-6 * size);
}

// OpenFOAM's cell centres and volumes of the case, written with 12 significant digits, must be
// ours to 1e-10 relative (their rounding, 5e-12, plus the difference in summation order), and
// every centre must be located in its own cell.
void expectCentresAndVolumes(const fs::path& caseDir, const PolyMesh& mesh,
                             const CellLocator& locator)
{
    runFoam(caseDir, "foamDictionary -entry writePrecision -set 12 system/controlDict", "prec");
    runFoam(caseDir, "postProcess -func writeCellCentres -time 0", "writeCellCentres");
    runFoam(caseDir, "postProcess -func writeCellVolumes -time 0", "writeCellVolumes");
    const std::vector<FoamVector> centres = internalVectors(caseDir / "0/C");
    const std::vector<double> volumes = internalScalars(caseDir / "0/V");
    ASSERT_EQ(static_cast<FoamLabel>(centres.size()), mesh.nCells());
    ASSERT_EQ(static_cast<FoamLabel>(volumes.size()), mesh.nCells());
    const double size = (mesh.bounds().max - mesh.bounds().min).norm();
    std::vector<Point> points(centres.size());
    for (FoamLabel c = 0; c < mesh.nCells(); ++c)
    {
        points[c] = Point(centres[c][0], centres[c][1], centres[c][2]);
        ASSERT_LT((points[c] - mesh.cellCentres()[c]).norm(), 1e-10 * size) << "cell " << c;
        ASSERT_NEAR(volumes[c], mesh.cellVolumes()[c], 1e-10 * volumes[c]) << "cell " << c;
    }
    const std::vector<FoamLabel> found = locator.findCells(points);
    for (FoamLabel c = 0; c < mesh.nCells(); ++c)
    {
        ASSERT_EQ(found[c], c) << points[c].transpose();
    }
}

} // namespace

TEST(MeshOpenFOAM, DamBreakAsciiBinaryGzipped)
{
    const fs::path dir = damBreakCase("damBreakForms");
    const CheckMesh c = checkMesh(dir);
    ASSERT_EQ(c.cells, 2268); // the tutorial's mesh (task statement), as checkMesh says
    const PolyMesh ascii(dir / "constant/polyMesh");
    EXPECT_EQ(FoamListReader(dir / "constant/polyMesh/faces").header().className, "faceList");
    expectMatchesCheckMesh(ascii, c);
    const std::map<std::string, long> starts = patchStarts(dir);
    ASSERT_EQ(starts.size(), ascii.patches().size());
    for (const PolyPatch& p : ascii.patches())
    {
        EXPECT_EQ(p.startFace, starts.at(p.name)) << p.name;
    }
    // Types and groups as OpenFOAM's own parser prints the boundary file.
    const std::string printed =
        runFoam(dir, "foamDictionary constant/polyMesh/boundary", "foamDictionary");
    FoamListReader printedReader(printed.substr(printed.find("FoamFile")), "foamDictionary");
    const std::vector<PolyPatch> foamPatches = readPolyBoundary(printedReader);
    ASSERT_EQ(foamPatches.size(), ascii.patches().size());
    for (std::size_t i = 0; i < foamPatches.size(); ++i)
    {
        EXPECT_EQ(ascii.patches()[i].type, foamPatches[i].type);
        EXPECT_EQ(ascii.patches()[i].inGroups, foamPatches[i].inGroups);
    }
    EXPECT_EQ(ascii.patches()[0].inGroups, std::vector<std::string>{"wall"});

    // Binary: foamFormatConvert writes faceCompactList and raw lists.
    runFoam(dir, "foamDictionary -entry writeFormat -set binary system/controlDict", "setBinary");
    runFoam(dir, "foamFormatConvert -constant", "foamFormatConvert");
    const FoamListReader points(dir / "constant/polyMesh/points");
    ASSERT_TRUE(points.header().binary());
    EXPECT_EQ(FoamListReader(dir / "constant/polyMesh/faces").header().className,
              "faceCompactList");
    const PolyMesh binary(dir / "constant/polyMesh");
    expectIdentical(ascii, binary);

    // Gzipped: v1912's writeCompression on compresses ascii output only (with writeFormat binary
    // it writes plain files), so: ascii .gz files from foamFormatConvert, then binary files
    // gzipped by gzip (as some tutorials ship them).  writePrecision 17 makes the ascii digits
    // round-trip the doubles exactly (with the default 6 they would be rounded).
    runFoam(dir, "foamDictionary -entry writeCompression -set on system/controlDict", "setGz");
    runFoam(dir, "foamDictionary -entry writePrecision -set 17 system/controlDict", "setPrec");
    runFoam(dir, "foamDictionary -entry writeFormat -set ascii system/controlDict", "setAscii");
    runFoam(dir, "foamFormatConvert -constant", "foamFormatConvertGz");
    ASSERT_TRUE(fs::exists(dir / "constant/polyMesh/faces.gz"));
    ASSERT_FALSE(fs::exists(dir / "constant/polyMesh/faces"));
    expectIdentical(ascii, PolyMesh(dir / "constant/polyMesh"));
    runFoam(dir, "foamDictionary -entry writeFormat -set binary system/controlDict", "setBinary2");
    runFoam(dir, "foamFormatConvert -constant", "foamFormatConvertBinary2");
    runFoam(dir, "gzip constant/polyMesh/*", "gzip");
    ASSERT_TRUE(fs::exists(dir / "constant/polyMesh/points.gz"));
    ASSERT_TRUE(FoamListReader(dir / "constant/polyMesh/points").header().binary());
    expectIdentical(ascii, PolyMesh(dir / "constant/polyMesh"));
    fs::remove_all(dir.parent_path());
}

TEST(MeshOpenFOAM, DamBreakCellCentresAndObstacle)
{
    const fs::path dir = damBreakCase("damBreakCentres");
    const PolyMesh mesh(dir / "constant/polyMesh");
    const CellLocator locator(mesh);
    expectCentresAndVolumes(dir, mesh, locator);
    // The obstacle [0.292, 0.316] x [0, 0.048] (blockMeshDict: vertices 2..2.16438 by 0..0.32876,
    // scale 0.146) is a hole of the non-convex domain; outside the box is outside too.
    const std::vector<Point> outside = {{0.30, 0.02, 0.007}, {0.295, 0.045, 0.001},
                                        {0.7, 0.3, 0.007},   {0.3, 0.3, 0.02},
                                        {-1e-4, 0.3, 0.007}, {0.3, 0.3, -1e-5}};
    const std::vector<FoamLabel> cells = locator.findCells(outside);
    for (std::size_t i = 0; i < outside.size(); ++i)
    {
        EXPECT_EQ(cells[i], -1) << outside[i].transpose();
    }
    const CellLocator::OutsideReport report = locator.outside(outside, cells, 2);
    EXPECT_EQ(report.count, outside.size());
    EXPECT_EQ(report.first, (std::vector<std::size_t>{0, 1}));
    // Random points over the bounding box against the brute-force search.
    std::mt19937 gen(4);
    std::uniform_real_distribution<double> u(-0.01, 1.01);
    const Point lo = mesh.bounds().min, hi = mesh.bounds().max;
    std::vector<Point> random(3000);
    for (Point& p : random)
    {
        p = lo + Point(u(gen), u(gen), u(gen)).cwiseProduct(hi - lo);
    }
    const std::vector<FoamLabel> found = locator.findCells(random);
    std::size_t inObstacle = 0;
    for (std::size_t i = 0; i < random.size(); ++i)
    {
        ASSERT_EQ(found[i], locator.findCellBruteForce(random[i])) << random[i].transpose();
        const Point& p = random[i];
        if (p.x() > 0.292 && p.x() < 0.316 && p.y() < 0.048 && p.y() > 0 && p.z() > 0 &&
            p.z() < 0.0146)
        {
            EXPECT_EQ(found[i], -1);
            ++inObstacle;
        }
    }
    EXPECT_GT(inObstacle, 0u);
    fs::remove_all(dir.parent_path());
}

TEST(MeshOpenFOAM, GradedSkewedCurvedBlock)
{
    // One skewed hexahedral block, graded along all three axes, with an outward arc on the bottom
    // and an inward arc on the top (a concave boundary): warped faces, non-convex domain.
    const std::string dict =
        "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n"
        "scale 1;\n"
        "vertices ((0 0 0) (2 0.2 0) (2.3 1.4 0.1) (0.1 1 0)\n"
        "          (0.2 0 1) (2.1 0.3 1.2) (2.5 1.5 1.1) (0 1.2 1));\n"
        "blocks (hex (0 1 2 3 4 5 6 7) (12 10 6) simpleGrading (4 0.25 2));\n"
        "edges (arc 0 1 (1 -0.3 0) arc 4 5 (1.1 0.5 1.1));\n"
        "boundary (walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) "
        "(4 5 6 7)); });\n";
    const fs::path dir = blockMeshCase("skewed", dict);
    const PolyMesh mesh(dir / "constant/polyMesh");
    expectMatchesCheckMesh(mesh, checkMesh(dir));
    const CellLocator locator(mesh);
    FoamLabel nonConvex = 0;
    for (FoamLabel c = 0; c < mesh.nCells(); ++c)
    {
        nonConvex += locator.convex(c) ? 0 : 1;
    }
    EXPECT_GT(nonConvex, 0); // the warped faces of the curved and skewed cells use the tetrahedra
    expectCentresAndVolumes(dir, mesh, locator);
    std::mt19937 gen(8);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Point> random(4000);
    const Point lo = mesh.bounds().min, hi = mesh.bounds().max;
    for (Point& p : random)
    {
        p = lo + Point(u(gen), u(gen), u(gen)).cwiseProduct(hi - lo);
    }
    const std::vector<FoamLabel> found = locator.findCells(random);
    std::size_t outside = 0;
    for (std::size_t i = 0; i < random.size(); ++i)
    {
        ASSERT_EQ(found[i], locator.findCellBruteForce(random[i])) << random[i].transpose();
        outside += found[i] < 0 ? 1 : 0;
    }
    // The skewed block fills part of its bounding box only.
    EXPECT_GT(outside, random.size() / 10);
    EXPECT_LT(outside, random.size() * 9 / 10);
    fs::remove_all(dir.parent_path());
}

TEST(MeshOpenFOAM, GzippedTutorialMeshInTheOldNeighbourFormat)
{
    // driftFluxFoam tank3D ships a gzipped polyMesh whose neighbour file lists all faces, -1 for
    // the boundary ones, with 20 patches and cells that are not convex.
    const fs::path dir = freshDir("tank3D") / "tank3D";
    fs::copy("/usr/share/doc/openfoam-examples/examples/multiphase/driftFluxFoam/RAS/tank3D", dir,
             fs::copy_options::recursive);
    runFoam(dir, "find system -name '*.gz' -exec gunzip -f {} +", "gunzip");
    ASSERT_TRUE(fs::exists(dir / "constant/polyMesh/neighbour.gz"));
    const PolyMesh mesh(dir / "constant/polyMesh");
    expectMatchesCheckMesh(mesh, checkMesh(dir));
    const CellLocator locator(mesh);
    FoamLabel nonConvex = 0;
    for (FoamLabel c = 0; c < mesh.nCells(); ++c)
    {
        nonConvex += locator.convex(c) ? 0 : 1;
    }
    EXPECT_GT(nonConvex, 0);
    expectCentresAndVolumes(dir, mesh, locator);
    fs::remove_all(dir.parent_path());
}

TEST(MeshOpenFOAM, MalformedFilesOfARealMesh)
{
    const fs::path dir = damBreakCase("damBreakBad");
    const fs::path poly = dir / "constant/polyMesh";
    const auto errorOf = [&]() -> FatalIOError
    {
        try
        {
            PolyMesh mesh(poly);
        }
        catch (const FatalIOError& e)
        {
            return e;
        }
        ADD_FAILURE() << "no FatalIOError";
        return FatalIOError("", "", 0);
    };
    const auto write = [](const fs::path& file, const std::string& text)
    { std::ofstream(file, std::ios::binary) << text; };
    // ascii owner with a bad label: named with its line.
    const std::string owner = readText(poly / "owner");
    {
        std::string bad = owner;
        const std::size_t at = bad.find("\n(\n") + 3;
        bad.replace(at, 1, "q");
        write(poly / "owner", bad);
        const FatalIOError e = errorOf();
        EXPECT_EQ(e.file(), (poly / "owner").string());
        EXPECT_EQ(e.line(), 1 + static_cast<int>(std::count(bad.begin(), bad.begin() + at, '\n')));
        write(poly / "owner", owner);
    }
    // Binary files cut at many places: always a FatalIOError on the file cut.
    runFoam(dir, "foamDictionary -entry writeFormat -set binary system/controlDict", "setBinary");
    runFoam(dir, "foamFormatConvert -constant", "foamFormatConvert");
    for (const char* name : {"points", "faces", "owner", "neighbour"})
    {
        const std::string text = readText(poly / name);
        // From just before the list to its closing ')' (the trailing comment line is optional).
        const std::size_t body = text.find("\n(") - 6;
        const std::size_t close = text.rfind(')');
        for (std::size_t cut = body; cut <= close; cut += (close - body) / 7)
        {
            write(poly / name, text.substr(0, cut));
            const FatalIOError e = errorOf();
            EXPECT_EQ(e.file(), (poly / name).string()) << name << " cut at " << cut;
        }
        write(poly / name, text);
    }
    const std::string points = readText(poly / "points");
    write(poly / "points", points.substr(0, points.size() - 1000));
    EXPECT_NE(errorOf().message().find("truncated binary list: expected 4746 entries of 24 bytes"),
              std::string::npos);
    write(poly / "points", points);
    // A gzipped file cut short.
    runFoam(dir, "gzip constant/polyMesh/faces", "gzip");
    const std::string gz = readText(poly / "faces.gz");
    write(poly / "faces.gz", gz.substr(0, gz.size() / 2));
    EXPECT_EQ(errorOf().file(), (poly / "faces").string());
    fs::remove_all(dir.parent_path());
}

TEST(MeshOpenFOAM, LocatorThroughput)
{
    // 30 x 30 x 22 = 19800 cells; 2e6 random points in the box plus a margin around it.
    const std::string dict =
        "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n"
        "scale 1;\n"
        "vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 0.7) (1 0 0.7) (1 1 0.7) (0 1 0.7));\n"
        "blocks (hex (0 1 2 3 4 5 6 7) (30 30 22) simpleGrading (1 1 1));\n"
        "boundary (walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) "
        "(4 5 6 7)); });\n";
    const fs::path dir = blockMeshCase("throughput", dict);
    const PolyMesh mesh(dir / "constant/polyMesh");
    ASSERT_EQ(mesh.nCells(), 19800);
    const auto t0 = std::chrono::steady_clock::now();
    const CellLocator locator(mesh);
    const auto t1 = std::chrono::steady_clock::now();
    std::mt19937 gen(1);
    std::uniform_real_distribution<double> u(-0.02, 1.02);
    std::vector<Point> points(2000000);
    for (Point& p : points)
    {
        p = Point(u(gen), u(gen), 0.7 * u(gen));
    }
    // Wall time, and the CPU time of all threads: the machine is shared (other builds and tests
    // run beside), so the requirement is asserted per CPU-second, which load does not inflate
    // and which is at most the wall rate of the 2 cores.
    const auto t2 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    const std::vector<FoamLabel> cells = locator.findCells(points);
    const std::clock_t cpu1 = std::clock();
    const auto t3 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t3 - t2).count();
    const double cpuSeconds = static_cast<double>(cpu1 - cpu0) / CLOCKS_PER_SEC;
    const double nPoints = static_cast<double>(points.size());
    std::printf("CellLocator: index of %d cells built in %.3f s; %zu points located in %.3f s "
                "wall (%.3g points/s), %.3f s CPU (%.3g points per CPU-second)\n",
                mesh.nCells(), std::chrono::duration<double>(t1 - t0).count(), points.size(),
                seconds, nPoints / seconds, cpuSeconds, nPoints / cpuSeconds);
    EXPECT_GE(nPoints / cpuSeconds,
              1e6); // the task's requirement (1e6 points/s on 2 cores, Release)
    // blockMesh numbers the cells of one block i + nx*(j + ny*k): check every result.
    for (std::size_t n = 0; n < points.size(); ++n)
    {
        const Point& p = points[n];
        const bool inside = (p.array() >= 0).all() && p.x() <= 1 && p.y() <= 1 && p.z() <= 0.7;
        // Away from the cell faces by more than the 1e-9 tolerance and the 10-digit points.
        const double fi = p.x() * 30, fj = p.y() * 30, fk = p.z() / 0.7 * 22;
        const auto nearFace = [](double f) { return std::abs(f - std::round(f)) < 1e-7; };
        if (nearFace(fi) || nearFace(fj) || nearFace(fk))
        {
            continue;
        }
        const FoamLabel expected =
            inside ? static_cast<FoamLabel>(fi) +
                         30 * (static_cast<FoamLabel>(fj) + 30 * static_cast<FoamLabel>(fk))
                   : -1;
        ASSERT_EQ(cells[n], expected) << p.transpose();
    }
    fs::remove_all(dir.parent_path());
}

TEST(MeshOpenFOAM, ListReaderThroughput)
{
    // 3e6 labels and 1e6 vectors in the layouts OpenFOAM writes (one entry per line).
    std::string labels = foamHeader("ascii", "labelList", "owner") + "3000000\n(\n";
    std::string vectors = foamHeader("ascii", "vectorField", "points") + "1000000\n(\n";
    char line[96];
    for (int i = 0; i < 3000000; ++i)
    {
        labels += std::to_string(i / 3) + "\n";
    }
    for (int i = 0; i < 1000000; ++i)
    {
        std::snprintf(line, sizeof line, "(%.10g %.10g %.10g)\n", 0.01269565217 * (i % 1000),
                      1e-3 * (i / 1000), 0.0146);
        vectors += line;
    }
    labels += ")\n";
    vectors += ")\n";
    // CPU time of this single-threaded parse (the machine is shared; see LocatorThroughput).
    const std::clock_t t0 = std::clock();
    FoamListReader l(labels, "owner");
    const std::vector<FoamLabel> owner = l.readLabelList();
    const std::clock_t t1 = std::clock();
    FoamListReader v(vectors, "points");
    const std::vector<FoamVector> points = v.readVectorList();
    const std::clock_t t2 = std::clock();
    const double labelRate =
        static_cast<double>(owner.size()) * CLOCKS_PER_SEC / static_cast<double>(t1 - t0);
    const double vectorRate =
        static_cast<double>(points.size()) * CLOCKS_PER_SEC / static_cast<double>(t2 - t1);
    std::printf("FoamListReader: %.3g labels/s, %.3g vectors/s (ascii, per CPU-second)\n",
                labelRate, vectorRate);
    ASSERT_EQ(owner.size(), 3000000u);
    EXPECT_EQ(owner.back(), 999999);
    ASSERT_EQ(points.size(), 1000000u);
    EXPECT_EQ(points[999999][1], 0.999);
    // "Millions of entries per second": measured ~1e8 labels/s and ~6e6 vectors/s unloaded;
    // the bounds leave a factor 10 or more for slower CI machines.
    EXPECT_GE(labelRate, 1e7);
    EXPECT_GE(vectorRate, 5e5); // 1.5e6 numbers/s
}
