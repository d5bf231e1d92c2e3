// scourSphFoam -parallel end to end: mpirun -np 2 and -np 3 on the CPU backend against the
// serial run of the same case (OpenFOAM's damBreak geometry from the openfoam-examples package,
// dp 0.008 m, double precision): a dam break and a hydrostatic tank (the same tank filled to
// 0.15 m at rest), compared particle by particle after 500 steps or more; particles conserved
// through migration; restarts from a serial run in parallel and from a parallel run in serial;
// the options that read deepest into the halo; exclusions; a 3-D tank on 4 ranks; bad set-ups.
//
// Tolerance: issue 10 asks for 1e-6 relative.  The decomposition is designed to do the same
// arithmetic as the serial run, in the same order (src/parallel/DistributedEngine.H), so the
// runs are expected to agree bitwise; the tests assert the 1e-6 (relative to the
// field's scale: the tank width for positions, the largest speed (at least sqrt(g H)) for
// velocities, rho0 for densities) and report the largest difference found.

#include "RunState.H"
#include "SphCloud.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <tuple>
#include <unistd.h>
#include <vector>

using namespace scour;
namespace fs = std::filesystem;

namespace
{

const fs::path openfoamDamBreak =
    "/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/damBreak/damBreak";

std::string slurp(const fs::path& f)
{
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Runs "command" in "dir" with OpenFOAM's environment and one OpenMP thread per process;
// output to dir/log.<name>.  mpirun as root needs the two OMPI_ALLOW variables (Open MPI
// refuses root otherwise); --oversubscribe lets -np 3 run on 2 cores.
int runIn(const fs::path& dir, const std::string& command, const std::string& name)
{
    std::string env = "WM_PROJECT_DIR=/usr/share/openfoam OMP_NUM_THREADS=1 ";
    if (getuid() == 0)
    {
        env += "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";
    }
    const std::string cmd =
        "cd '" + dir.string() + "' && " + env + command + " > log." + name + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

void setEntry(const fs::path& file, const std::string& key, const std::string& value)
{
    std::string t = slurp(file);
    const std::regex re("\\n" + key + "\\s+[^;]*;");
    ASSERT_TRUE(std::regex_search(t, re)) << key << " in " << file;
    t = std::regex_replace(t, re, "\n" + key + " " + value + ";");
    writeFileAtomically(file, t);
}

void writeDecomposeParDict(const fs::path& d, int n, const std::string& method,
                           const std::string& slabs, const std::string& extra = "")
{
    std::ostringstream os;
    os << "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
       << "numberOfSubdomains " << n << ";\nmethod " << method << ";\n"
       << method << "Coeffs { n " << slabs
       << "; }\n"
       // Rebalance often, so that the slab boundaries move (and particles migrate) during the
       // short runs of the tests; the results must not depend on it.
       << "loadBalancing { every 25; tolerance 0.05; }\n"
       << extra;
    writeFileAtomically(d / "system" / "decomposeParDict", os.str());
}

struct Difference
{
    double position = 0, velocity = 0, density = 0; // relative to the scales (file header)
    std::size_t missing = 0;
};

// Particle by particle (by origId): the largest differences of b from a.
Difference compareClouds(const fs::path& a, const fs::path& b, double length)
{
    const sphCase::SphCloudData ca = sphCase::readSphCloud(a, "sph");
    const sphCase::SphCloudData cb = sphCase::readSphCloud(b, "sph");
    std::map<std::int32_t, std::size_t> index;
    for (std::size_t i = 0; i < cb.size(); ++i)
    {
        index[cb.origId[i]] = i;
    }
    double uMax = 0;
    for (const auto& u : ca.velocity)
    {
        uMax = std::max(uMax, std::hypot(u[0], u[1], u[2]));
    }
    const double rho0 = 1000; // the water density
    // At rest (the tank) the speeds are round-off: the scale is then the speed of gravity
    // waves over the 0.15 m of water, sqrt(g H).
    uMax = std::max(uMax, std::sqrt(9.81 * 0.15));
    Difference d;
    d.missing = ca.size() > cb.size() ? ca.size() - cb.size() : cb.size() - ca.size();
    for (std::size_t i = 0; i < ca.size(); ++i)
    {
        const auto it = index.find(ca.origId[i]);
        if (it == index.end())
        {
            ++d.missing;
            continue;
        }
        const std::size_t j = it->second;
        for (int k = 0; k < 3; ++k)
        {
            d.position = std::max(d.position, std::fabs(ca.position[i][k] - cb.position[j][k]));
            d.velocity = std::max(d.velocity, std::fabs(ca.velocity[i][k] - cb.velocity[j][k]));
        }
        d.density = std::max(d.density, std::fabs(ca.density[i] - cb.density[j]));
    }
    d.position /= length;
    d.velocity /= uMax;
    d.density /= rho0;
    return d;
}

void expectSame(const fs::path& a, const fs::path& b, const std::string& what,
                double length = 0.584) // the tank width
{
    const Difference d = compareClouds(a, b, length);
    EXPECT_EQ(d.missing, 0u) << what;
    EXPECT_LE(d.position, 1e-6) << what;
    EXPECT_LE(d.velocity, 1e-6) << what;
    EXPECT_LE(d.density, 1e-6) << what;
    std::cout << "[ parallel ] " << what << ": max relative difference position " << d.position
              << ", velocity " << d.velocity << ", density " << d.density << "\n";
}

// The parallel summary's interior particles per step (overlapInterior), summed over the ranks.
std::uint64_t interiorParticles(const std::string& log)
{
    const std::regex interior("rank [0-9]+: compute .* interior ([0-9]+), migrated");
    std::uint64_t total = 0;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), interior);
         it != std::sregex_iterator(); ++it)
    {
        total += std::stoull((*it)[1].str());
    }
    return total;
}

