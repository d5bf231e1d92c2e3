// scourSphFoam end to end on the damBreak case of OpenFOAM's interFoam tutorial (its own
// blockMeshDict and setFieldsDict, from the openfoam-examples package), with the real tools:
// blockMesh, sphCreateParticles, scourSphFoam, foamToVTK and VTK's vtkOpenFOAMReader (the reader
// behind ParaView's OpenFOAMReader).  Coarse (dp 0.008 m, ~1100 particles, 0.04 s) so that each
// run takes a second or two on 2 cores.

#include "RunState.H"
#include "SphCloud.H"
#include "dictionary/Dictionary.H"
#include "streams/FileContents.H"
#include "streams/FoamListReader.H"

#include <gtest/gtest.h>

#include <vtkCompositeDataIterator.h>
#include <vtkDataObjectTreeIterator.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOpenFOAMReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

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

// Runs "command" in "dir" with OpenFOAM's environment; output to dir/log.<name>.
int runIn(const fs::path& dir, const std::string& command, const std::string& name)
{
    const std::string cmd = "cd '" + dir.string() +
                            "' && WM_PROJECT_DIR=/usr/share/openfoam OMP_NUM_THREADS=1 " + command +
                            " > log." + name + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

void setEntry(const fs::path& file, const std::string& key, const std::string& value)
{
    std::string t = slurp(file);
    const std::regex re("\\n" + key + "\\s+[^;]*;");
    ASSERT_TRUE(std::regex_search(t, re)) << key << " in " << file;
    t = std::regex_replace(t, re, "\n" + key + " " + value + ";");
    writeFileAtomically(file, t); // as editors save: a running solver never reads half a file
}

// The base case: the tutorial's dictionaries, OpenFOAM's mesh and water column, the particles.
class DamBreak : public ::testing::Test
{
protected:
    // Per process: ctest may run the tests of this file in parallel.
    static fs::path root()
    {
        return fs::temp_directory_path() / ("scourSolverTest_" + std::to_string(getpid()));
    }
    static fs::path base() { return root() / "base"; }

    static void TearDownTestSuite()
    {
        if (!::testing::UnitTest::GetInstance()->Failed())
        {
            fs::remove_all(root());
        }
    }

    static void SetUpTestSuite()
    {
        const fs::path b = base();
        fs::remove_all(b);
        fs::create_directories(b);
        const fs::path tut = fs::path(SCOUR_SOURCE_DIR) / "tutorials" / "damBreak";
        fs::copy(tut / "system", b / "system", fs::copy_options::recursive);
        fs::copy(tut / "constant", b / "constant", fs::copy_options::recursive);
        for (const char* f : {"blockMeshDict", "setFieldsDict"})
        {
            writeFileAtomically(b / "system" / f,
                                readFileContents(openfoamDamBreak / "system" / f).bytes);
        }
        // Coarse and short: dp 0.008 (18 x 36 water particles), 0.04 s written every 0.02 s.
        setEntry(b / "system" / "sphDict", "dp", "0.008");
        setEntry(b / "system" / "controlDict", "endTime", "0.04");
        setEntry(b / "system" / "controlDict", "writeInterval", "0.02");
        ASSERT_EQ(runIn(b, "blockMesh", "blockMesh"), 0) << slurp(b / "log.blockMesh");
        ASSERT_EQ(runIn(b, SCOUR_CREATE_PARTICLES, "sphCreateParticles"), 0)
            << slurp(b / "log.sphCreateParticles");
    }

    // A fresh copy of the base case.
    static fs::path copyCase(const std::string& name)
    {
        const fs::path d = root() / name;
        fs::remove_all(d);
        fs::copy(base(), d, fs::copy_options::recursive);
        return d;
    }

    static int solve(const fs::path& d, const std::string& args = "-threads 1")
    {
        return runIn(d, std::string(SCOUR_SOLVER) + " " + args, "scourSphFoam");
    }

    static std::int64_t cloudCount(const fs::path& timeDir)
    {
        const Dictionary cp =
            Dictionary::read(timeDir / "uniform" / "lagrangian" / "sph" / "cloudProperties");
        return cp.subDict("processor0").get<long long>("particleCount");
    }
};

vtkPolyData* findLagrangian(vtkMultiBlockDataSet* mb)
{
    vtkNew<vtkDataObjectTreeIterator> it;
    it->SetDataSet(mb);
    it->VisitOnlyLeavesOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
        if (vtkPolyData* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
        {
            const char* name = it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME());
            if (name && std::string(name) == "sph")
            {
                return pd;
            }
        }
    }
    return nullptr;
}

} // namespace

