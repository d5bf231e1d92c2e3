// sphCompare and the postProcessing file layouts: OpenFOAM's probes and interfaceHeight files
// written byte for byte as OpenFOAM writes them and read back, volFieldValue tables and CSV
// measurements read, the time alignment and the RMS / max differences against analytical
// values, and the utility end to end (differences.dat, a PNG drawn by Debian's matplotlib).

#include "../preProcessing/CaseFiles.H"
#include "PostProcessingFiles.H"
#include "SeriesComparison.H"
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <unistd.h>

using namespace scour;
using namespace scour::functionObjects;
using namespace scour::testing;
namespace fs = std::filesystem;

namespace
{

// The scratch folders of this process, removed when it exits.
struct ScratchRoot
{
    fs::path dir = fs::temp_directory_path() / ("scourCompare_" + std::to_string(getpid()));
    ~ScratchRoot() { fs::remove_all(dir); }
};

fs::path scratch(const std::string& name)
{
    static ScratchRoot root;
    const fs::path d = root.dir / name;
    fs::remove_all(d);
    fs::create_directories(d / "system");
    return d;
}

} // namespace

TEST(PostProcessingFiles, ProbesLayoutOfOpenFOAMv1912)
{
    // The header and rows of interop.md section 4 (interFoam v1912, writePrecision 6): columns
    // 13 wide, "# Not Found" after a probe outside the mesh, -1e+300 as its value.
    const fs::path d = scratch("probes");
    {
        ProbesFileWriter w(d / "alpha", {{0.1, 0.02, 0.0073}, {0.9, 0.9, 0.0073}}, {true, false},
                           6);
        w.writeScalars(0.5, {1, probeMissingValue});
        w.writeScalars(0.55, {0.318151, probeMissingValue});
    }
    EXPECT_EQ(readText(d / "alpha"), "# Probe 0 (0.1 0.02 0.0073)\n"
                                     "# Probe 1 (0.9 0.9 0.0073)  # Not Found\n"
                                     "#       Probe             0             1\n"
                                     "#        Time\n"
                                     "          0.5             1       -1e+300\n"
                                     "         0.55      0.318151       -1e+300\n");
    const TimeSeries s = readProbesFile(d / "alpha");
    ASSERT_EQ(s.times.size(), 2u);
    ASSERT_EQ(s.locations.size(), 2u);
    EXPECT_DOUBLE_EQ(s.locations[1][1], 0.9);
    EXPECT_DOUBLE_EQ(s.values[0][1], 0.318151);
    EXPECT_TRUE(std::isnan(s.values[1][0])); // -1e+300 is "no value"

    // Vectors: "(x y z)" right-justified in the column; components and magnitude read back.
    {
        ProbesFileWriter w(d / "U", {{0, 0, 0}}, {true}, 6);
        w.writeVectors(1, {{0.00952174, -0.0041999, 0}});
        w.writeVectors(2, {{3, 4, 0}});
    }
    EXPECT_NE(readText(d / "U").find("            1 (0.00952174 -0.0041999 0)\n"),
              std::string::npos)
        << readText(d / "U");
    EXPECT_DOUBLE_EQ(readProbesFile(d / "U", 1).values[0][0], -0.0041999);
    EXPECT_DOUBLE_EQ(readProbesFile(d / "U").values[0][1], 5.0);
}

