// Reliability (issue 9, docs/reliability.md), the checks without a run: inputs checked when
// read, geometry faults found before the first step, the wall-escape test, the likely causes of
// the fault reports and the hints of failed writes.  The runs are in testReliabilityRuns.C.

#include "InitialParticles.H"
#include "RunState.H"
#include "SphCase.H"
#include "SphCloud.H"
#include "TinyTank.H"
#include "core/ParticleType.H"
#include "diagnostics/FaultReport.H"
#include "diagnostics/WallEnclosure.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"
#include "time/ControlDict.H"

#include <gtest/gtest.h>

#include <cerrno>
#include <fstream>
#include <unistd.h>

using namespace scour;
using namespace scour::sphCase;
using scour::test::slurp;
namespace fs = std::filesystem;

namespace
{

SphCase parse(const std::string& sphDict, const std::string& props = "")
{
    return parseSphCase(Dictionary::parse(sphDict, "/case/system/sphDict"),
                        Dictionary::parse(props, "/case/constant/sphProperties"),
                        Dictionary::parse("value (0 0 -9.81);", "/case/constant/g"));
}

// The FatalIOError of "f" (fails the test when there is none).
template <class F> FatalIOError ioErrorOf(F&& f)
{
    try
    {
        f();
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    ADD_FAILURE() << "no FatalIOError";
    return FatalIOError("none", "", 0);
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

// ---- Inputs -------------------------------------------------------------------------------

TEST(InputChecks, FaultSettingsOfLimitsAreCheckedWithTheirRange)
{
    const FatalIOError action = ioErrorOf([] { parse("plane xz;\n\nlimits { action abort; }\n"); });
    EXPECT_EQ(action.keyword(), "action");
    EXPECT_EQ(action.line(), 3);
    EXPECT_TRUE(contains(action.what(), "one of (exclude stop)")) << action.what();
    const FatalIOError floor = ioErrorOf([] { parse("plane xz; limits { dtFloor -1e-6; }"); });
    EXPECT_EQ(floor.keyword(), "dtFloor");
    EXPECT_TRUE(contains(floor.what(), "> 0 s")) << floor.what();
    const FatalIOError every = ioErrorOf([] { parse("plane xz; limits { lastGoodEvery 0; }"); });
    EXPECT_TRUE(contains(every.what(), ">= 1 steps")) << every.what();
    const FatalIOError misspelt = ioErrorOf([] { parse("plane xz; limits { acton stop; }"); });
    EXPECT_TRUE(contains(misspelt.what(), "did you mean 'action'")) << misspelt.what();
    const SphCase c = parse("plane xz; limits { action stop; dtFloor 1e-7; lastGoodEvery 10; }");
    EXPECT_EQ(c.settings.onLimit, "stop");
    EXPECT_EQ(c.settings.dtFloor, 1e-7);
    EXPECT_EQ(c.settings.lastGoodEvery, 10);
}

TEST(InputChecks, ControlDictMisspellingsAreCaughtAndOpenFoamsEntriesLeftAlone)
{
    const std::string good = "deltaT 0.1;\nendTime 1;\nwriteInterval 1;\n";
    // interFoam's entries and an application's own are not ScourSPH's business.
    EXPECT_NO_THROW(readTimeSettings(Dictionary::parse(
        good + "maxCo 0.5;\nmaxAlphaCo 1;\nlibs (a);\nmyOwnSwitch 1;\n", "/c/system/controlDict")));
    const FatalIOError e = ioErrorOf(
        [&] {
            readTimeSettings(
                Dictionary::parse(good + "\nwriteIntreval 5;\n", "/c/system/controlDict"));
        });
    EXPECT_EQ(e.keyword(), "writeIntreval");
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.file(), "/c/system/controlDict");
    EXPECT_TRUE(contains(e.what(), "did you mean 'writeInterval'")) << e.what();
}

// ---- Geometry and consistency ---------------------------------------------------------------

TEST(GeometryChecks, KernelSupportLargerThanTheDomainIsAnErrorAtTheDomainEntry)
{
    // dp 0.02, coefh 1.5: support 2h = 0.06 m > the 0.05 m of the domain along x.
    SphCase c = parse("plane xz;\ndp 0.02;\ndomain\n{\n    min (0 0 0);\n    max (0.05 0 1);\n}\n");
    sph::ParticleSet ps;
    ps.add({0.01, 0, 0.01}, {0, 0, 0}, 1000, 0.4, sph::kindFluid);
    const FatalIOError e = ioErrorOf([&] { completeParameters(c, ps); });
    EXPECT_EQ(e.keyword(), "domain");
    EXPECT_EQ(e.line(), 4);
    EXPECT_TRUE(contains(e.what(), "kernel support 2h = 0.06 m")) << e.what();
    EXPECT_TRUE(contains(e.what(), "0.05 m long along x")) << e.what();
    // A periodic axis needs three neighbour cells: 0.15 m < 3 x 0.06 m.
    SphCase p = parse("plane xz;\ndp 0.02;\ndomain { min (0 0 0); max (0.15 0 1); "
                      "periodic (yes no no); }\n");
    const FatalIOError q = ioErrorOf([&] { completeParameters(p, ps); });
    EXPECT_TRUE(contains(q.what(), "a periodic axis needs at least 0.18 m")) << q.what();
}

TEST(GeometryChecks, ParticleOutsideTheGivenDomainIsNamedWithItsPosition)
{
    SphCase c = parse("plane xz;\n\ndomain { min (0 0 0); max (1 0 1); }\n");
    sph::ParticleSet ps;
    ps.add({0.5, 0, 0.5}, {0, 0, 0}, 1000, 0.4, sph::kindFluid);
    ps.add({1.5, 0, 0.5}, {0, 0, 0}, 1000, 0.4, sph::kindFixedBoundary);
    c.settings.sphDictFile = "/case/system/sphDict";
    const FatalIOError e = ioErrorOf([&] { completeParameters(c, ps); });
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(contains(e.what(), "particle 1 at (1.5 0 0.5) lies outside the domain"))
        << e.what();
}

TEST(GeometryChecks, WallsAcrossAPeriodicAxisAreAnError)
{
    const std::string dict =
        "plane xz;\ndp 0.02;\ndomain\n{\n min (-0.1 0 -0.1); max (0.3 0 0.3);\n periodic (yes no "
        "no);\n}\n";
    test::TinyTank closed;
    SphCase c = parse(dict);
    const sph::ParticleSet tank = test::tinyTankParticles(closed);
    completeParameters(c, tank);
    const FatalIOError e = ioErrorOf([&] { checkInitialParticles(c, tank); });
    EXPECT_EQ(e.keyword(), "periodic");
    EXPECT_EQ(e.line(), 4);
    EXPECT_TRUE(contains(e.what(), "axis x is periodic but wall particles lie across it"))
        << e.what();
    // The same water over a floor only (a periodic channel): nothing blocks the flow.
    sph::ParticleSet channel;
    sph::fillBox(channel, {-0.1, 0, 0}, {0.3, 0, 0.1}, 0.02, 2, 1000, sph::kindFluid);
    sph::TankWalls floorOnly;
    floorOnly.xMin = floorOnly.xMax = false;
    sph::addTankWalls(channel, {-0.1, 0, 0}, {0.3, 0, 0.2}, 0.02, 3, 2, 1000,
                      sph::kindFixedBoundary, floorOnly);
    SphCase open = parse(dict);
    completeParameters(open, channel);
    EXPECT_NO_THROW(checkInitialParticles(open, channel));
}

TEST(GeometryChecks, PhaseWithoutParticlesAndOverlappingParticlesAreErrors)
{
    const test::TinyTank tank;
    const sph::ParticleSet ps = test::tinyTankParticles(tank);
    SphCase two =
        parse("plane xz;\ndp 0.02;\n", "phases (water sand);\nwater { rho0 1000; coefSound 10; }\n"
                                       "sand { type sediment; }\n");
    two.settings.sphPropertiesFile = "/case/constant/sphProperties";
    completeParameters(two, ps);
    const FatalIOError e = ioErrorOf([&] { checkInitialParticles(two, ps); });
    EXPECT_EQ(e.keyword(), "phases");
    EXPECT_EQ(e.line(), 1);
    EXPECT_TRUE(contains(e.what(), "phase sand of dictionary")) << e.what();
    EXPECT_TRUE(contains(e.what(), "has no particle")) << e.what();

    // A second wall particle 0.1 dp from the last one (two walls on top of each other).
    sph::ParticleSet twice = ps;
    const sph::Vec3<double> x = twice.position.back();
    twice.add({x.x + 0.002, 0, x.z}, {0, 0, 0}, 1000, 0.4, sph::kindFixedBoundary);
    SphCase one = parse("plane xz;\ndp 0.02;\n");
    completeParameters(one, twice);
    try
    {
        checkInitialParticles(one, twice);
        ADD_FAILURE() << "overlap not found";
    }
    catch (const FatalError& f)
    {
        const std::string m = f.what();
        EXPECT_TRUE(contains(m, "1 pairs of particles at the start time are closer than dp/2"))
            << m;
        EXPECT_TRUE(contains(m, "wall particle " + std::to_string(ps.size() - 1))) << m;
        EXPECT_TRUE(contains(m, "wall particle " + std::to_string(ps.size()))) << m;
        EXPECT_TRUE(contains(m, "0.002 m apart")) << m;
    }
    // The tank itself passes every check.
    EXPECT_NO_THROW(checkInitialParticles(one, ps));
}

TEST(WallEnclosure, FluidBehindAWallIsEscapedFluidOverTheTopOfAnOpenTankIsNot)
{
    sph::Parameters<double> p;
    p.dimension = 2;
    p.dp = 0.02;
    test::TinyTank closed;
    closed.lid = true;
    const sph::ParticleSet box = test::tinyTankParticles(closed);
    const sph::WallEnclosure inBox(box, p);
    ASSERT_TRUE(inBox.active());
    for (int f = 0; f < 6; ++f)
    {
        EXPECT_FALSE(inBox.openFace(f)) << f; // the lid closes the top
    }
    sph::ParticleSet moved = box;
    EXPECT_TRUE(inBox.escaped(moved).empty());
    moved.position[0] = {0.3, 0, 0.05};  // beyond the right wall (its outer layer at 0.25)
    moved.position[1] = {0.1, 0, 0.15};  // in the air inside the tank: fine
    moved.position[2] = {0.1, 0, -0.12}; // below the floor
    const std::vector<std::size_t> out = inBox.escaped(moved);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0], 0u);
    EXPECT_EQ(out[1], 2u);