TEST_F(DamBreak, RunsWritesAndConvertsWithFoamToVTKAndTheOpenFOAMReader)
{
    const fs::path d = copyCase("run");
    ASSERT_EQ(solve(d), 0) << slurp(d / "log.scourSphFoam");
    const std::string log = slurp(d / "log.scourSphFoam");
    for (const char* s : {"Create time", "Time = 0.02", "deltaT = ", "ExecutionTime = ", "ETA = ",
                          "Writing time 0.04", "End", "particle-steps per sec", "peak memory"})
    {
        EXPECT_NE(log.find(s), std::string::npos) << s;
    }
    // The run summary's phase times: Symplectic evaluates the forces twice a step, each time
    // after a sort, and the phases' clocks add up to no more than the run's wall time (they
    // leave out the function objects, the writes and the step's own bookkeeping).
    {
        std::smatch m, w, r;
        ASSERT_TRUE(std::regex_search(log, m, std::regex("time steps += ([0-9]+) in this run")));
        ASSERT_TRUE(std::regex_search(log, w, std::regex("wall time += ([0-9.eE+-]+) s")));
        ASSERT_TRUE(std::regex_search(
            log, r,
            std::regex("backend report += time per force evaluation \\(wall clock\\): neighbour "
                       "search ([0-9.]+) ms \\([0-9]+%\\), interaction ([0-9.]+) ms \\([0-9]+%\\), "
                       "update ([0-9.]+) ms \\([0-9]+%\\); ([0-9]+) force evaluations, ([0-9]+) "
                       "sorts")))
            << log;
        const long steps = std::stol(m[1]);
        const long evaluations = std::stol(r[4]);
        const double n = double(evaluations);
        EXPECT_EQ(evaluations, 2 * steps);
        EXPECT_EQ(std::stol(r[5]), evaluations);
        const double phasesMs = n * (std::stod(r[1]) + std::stod(r[2]) + std::stod(r[3]));
        EXPECT_GT(phasesMs, 0.0);
        // The line rounds each phase to 1 us an evaluation.
        EXPECT_LE(phasesMs, 1e3 * std::stod(w[1]) + 3e-3 * n);
    }
    ASSERT_TRUE(fs::exists(d / "0.02" / "uniform" / "sphState"));
    ASSERT_TRUE(fs::exists(d / "0.04" / "lagrangian" / "sph" / "positions"));

    // Mass: every particle is still there (no exclusion) and the total is exactly the initial.
    const sphCase::SphCloudData c0 = sphCase::readSphCloud(d / "0", "sph");
    const sphCase::SphCloudData c1 = sphCase::readSphCloud(d / "0.04", "sph");
    ASSERT_EQ(c0.size(), c1.size());
    double m0 = 0, m1 = 0, front0 = 0, front1 = 0;
    for (std::size_t i = 0; i < c0.size(); ++i)
    {
        m0 += c0.mass[i];
        m1 += c1.mass[i];
        if (c0.type[i] == 0)
        {
            front0 = std::max(front0, c0.position[i][0]);
        }
        if (c1.type[i] == 0)
        {
            front1 = std::max(front1, c1.position[i][0]);
            // 2-D: every particle stays on the mesh mid-plane.
            EXPECT_EQ(c1.position[i][2], c0.position[0][2]);
        }
    }
    // Masses are stored in the engine's float: the sum agrees to float round-off.
    EXPECT_NEAR(m1, m0, 1e-6 * m0);
    // The column collapses: after 0.04 s the front (at 0.1461 m at rest) has moved by more than
    // a particle spacing (shallow-water front speed 2 sqrt(g H) = 3.4 m/s would give 0.13 m;
    // the start-up from rest makes it less, Martin & Moyce 1952).
    EXPECT_GT(front1, front0 + 0.008);

    // foamListTimes lists the write times.
    ASSERT_EQ(runIn(d, "foamListTimes -withZero", "foamListTimes"), 0);
    EXPECT_EQ(slurp(d / "log.foamListTimes").find("0\n0.02\n0.04\n") != std::string::npos, true)
        << slurp(d / "log.foamListTimes");

    // foamToVTK converts every particle of the lagrangian cloud.
    ASSERT_EQ(runIn(d, "foamToVTK -no-internal -no-boundary", "foamToVTK"), 0)
        << slurp(d / "log.foamToVTK");
    const Dictionary ut = Dictionary::read(d / "0.04" / "uniform" / "time");
    const fs::path vtp = d / "VTK" / "lagrangian" / "sph" /
                         ("sph_" + std::to_string(ut.get<long long>("index")) + ".vtp");
    ASSERT_TRUE(fs::exists(vtp)) << slurp(d / "log.foamToVTK");
    vtkNew<vtkXMLPolyDataReader> xr;
    xr->SetFileName(vtp.string().c_str());
    xr->Update();
    ASSERT_EQ(xr->GetOutput()->GetNumberOfPoints(), cloudCount(d / "0.04"));
    EXPECT_NE(xr->GetOutput()->GetPointData()->GetArray("rho"), nullptr);
    // ... at our positions: foamToVTK places each particle by tracking from the owner cell we
    // wrote, so a wrong cell in this non-convex mesh (the obstacle) would move it
    // (openfoam-interop.md section 3).  foamToVTK writes Float32: 1e-6 m covers its rounding.
    ASSERT_EQ(std::size_t(cloudCount(d / "0.04")), c1.size()); // every particle is in the mesh
    for (std::size_t i = 0; i < c1.size(); ++i)
    {
        double x[3];
        xr->GetOutput()->GetPoint(vtkIdType(i), x);
        for (std::size_t k = 0; k < 3; ++k)
        {
            ASSERT_NEAR(x[k], c1.position[i][k], 1e-6) << "particle " << i;
        }
    }

    // Our own .vtp of the same time: every particle, exact doubles.
    const std::string series = slurp(d / "VTK" / "sph.vtp.series");
    EXPECT_NE(series.find("\"time\" : 0.04"), std::string::npos) << series;
    EXPECT_NE(series.find("\"time\" : 0 }"), std::string::npos) << series;
    vtkNew<vtkXMLPolyDataReader> own;
    own->SetFileName((d / "VTK" / ("sph_" + std::to_string(ut.get<long long>("index")) + ".vtp"))
                         .string()
                         .c_str());
    own->Update();
    ASSERT_EQ(own->GetOutput()->GetNumberOfPoints(), vtkIdType(c1.size()));
    EXPECT_EQ(own->GetOutput()->GetNumberOfVerts(), vtkIdType(c1.size()));

    // ParaView's OpenFOAM reader on <case>.foam with the region lagrangian/sph.
    std::ofstream(d / "case.foam").close();
    vtkNew<vtkOpenFOAMReader> r;
    r->SetFileName((d / "case.foam").string().c_str());
    r->UpdateInformation();
    r->SetPatchArrayStatus("lagrangian/sph", 1);
    r->EnableAllLagrangianArrays();
    r->UpdateTimeStep(0.04);
    vtkPolyData* lag = findLagrangian(r->GetOutput());
    ASSERT_NE(lag, nullptr);
    EXPECT_EQ(lag->GetNumberOfPoints(), cloudCount(d / "0.04"));
    EXPECT_NE(lag->GetPointData()->GetArray("U"), nullptr);
    EXPECT_NE(lag->GetPointData()->GetArray("origId"), nullptr);

    // The same with Debian's ParaView itself (pvbatch, headless, no rendering): its OpenFOAMReader
    // on case.foam with the regions internalMesh and lagrangian/sph.  Debian's python3-paraview
    // conflicts with python3-vtk9 (which libvtk9-dev needs), so Allwmake unpacks it privately into
    // platforms/paraview and pvbatch finds it through PYTHONPATH.
    {
        std::ofstream py(d / "readWithParaView.py");
        py << "from paraview.simple import *\n"
              "from paraview import servermanager\n"
              "r = OpenFOAMReader(FileName='case.foam')\n"
              "r.MeshRegions = ['internalMesh', 'lagrangian/sph']\n"
              "r.UpdatePipelineInformation()\n"
              "r.UpdatePipeline(0.04)\n"
              "data = servermanager.Fetch(r)\n"
              "it = data.NewIterator()\n"
              "it.InitTraversal()\n"
              "while not it.IsDoneWithTraversal():\n"
              "    b = it.GetCurrentDataObject()\n"
              "    pd = b.GetPointData()\n"
              "    print('block', b.GetClassName(), b.GetNumberOfPoints(),\n"
              "          pd.GetArray('U') is not None, pd.GetArray('origId') is not None)\n"
              "    it.GoToNextItem()\n";
    }
    ASSERT_EQ(
        runIn(d, "PYTHONPATH=" SCOUR_PARAVIEW_PYTHONPATH " timeout 120 pvbatch readWithParaView.py",
              "pvbatch"),
        0)
        << slurp(d / "log.pvbatch");
    const std::string pv = slurp(d / "log.pvbatch");
    EXPECT_NE(pv.find("block vtkPolyData " + std::to_string(cloudCount(d / "0.04")) + " True True"),
              std::string::npos)
        << pv;

    // The function object: max(rho) of the fluid at the write time 0.04, as written with
    // writePrecision 8 (scientific, 8 digits), equals the cloud's to that precision.
    const std::string mm = slurp(d / "postProcessing" / "minMax" / "0" / "fieldMinMax.dat");
    EXPECT_EQ(mm.rfind("# Field minima and maxima\n# Time", 0), 0u) << mm;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        mm, m, std::regex("\\n0\\.04 +\\trho +\\t([^\\t]+)\\t[^\\t]+\\t([^\\t]+)\\t")))
        << mm;
    double rhoMax = 0;
    for (std::size_t i = 0; i < c1.size(); ++i)
    {
        if (c1.type[i] == 0)
        {
            rhoMax = std::max(rhoMax, c1.density[i]);
        }
    }
    EXPECT_NEAR(std::stod(m[2].str()), rhoMax, 1e-8 * rhoMax);
}

