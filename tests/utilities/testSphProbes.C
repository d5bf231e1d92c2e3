// sphProbes: the function object (as scourSphFoam runs it, through controlDict's functions) on a
// resting SPH water layer over a DBC floor, against the exact fields it carries: a uniform
// velocity, the hydrostatic pressure, the rest density, the depth of the layer; OpenFOAM's
// probes and interfaceHeight layouts read back; errors in OpenFOAM's style.

#include "../preProcessing/CaseFiles.H"
#include "FunctionObject.H"
#include "FunctionObjectTable.H"
#include "PostProcessingFiles.H"
#include "SphProbes.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

using namespace scour;
using namespace scour::functionObjects;
using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

constexpr double dp = 0.01, H = 0.2, rho0 = 1000, g = 9.81;
constexpr double zMid = 0.0073; // the mid-plane of a one-cell-thick 2-D mesh

class FixedCloud final : public CloudAccess
{
public:
    sphCase::SphCloudData data;
    const sphCase::SphCloudData& cloud() override { return data; }
};

// A water layer of depth H on x in [0, 0.6] (lattice (i + 1/2) dp), at rest but for a uniform
// velocity U0, with the hydrostatic pressure rho0 g (H - y), over 3 layers of wall particles
// below y = 0 that reach 3 dp beyond the water on either side.
FixedCloud waterLayer()
{
    FixedCloud c;
    auto add = [&](double x, double y, int type)
    {
        c.data.position.push_back({x, y, zMid});
        c.data.velocity.push_back(type == 0 ? std::array<double, 3>{0.3, -0.1, 0}
                                            : std::array<double, 3>{0, 0, 0});
        c.data.density.push_back(rho0);
        c.data.pressure.push_back(type == 0 ? rho0 * g * (H - y) : 0.0);
        c.data.mass.push_back(rho0 * dp * dp);
        c.data.phase.push_back(0);
        c.data.origId.push_back(std::int32_t(c.data.origId.size()));
        c.data.type.push_back(type);
        c.data.ghostOffset.push_back({0, 0, 0});
    };
    for (int i = -3; i < 63; ++i)
    {
        for (int j = -3; j < 20; ++j)
        {
            const double x = (i + 0.5) * dp, y = (j + 0.5) * dp;
            if (j < 0)
            {
                add(x, y, 1);
            }
            else if (i >= 0 && i < 60)
            {
                add(x, y, 0);
            }
        }
    }
    return c;
}

