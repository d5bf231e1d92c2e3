// Unit tests of the caseIO writers: exact text and byte layouts against files written by
// OpenFOAM v1912 itself (foamFormatConvert, interFoam), the API's refusals of inconsistent
// clouds, and the atomicity of time directories.
#include "FoamTestCase.H"

#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "output/FoamListWriter.H"
#include "output/LagrangianCloud.H"
#include "output/TimeDirectoryWriter.H"
#include "output/UniformTimeWriter.H"
#include "output/VolFieldWriter.H"
#include "streams/FileContents.H"
#include "time/TimeList.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sys/wait.h>

using namespace scour;
using namespace scour::test;

namespace
{
// The part of a file from its "FoamFile" line on (the banner is a comment that differs between
// builds: Debian's v1912 leaves "Version:" blank).
std::string fromFoamFile(const std::string& text)
{
    return text.substr(text.find("FoamFile"));
}

std::string raw(const void* data, std::size_t n)
{
    return std::string(static_cast<const char*>(data), n);
}

std::vector<std::string> dirEntries(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
    {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}
} // namespace

TEST(FoamFileHeader, BinaryHeaderIsWhatFoamFormatConvertWrites)
{
    // foamFormatConvert v1912 with writeFormat binary, field "alpha" at time 0.5.
    const std::string openfoam = "FoamFile\n"
                                 "{\n"
                                 "    version     2.0;\n"
                                 "    format      binary;\n"
                                 "    class       volScalarField;\n"
                                 "    arch        \"LSB;label=32;scalar=64\";\n"
                                 "    location    \"0.5\";\n"
                                 "    object      alpha;\n"
                                 "}\n"
                                 "// * * * * * * * * * * * * * * * * * * *"
                                 " * * * * * * * * * * * * * * * * * * //\n\n";
    const std::string ours = foamFileHeader("volScalarField", "0.5", "alpha", StreamFormat::binary);
    EXPECT_EQ(fromFoamFile(ours), openfoam);
    EXPECT_EQ(ours.rfind("/*----", 0), 0u);   // starts with the banner
    EXPECT_EQ(foamBanner().size(), 7u * 80u); // 7 lines of 79 columns
}

TEST(FoamFileHeader, AsciiHeaderHasNoArch)
{
    const std::string h =
        foamFileHeader("scalarField", "1/lagrangian/sph", "rho", StreamFormat::ascii);
    EXPECT_NE(h.find("    format      ascii;\n"), std::string::npos);
    EXPECT_EQ(h.find("arch"), std::string::npos);
    EXPECT_NE(h.find("    location    \"1/lagrangian/sph\";\n"), std::string::npos);
}

TEST(UniformTime, TextIsWhatInterFoamWrites)
{
    // interFoam v1912 (damBreak, adjustableRunTime 0.01) wrote this 0.01/uniform/time.
    const std::string openfoam = "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                                 "    class       dictionary;\n    location    \"0.01/uniform\";\n"
                                 "    object      time;\n}\n"
                                 "// * * * * * * * * * * * * * * * * * * *"
                                 " * * * * * * * * * * * * * * * * * * //\n\n"
                                 "value           0.0100000000000000002;\n\n"
                                 "name            \"0.01\";\n\n"
                                 "index           6;\n\n"
                                 "deltaT          0.00182292;\n\n"
                                 "deltaT0         0.00182292;\n\n\n"
                                 "// *********************************************************"
                                 "**************** //\n";
    UniformTime t;
    t.value = "0.0100000000000000002";
    t.name = "0.01";
    t.index = 6;
    t.deltaT = 0.0018229166666666667;
    t.deltaT0 = 0.0018229166666666667;
    EXPECT_EQ(fromFoamFile(uniformTimeText(t, "0.01/uniform", 6)), openfoam);
}

TEST(FoamListWriter, AsciiScalarsPrintLikeAnOstream)
{
    std::string s;
    appendScalar(s, 0.1 + 0.2, 6);
    EXPECT_EQ(s, "0.3");
    s.clear();
    appendScalar(s, 1e-7, 6);
    EXPECT_EQ(s, "1e-07");
    s.clear();
    appendScalar(s, 123456789.0, 6);
    EXPECT_EQ(s, "1.23457e+08");
    s.clear();
    appendScalar(s, 0.1 + 0.2, 17);
    EXPECT_EQ(s, "0.30000000000000004");
}

TEST(FoamListWriter, BinaryListsAreCountThenRawBytes)
{
    // The layout foamFormatConvert v1912 writes: "N\n(" + raw little-endian data + ")".
    const double values[3] = {1000, 1001.5, 999.8};
    std::string s;
    WriteOptions binary;
    binary.format = StreamFormat::binary;
    appendScalarList(s, values, 3, 1, binary, "rho");
    EXPECT_EQ(s, "3\n(" + raw(values, sizeof(values)) + ")");

    const std::int32_t labels[2] = {7, -1};
    s.clear();
    appendLabelList(s, labels, 2, StreamFormat::binary);
    EXPECT_EQ(s, "2\n(" + raw(labels, sizeof(labels)) + ")");

    s.clear();
    appendScalarList(s, values, 1, 3, WriteOptions{}, "U");
    EXPECT_EQ(s, "1\n(\n(1000 1001.5 999.8)\n)");
}

TEST(FoamListWriter, RefusesNonFiniteValuesAndBadPrecision)
{
    const double values[2] = {1, std::nan("")};
    std::string s;
    EXPECT_THROW(appendScalarList(s, values, 2, 1, WriteOptions{}, "rho"), FatalError);
    WriteOptions bad;
    bad.precision = 0;
    EXPECT_THROW(appendScalarList(s, values, 1, 1, bad, "rho"), FatalError);
}

TEST(LagrangianCloud, RefusesInconsistentData)
{
    const std::vector<std::array<double, 3>> x{{0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}};
    EXPECT_THROW(LagrangianCloud("sph", x, {0}), FatalError);      // 2 positions, 1 cell
    EXPECT_THROW(LagrangianCloud("sph", x, {0, -2}), FatalError);  // invalid cell label
    EXPECT_THROW(LagrangianCloud("s p h", x, {0, 1}), FatalError); // not a word
    EXPECT_THROW(LagrangianCloud("sph", {{0, std::nan(""), 0}}, {0}), FatalError);

    LagrangianCloud cloud("sph", x, {0, -1});
    EXPECT_THROW(cloud.addScalarField("rho", {1000.0}), FatalError); // 1 value, 2 particles
    try
    {
        cloud.addVectorField("U", {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
        FAIL() << "a 3-value field on a 2-particle cloud was accepted";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(e.message().find("3 values for 2 particles"), std::string::npos) << e.what();
    }
    EXPECT_THROW(cloud.addLabelField("positions", {0, 0}), FatalError);
    EXPECT_THROW(cloud.addScalarField("rho", {1.0, std::numeric_limits<double>::infinity()}),
                 FatalError);
    cloud.addScalarField("rho", {1000.0, 1001.0});
    EXPECT_THROW(cloud.addScalarField("rho", {1000.0, 1001.0}), FatalError); // duplicate
    EXPECT_EQ(cloud.fields().size(), 1u);
}

TEST(LagrangianCloud, RefusesToWriteWithoutFields)
{
    const fs::path caseDir = freshDir("cloudNoField");
    LagrangianCloud cloud("sph", {{0.5, 0.5, 0.5}}, {0});
    {
        TimeDirectoryWriter dir(caseDir, "1");
        EXPECT_THROW(cloud.write(dir, WriteOptions{}), FatalError);
    }
    EXPECT_EQ(dirEntries(caseDir), std::vector<std::string>{}); // nothing left behind
    fs::remove_all(caseDir);
}

TEST(LagrangianCloud, WritesTheVerifiedFileSet)
{
    // The file set of openfoam-interop.md section 3 (verified with foamToVTK v1912).
    const fs::path caseDir = freshDir("cloudFiles");
    LagrangianCloud cloud("sph", {{0.05, 0.05, 0.05}, {0.55, 0.25, 0.05}, {0.95, 0.95, 0.05}},
                          {0, 25, -1});
    cloud.addScalarField("rho", {1000, 1001.5, 999.8});
    cloud.addVectorField("U", {{0.1, 0, 0}, {0, -0.2, 0}, {0.3, 0.3, 0}});
    cloud.addLabelField("phase", {0, 1, 2});
    cloud.addSphericalTensorField("iso", {1, 2, 3});
    TimeDirectoryWriter dir(caseDir, "0.5");
    cloud.write(dir, WriteOptions{});
    dir.commit();

    const std::string props =
        fromFoamFile(readText(caseDir / "0.5/uniform/lagrangian/sph/cloudProperties"));
    EXPECT_NE(props.find("location    \"0.5/uniform/lagrangian/sph\";"), std::string::npos);
    EXPECT_NE(props.find("\ngeometry        positions;\n"), std::string::npos);
    EXPECT_NE(props.find("\nprocessor0\n{\n    particleCount   3;\n}\n"), std::string::npos);

    const std::string positions = readText(caseDir / "0.5/lagrangian/sph/positions");
    EXPECT_NE(positions.find("class       Cloud<passiveParticle>;"), std::string::npos);
    EXPECT_NE(positions.find("\n3\n(\n(0.05 0.05 0.05) 0\n(0.55 0.25 0.05) 25\n"
                             "(0.95 0.95 0.05) -1\n)\n"),
              std::string::npos);
    EXPECT_NE(readText(caseDir / "0.5/lagrangian/sph/rho").find("\n3\n(\n1000\n1001.5\n999.8\n)\n"),
              std::string::npos);
    EXPECT_NE(readText(caseDir / "0.5/lagrangian/sph/phase").find("class       labelField;"),
              std::string::npos);
    EXPECT_NE(readText(caseDir / "0.5/lagrangian/sph/iso").find("\n3\n(\n(1)\n(2)\n(3)\n)\n"),
              std::string::npos);
    fs::remove_all(caseDir);
}

TEST(LagrangianCloud, BinaryPositionsHaveFoamFormatConvertLayout)
{
    // foamFormatConvert v1912: "N\n(\n", then per particle '(' 3 float64, int32 ')' '\n', ")\n".
    const fs::path caseDir = freshDir("cloudBinary");
    const std::array<double, 3> x0{0.05, 0.05, 0.05}, x1{0.55, 0.25, 0.05};
    const std::int32_t c0 = 0, c1 = 6;
    LagrangianCloud cloud("sph", {x0, x1}, {c0, c1});
    cloud.addLabelField("phase", {4, 5});
    WriteOptions binary;
    binary.format = StreamFormat::binary;
    TimeDirectoryWriter dir(caseDir, "2");
    cloud.write(dir, binary);
    dir.commit();
    const std::string positions = readText(caseDir / "2/lagrangian/sph/positions");
    EXPECT_NE(positions.find("    arch        \"LSB;label=32;scalar=64\";\n"), std::string::npos);
    const std::string body = "\n2\n(\n(" + raw(x0.data(), 24) + raw(&c0, 4) + ")\n(" +
                             raw(x1.data(), 24) + raw(&c1, 4) + ")\n)\n";
    EXPECT_NE(positions.find(body), std::string::npos);
    const std::int32_t phase[2] = {4, 5};
    EXPECT_NE(readText(caseDir / "2/lagrangian/sph/phase").find("\n\n2\n(" + raw(phase, 8) + ")\n"),
              std::string::npos);
    fs::remove_all(caseDir);
}

TEST(VolFieldWriter, BoundaryFieldHasAnEntryOpenFOAMAcceptsPerPatch)
{
    const std::vector<PatchInfo> patches{
        {"walls", "wall"}, {"top", "patch"}, {"frontAndBack", "empty"}, {"axis", "symmetryPlane"}};
    VolFieldOptions options;
    options.dimensions = {0, 1, -1, 0, 0, 0, 0};
    const double u[6] = {1, 2, 3, 4, 5, 6.5};
    const std::string zg = volFieldText("U", "1", 3, patches, u, 2, false, options);
    EXPECT_NE(zg.find("class       volVectorField;"), std::string::npos);
    EXPECT_NE(zg.find("dimensions      [0 1 -1 0 0 0 0];"), std::string::npos);
    EXPECT_NE(zg.find("internalField   nonuniform List<vector> \n2\n(\n(1 2 3)\n(4 5 6.5)\n);\n"),
              std::string::npos);
    EXPECT_NE(zg.find("    walls\n    {\n        type            zeroGradient;\n    }\n"),
              std::string::npos);
    EXPECT_NE(zg.find("    frontAndBack\n    {\n        type            empty;\n    }\n"),
              std::string::npos);
    EXPECT_NE(zg.find("    axis\n    {\n        type            symmetryPlane;\n    }\n"),
              std::string::npos);

    options.genericPatchField = GenericPatchField::calculated;
    const std::string calc = volFieldText("U", "1", 3, patches, u, 2, false, options);
    EXPECT_NE(calc.find("    top\n    {\n        type            calculated;\n"
                        "        value           uniform (0 0 0);\n    }\n"),
              std::string::npos);
    EXPECT_NE(calc.find("    frontAndBack\n    {\n        type            empty;\n"),
              std::string::npos);

    EXPECT_THROW(
        volFieldText("U", "1", 3, {{"procBoundary0to1", "processor"}}, u, 2, false, options),
        FatalError);
    EXPECT_THROW(volFieldText("U", "1", 3, {{"a", "wall"}, {"a", "wall"}}, u, 2, false, options),
                 FatalError);
    options.nCells = 3; // 2 values on a 3-cell mesh
    EXPECT_THROW(volFieldText("U", "1", 3, patches, u, 2, false, options), FatalError);
    options.nCells = 2;
    EXPECT_NO_THROW(volFieldText("U", "1", 3, patches, u, 2, false, options));
}

TEST(VolFieldWriter, BinaryInternalFieldHasFoamFormatConvertLayout)
{
    // foamFormatConvert v1912: "internalField   nonuniform List<scalar> \n16\n(" raw ");"
    VolFieldOptions options;
    options.write.format = StreamFormat::binary;
    const double a[3] = {1, 2, 3};
    const std::string text =
        volFieldText("alpha", "0.5", 1, {{"fb", "empty"}}, a, 3, false, options);
    EXPECT_NE(text.find("internalField   nonuniform List<scalar> \n3\n(" + raw(a, 24) + ");\n"),
              std::string::npos);
    EXPECT_NE(text.find("dimensions      [0 0 0 0 0 0 0];"), std::string::npos);
    const std::string uniform =
        volFieldText("alpha", "0.5", 1, {}, a + 2, 1, true, VolFieldOptions{});
    EXPECT_NE(uniform.find("internalField   uniform 3;\n"), std::string::npos);
}

TEST(TimeDirectoryWriter, CommitMakesTheDirectoryAppearWhole)
{
    const fs::path caseDir = freshDir("tdwCommit");
    {
        TimeDirectoryWriter dir(caseDir, "0.25");
        dir.writeFile("alpha", "first");
        dir.writeFile("lagrangian/sph/rho", "second", true);
        EXPECT_FALSE(fs::exists(caseDir / "0.25")); // invisible until committed
        EXPECT_EQ(dirEntries(caseDir), std::vector<std::string>{".0.25.writing"});
        dir.commit();
    }
    EXPECT_EQ(dirEntries(caseDir), std::vector<std::string>{"0.25"});
    EXPECT_EQ(readText(caseDir / "0.25/alpha"), "first");
    EXPECT_EQ(readFileContents(caseDir / "0.25/lagrangian/sph/rho").bytes, "second");
    fs::remove_all(caseDir);
}

TEST(TimeDirectoryWriter, CommitReplacesAnExistingTimeWholly)
{
    const fs::path caseDir = freshDir("tdwReplace");
    writeText(caseDir / "1/old", "old");
    writeText(caseDir / "1/alpha", "old alpha");
    TimeDirectoryWriter dir(caseDir, "1");
    dir.writeFile("alpha", "new alpha");
    dir.commit();
    EXPECT_EQ(dirEntries(caseDir), std::vector<std::string>{"1"}); // no hidden leftovers
    EXPECT_EQ(dirEntries(caseDir / "1"), std::vector<std::string>{"alpha"});
    EXPECT_EQ(readText(caseDir / "1/alpha"), "new alpha");
    fs::remove_all(caseDir);
}

TEST(TimeDirectoryWriter, FailureMidWayLeavesTheExistingTimeIntact)
{
    const fs::path caseDir = freshDir("tdwFail");
    writeText(caseDir / "1/alpha", "old alpha");
    writeText(caseDir / "1/lagrangian/sph/positions", "old positions");
    try
    {
        TimeDirectoryWriter dir(caseDir, "1");
        dir.writeFile("alpha", "new alpha");
        dir.writeFile("lagrangian", "a file where a directory is needed");
        // Blocked: "lagrangian" is a file, so the cloud's directory cannot be created.
        dir.writeFile("lagrangian/sph/positions", "new positions");
        FAIL() << "writing below a file succeeded";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(e.message().find("lagrangian"), std::string::npos) << e.what();
    }
    EXPECT_EQ(dirEntries(caseDir), std::vector<std::string>{"1"});
    EXPECT_EQ(readText(caseDir / "1/alpha"), "old alpha");
    EXPECT_EQ(readText(caseDir / "1/lagrangian/sph/positions"), "old positions");
    fs::remove_all(caseDir);
}

TEST(TimeDirectoryWriter, BlockedTargetFailsWithoutPartialDirectory)
{
    const fs::path caseDir = freshDir("tdwBlocked");
    writeText(caseDir / "2", "a file named like the time"); // the target cannot be a directory
    {
        TimeDirectoryWriter dir(caseDir, "2");
        dir.writeFile("alpha", "x");
        EXPECT_THROW(dir.commit(), FatalError);
    }
    EXPECT_EQ(dirEntries(caseDir), std::vector<std::string>{"2"});
    EXPECT_EQ(readText(caseDir / "2"), "a file named like the time");
    EXPECT_THROW(TimeDirectoryWriter(caseDir / "missing", "3"), FatalError);
    EXPECT_THROW(TimeDirectoryWriter(caseDir, "a/b"), FatalError);
    fs::remove_all(caseDir);
}

TEST(TimeDirectoryWriter, CrashBeforeCommitLeavesNoTimeDirectory)
{
    const fs::path caseDir = freshDir("tdwCrash");
    writeText(caseDir / "3/alpha", "old alpha");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
        // The child dies abruptly half-way, without destructors (as a crash would).
        auto* dir = new TimeDirectoryWriter(caseDir, "3");
        dir->writeFile("alpha", "new alpha");
        dir->writeFile("U", "new U");
        _exit(0);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    // The old time is intact, the half-written one is only a hidden staging directory, which is
    // not a time for OpenFOAM's findTimes nor for listTimes.
    EXPECT_EQ(readText(caseDir / "3/alpha"), "old alpha");
    EXPECT_FALSE(fs::exists(caseDir / "3/U"));
    EXPECT_TRUE(fs::exists(caseDir / ".3.writing/U"));
    const auto times = listTimes(caseDir);
    ASSERT_EQ(times.size(), 1u);
    EXPECT_EQ(times[0].name, "3");
    {
        // Writing the time again clears the stale staging directory.
        TimeDirectoryWriter dir(caseDir, "3");
        dir.writeFile("alpha", "newer alpha");
        EXPECT_FALSE(fs::exists(caseDir / ".3.writing/U"));
        dir.commit();
    }
    EXPECT_EQ(dirEntries(caseDir), std::vector<std::string>{"3"});
    EXPECT_EQ(readText(caseDir / "3/alpha"), "newer alpha");
    fs::remove_all(caseDir);
}