class ParallelRun : public ::testing::Test
{
protected:
    static fs::path root()
    {
        return fs::temp_directory_path() / ("scourParallelTest_" + std::to_string(getpid()));
    }

    static void TearDownTestSuite()
    {
        if (!::testing::UnitTest::GetInstance()->Failed())
        {
            fs::remove_all(root());
        }
    }

    // The damBreak tutorial's case with OpenFOAM's mesh, coarse, in double precision;
    // "fill": setFieldsDict's water box, "endTime" and "writeInterval" of the run.
    static fs::path makeCase(const std::string& name, const std::string& fill, double endTime,
                             double writeInterval, const std::string& sphDictExtra = "")
    {
        const fs::path d = root() / name;
        fs::remove_all(d);
        fs::create_directories(d);
        const fs::path tut = fs::path(SCOUR_SOURCE_DIR) / "tutorials" / "damBreak";
        fs::copy(tut / "system", d / "system", fs::copy_options::recursive);
        fs::copy(tut / "constant", d / "constant", fs::copy_options::recursive);
        for (const char* f : {"blockMeshDict", "setFieldsDict"})
        {
            writeFileAtomically(d / "system" / f,
                                readFileContents(openfoamDamBreak / "system" / f).bytes);
        }
        std::string sf = slurp(d / "system" / "setFieldsDict");
        const std::regex box("box\\s*\\([^)]*\\)\\s*\\([^)]*\\)");
        EXPECT_TRUE(std::regex_search(sf, box));
        writeFileAtomically(d / "system" / "setFieldsDict",
                            std::regex_replace(sf, box, "box " + fill));
        setEntry(d / "system" / "sphDict", "dp", "0.008");
        if (sphDictExtra.empty())
        {
            std::ofstream(d / "system" / "sphDict", std::ios::app) << "\nprecision double;\n";
        }
        else
        {
            // Later entries replace earlier ones (OpenFOAM's rule for duplicate keywords).
            std::ofstream(d / "system" / "sphDict", std::ios::app) << "\n" << sphDictExtra;
        }
        setEntry(d / "system" / "controlDict", "endTime", std::to_string(endTime));
        setEntry(d / "system" / "controlDict", "writeInterval", std::to_string(writeInterval));
        // No function objects, no VTK: only the time directories are compared.
        setEntry(d / "system" / "sphDict", "writeVTK", "no");
        EXPECT_EQ(runIn(d, "blockMesh", "blockMesh"), 0) << slurp(d / "log.blockMesh");
        EXPECT_EQ(runIn(d, SCOUR_CREATE_PARTICLES, "sphCreateParticles"), 0)
            << slurp(d / "log.sphCreateParticles");
        return d;
    }

    static fs::path copyCase(const fs::path& from, const std::string& name)
    {
        const fs::path d = root() / name;
        fs::remove_all(d);
        fs::copy(from, d, fs::copy_options::recursive);
        return d;
    }

