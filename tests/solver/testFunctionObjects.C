// functionObjects: the write controls as OpenFOAM v1912's timeControl applies them, the
// run-time table's error for an unknown type, and sphFieldMinMax's file layout and values.

#include "FunctionObject.H"
#include "FunctionObjectTable.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "time/ControlDict.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace scour;
using namespace scour::functionObjects;
namespace fs = std::filesystem;

namespace
{

class FixedCloud final : public CloudAccess
{
public:
    sphCase::SphCloudData data;
    int fetches = 0;
    const sphCase::SphCloudData& cloud() override
    {
        ++fetches;
        return data;
    }
};

FixedCloud threeParticles()
{
    FixedCloud c;
    c.data.position = {{0, 0, 0}, {1, 2, 3}, {-1, 0.5, 0}};
    c.data.velocity = {{3, 4, 0}, {0, 0, 1}, {100, 0, 0}};
    c.data.density = {1001, 999, 5000};
    c.data.pressure = {10, -20, 1e6};
    c.data.mass = {1, 2, 3};
    c.data.phase = {0, 0, 0};
    c.data.origId = {7, 8, 9};
    c.data.type = {0, 0, 1}; // the third is a wall: ignored
    c.data.ghostOffset = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    return c;
}

fs::path freshCase(const std::string& name)
{
    const fs::path d = fs::temp_directory_path() /
                       ("scourFunctionObjects_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& f)
{
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Runs the functions of "controlDictText" over steps 1..n of dt (writeEvery: solver write times)
// and returns the times at which sphFieldMinMax "f" wrote a row.
std::vector<double> rowTimes(const std::string& fDict, int n, double dt, int writeEvery = 1000)
{
    const fs::path d = freshCase("rows");
    const Dictionary cd =
        Dictionary::parse("functions { f { type sphFieldMinMax; fields (rho); " + fDict + " } }",
                          (d / "system" / "controlDict").string());
    FunctionObjectList list(cd, RunContext{d, "0", 0.0, 6});
    FixedCloud c = threeParticles();
    std::ostringstream log;
    for (int i = 1; i <= n; ++i)
    {
        StepInfo s;
        s.time = i * dt;
        s.deltaT = dt;
        s.timeIndex = i;
        s.writeTime = i % writeEvery == 0;
        list.afterStep(s, c, log);
    }
    std::vector<double> t;
    std::istringstream in(slurp(d / "postProcessing" / "f" / "0" / "fieldMinMax.dat"));
    std::string line;
    while (std::getline(in, line))
    {
        if (!line.empty() && line[0] != '#')
        {
            t.push_back(std::stod(line));
        }
    }
    fs::remove_all(d);
    return t;
}

} // namespace

TEST(FunctionObjects, WriteControlsFollowOpenFOAMsTimeControl)
{
    // timeStep 3: steps 3, 6, 9.
    EXPECT_EQ(rowTimes("writeControl timeStep; writeInterval 3;", 10, 0.1),
              (std::vector<double>{0.3, 0.6, 0.9}));
    // writeTime: the solver's write times (every 4th step here).
    EXPECT_EQ(rowTimes("writeControl writeTime;", 10, 0.1, 4), (std::vector<double>{0.4, 0.8}));
    // runTime 0.25 with dt 0.1: the first step past each multiple, label((t + dt/2)/0.25).
    const std::vector<double> r = rowTimes("writeControl runTime; writeInterval 0.25;", 10, 0.1);
    ASSERT_EQ(r.size(), 4u);
    EXPECT_DOUBLE_EQ(r[0], 0.2); // (0.2 + 0.05)/0.25 = 1
    EXPECT_DOUBLE_EQ(r[1], 0.5);
    EXPECT_DOUBLE_EQ(r[2], 0.7); // (0.7 + 0.05)/0.25 = 3
    EXPECT_DOUBLE_EQ(r[3], 1.0);
    // timeStart/timeEnd bound the active window, t in [timeStart, timeEnd] as OpenFOAM compares
    // it (6 * 0.1 is 0.6000000000000001, so the window ends at 0.65 here).
    EXPECT_EQ(rowTimes("timeStart 0.35; timeEnd 0.65;", 10, 0.1),
              (std::vector<double>{0.4, 0.5, 0.6}));
    EXPECT_TRUE(rowTimes("writeControl none;", 10, 0.1).empty());
}

TEST(FunctionObjects, UnknownTypeAndKeywordAreErrors)
{
    const RunContext ctx{fs::temp_directory_path(), "0", 0.0, 6};
    try
    {
        FunctionObjectList(Dictionary::parse("functions { p { type probes; } }", "/c/controlDict"),
                           ctx);
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_NE(std::string(e.what()).find("Unknown function type probes"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("sphFieldMinMax"), std::string::npos);
    }
    EXPECT_THROW(
        FunctionObjectList(Dictionary::parse("functions { m { type sphFieldMinMax; feilds (p); } }",
                                             "/c/controlDict"),
                           ctx),
        FatalIOError);
    EXPECT_THROW(
        FunctionObjectList(Dictionary::parse("functions { m { type sphFieldMinMax; fields (T); } }",
                                             "/c/controlDict"),
                           ctx),
        FatalIOError);
    // enabled no: not constructed at all.
    EXPECT_EQ(FunctionObjectList(Dictionary::parse("functions { p { type probes; enabled no; } }",
                                                   "/c/controlDict"),
                                 ctx)
                  .size(),
              0u);
}

TEST(FunctionObjects, FieldMinMaxValuesLocationsAndLayout)
{
    const fs::path d = freshCase("layout");
    const Dictionary cd = Dictionary::parse(
        "functions { mm { type sphFieldMinMax; fields (U p); } }", (d / "controlDict").string());
    FunctionObjectList list(cd, RunContext{d, "0.5", 0.5, 6});
    FixedCloud c = threeParticles();
    std::ostringstream log;
    StepInfo s;
    s.time = 0.625;
    s.timeIndex = 1;
    list.afterStep(s, c, log);
    const std::string t = slurp(d / "postProcessing" / "mm" / "0.5" / "fieldMinMax.dat");
    // Header and rows as interFoam v1912's fieldMinMax writes them (columns of width 14).
    EXPECT_EQ(t, "# Field minima and maxima\n"
                 "# Time        \tfield         \tmin           \tlocation(min) \tmax           "
                 "\tlocation(max) \n"
                 "0.625         \tmag(U)        \t1.000000e+00\t(1.000000e+00 2.000000e+00 "
                 "3.000000e+00)\t5.000000e+00\t(0.000000e+00 0.000000e+00 0.000000e+00)\n"
                 "0.625         \tp             \t-2.000000e+01\t(1.000000e+00 2.000000e+00 "
                 "3.000000e+00)\t1.000000e+01\t(0.000000e+00 0.000000e+00 0.000000e+00)\n");
    EXPECT_NE(log.str().find("max(mag(U)) = 5 of particle 7"), std::string::npos) << log.str();
    EXPECT_EQ(c.fetches, 1);
    fs::remove_all(d);
}

TEST(FunctionObjects, AnnotatedControlDictFunctionsRead)
{
    const Dictionary cd = Dictionary::read(fs::path(SCOUR_SOURCE_DIR) / "etc" / "caseDicts" /
                                           "annotated" / "controlDict");
    const FunctionObjectList list(cd, RunContext{fs::temp_directory_path(), "0", 0.0, 6});
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].type(), "sphFieldMinMax");
    const TimeSettings t = readTimeSettings(cd);
    EXPECT_EQ(t.writeControl, WriteControl::adjustableRunTime);
    EXPECT_EQ(t.writeInterval, 0.05);
}
