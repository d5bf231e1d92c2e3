// Region downloads of the function objects (issue 8, docs/validation.md "Function objects on GPU
// runs: region downloads"): scourSphFoam fetches for sphProbes only the engine cells around its
// probes and water-level columns (SampledRegion.H, SphEngine::particlesNear).  The probe files
// must be the same bit for bit as with every particle fetched (sphProbes { regionDownload no; }),
// in 3-D and in a 2-D case (whose boxes span the coordinate normal to the plane), and the
// particles fetched must be bounded by the volume of the columns.

#include "CaseAxes.H"
#include "SphCloud.H"
#include "TinyTank.H"
#include "core/ParticleType.H"
#include "output/TimeDirectoryWriter.H"
#include "setup/LatticeFill.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <unistd.h>

using namespace scour;
using scour::test::foamHeader;
using scour::test::runSolver;
using scour::test::slurp;
namespace fs = std::filesystem;

namespace
{

fs::path scratch(const std::string& name)
{
    return fs::temp_directory_path() /
           ("scourSphRunRegionDownloads_" + std::to_string(getpid()) + "_" + name);
}

// A 3-D dam break in an open tank [0, 1.2] x [0, 0.6] x [0, 0.14] (3 wall layers, dp 0.02 m,
// coefh 1.5): water [0, 0.4] x [0, 0.6] x [0, 0.1].  About 14 000 particles, 3000 of them fluid.
constexpr double dp3 = 0.02, coefh = 1.5;
constexpr double tankX = 1.2, tankY = 0.6, tankZ = 0.14;

// sphProbes at the gauges (x, y) = (0.2, 0.3) (in the water) and (0.38, 0.12) (at the dam
// front), a probe in the air above the first; p U rho alpha.water at the probes and the water
// levels under all three, every 2nd step; a write time at step 10 (its particles are the whole
// cloud).
std::string probesDict(bool region, const std::string& locations)
{
    return "functions\n{\n    gauges\n    {\n        type sphProbes;\n"
           "        writeControl timeStep;\n        writeInterval 2;\n"
           "        fields (p U rho alpha.water);\n        probeLocations (" +
           locations + ");\n        interfaceHeight yes;\n" +
           (region ? "" : "        regionDownload no;\n") + "    }\n}\n";
}

void writeTank3D(const fs::path& dir, bool region)
{
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    writeFileAtomically(
        dir / "system" / "controlDict",
        foamHeader("dictionary", "system", "controlDict") +
            "application scourSphFoam;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\n"
            "endTime 0.012;\ndeltaT 1e-4;\nwriteControl timeStep;\nwriteInterval 10;\n"
            "purgeWrite 0;\nwriteFormat ascii;\nwritePrecision 10;\ntimeFormat general;\n"
            "timePrecision 10;\nrunTimeModifiable no;\n" +
            probesDict(region, "(0.2 0.3 0.05) (0.38 0.12 0.05) (0.2 0.3 0.3)"));
    writeFileAtomically(dir / "system" / "sphDict", foamHeader("dictionary", "system", "sphDict") +
                                                        "dimension 3;\ndp " + std::to_string(dp3) +
                                                        ";\ncoefh " + std::to_string(coefh) +
                                                        ";\nwriteVTK no;\n");
    writeFileAtomically(dir / "constant" / "sphProperties",
                        foamHeader("dictionary", "constant", "sphProperties") +
                            "liquid { rho0 1000; coefSound 10; }\n");
    writeFileAtomically(dir / "constant" / "g",
                        foamHeader("uniformDimensionedVectorField", "constant", "g") +
                            "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n");
    sph::ParticleSet ps;
    sph::fillBox(ps, {0, 0, 0}, {0.4, tankY, 0.1}, dp3, 3, 1000, sph::kindFluid);
    sph::addTankWalls(ps, {0, 0, 0}, {tankX, tankY, tankZ}, dp3, 3, 3, 1000,
                      sph::kindFixedBoundary);
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        ps.id[i] = std::uint32_t(i);
    }
    const sphCase::CaseAxes axes(3, sphCase::Plane::xz, 0.0);
    const double c0 = 10 * std::sqrt(9.81 * 0.1);
    const sphCase::SphCloudData cloud = sphCase::fromEngine(ps, axes, 1000, c0 * c0 * 1000 / 7, 7);
    TimeDirectoryWriter w(dir, "0");
    sphCase::writeSphCloud(w, "sph", cloud, {}, WriteOptions{});
    w.commit();
}

// The files of postProcessing/gauges/0 (name -> contents).
std::map<std::string, std::string> probeFiles(const fs::path& dir)
{
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(dir / "postProcessing" / "gauges" / "0"))
    {
        files[e.path().filename().string()] = slurp(e.path());
    }
    return files;
}