// Runs the case "name" (set up by "configure") to 0.04 s, and again to 0.02 s and from there on
// (startFrom latestTime) to 0.04 s: the complete state at 0.04 s must be byte for byte the same,
// including the state of the scheme ("extra": Verlet's previous step, the SPS stress).
static void checkBitwiseRestart(const fs::path& full, const fs::path& half,
                                const std::vector<std::string>& extra)
{
    ASSERT_EQ(runIn(full, std::string(SCOUR_SOLVER) + " -threads 1", "scourSphFoam"), 0)
        << slurp(full / "log.scourSphFoam");
    setEntry(half / "system" / "controlDict", "endTime", "0.02");
    ASSERT_EQ(runIn(half, std::string(SCOUR_SOLVER) + " -threads 1", "scourSphFoam"), 0)
        << slurp(half / "log.scourSphFoam");
    ASSERT_TRUE(fs::exists(half / "0.02"));
    ASSERT_FALSE(fs::exists(half / "0.04"));
    setEntry(half / "system" / "controlDict", "endTime", "0.04");
    ASSERT_EQ(runIn(half, std::string(SCOUR_SOLVER) + " -threads 1", "scourSphFoam"), 0)
        << slurp(half / "log.scourSphFoam");
    const std::string log = slurp(half / "log.scourSphFoam");
    EXPECT_NE(log.find("Starting from time 0.02"), std::string::npos);
    EXPECT_EQ(log.find("Warning"), std::string::npos) << log; // nothing missing for the restart

    // The complete state of the particles, binary doubles: byte for byte the same.
    const fs::path rel = fs::path("0.04") / "uniform" / "lagrangian" / "sph" / "sphParticles";
    std::vector<std::string> files{"positions", "U", "rho", "mass", "type", "origId"};
    files.insert(files.end(), extra.begin(), extra.end());
    for (const std::string& f : files)
    {
        const std::string a = slurp(full / rel / f);
        ASSERT_FALSE(a.empty()) << f;
        EXPECT_TRUE(a == slurp(half / rel / f)) << "field " << f << " differs after the restart";
    }
    const auto sa = sphCase::readRunState(full / "0.04");
    const auto sb = sphCase::readRunState(half / "0.04");
    ASSERT_TRUE(sa && sb);
    EXPECT_EQ(sa->time, sb->time);
    EXPECT_EQ(sa->steps, sb->steps); // the step count (Verlet's Euler steps) carried over
    EXPECT_EQ(sa->lastDeltaT, sb->lastDeltaT);
}