    const test::TinyTank openTop;
    const sph::ParticleSet tank = test::tinyTankParticles(openTop);
    const sph::WallEnclosure inTank(tank, p);
    EXPECT_TRUE(inTank.openFace(5));  // +z: the open top
    EXPECT_FALSE(inTank.openFace(0)); // -x: the left wall
    sph::ParticleSet splash = tank;
    splash.position[0] = {0.1, 0, 0.5};   // thrown over the top: not through a wall
    splash.position[1] = {-0.2, 0, 0.05}; // beside the left wall, below its top
    const std::vector<std::size_t> out2 = inTank.escaped(splash);
    ASSERT_EQ(out2.size(), 1u);
    EXPECT_EQ(out2[0], 1u);

    p.numMotions = 1;
    EXPECT_FALSE(sph::WallEnclosure(tank, p).active());
}

TEST(FaultReport, LikelyCausesNameTheQuantitiesAndTheRemedy)
{
    sph::StepFacts f;
    f.dt = 6e-3;
    f.dtAtRest = 6e-4;
    f.h = 0.03;
    f.dp = 0.02;
    f.c0 = 9.9;
    f.maxSpeed = 2.5;
    f.dtFixed = 6e-3;
    sph::ExcludedParticle e;
    e.velocity = {5, 0, 0};
    const std::string nan = likelyCause(sph::FaultKind::notFinite, 0, f, {e});
    EXPECT_TRUE(contains(nan, "dtFixed = 0.006 s")) << nan;
    const std::string dense =
        likelyCause(sph::FaultKind::beyondLimits, sph::exclusionDensityTooHigh, f, {e});
    EXPECT_TRUE(contains(dense, "fastest 2.5 m/s against c0 = 9.9 m/s")) << dense;
    EXPECT_TRUE(contains(dense, "coefSound")) << dense;
    // 5 m/s x 6 ms = 0.03 m = 1 h in one step: past the walls' reach.
    const std::string left = likelyCause(sph::FaultKind::leftDomain, 0, f, {e});
    EXPECT_TRUE(contains(left, "moved 0.03 m = 1 h")) << left;
    EXPECT_TRUE(contains(left, "lower CFL")) << left;
    const std::string wall = likelyCause(sph::FaultKind::escapedWall, 0, f, {e});
    EXPECT_TRUE(contains(wall, "at least 3 layers for 2h = 0.06 m")) << wall;
    f.dtCriteria = 1e-9;
    f.dtFloor = 6e-7;
    f.maxAcceleration = 3e7;
    const std::string dt = likelyCause(sph::FaultKind::dtCollapse, 0, f, {});
    EXPECT_TRUE(contains(dt, "fell to 1e-09 s, below the floor 6e-07 s")) << dt;
    EXPECT_TRUE(contains(dt, "criterion sqrt(h/|a|) = 3.16")) << dt;
}