    // functions: run controlDict's function objects (the tutorial's minMax and gauges).
    static int serial(const fs::path& d, bool functions = false)
    {
        return runIn(
            d, std::string(SCOUR_SOLVER) + " -threads 1" + (functions ? "" : " -noFunctionObjects"),
            "serial");
    }

    static int parallel(const fs::path& d, int np, const std::string& name, bool functions = false)
    {
        return runIn(d,
                     std::string(SCOUR_MPIRUN) + " --oversubscribe -np " + std::to_string(np) +
                         " " + SCOUR_SOLVER + " -parallel" +
                         (functions ? "" : " -noFunctionObjects"),
                     name);
    }
};

// The water column of the tutorial (0.1461 m x 0.292 m) collapsing, 0.072 s (about 500 steps
// at dp 0.008): the front crosses the slab boundaries of both decompositions.
// The log's exclusion lines ("excluded at t = ...": id, time, reason, position, velocity,
// density), sorted: within a step the ranks' lines come in rank order, and a rank's in the order
// of its arrays (the zones first with the interior overlap), so runs are compared as sets.
std::vector<std::string> exclusionLines(const fs::path& log)
{
    std::vector<std::string> lines;
    std::istringstream in(slurp(log));
    for (std::string l; std::getline(in, l);)
    {
        if (l.find("excluded at t =") != std::string::npos)
        {
            lines.push_back(l);
        }
    }
    std::sort(lines.begin(), lines.end());
    return lines;
}

TEST_F(ParallelRun, DamBreakOnTwoAndThreeRanksEqualsTheSerialRunAndRestartsCross)
{
    const double endTime = 0.072;
    const std::string fill = "(0 0 -1) (0.1461 0.292 1)";
    const fs::path s = makeCase("damBreakSerial", fill, endTime, endTime / 2);
    const fs::path p2 = copyCase(s, "damBreakNp2");
    const fs::path p3 = copyCase(s, "damBreakNp3");
    // np 2 with the exchange waited for as soon as it is posted, np 3 overlapped (the default):
    // the order of the local work around the messages must not change a bit.
    writeDecomposeParDict(p2, 2, "simple", "(2 1 1)", "overlapExchange no;\n");
    writeDecomposeParDict(p3, 3, "hierarchical", "(3 1 1)");
    ASSERT_EQ(serial(s), 0) << slurp(s / "log.serial");
    ASSERT_EQ(parallel(p2, 2, "np2"), 0) << slurp(p2 / "log.np2");
    ASSERT_EQ(parallel(p3, 3, "np3"), 0) << slurp(p3 / "log.np3");
    EXPECT_NE(slurp(p2 / "log.np2").find("exchange not overlapped"), std::string::npos);
    // Every rank says where it runs: its place on the host (MPI_Comm_split_type: the 3 ranks
    // share this machine) and its backend.
    for (int r = 0; r < 3; ++r)
    {
        const std::string line = "rank " + std::to_string(r) + ": host ";
        const std::string where =
            ", local rank " + std::to_string(r) + " of 3, cpu backend, 1 OpenMP thread\n";
        const std::string log = slurp(p3 / "log.np3");
        const std::size_t at = log.find(line);
        ASSERT_NE(at, std::string::npos) << log;
        EXPECT_NE(log.find(where, at), std::string::npos) << log;
    }

    const std::string end = "0.072", half = "0.036";
    const auto state = sphCase::readRunState(s / end);
    ASSERT_TRUE(state);
    EXPECT_GE(state->steps, 500u);
    for (const fs::path& p : {p2, p3})
    {
        const auto ps = sphCase::readRunState(p / end);
        ASSERT_TRUE(ps);
        EXPECT_EQ(ps->steps, state->steps); // the same global time steps
        EXPECT_EQ(ps->time, state->time);
    }
    expectSame(s / end, p2 / end, "dam break, np 2 vs serial");
    expectSame(s / end, p3 / end, "dam break, np 3 vs serial");

    // Migration: particles crossed the slab boundaries (the log's parallel summary), and none
    // was lost or duplicated (compareClouds counts the particles missing by id; the engine
    // also checks the global count at every exchange).
    const std::string log3 = slurp(p3 / "log.np3");
    const std::regex migrated("migrated in ([0-9]+)");
    std::uint64_t total = 0;
    for (auto it = std::sregex_iterator(log3.begin(), log3.end(), migrated);
         it != std::sregex_iterator(); ++it)
    {
        total += std::stoull((*it)[1].str());
    }
    EXPECT_GT(total, 0u) << log3;

    // Restarts: the serial run's half time continued on 2 ranks, the 3-rank run's half time
    // continued in serial; both must end where the uninterrupted serial run ended.
    const fs::path sp = root() / "restartSerialToParallel";
    const fs::path ps = root() / "restartParallelToSerial";
    for (const auto& [dir, from] : {std::pair{sp, s}, std::pair{ps, p3}})
    {
        fs::remove_all(dir);
        fs::create_directories(dir);
        for (const char* sub : {"system", "constant", half.c_str()})
        {
            fs::copy(from / sub, dir / sub, fs::copy_options::recursive);
        }
    }
    writeDecomposeParDict(sp, 2, "simple", "(2 1 1)");
    ASSERT_EQ(parallel(sp, 2, "np2"), 0) << slurp(sp / "log.np2");
    ASSERT_EQ(serial(ps), 0) << slurp(ps / "log.serial");
    EXPECT_NE(slurp(sp / "log.np2").find("Starting from time " + half), std::string::npos);
    EXPECT_NE(slurp(ps / "log.serial").find("Starting from time " + half), std::string::npos);
    expectSame(s / end, sp / end, "dam break, serial to 0.036 s then np 2");
    expectSame(s / end, ps / end, "dam break, np 3 to 0.036 s then serial");
}