TEST_F(DamBreak, RestartFromHalfTimeIsBitwiseEqualToTheUninterruptedRun)
{
    const fs::path half = copyCase("restartHalf");
    checkBitwiseRestart(copyCase("restartFull"), half, {});
    // The VTK series of the restarted run lists 0, 0.02 and 0.04 once each.
    const std::string series = slurp(half / "VTK" / "sph.vtp.series");
    EXPECT_EQ(std::count(series.begin(), series.end(), '{'), 4) << series;
}

TEST_F(DamBreak, VerletAndLaminarSpsRestartsAreBitwiseEqualToTheUninterruptedRuns)
{
    // Verlet with an Euler step every 9 steps (the 0.02 s restart falls between two of them, so
    // the step count decides which restarted steps are Euler steps), and Symplectic with
    // laminarSPS (its stress lags one force evaluation).
    const auto verlet = [](const fs::path& d)
    {
        setEntry(d / "system" / "sphDict", "timeScheme", "verlet");
        std::ofstream(d / "system" / "sphDict", std::ios::app) << "\nverletEulerEvery 9;\n";
    };
    const auto sps = [](const fs::path& d)
    {
        std::string t = slurp(d / "system" / "sphDict");
        const std::regex re("viscosity\\s*\\{[^}]*\\}");
        ASSERT_TRUE(std::regex_search(t, re));
        t = std::regex_replace(t, re, "viscosity { model laminarSPS; }");
        writeFileAtomically(d / "system" / "sphDict", t);
    };
    {
        const fs::path full = copyCase("verletFull"), half = copyCase("verletHalf");
        verlet(full);
        verlet(half);
        checkBitwiseRestart(full, half, {"previousU", "previousRho"});
        const auto s = sphCase::readRunState(half / "0.02");
        ASSERT_TRUE(s);
        EXPECT_NE((s->steps + 1) % 9, 0u) << "the restart should not fall on an Euler step";
    }
    {
        const fs::path full = copyCase("spsFull"), half = copyCase("spsHalf");
        sps(full);
        sps(half);
        checkBitwiseRestart(full, half, {"stress"});
        // laminarSPS is on: the stress it stores is not zero.
        const sphCase::SphCloudData c = sphCase::readSphCloud(half / "0.02", "sph");
        double tauMax = 0;
        for (const auto& t : c.stress)
        {
            for (double v : t)
            {
                tauMax = std::max(tauMax, std::fabs(v));
            }
        }
        EXPECT_GT(tauMax, 0);
    }
}