TEST(PostProcessingFiles, InterfaceHeightLayoutAndRoundTrip)
{
    // OpenFOAM's writeFile with writePrecision 6: "# " + name left-justified in 12 + ": ",
    // values left-justified in 15 columns, the time name then a TAB (interfaceHeight.C).
    const fs::path d = scratch("height");
    const std::vector<Point> loc{{0.1, 0.3, 0.0073}, {0.2, 0.01, 0.0073}};
    const Point gHat{0, -1, 0};
    {
        InterfaceHeightWriter w(d, loc, 6);
        w.write("0.05", {makeInterfaceHeight(0.279936, 0.3, loc[0], gHat),
                         makeInterfaceHeight(0.0125, 0.01, loc[1], gHat)});
    }
    const std::string h = readText(d / "height.dat");
    EXPECT_EQ(h.substr(0, h.find("# Location    ")),
              "# Location 0  : (0.1 0.3 0.0073)\n"
              "# Location 1  : (0.2 0.01 0.0073)\n"
              "# hB          : Interface height above the boundary\n"
              "# hL          : Interface height above the location\n");
    EXPECT_NE(h.find("\n# Time        hB             hL             hB             hL"
                     "             \n"),
              std::string::npos)
        << h;
    EXPECT_NE(h.find("\n0.05\t0.279936       -0.020064      0.0125         0.0025         \n"),
              std::string::npos)
        << h;
    const std::string p = readText(d / "position.dat");
    EXPECT_NE(p.find("# p           : Interface position\n"), std::string::npos);
    // The interface position is location - gHat hL: (0.1, 0.3 - 0.020064, 0.0073).
    EXPECT_NE(p.find("0.05\t(0.1            0.279936       0.0073        ) "), std::string::npos)
        << p;

    const TimeSeries s = readInterfaceHeightFile(d / "height.dat");
    ASSERT_EQ(s.locations.size(), 2u);
    ASSERT_EQ(s.columns.size(), 4u);
    EXPECT_EQ(s.columns[2], "hB 1");
    EXPECT_DOUBLE_EQ(s.values[0][0], 0.279936);
    EXPECT_DOUBLE_EQ(s.values[1][0], -0.020064);
    EXPECT_DOUBLE_EQ(s.values[3][0], 0.0025);
}

TEST(PostProcessingFiles, VolFieldValueTableAndCsv)
{
    const fs::path d = scratch("tables");
    // volFieldValue of interFoam v1912 (interop.md section 4).
    writeText(d / "volFieldValue.dat", "# Region      : all region0\n"
                                       "# Cells       : 2268\n"
                                       "# Volume      : 4.962599e-03\n"
                                       "# Time        \tvolIntegrate(alpha.water)\n"
                                       "0.00119048    \t6.460986e-04\n"
                                       "0.00238095    \t6.460985e-04\n");
    const TimeSeries t = readTimeTable(d / "volFieldValue.dat");
    ASSERT_EQ(t.columns.size(), 1u);
    EXPECT_EQ(t.columns[0], "volIntegrate(alpha.water)");
    EXPECT_DOUBLE_EQ(t.times[1], 0.00238095);
    EXPECT_DOUBLE_EQ(t.values[0][1], 6.460985e-04);

    writeText(d / "gauges.csv", "# gauge data, mm\n\"t\";\"H1\";\"H2\"\n0;290;\n0.1;250;45\n");
    const CsvTable c = readCsvFile(d / "gauges.csv");
    ASSERT_EQ(c.header.size(), 3u);
    EXPECT_EQ(c.header[2], "H2");
    ASSERT_EQ(c.rows.size(), 2u);
    EXPECT_TRUE(std::isnan(c.rows[0][2])); // an empty cell is missing
    EXPECT_DOUBLE_EQ(c.rows[1][2], 45);

    // A malformed row names the file and its line.
    writeText(d / "bad.csv", "t,H\n0,1\n0.1,x\n");
    try
    {
        readCsvFile(d / "bad.csv");
        FAIL() << "a non-number was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.file(), (d / "bad.csv").string());
    }
}