// The tank filled to 0.15 m at rest (over the obstacle): hydrostatic, 0.105 s (about 510 steps).
TEST_F(ParallelRun, HydrostaticTankOnTwoAndThreeRanksEqualsTheSerialRun)
{
    const double endTime = 0.105;
    const fs::path s = makeCase("tankSerial", "(0 0 -1) (0.584 0.15 1)", endTime, endTime);
    const fs::path p2 = copyCase(s, "tankNp2");
    const fs::path p3 = copyCase(s, "tankNp3");
    writeDecomposeParDict(p2, 2, "simple", "(1 2 1)"); // split along the height (case y)
    writeDecomposeParDict(p3, 3, "simple", "(3 1 1)");
    // With the tutorial's function objects (field min/max at write times, pressure and
    // velocity gauges every 20 steps: each a gather to rank 0) on 2 ranks.
    ASSERT_EQ(serial(s, true), 0) << slurp(s / "log.serial");
    ASSERT_EQ(parallel(p2, 2, "np2", true), 0) << slurp(p2 / "log.np2");
    ASSERT_EQ(parallel(p3, 3, "np3"), 0) << slurp(p3 / "log.np3");
    const std::string end = "0.105";
    const auto state = sphCase::readRunState(s / end);
    ASSERT_TRUE(state);
    EXPECT_GE(state->steps, 500u);
    expectSame(s / end, p2 / end, "hydrostatic tank, np 2 vs serial");
    expectSame(s / end, p3 / end, "hydrostatic tank, np 3 vs serial");
    // The function objects' files: the same bytes (the same particles at the same steps).
    std::size_t files = 0;
    for (const auto& f : fs::recursive_directory_iterator(s / "postProcessing"))
    {
        if (f.is_regular_file())
        {
            ++files;
            const fs::path rel = fs::relative(f.path(), s);
            EXPECT_TRUE(slurp(f.path()) == slurp(p2 / rel)) << rel << " differs";
        }
    }
    EXPECT_GE(files, 2u);
}