// Starts the solver, sends "sig" after 20 steps and checks the stop: exit 0, the time it stopped
// at written completely, and a restart from it.
static void stopBySignal(const fs::path& d, int sig, const std::string& sigName)
{
    setEntry(d / "system" / "controlDict", "endTime", "10");
    setEntry(d / "system" / "controlDict", "writeInterval", "5");
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
        const std::string logFile = (d / "log.scourSphFoam").string();
        if (!freopen(logFile.c_str(), "w", stdout) || !freopen(logFile.c_str(), "a", stderr))
        {
            _exit(127);
        }
        setenv("OMP_NUM_THREADS", "1", 1);
        execl(SCOUR_SOLVER, SCOUR_SOLVER, "-case", d.string().c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait for the time loop to run a few steps (at most 60 s).
    for (int k = 0; k < 600; ++k)
    {
        const std::string log = slurp(d / "log.scourSphFoam");
        if (log.find("step = 20 ") != std::string::npos)
        {
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_EQ(kill(pid, sig), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    const std::string log = slurp(d / "log.scourSphFoam");
    ASSERT_TRUE(WIFEXITED(status)) << log;
    EXPECT_EQ(WEXITSTATUS(status), 0) << log;
    EXPECT_NE(log.find(sigName + " received"), std::string::npos) << log;
    EXPECT_NE(log.find("End"), std::string::npos);
    // One time directory besides 0: the time it stopped at, complete.
    std::vector<std::string> times;
    for (const auto& e : fs::directory_iterator(d))
    {
        const std::string n = e.path().filename().string();
        if (e.is_directory() && n != "0" && std::isdigit(static_cast<unsigned char>(n[0])))
        {
            times.push_back(n);
        }
    }
    ASSERT_EQ(times.size(), 1u) << log;
    const auto state = sphCase::readRunState(d / times[0]);
    ASSERT_TRUE(state);
    EXPECT_GT(state->steps, 20u);
    EXPECT_LT(state->time, 5.0);
    const sphCase::SphCloudData c = sphCase::readSphCloud(d / times[0], "sph");
    EXPECT_EQ(c.size(), sphCase::readSphCloud(d / "0", "sph").size());
    // It restarts from there.
    setEntry(d / "system" / "controlDict", "endTime", std::to_string(state->time + 0.002));
    const std::string cmd =
        "cd '" + d.string() + "' && OMP_NUM_THREADS=1 " + SCOUR_SOLVER + " > log.restart 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(d / "log.restart");
}

TEST_F(DamBreak, SigtermWritesTheCurrentTimeAndStopsCleanly)
{
    stopBySignal(copyCase("sigterm"), SIGTERM, "SIGTERM");
}

TEST_F(DamBreak, SigintWritesTheCurrentTimeAndStopsCleanly)
{
    stopBySignal(copyCase("sigint"), SIGINT, "SIGINT");
}

TEST_F(DamBreak, BadCaseFoldersFailClearlyAndLeaveEarlierOutputUntouched)
{
    const fs::path d = copyCase("bad");
    setEntry(d / "system" / "controlDict", "endTime", "0.02");
    ASSERT_EQ(solve(d), 0) << slurp(d / "log.scourSphFoam");
    const std::string before =
        slurp(d / "0.02" / "uniform" / "lagrangian" / "sph" / "sphParticles" / "positions");
    setEntry(d / "system" / "controlDict", "endTime", "0.04");
    const std::string sphDict = slurp(d / "system" / "sphDict");

    struct Bad
    {
        std::string what;
        std::function<void()> apply;
        std::string expect;
    };
    const std::vector<Bad> bad{
        {"negative dp", [&] { setEntry(d / "system" / "sphDict", "dp", "-0.008"); }, "dp"},
        {"wrong type", [&] { setEntry(d / "system" / "sphDict", "CFL", "large"); }, "CFL"},
        {"CFL > 1", [&] { setEntry(d / "system" / "sphDict", "CFL", "1.5"); }, "(0, 1]"},
        {"unknown keyword",
         [&] { std::ofstream(d / "system" / "sphDict", std::ios::app) << "\ntimeSchem verlet;\n"; },
         "did you mean 'timeScheme'"},
        {"missing sphDict", [&] { fs::remove(d / "system" / "sphDict"); }, "sphDict"},
        {"missing g", [&] { fs::rename(d / "constant" / "g", d / "g.off"); }, "constant/g"},
    };
    for (const Bad& b : bad)
    {
        b.apply();
        EXPECT_NE(solve(d), 0) << b.what;
        const std::string log = slurp(d / "log.scourSphFoam");
        EXPECT_NE(log.find("FOAM FATAL"), std::string::npos) << b.what << "\n" << log;
        EXPECT_NE(log.find(b.expect), std::string::npos) << b.what << "\n" << log;
        EXPECT_FALSE(fs::exists(d / "0.04")) << b.what;
        // restore
        std::ofstream(d / "system" / "sphDict", std::ios::binary) << sphDict;
        if (fs::exists(d / "g.off"))
        {
            fs::rename(d / "g.off", d / "constant" / "g");
        }
    }
    EXPECT_EQ(slurp(d / "0.02" / "uniform" / "lagrangian" / "sph" / "sphParticles" / "positions"),
              before);
    // -parallel without mpirun is one MPI rank; the tutorial's system/decomposeParDict asks for
    // 2: the error names the file.
    EXPECT_NE(solve(d, "-parallel"), 0);
    EXPECT_NE(slurp(d / "log.scourSphFoam").find("decomposeParDict"), std::string::npos);
}

TEST_F(DamBreak, ExcludedParticlesAreReportedNeverSilently)
{
    // A speed limit below the collapse's speeds (|U| reaches ~0.4 m/s by 0.02 s): fluid
    // particles are excluded, and every one is in the log with its id, time, position, reason.
    const fs::path d = copyCase("excluded");
    setEntry(d / "system" / "controlDict", "endTime", "0.02");
    std::ofstream(d / "system" / "sphDict", std::ios::app) << "\nlimits { speedMax 0.3; }\n";
    ASSERT_EQ(solve(d, "-threads 1 -noFunctionObjects"), 0) << slurp(d / "log.scourSphFoam");
    EXPECT_FALSE(fs::exists(d / "postProcessing")); // the controlDict's minMax did not run
    const std::string log = slurp(d / "log.scourSphFoam");
    const std::regex line(R"(particle (\d+) excluded at t = [0-9.e-]+ s: speed above the limit; )"
                          R"(position \([-0-9.e]+ [-0-9.e]+ 0\.0073\))");
    std::set<long> ids;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator();
         ++it)
    {
        ids.insert(std::stol((*it)[1].str()));
    }
    ASSERT_GT(ids.size(), 0u) << log;
    const sphCase::SphCloudData c0 = sphCase::readSphCloud(d / "0", "sph");
    const sphCase::SphCloudData c1 = sphCase::readSphCloud(d / "0.02", "sph");
    // Exactly the reported particles are gone.
    EXPECT_EQ(c1.size() + ids.size(), c0.size());
    for (std::int32_t id : c1.origId)
    {
        EXPECT_EQ(ids.count(id), 0u) << "particle " << id << " reported excluded but still there";
    }
    const auto state = sphCase::readRunState(d / "0.02");
    ASSERT_TRUE(state);
    EXPECT_EQ(state->excluded, ids.size());
    EXPECT_NE(log.find("particles excluded     = " + std::to_string(ids.size())),
              std::string::npos);
}

TEST_F(DamBreak, RunTimeModifiableEndTimeAndWriteIntervalArePickedUp)
{
    const fs::path d = copyCase("modifiable");
    setEntry(d / "system" / "controlDict", "endTime", "10");
    setEntry(d / "system" / "controlDict", "writeInterval", "5");
    const std::string cmd = "cd '" + d.string() + "' && OMP_NUM_THREADS=1 exec " + SCOUR_SOLVER +
                            " > log.scourSphFoam 2>&1";
    std::thread solver([&] { EXPECT_EQ(std::system(cmd.c_str()), 0); });
    for (int k = 0; k < 600; ++k)
    {
        if (slurp(d / "log.scourSphFoam").find("step = 5 ") != std::string::npos)
        {
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    // While it runs: end at 0.02 instead of 10, write every 0.01 instead of 5, in one save (two
    // saves let a fast solver pass t = 0.01 between them; t = 0.01 is ~70 steps after step 5).
    {
        const fs::path dict = d / "system" / "controlDict";
        std::string t = slurp(dict);
        t = std::regex_replace(t, std::regex("\\nendTime\\s+[^;]*;"), "\nendTime 0.02;");
        t = std::regex_replace(t, std::regex("\\nwriteInterval\\s+[^;]*;"),
                               "\nwriteInterval 0.01;");
        writeFileAtomically(dict, t);
    }
    solver.join();
    const std::string log = slurp(d / "log.scourSphFoam");
    EXPECT_TRUE(fs::exists(d / "0.01")) << log;
    EXPECT_TRUE(fs::exists(d / "0.02")) << log;
    EXPECT_FALSE(fs::exists(d / "5"));
    const auto state = sphCase::readRunState(d / "0.02");
    ASSERT_TRUE(state);
    EXPECT_NEAR(state->time, 0.02, 1e-9);
}