// ---- Faults of the machine ------------------------------------------------------------------

TEST(MachineFaults, WriteFailureHintsNameTheDiskTheQuotaAndTheFileSizeLimit)
{
    EXPECT_TRUE(contains(writeFailureHint(ENOSPC), "The disk (or the quota) is full"));
    EXPECT_TRUE(contains(writeFailureHint(EDQUOT), "The disk (or the quota) is full"));
    EXPECT_TRUE(contains(writeFailureHint(EFBIG), "file-size limit"));
    EXPECT_EQ(writeFailureHint(EACCES), "");
}

// ---- The cloud reader on the fuzz corpus ------------------------------------------------------

namespace
{

// Writes a corpus file of tests/fuzz/corpus/cloud into time directory "time" the way
// tests/fuzz/fuzzCloud.C does (first byte: the layout; parts split at "\n@@\n"; an empty part: no
// file).
void unpackCloudSeed(const std::string& seed, const fs::path& time)
{
    static const std::vector<std::string> lagrangian = {
        "positions", "U", "rho", "mass", "type", "origId", "phase", "ghostOffset"};
    static const std::vector<std::string> restart = {
        "positions", "U",         "rho",         "mass",   "ghostOffset",  "phase",     "origId",
        "type",      "previousU", "previousRho", "stress", "porePressure", "muApparent"};
    fs::remove_all(time);
    const bool restartLayout = (seed[0] & 1) != 0;
    const fs::path dir = restartLayout ? time / "uniform" / "lagrangian" / "sph" / "sphParticles"
                                       : time / "lagrangian" / "sph";
    fs::create_directories(dir);
    const std::string input = seed.substr(1);
    std::size_t begin = 0;
    for (const std::string& name : restartLayout ? restart : lagrangian)
    {
        const std::size_t at = input.find("\n@@\n", begin);
        const std::string part =
            input.substr(begin, at == std::string::npos ? std::string::npos : at - begin);
        if (!part.empty())
        {
            std::ofstream(dir / name, std::ios::binary) << part;
        }
        if (at == std::string::npos)
        {
            break;
        }
        begin = at + 4;
    }
}

} // namespace