// The options whose neighbour reads go deepest into the halo (DistributedEngine.H): mDBC (the
// wall densities from the ghost nodes' neighbours), laminar + SPS (the stress of the previous
// force evaluation), particle shifting, cells of h (a search range of 2 cells, halo 12 cells),
// in single precision; then Verlet with Euler steps every 9 steps, split along the height, with
// a speed limit that excludes particles.
// Short runs (0.02 s, about 130 steps): every option is in use from the first step.
TEST_F(ParallelRun, MdbcSpsShiftingCellsOfHAndVerletEqualTheSerialRunInSinglePrecision)
{
    const double endTime = 0.02;
    const std::string fill = "(0 0 -1) (0.1461 0.292 1)";
    const std::string options = "precision single;\ncellSize h;\nwallTreatment { model mDBC; }\n"
                                "viscosity { model laminarSPS; }\nshifting { model Lind; }\n";
    const std::string end = "0.02";
    {
        const fs::path s = makeCase("mdbcSerial", fill, endTime, endTime, options);
        const fs::path p = copyCase(s, "mdbcNp3");
        writeDecomposeParDict(p, 3, "simple", "(3 1 1)");
        ASSERT_EQ(serial(s), 0) << slurp(s / "log.serial");
        ASSERT_EQ(parallel(p, 3, "np3"), 0) << slurp(p / "log.np3");
        expectSame(s / end, p / end, "mDBC, SPS, shifting, cells of h, float, np 3 vs serial");
    }
    {
        // A speed limit below the collapse's speeds: particles are excluded on both ranks.
        const fs::path s = makeCase("verletSerial", fill, endTime, endTime,
                                    options + "timeScheme verlet;\nverletEulerEvery 9;\n" +
                                        "limits { speedMax 0.15; }\n");
        const fs::path p = copyCase(s, "verletNp2");
        writeDecomposeParDict(p, 2, "simple", "(1 2 1)");
        ASSERT_EQ(serial(s), 0) << slurp(s / "log.serial");
        ASSERT_EQ(parallel(p, 2, "np2"), 0) << slurp(p / "log.np2");
        expectSame(s / end, p / end, "the same with Verlet, np 2 (split along y) vs serial");
        // The same exclusions reported (id, time, reason, position, velocity, density), once.
        const std::vector<std::string> ex = exclusionLines(s / "log.serial");
        EXPECT_GT(ex.size(), 0u);
        EXPECT_EQ(exclusionLines(p / "log.np2"), ex);
    }
}

// A bad parallel set-up stops on every rank with the usual error on rank 0 and nothing written;
// "timeout" turns a hang (a rank left waiting for the others) into a failure.
TEST_F(ParallelRun, BadSetupsStopAllRanksWithAClearError)
{
    const fs::path d = makeCase("bad", "(0 0 -1) (0.1461 0.292 1)", 0.01, 0.01);
    const auto run = [&](int np, const std::string& extra, const std::string& env = "")
    {
        return runIn(d,
                     env + "timeout 120 " + std::string(SCOUR_MPIRUN) + " --oversubscribe -np " +
                         std::to_string(np) + " " + SCOUR_SOLVER + " -parallel " + extra,
                     "bad");
    };
    const auto log = [&] { return slurp(d / "log.bad"); };
    fs::remove(d / "system" / "decomposeParDict"); // the tutorial's
    EXPECT_EQ(run(2, ""), 1);
    EXPECT_NE(log().find("cannot open file"), std::string::npos) << log();
    EXPECT_NE(log().find("decomposeParDict"), std::string::npos) << log();
    writeDecomposeParDict(d, 2, "simple", "(2 1 1)");
    EXPECT_EQ(run(3, ""), 1);
    EXPECT_NE(log().find("numberOfSubdomains 2 is not the number of MPI ranks, 3"),
              std::string::npos)
        << log();
    // -device cuda with no GPU visible (CUDA_VISIBLE_DEVICES empty, so also on a GPU machine):
    // with CUDA built, every rank tries to take its GPU and the error at rank 0 names both; a
    // build without CUDA refuses the backend itself (the same start of the message).
    EXPECT_EQ(run(2, "-device cuda", "CUDA_VISIBLE_DEVICES= "), 1);
    EXPECT_NE(log().find("--> FOAM FATAL ERROR"), std::string::npos) << log();
    EXPECT_NE(log().find("-device cuda with -parallel: "), std::string::npos) << log();
#if defined(SCOUR_HAVE_CUDA)
    for (const char* rank : {"rank 0: host ", "rank 1: host "})
    {
        const std::size_t at = log().find(rank);
        ASSERT_NE(at, std::string::npos) << log();
        EXPECT_NE(log().find("no GPU: cudaGetDeviceCount", at), std::string::npos) << log();
    }
#endif
    EXPECT_EQ(run(2, "-device cpu -gpu 1"), 1);
    EXPECT_NE(log().find("-gpu with -parallel"), std::string::npos) << log();
    EXPECT_FALSE(fs::exists(d / "0.01"));
}

