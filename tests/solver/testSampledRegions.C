// The regions function objects declare (SampledRegion.H, issue 8): what sphProbes declares, how
// FunctionObjectList unites the regions of the functions due at a step, and the contract that a
// function gives the same results from any cloud holding at least the particles of its region:
// sphProbes on a cloud cut to its boxes against the whole cloud, bit for bit.

#include "../preProcessing/CaseFiles.H"
#include "FunctionObject.H"
#include "SampledRegion.H"
#include "SphProbes.H"
#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <unistd.h>

using namespace scour;
using namespace scour::functionObjects;
using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

constexpr double dp = 0.01, coefh = 1.5, support = 2 * coefh * dp;
constexpr double inf = std::numeric_limits<double>::infinity();

// A cloud that records the regions it was restricted to.
class RecordingCloud final : public CloudAccess
{
public:
    sphCase::SphCloudData data;
    std::vector<SampledRegion> regions;
    const sphCase::SphCloudData& cloud() override { return data; }
    void restrictTo(const SampledRegion& region) override { regions.push_back(region); }
};

fs::path caseDir(const std::string& name, int dimension, const std::string& g)
{
    const fs::path d = fs::temp_directory_path() /
                       ("scourSampledRegions_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(d);
    writeText(d / "system" / "sphDict", header("sphDict") + "dimension " +
                                            std::to_string(dimension) + ";\n" +
                                            (dimension == 2 ? "plane xy;\n" : "") +
                                            "dp 0.01;\nkernel WendlandC2;\ncoefh 1.5;\n");
    writeText(d / "constant" / "sphProperties",
              header("sphProperties") + "phases (water);\nwater { type liquid; rho0 1000; }\n");
    writeText(d / "constant" / "g",
              "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; "
              "object g; }\ndimensions [0 1 -2 0 0 0 0];\nvalue " +
                  g + ";\n");
    return d;
}

StepInfo step(int i)
{
    StepInfo s;
    s.time = 0.001 * i;
    s.deltaT = 0.001;
    s.timeIndex = i;
    s.timeName = std::to_string(s.time);
    return s;
}

void expectBox(const RegionBox& b, const std::array<double, 3>& lo, const std::array<double, 3>& hi)
{
    for (std::size_t a = 0; a < 3; ++a)
    {
        // The bounds are x -+ 2h computed in double: to 1 ulp of the coordinates (1e-15); an
        // unbounded side is exactly infinite.
        for (const auto& [got, want] : {std::pair{b.min[a], lo[a]}, std::pair{b.max[a], hi[a]}})
        {
            if (std::isinf(want))
            {
                EXPECT_EQ(got, want) << "axis " << a;
            }
            else
            {
                EXPECT_NEAR(got, want, 1e-15) << "axis " << a;
            }
        }
    }
}

bool inside(const SampledRegion& r, const std::array<double, 3>& x)
{
    for (const RegionBox& b : r.boxes())
    {
        bool in = true;
        for (std::size_t a = 0; a < 3; ++a)
        {
            in = in && x[a] >= b.min[a] && x[a] <= b.max[a];
        }
        if (in)
        {
            return true;
        }
    }
    return false;
}

// A 3-D water layer 0.1 deep on [0, 0.3] x [0, 0.2] over 3 layers of wall particles, the lattice
// jittered by up to 0.15 dp (deterministically) so that the sums at a point depend on their
// order, with a velocity and density varying in space.
sphCase::SphCloudData jitteredLayer()
{
    sphCase::SphCloudData c;
    int k = 0;
    for (int i = -3; i < 33; ++i)
    {
        for (int j = -3; j < 23; ++j)
        {
            for (int l = -3; l < 10; ++l)
            {
                const bool wall = l < 0 || i < 0 || i >= 30 || j < 0 || j >= 20;
                if (wall && l >= 0)
                {
                    continue; // an open tank: the floor only
                }
                ++k;
                const double jx = 0.15 * dp * std::sin(1.3 * k), jy = 0.15 * dp * std::sin(2.1 * k),
                             jz = 0.15 * dp * std::sin(0.7 * k);
                const double x = (i + 0.5) * dp + (wall ? 0 : jx),
                             y = (j + 0.5) * dp + (wall ? 0 : jy),
                             z = (l + 0.5) * dp + (wall ? 0 : jz);
                c.position.push_back({x, y, z});
                c.velocity.push_back({std::sin(7 * x), std::cos(5 * y), z * x});
                c.density.push_back(1000 + 10 * std::sin(11 * x + 3 * z));
                c.pressure.push_back(9810 * (0.1 - z));
                c.mass.push_back(1000 * dp * dp * dp);
                c.phase.push_back(0);
                c.origId.push_back(k);
                c.type.push_back(wall ? 1 : 0);
                c.ghostOffset.push_back({0, 0, 0});
            }
        }
    }
    return c;
}

// The particles of "c" inside the region's boxes, in their order.
sphCase::SphCloudData cut(const sphCase::SphCloudData& c, const SampledRegion& r)
{
    sphCase::SphCloudData out;
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        if (inside(r, c.position[i]))
        {
            out.position.push_back(c.position[i]);
            out.velocity.push_back(c.velocity[i]);
            out.density.push_back(c.density[i]);
            out.pressure.push_back(c.pressure[i]);
            out.mass.push_back(c.mass[i]);
            out.phase.push_back(c.phase[i]);
            out.origId.push_back(c.origId[i]);
            out.type.push_back(c.type[i]);
            out.ghostOffset.push_back(c.ghostOffset[i]);
        }
    }
    return out;
}

} // namespace