// Every row of two runs' probe files the same, byte for byte; at least "rows" data rows.
void expectSameProbeFiles(const fs::path& a, const fs::path& b, std::size_t rows)
{
    const auto fa = probeFiles(a), fb = probeFiles(b);
    ASSERT_EQ(fa.size(), 6u) << "p U rho alpha.water height.dat position.dat";
    for (const auto& [name, text] : fa)
    {
        ASSERT_EQ(fb.count(name), 1u) << name;
        EXPECT_EQ(text, fb.at(name)) << name;
        std::size_t data = 0;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
        {
            data += !line.empty() && line[0] != '#' ? 1 : 0;
        }
        EXPECT_GE(data, rows) << name;
    }
    // Probe 0 is in the water: its density is sampled (not OpenFOAM's no-value -1e+300) on
    // every row, within 2 % of rho0 (a hydrostatic column 0.1 m deep at coefSound 10 is
    // compressed by 0.1 %).
    std::istringstream in(fa.at("rho"));
    std::size_t sampled = 0;
    for (std::string line; std::getline(in, line);)
    {
        if (!line.empty() && line[0] != '#')
        {
            std::istringstream row(line);
            double t = 0, rho = 0;
            row >> t >> rho;
            EXPECT_NEAR(rho, 1000, 20) << line;
            ++sampled;
        }
    }
    EXPECT_GE(sampled, rows);
}

struct Fetched
{
    double most = -1, total = -1;
};

// The summary's "particles fetched = M per fetch at most, A on average, of T (...)".
Fetched fetched(const fs::path& dir)
{
    const std::string log = slurp(dir / "log.scourSphFoam");
    std::smatch m;
    Fetched f;
    if (std::regex_search(log, m,
                          std::regex("particles fetched += ([0-9.e+]+) per fetch at most, "
                                     "[0-9.e+]+ on average, of ([0-9.e+]+)")))
    {
        f.most = std::stod(m[1]);
        f.total = std::stod(m[2]);
    }
    return f;
}

} // namespace

TEST(SphRunRegionDownloads, ProbesOfTheRegionDownloadAreBitwiseThoseOfTheFullDownload3D)
{
    const fs::path region = scratch("region3D"), full = scratch("full3D");
    writeTank3D(region, true);
    writeTank3D(full, false);
    ASSERT_EQ(runSolver(region), 0) << slurp(region / "log.scourSphFoam");
    ASSERT_EQ(runSolver(full), 0) << slurp(full / "log.scourSphFoam");
    // The step count of the 12 ms with dt ~ 0.2 h / c0 (c0 ~ 10 m/s): about 20 steps, every 2nd
    // sampled.
    expectSameProbeFiles(region, full, 8);
    // The runs themselves are the same: the region downloads change nothing in the engine.
    const std::vector<std::string> times = scour::test::timeDirectories(region);
    ASSERT_GE(times.size(), 3u);
    EXPECT_EQ(slurp(region / times.back() / "uniform" / "lagrangian" / "sph" / "sphParticles"),
              slurp(full / times.back() / "uniform" / "lagrangian" / "sph" / "sphParticles"));

    // The particles fetched.  The probes lie in the columns of the water levels (the same x, y),
    // so the region is the two columns |x - xg|, |y - yg| < 2h, unbounded in z.  The engine's
    // cells (2h, or h) that overlap a column's 4h across are at most 4 cells of 2h (8h) per
    // axis, and the particles of a slab 8h wide are at most 8h / dp + 1 lattice planes; along z
    // the particles span the tank's height and the 3 floor layers, (tankZ + 3 dp) / dp + 1
    // planes.  A factor 1.1 allows for the compression (a few per mille at coefSound 10) and
    // the lattice's small distortion in 12 ms.
    const double width = 8 * coefh * dp3;
    const double perColumn = std::pow(width / dp3 + 1, 2) * ((tankZ + 3 * dp3) / dp3 + 1) * 1.1;
    const Fetched r = fetched(region), f = fetched(full);
    ASSERT_GT(r.most, 0) << slurp(region / "log.scourSphFoam");
    std::cout << "region download: at most " << r.most << " of " << r.total
              << " particles a fetch (bound " << 2 * perColumn << ")\n";
    EXPECT_LE(r.most, 2 * perColumn);
    // The two columns are a small part of the tank: under a quarter of the particles here
    // (about 12 % with 3 cells across a column), 1/1000 on the GPU tutorial's flume.
    EXPECT_LT(r.most, 0.25 * r.total);
    // regionDownload no: every particle, every time.
    EXPECT_EQ(f.most, f.total);
    fs::remove_all(region);
    fs::remove_all(full);
}

TEST(SphRunRegionDownloads, ProbesOfTheRegionDownloadAreBitwiseThoseOfTheFullDownload2D)
{
    // The tiny tank in the case plane x-z, widened to 1 m; the probes at y = 0.3, away from the
    // particles' plane y = 0, which the sampler ignores in 2-D: the boxes span y.
    for (const bool region : {true, false})
    {
        scour::test::TinyTank t;
        t.width = 1.0;
        t.waterWidth = 0.4;
        t.waterDepth = 0.12;
        t.controlDict =
            "endTime 0.03;\nwriteInterval 15;\n" +
            probesDict(region, "(0.3 0.3 0.06) (0.41 0.3 0.04) (0.7 0.3 0.02) (0.2 0.3 0.15)");
        const fs::path dir = scratch(region ? "region2D" : "full2D");
        scour::test::writeTinyTank(dir, t);
        ASSERT_EQ(runSolver(dir), 0) << slurp(dir / "log.scourSphFoam");
    }
    expectSameProbeFiles(scratch("region2D"), scratch("full2D"), 10);
    const Fetched r = fetched(scratch("region2D"));
    EXPECT_GT(r.most, 0);
    std::cout << "region download: at most " << r.most << " of " << r.total
              << " particles a fetch\n";
    EXPECT_LT(r.most, r.total);
    fs::remove_all(scratch("region2D"));
    fs::remove_all(scratch("full2D"));
}