// 3-D: a water column in a box tank (walls from particlesDict, no mesh), dp 0.01 m (9376
// particles), split into 2 x 1 x 2 boxes on 4 ranks (edges and corners of the halo), 0.01 s.
TEST_F(ParallelRun, ThreeDimensionalTankOnFourRanksEqualsTheSerialRun)
{
    const fs::path s = root() / "tank3dSerial";
    fs::remove_all(s);
    fs::create_directories(s);
    const fs::path tut = fs::path(SCOUR_SOURCE_DIR) / "tutorials" / "damBreak";
    fs::copy(tut / "system", s / "system", fs::copy_options::recursive);
    fs::copy(tut / "constant", s / "constant", fs::copy_options::recursive); // g: (0 -9.81 0)
    std::string sd = slurp(s / "system" / "sphDict");
    sd = std::regex_replace(sd, std::regex("\\ndimension\\s+2;"), "\ndimension 3;");
    sd = std::regex_replace(sd, std::regex("\\nplane\\s+xy;"), "\n");
    sd = std::regex_replace(sd, std::regex("domain\\s*\\{[^}]*\\}"),
                            "domain { min (-0.04 -0.04 -0.04); max (0.24 0.34 0.14); }");
    writeFileAtomically(s / "system" / "sphDict", sd + "\nprecision double;\n");
    setEntry(s / "system" / "sphDict", "dp", "0.01");
    setEntry(s / "system" / "sphDict", "writeVTK", "no");
    writeFileAtomically(
        s / "system" / "particlesDict",
        "FoamFile { version 2.0; format ascii; class dictionary; object particlesDict; }\n"
        "layers 3;\n"
        "domain { min (-0.03 -0.03 -0.03); max (0.23 0.33 0.13); }\n"
        "setFields no;\n"
        "regions ( water { type box; min (0 0 0); max (0.06 0.12 0.1); } );\n"
        "walls ( tank { type box; min (0 0 0); max (0.2 0.3 0.1); fluidSide inside; } );\n");
    setEntry(s / "system" / "controlDict", "endTime", "0.01");
    setEntry(s / "system" / "controlDict", "writeInterval", "0.01");
    ASSERT_EQ(runIn(s, SCOUR_CREATE_PARTICLES, "sphCreateParticles"), 0)
        << slurp(s / "log.sphCreateParticles");
    const fs::path p = copyCase(s, "tank3dNp4");
    writeDecomposeParDict(p, 4, "hierarchical", "(2 1 2)");
    ASSERT_EQ(serial(s), 0) << slurp(s / "log.serial");
    ASSERT_EQ(parallel(p, 4, "np4"), 0) << slurp(p / "log.np4");
    EXPECT_NE(slurp(p / "log.np4").find("2 x 1 x 2 boxes"), std::string::npos);
    expectSame(s / "0.01", p / "0.01", "3-D tank, np 4 (2 x 1 x 2) vs serial", 0.2);
}

// The tutorial's system/decomposeParDict (with ScourSPH's loadBalancing entry) is one that
// OpenFOAM's own decomposePar reads: the same file serves interFoam -parallel.
TEST_F(ParallelRun, TutorialDecomposeParDictIsReadByOpenFoamsDecomposePar)
{
    const fs::path d = makeCase("decomposePar", "(0 0 -1) (0.1461 0.292 1)", 0.01, 0.01);
    fs::copy_file(fs::path(SCOUR_SOURCE_DIR) / "tutorials" / "damBreak" / "system" /
                      "decomposeParDict",
                  d / "system" / "decomposeParDict", fs::copy_options::overwrite_existing);
    ASSERT_EQ(runIn(d, "decomposePar -dry-run", "decomposePar"), 0)
        << slurp(d / "log.decomposePar");
    const std::string log = slurp(d / "log.decomposePar");
    EXPECT_NE(log.find("Selecting decompositionMethod hierarchical [2]"), std::string::npos) << log;
    EXPECT_NE(log.find("Finished decomposition into 2 domains"), std::string::npos) << log;
}