TEST(SampledRegions, SphProbesDeclaresProbeBoxesAndColumnsAndTheListUnitesTheDueOnes)
{
    const fs::path d = caseDir("declared", 3, "(0 0 -9.81)");
    const Dictionary cd = Dictionary::parse(
        "functions {\n"
        "  gauges { type sphProbes; writeControl timeStep; writeInterval 1; fields (p);\n"
        "           probeLocations ((0.1 0.05 0.02)); heightLocations ((0.2 0.1 0.5)); }\n"
        "  minMax { type sphFieldMinMax; writeControl timeStep; writeInterval 2; }\n"
        "  all { type sphProbes; writeControl timeStep; writeInterval 3; regionDownload no;\n"
        "        probeLocations ((0.1 0.05 0.02)); }\n"
        "}",
        (d / "system" / "controlDict").string());
    FunctionObjectList list(cd, RunContext{d, "0", 0.0, 8});
    ASSERT_EQ(list.size(), 3u);
    // gauges: the probe's box +-2h; the water level's column +-2h across, unbounded along g.
    const SampledRegion r = list[0].region();
    ASSERT_FALSE(r.isEverything());
    ASSERT_EQ(r.boxes().size(), 2u);
    expectBox(r.boxes()[0], {0.1 - support, 0.05 - support, 0.02 - support},
              {0.1 + support, 0.05 + support, 0.02 + support});
    expectBox(r.boxes()[1], {0.2 - support, 0.1 - support, -inf},
              {0.2 + support, 0.1 + support, inf});
    EXPECT_TRUE(list[1].region().isEverything()); // declares nothing
    EXPECT_TRUE(list[2].region().isEverything()); // regionDownload no

    // Step 1: gauges alone (its boxes); step 2: with minMax (everything); step 3: with all
    // (everything); step 5: gauges alone again.  A step with none due restricts nothing.
    RecordingCloud c;
    c.data = jitteredLayer();
    std::ostringstream log;
    EXPECT_EQ(list.afterStep(step(1), c, log), 1u);
    EXPECT_EQ(list.afterStep(step(2), c, log), 2u);
    EXPECT_EQ(list.afterStep(step(3), c, log), 2u);
    EXPECT_EQ(list.afterStep(step(5), c, log), 1u);
    ASSERT_EQ(c.regions.size(), 4u);
    EXPECT_EQ(c.regions[0].boxes().size(), 2u);
    EXPECT_TRUE(c.regions[1].isEverything());
    EXPECT_TRUE(c.regions[2].isEverything());
    EXPECT_EQ(c.regions[3].boxes().size(), 2u);
    fs::remove_all(d);
}