TEST(SeriesComparison, AlignmentRmsAndMaxAgainstAnalyticalValues)
{
    using namespace scour::compare;
    // Reference y = t at t = 0, 0.1, ..., 1.  A series y = t + 0.01 sampled at other times
    // (0.05, 0.15, ...): linear interpolation of a linear function is exact, so every aligned
    // difference is 0.01; reference times outside the series' range (0, 1) are left out.
    Curve ref, s;
    for (int k = 0; k <= 10; ++k)
    {
        ref.x.push_back(0.1 * k);
        ref.y.push_back(0.1 * k);
    }
    for (int k = 0; k < 10; ++k)
    {
        s.x.push_back(0.05 + 0.1 * k);
        s.y.push_back(0.05 + 0.1 * k + 0.01);
    }
    const Difference d = difference(s, ref);
    EXPECT_EQ(d.samples, 9u); // 0.1 .. 0.9
    EXPECT_NEAR(d.rms, 0.01, 1e-12);
    EXPECT_NEAR(d.max, 0.01, 1e-12);

    // y = 2t against y = t: the difference is t at the reference times, rms = sqrt(mean t^2)
    // over t = 0.1 .. 0.5 (timeRange) = sqrt(0.11) / 10, max 0.5 at t = 0.5.
    Curve s2{ref.x, {}};
    for (double x : ref.x)
    {
        s2.y.push_back(2 * x);
    }
    const Difference d2 = difference(s2, ref, 0.1, 0.5);
    EXPECT_EQ(d2.samples, 5u);
    EXPECT_NEAR(d2.rms, std::sqrt((0.01 + 0.04 + 0.09 + 0.16 + 0.25) / 5), 1e-12);
    EXPECT_NEAR(d2.max, 0.5, 1e-12);
    EXPECT_NEAR(d2.xMax, 0.5, 1e-12);

    // A missing value (NaN) removes the reference times on either side of it.
    s2.y[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(difference(s2, ref, 0.1, 0.5).samples, 4u); // t = 0.3 has no value
    EXPECT_TRUE(std::isnan(interpolate(s2, 0.25)));
    EXPECT_NEAR(interpolate(s2, 0.45), 0.9, 1e-12);
}

TEST(SeriesComparison, DictionaryErrorsNameFileLineAndKeyword)
{
    const fs::path d = scratch("dictErrors");
    writeText(d / "a.csv", "t,h\n0,1\n1,2\n");
    writeText(d / "system" / "sphCompare", header("sphCompare") +
                                               "series\n{\n"
                                               "    a { file \"a.csv\"; }\n"
                                               "    b { file \"missing.csv\"; }\n"
                                               "}\n");
    try
    {
        compare::readComparison(d / "system" / "sphCompare", d);
        FAIL() << "a missing file was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "file");
        EXPECT_EQ(e.line(), 5);
        EXPECT_NE(e.message().find("missing.csv"), std::string::npos) << e.what();
    }
    writeText(d / "system" / "sphCompare", header("sphCompare") +
                                               "series\n{\n"
                                               "    a { file \"a.csv\"; }\n"
                                               "    b { file \"a.csv\"; columns (H7); }\n"
                                               "}\n");
    try
    {
        compare::readComparison(d / "system" / "sphCompare", d);
        FAIL() << "an unknown column was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "columns");
        EXPECT_EQ(e.line(), 5);
        EXPECT_NE(e.message().find("(h)"), std::string::npos) << e.what(); // lists the valid ones
    }
}

TEST(SphCompare, UtilityWritesDifferencesAndPng)
{
    // Two interfaceHeight files (an "SPH" and an "Eulerian" series) and CSV data in mm: the
    // table holds the analytical differences, the PNG is a real PNG drawn by matplotlib.
    const fs::path d = scratch("utility");
    const std::vector<Point> loc{{0.1, 0.1, 0}, {0.2, 0.1, 0}};
    const Point gHat{0, -1, 0};
    {
        InterfaceHeightWriter e(d / "euler", loc, 6);
        InterfaceHeightWriter s(d / "sph", loc, 6);
        for (int k = 0; k <= 20; ++k)
        {
            const double t = 0.02 * k;
            e.write(std::to_string(t), {makeInterfaceHeight(0.3 - 0.5 * t, 0.1, loc[0], gHat),
                                        makeInterfaceHeight(0.2 * t, 0.1, loc[1], gHat)});
            if (k % 2 == 0) // the SPH series at every other time, 5 mm higher at probe 1
            {
                s.write(std::to_string(t),
                        {makeInterfaceHeight(0.3 - 0.5 * t, 0.1, loc[0], gHat),
                         makeInterfaceHeight(0.2 * t + 0.005, 0.1, loc[1], gHat)});
            }
        }
    }
    writeText(d / "gauges.csv", "# t [s], H1 and H2 [mm]\nt,H1,H2\n0.1,252,22\n0.3,148,60\n");
    writeText(d / "system" / "sphCompare",
              header("sphCompare") +
                  "series\n{\n"
                  "    euler { file \"euler/height.dat\"; label \"interFoam\"; }\n"
                  "    sph { file \"sph/height.dat\"; }\n"
                  "    data { file \"gauges.csv\"; xColumn t; columns (H1 H2); "
                  "scale 0.001; }\n"
                  "}\nreference euler;\n"
                  "probeNames (\"x = 0.1 m\" \"x = 0.2 m\");\n"
                  "ylabel \"hB [m]\";\n");
    const std::string cmd =
        "'" SCOUR_SPHCOMPARE "' -case '" + d.string() + "' > '" + (d / "log").string() + "' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readText(d / "log");
    // Rows: group probe series reference samples rms max at
    std::istringstream in(readText(d / "postProcessing" / "sphCompare" / "differences.dat"));
    std::string line;
    std::map<std::string, std::vector<std::string>> rows;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream ls(line);
        std::vector<std::string> f;
        std::string x;
        while (std::getline(ls, x, '\t'))
        {
            f.push_back(x);
        }
        ASSERT_EQ(f.size(), 8u) << line;
        rows[f[1] + " " + f[2]] = f;
    }
    ASSERT_EQ(rows.size(), 4u);
    // Probe 0: SPH equal to the reference (linear in t, interpolated exactly) at its 21 times.
    EXPECT_EQ(rows["0 sph"][4], "21");
    EXPECT_LT(std::stod(rows["0 sph"][5]), 1e-6); // the files' 6 digits
    // Probe 1: 5 mm everywhere.
    EXPECT_NEAR(std::stod(rows["1 sph"][5]), 0.005, 1e-6);
    EXPECT_NEAR(std::stod(rows["1 sph"][6]), 0.005, 1e-6);
    // Data: at the reference times between 0.1 and 0.3 (11 of them), interpolated in the data:
    // probe 0 data = 0.252 - 0.52 (t - 0.1) against 0.3 - 0.5 t: difference 0.004 - 0.02 t,
    // +-0.002 at both ends; probe 1: 0.022 + 0.19 (t - 0.1) against 0.2 t: 0.003 - 0.01 t,
    // largest (0.002) at t = 0.1.  (The tolerances: the 6 digits of the files.)
    EXPECT_EQ(rows["0 data"][4], "11");
    EXPECT_NEAR(std::stod(rows["0 data"][6]), 0.002, 1e-6);
    EXPECT_NEAR(std::stod(rows["1 data"][6]), 0.002, 1e-6);
    EXPECT_NEAR(std::stod(rows["1 data"][7]), 0.1, 1e-9);

    const std::string png = readText(d / "postProcessing" / "sphCompare" / "sphCompare.png");
    ASSERT_GT(png.size(), 10000u); // two panels with curves, not an empty canvas
    EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(SeriesComparison, ProfilesFromRawSetsAndCsv)
{
    // Bed profiles z(x): an Eulerian raw set (x z, OpenFOAM's " \t" separator) sampled every
    // 0.1 m, an SPH one every 0.05 m offset by 2 mm, and measured points in mm; a profile group
    // is compared along x at the reference's abscissae, as series are in time.
    const fs::path d = scratch("profiles");
    std::string euler, sph;
    for (int k = 0; k <= 10; ++k)
    {
        euler += std::to_string(0.1 * k) + " \t" + std::to_string(0.05 + 0.01 * k) + "\n";
    }
    for (int k = 0; k <= 20; ++k)
    {
        sph += std::to_string(0.05 * k) + " \t" + std::to_string(0.052 + 0.005 * k) + "\n";
    }
    writeText(d / "euler" / "bed.xy", euler);
    writeText(d / "sph" / "bed.xy", sph);
    writeText(d / "bed.csv", "x [m],z [mm]\n0.25,75\n0.75,125\n");
    writeText(d / "system" / "sphCompare", header("sphCompare") +
                                               "profiles\n{\n    bed\n    {\n"
                                               "        reference euler;\n"
                                               "        euler { file \"euler/bed.xy\"; }\n"
                                               "        sph { file \"sph/bed.xy\"; }\n"
                                               "        data { file \"bed.csv\"; scale 0.001; }\n"
                                               "    }\n}\nplots no;\n");
    const compare::Comparison c = compare::readComparison(d / "system" / "sphCompare", d);
    ASSERT_EQ(c.profiles.size(), 1u);
    EXPECT_FALSE(c.plots);
    const std::vector<compare::TableRow> rows = compare::differences(c);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].group, "bed");
    EXPECT_EQ(rows[0].source, "sph");
    EXPECT_EQ(rows[0].d.samples, 11u);
    EXPECT_NEAR(rows[0].d.rms, 0.002, 1e-9);
    // The data lie on the Eulerian line z = 0.05 + 0.1 x at x = 0.3 .. 0.7 (the reference's
    // abscissae inside the data's range): no difference.
    EXPECT_EQ(rows[1].d.samples, 5u);
    EXPECT_NEAR(rows[1].d.max, 0.0, 1e-9);
}