// The multiphase model (docs/sedimentModel.md): the dam break onto a sediment bed (porosity
// 0.4, grains 2650 kg/m^3, friction angle 30 degrees, HBP rheology) on 3 ranks, 0.02 s.  Besides
// positions, velocities and densities, the state the multiphase interaction carries from one
// force evaluation to the next (the lagged stress, the apparent viscosity) must agree.
TEST_F(ParallelRun, SedimentBedUnderADamBreakOnThreeRanksEqualsTheSerialRun)
{
    const fs::path s = makeCase("sedimentSerial", "(0 0 -1) (0.1461 0.292 1)", 0.02, 0.02);
    std::string props = slurp(s / "constant" / "sphProperties");
    props =
        std::regex_replace(props, std::regex("phases\\s+\\(water\\);"), "phases (water sediment);");
    writeFileAtomically(s / "constant" / "sphProperties",
                        props + "\nsediment { type sediment; porosity 0.4; grainDensity 2650; "
                                "frictionAngle 30; rheology { model HBP; m 100; n 1; mu 0; "
                                "muMax 1000; } }\n");
    std::string pd = slurp(s / "system" / "particlesDict");
    pd = std::regex_replace(pd, std::regex("\\nsetFields\\s+yes;"),
                            "\nsetFields yes;\nregions ( bed { type box; min (0.2 0 -1); "
                            "max (0.584 0.04 1); phase sediment; } );");
    writeFileAtomically(s / "system" / "particlesDict", pd);
    fs::remove_all(s / "0");
    ASSERT_EQ(runIn(s, SCOUR_CREATE_PARTICLES, "sphCreateParticles"), 0)
        << slurp(s / "log.sphCreateParticles");
    const fs::path p = copyCase(s, "sedimentNp3");
    writeDecomposeParDict(p, 3, "simple", "(3 1 1)");
    ASSERT_EQ(serial(s), 0) << slurp(s / "log.serial");
    ASSERT_EQ(parallel(p, 3, "np3"), 0) << slurp(p / "log.np3");
    expectSame(s / "0.02", p / "0.02", "dam break on a sediment bed, np 3 vs serial");
    // The outer slabs' interior (the first and last columns of cells) took the overlapped
    // corrector's second part: the sediment state split in two is the serial one.
    EXPECT_GT(interiorParticles(slurp(p / "log.np3")), 0u);

    const sphCase::SphCloudData a = sphCase::readSphCloud(s / "0.02", "sph");
    const sphCase::SphCloudData b = sphCase::readSphCloud(p / "0.02", "sph");
    ASSERT_EQ(a.size(), b.size());
    std::size_t sediment = 0;
    for (const std::int32_t ph : a.phase)
    {
        sediment += ph == 1 ? 1 : 0;
    }
    EXPECT_GT(sediment, 0u);
    std::map<std::int32_t, std::size_t> index;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        index[b.origId[i]] = i;
    }
    ASSERT_EQ(a.stress.size(), a.size());
    ASSERT_EQ(a.apparentViscosity.size(), a.size());
    ASSERT_EQ(b.stress.size(), b.size());
    ASSERT_EQ(b.apparentViscosity.size(), b.size());
    // Relative to the largest value of each: the same 1e-6 as above.
    double tauMax = 0, muMax = 0, dTau = 0, dMu = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const std::size_t j = index.at(a.origId[i]);
        for (int k = 0; k < 6; ++k)
        {
            tauMax = std::max(tauMax, std::fabs(a.stress[i][k]));
            dTau = std::max(dTau, std::fabs(a.stress[i][k] - b.stress[j][k]));
        }
        muMax = std::max(muMax, std::fabs(a.apparentViscosity[i]));
        dMu = std::max(dMu, std::fabs(a.apparentViscosity[i] - b.apparentViscosity[j]));
    }
    EXPECT_GT(tauMax, 0);
    EXPECT_LE(dTau, 1e-6 * tauMax);
    EXPECT_LE(dMu, 1e-6 * muMax);
    std::cout << "[ parallel ] sediment bed: stress " << dTau / tauMax << ", apparent viscosity "
              << dMu / muMax << " (max relative differences)\n";
}

} // namespace