TEST(SampledRegions, TwoDimensionalBoxesSpanTheNormalAndAnObliqueLineReadsEverything)
{
    // 2-D in x-y: the sampler ignores z, so do the boxes.
    const fs::path d2 = caseDir("plane", 2, "(0 -9.81 0)");
    const Dictionary cd =
        Dictionary::parse("functions { w { type sphProbes; probeLocations ((0.3 0.1 0.0073)); } }",
                          (d2 / "system" / "controlDict").string());
    const FunctionObjectList list(cd, RunContext{d2, "0", 0.0, 8});
    const SampledRegion r = list[0].region();
    ASSERT_EQ(r.boxes().size(), 2u); // the probe and the line under it (heightLocations default)
    expectBox(r.boxes()[0], {0.3 - support, 0.1 - support, -inf},
              {0.3 + support, 0.1 + support, inf});
    expectBox(r.boxes()[1], {0.3 - support, -inf, -inf}, {0.3 + support, inf, inf});
    fs::remove_all(d2);

    // A water level along a direction off the axes crosses the domain obliquely: everything.
    const fs::path d3 = caseDir("oblique", 3, "(0 0 -9.81)");
    const Dictionary oblique = Dictionary::parse(
        "functions { w { type sphProbes; probeLocations ((0.1 0.1 0.1)); direction (1 0 -1); } }",
        (d3 / "system" / "controlDict").string());
    EXPECT_TRUE(
        FunctionObjectList(oblique, RunContext{d3, "0", 0.0, 8})[0].region().isEverything());
    fs::remove_all(d3);
}

TEST(SampledRegions, SphProbesOnTheCloudCutToItsRegionIsBitwiseTheWholeCloud)
{
    // Probes in the water, at the layer's (wall-less) edge, near the floor and in the air; water
    // levels under them.  The cut keeps only the particles inside the boxes (a region download
    // keeps whole cells around them: more, never less).
    const fs::path d = caseDir("cut", 3, "(0 0 -9.81)");
    const Dictionary fd = Dictionary::parse(
        "type sphProbes; fields (p U rho alpha.water);\n"
        "probeLocations ((0.1 0.05 0.05) (0.297 0.1 0.03) (0.2 0.15 0.004) (0.1 0.1 0.3));",
        (d / "system" / "controlDict").string());
    SphProbes probes("w", fd, RunContext{d, "0", 0.0, 8});
    const sphCase::SphCloudData whole = jitteredLayer();
    const sphCase::SphCloudData part = cut(whole, probes.region());
    // The region is a small part of the layer (4 columns 4h = 6 dp wide of 30 x 20 dp).
    ASSERT_GT(part.size(), 0u);
    EXPECT_LT(part.size(), whole.size() / 4);
    std::ostringstream log;
    probes.sample(0.001, "0.001", whole, log);
    const std::vector<std::vector<double>> values = probes.lastValues();
    const std::vector<InterfaceHeight> heights = probes.lastHeights();
    probes.sample(0.002, "0.002", part, log);
    ASSERT_EQ(probes.lastValues().size(), values.size());
    for (std::size_t f = 0; f < values.size(); ++f)
    {
        ASSERT_EQ(probes.lastValues()[f].size(), values[f].size());
        for (std::size_t i = 0; i < values[f].size(); ++i)
        {
            // Bit for bit (NaN, no value, in the air, compares by its bits too).
            EXPECT_EQ(std::isnan(values[f][i]), std::isnan(probes.lastValues()[f][i]));
            if (!std::isnan(values[f][i]))
            {
                EXPECT_EQ(values[f][i], probes.lastValues()[f][i]) << "field " << f << " " << i;
            }
        }
    }
    ASSERT_EQ(probes.lastHeights().size(), heights.size());
    for (std::size_t i = 0; i < heights.size(); ++i)
    {
        EXPECT_EQ(heights[i].hB, probes.lastHeights()[i].hB) << i;
        EXPECT_EQ(heights[i].hL, probes.lastHeights()[i].hL) << i;
    }
    // The water levels are those of the layer, 0.1 deep, to the lattice's jitter (dp / 5).
    EXPECT_NEAR(heights[0].hB, 0.1, dp / 5);
    fs::remove_all(d);
}