TEST(CloudReader, ValidSeedsReadAndEveryMalformedOneIsAFatalErrorNamingTheFile)
{
    const fs::path corpus = fs::path(SCOUR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "cloud";
    const fs::path time =
        fs::temp_directory_path() / ("scourCloudCorpus_" + std::to_string(getpid())) / "0";
    int good = 0, bad = 0;
    for (const auto& e : fs::directory_iterator(corpus))
    {
        const std::string name = e.path().filename().string();
        SCOPED_TRACE(name);
        unpackCloudSeed(slurp(e.path()), time);
        const auto read = [&]
        {
            const SphCloudData c = readSphCloud(time, "sph", 1 << 16);
            CaseAxes axes(2, Plane::xy);
            return toEngine(c, axes).size();
        };
        if (name.compare(0, 4, "bad_") == 0)
        {
            ++bad;
            try
            {
                read();
                ADD_FAILURE() << "read without error";
            }
            catch (const FatalIOError& f)
            {
                EXPECT_TRUE(contains(f.file(), time.string())) << f.what();
            }
            catch (const FatalError& f)
            {
                // The reader names the file; toEngine's checks of the codes name the particle.
                EXPECT_TRUE(contains(f.what(), time.string()) || contains(f.what(), "(origId "))
                    << f.what();
            }
        }
        else
        {
            ++good;
            EXPECT_EQ(read(), 3u);
        }
    }
    EXPECT_EQ(good, 3);
    EXPECT_EQ(bad, 8);
    fs::remove_all(time.parent_path());
}