fs::path sphCaseDir(const std::string& name)
{
    const fs::path d =
        fs::temp_directory_path() / ("scourSphProbes_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(d);
    writeText(d / "system" / "sphDict",
              header("sphDict") + "dimension 2;\nplane xy;\ndp 0.01;\nkernel WendlandC2;\n"
                                  "coefh 1.5;\n");
    writeText(d / "constant" / "sphProperties",
              header("sphProperties") + "phases (water);\nwater { type liquid; rho0 1000; }\n");
    writeText(d / "constant" / "g",
              "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; "
              "object g; }\ndimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    return d;
}

} // namespace

TEST(SphProbes, RestingLayerExactFieldsAndDepthThroughControlDict)
{
    const fs::path d = sphCaseDir("layer");
    // Probes: in the bulk (0.3 0.1) halfway between lattice rows and columns, where the particle
    // distribution within 2h is symmetric; near the floor (0.3 0.02); in the air (0.3 0.3).
    const Dictionary cd = Dictionary::parse(
        "functions { levels { type sphProbes; writeControl timeStep; writeInterval 2;\n"
        "fields (p U rho alpha.water);\n"
        "probeLocations ((0.3 0.1 0.0073) (0.3 0.02 0.0073) (0.3 0.3 0.0073));\n"
        "heightLocations ((0.3 0.1 0.0073) (0.205 0.3 0)); } }",
        (d / "system" / "controlDict").string());
    FunctionObjectList list(cd, RunContext{d, "0", 0.0, 8});
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].type(), "sphProbes");
    FixedCloud c = waterLayer();
    std::ostringstream log;
    for (int i = 1; i <= 4; ++i)
    {
        StepInfo s;
        s.time = 0.001 * i;
        s.deltaT = 0.001;
        s.timeIndex = i;
        s.timeName = std::to_string(s.time);
        list.afterStep(s, c, log);
    }
    const auto& probes = dynamic_cast<const SphProbes&>(list[0]);

    // Shepard interpolation reproduces a constant exactly and a linear field exactly where the
    // weights are symmetric: U and rho to round-off everywhere a particle is in reach, p in the
    // bulk to 1e-9 relative.
    const auto& v = probes.lastValues();
    ASSERT_EQ(v.size(), 4u);
    EXPECT_NEAR(v[0][0], rho0 * g * (H - 0.1), 1e-9 * rho0 * g * H);
    EXPECT_NEAR(v[1][0], 0.3, 1e-12);
    EXPECT_NEAR(v[1][1], -0.1, 1e-12);
    EXPECT_NEAR(v[2][0], rho0, 1e-9);
    EXPECT_NEAR(v[3][0], 1.0, 1e-12); // the bulk is all water (alpha clipped at 1)
    // Near the floor the kernel reaches below y = 0 only into wall particles: U and rho still
    // exact; p is the Shepard mean over an asymmetric support (more weight above), so between
    // the hydrostatic values at y = 0.02 +- 2h.
    EXPECT_NEAR(v[1][3], 0.3, 1e-12);
    EXPECT_GT(v[0][1], rho0 * g * (H - 0.02 - 0.03));
    EXPECT_LT(v[0][1], rho0 * g * (H - 0.02 + 0.03));
    EXPECT_NEAR(v[3][1], 1.0, 0.02); // the walls fill the support: a wetted wall stays wet
    // In the air: no particle within 2h: no value.
    EXPECT_TRUE(std::isnan(v[0][2]));
    EXPECT_EQ(v[3][2], 0.0);

    // Water level: the depth of the layer.  alpha falls from 1 to 0 across the surface over 2h,
    // antisymmetrically about it for a half-space, so its integral is H to the lattice's
    // discreteness; the bed is where the wall particles fill half the support, y = 0 likewise.
    // Both within dp / 20 (measured: under dp / 100).  The second location is above the water
    // (y = 0.3) and off the mid-plane (z = 0): the normal coordinate does not matter in 2-D.
    const auto& h = probes.lastHeights();
    ASSERT_EQ(h.size(), 2u);
    for (const InterfaceHeight& x : h)
    {
        EXPECT_NEAR(x.hB, H, dp / 20);
        EXPECT_NEAR(x.position[1], H, dp / 20);
    }
    EXPECT_NEAR(h[0].hL, h[0].hB - 0.1, dp / 20);
    EXPECT_NEAR(h[1].hL, h[1].hB - 0.3, dp / 20);
    EXPECT_DOUBLE_EQ(h[0].position[0], 0.3);

    // The files: rows at steps 2 and 4 (writeInterval 2), in OpenFOAM's layouts, read back.
    const fs::path out = d / "postProcessing" / "levels" / "0";
    const TimeSeries p = readProbesFile(out / "p");
    ASSERT_EQ(p.times.size(), 2u);
    EXPECT_DOUBLE_EQ(p.times[1], 0.004);
    ASSERT_EQ(p.locations.size(), 3u);
    EXPECT_NEAR(p.values[0][1], v[0][0], 1e-7 * v[0][0]); // writePrecision 8
    EXPECT_TRUE(std::isnan(p.values[2][1]));              // -1e+300 in the file
    EXPECT_NE(readText(out / "p").find("-1e+300"), std::string::npos);
    EXPECT_NEAR(readProbesFile(out / "U", 0).values[0][0], 0.3, 1e-12);
    const TimeSeries hf = readInterfaceHeightFile(out / "height.dat");
    ASSERT_EQ(hf.times.size(), 2u);
    EXPECT_NEAR(hf.values[0][1], h[0].hB, 1e-7);
    EXPECT_NEAR(hf.values[3][1], h[1].hL, 1e-7);
    EXPECT_TRUE(fs::exists(out / "position.dat"));
    EXPECT_NE(log.str().find("sphProbes levels write:"), std::string::npos);
    fs::remove_all(d);
}

TEST(SphProbes, ErrorsNameFileLineAndKeyword)
{
    const fs::path d = sphCaseDir("errors");
    const std::string file = (d / "system" / "controlDict").string();
    const RunContext context{d, "0", 0.0, 6};
    try
    {
        FunctionObjectList(Dictionary::parse("functions\n{\n    w\n    {\n        type sphProbes;\n"
                                             "        fields (p T);\n"
                                             "        probeLocations ((0 0 0));\n    }\n}\n",
                                             file),
                           context);
        FAIL() << "an unknown field was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "fields");
        EXPECT_EQ(e.line(), 6);
        EXPECT_EQ(e.file(), file);
        EXPECT_NE(e.message().find("alpha.water"), std::string::npos) << e.what();
    }
    try
    {
        FunctionObjectList(Dictionary::parse("functions { w { type sphProbes; } }", file), context);
        FAIL() << "no location was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "probeLocations");
    }
    // The run-time table lists it with the other types.
    try
    {
        FunctionObjectTable::create("w", Dictionary::parse("type probes;", file), context);
        FAIL() << "an unknown type was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_NE(e.message().find("sphProbes"), std::string::npos) << e.what();
    }
    fs::remove_all(d);
}