// overlapInterior (docs/parallel.md, "Overlap"): Symplectic's second force evaluation and
// corrector split into the send zone, done before the exchange is posted, and the interior, done
// while the messages travel.  Each particle is computed as in the non-overlapped step, so the
// runs must agree bitwise (the difference asserted is 0, not 1e-6), on 2 ranks (simple) and on
// 3 (hierarchical, rebalanced every 25 steps: the zones follow the moving slab boundaries).
// The dam break's water column (x < 0.146 m) lies in the interior of rank 0 on 2 ranks (its box
// is about 11 cells of 2h wide, the zone 6): the interior share must not be empty there.
TEST_F(ParallelRun, InteriorOverlapIsBitwiseTheNonOverlappedStepOnTwoAndThreeRanks)
{
    const double endTime = 0.03;
    const fs::path base = makeCase("interiorBase", "(0 0 -1) (0.1461 0.292 1)", endTime, endTime);
    const std::string end = "0.03";
    for (const auto& [np, method, slabs] :
         {std::tuple{2, "simple", "(2 1 1)"}, std::tuple{3, "hierarchical", "(3 1 1)"}})
    {
        const std::string n = std::to_string(np);
        const fs::path yes = copyCase(base, "interiorYesNp" + n);
        const fs::path no = copyCase(base, "interiorNoNp" + n);
        writeDecomposeParDict(yes, np, method, slabs, "overlapInterior yes;\n");
        writeDecomposeParDict(no, np, method, slabs, "overlapInterior no;\n");
        ASSERT_EQ(parallel(yes, np, "yes"), 0) << slurp(yes / "log.yes");
        ASSERT_EQ(parallel(no, np, "no"), 0) << slurp(no / "log.no");
        const std::string logYes = slurp(yes / "log.yes"), logNo = slurp(no / "log.no");
        EXPECT_NE(logYes.find("exchange overlapped with the interior corrector"), std::string::npos)
            << logYes;
        EXPECT_EQ(logNo.find("interior corrector"), std::string::npos) << logNo;
        const auto ry = sphCase::readRunState(yes / end), rn = sphCase::readRunState(no / end);
        ASSERT_TRUE(ry && rn);
        EXPECT_EQ(ry->steps, rn->steps);
        EXPECT_EQ(ry->time, rn->time);
        const Difference d = compareClouds(no / end, yes / end, 0.584);
        EXPECT_EQ(d.missing, 0u);
        EXPECT_EQ(d.position, 0.0);
        EXPECT_EQ(d.velocity, 0.0);
        EXPECT_EQ(d.density, 0.0);
        std::cout << "[ parallel ] overlapInterior yes vs no, np " << np
                  << ": max relative difference position " << d.position << ", velocity "
                  << d.velocity << ", density " << d.density << "\n";
        // The interior share: particles per step evaluated behind the messages, per rank.
        const std::regex interior("rank ([0-9]+): compute .* interior ([0-9]+), migrated");
        std::uint64_t total = 0, ranks = 0;
        for (auto it = std::sregex_iterator(logYes.begin(), logYes.end(), interior);
             it != std::sregex_iterator(); ++it)
        {
            total += std::stoull((*it)[2].str());
            ++ranks;
            std::cout << "[ parallel ] np " << np << " " << (*it)[0].str() << "\n";
        }
        EXPECT_EQ(ranks, std::uint64_t(np)) << logYes;
        if (np == 2)
        {
            EXPECT_GT(total, 0u) << logYes;
        }
    }
    // Exclusions in both parts of the corrector (a speed limit below the collapse's speeds):
    // the same particles, reported once each with the same lines, as without the overlap; with
    // the SPS stress (updated in two parts) and shifting.
    const fs::path limited =
        makeCase("interiorLimited", "(0 0 -1) (0.1461 0.292 1)", endTime, endTime,
                 "precision double;\nlimits { speedMax 0.15; }\nviscosity { model laminarSPS; "
                 "}\nshifting { model Lind; }\n");
    const fs::path yes = copyCase(limited, "interiorLimitedYes");
    const fs::path no = copyCase(limited, "interiorLimitedNo");
    writeDecomposeParDict(yes, 2, "simple", "(2 1 1)", "overlapInterior yes;\n");
    writeDecomposeParDict(no, 2, "simple", "(2 1 1)", "overlapInterior no;\n");
    ASSERT_EQ(parallel(yes, 2, "yes"), 0) << slurp(yes / "log.yes");
    ASSERT_EQ(parallel(no, 2, "no"), 0) << slurp(no / "log.no");
    const Difference d = compareClouds(no / end, yes / end, 0.584);
    EXPECT_EQ(d.missing, 0u);
    EXPECT_EQ(d.position, 0.0);
    EXPECT_EQ(d.velocity, 0.0);
    EXPECT_EQ(d.density, 0.0);
    EXPECT_GT(interiorParticles(slurp(yes / "log.yes")), 0u);
    const std::vector<std::string> ex = exclusionLines(no / "log.no");
    EXPECT_GT(ex.size(), 0u);
    EXPECT_EQ(exclusionLines(yes / "log.yes"), ex);
    std::cout << "[ parallel ] overlapInterior with a speed limit, np 2: " << ex.size()
              << " exclusions, the same lines; max relative difference position " << d.position
              << "\n";
}
