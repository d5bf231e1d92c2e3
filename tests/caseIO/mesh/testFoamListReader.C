// FoamListReader on hand-written list files: every list form of
// ../shared/docs/openfoam-interop.md sections 3 and 5, ascii and binary, and the errors.
#include "errors/FatalError.H"
#include "streams/FileContents.H"
#include "streams/FoamListReader.H"

#include "MeshTestTools.H"

#include <gtest/gtest.h>

#include <cstring>

using namespace scour;
using scour::test::appendRaw;
using scour::test::foamHeader;

namespace
{

// The FatalIOError thrown by "body", or a failed test when none is thrown.
template <class Body> FatalIOError ioErrorOf(Body&& body)
{
    try
    {
        body();
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    ADD_FAILURE() << "no FatalIOError thrown";
    return FatalIOError("none", "", 0);
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

TEST(FoamListReader, HeaderEntries)
{
    FoamListReader r(foamHeader("ascii", "labelList", "owner",
                                "    note \"nPoints:8  nCells:1  nFaces:6  nInternalFaces:0\";\n") +
                         "0()\n",
                     "owner");
    EXPECT_EQ(r.header().format, "ascii");
    EXPECT_EQ(r.header().className, "labelList");
    EXPECT_EQ(r.header().object, "owner");
    EXPECT_EQ(r.header().location, "constant/polyMesh");
    EXPECT_EQ(r.header().note, "nPoints:8  nCells:1  nFaces:6  nInternalFaces:0");
    EXPECT_TRUE(r.readLabelList().empty());
    EXPECT_TRUE(r.atEnd());
    // The one-line header form, and a headerless file.
    FoamListReader oneLine("FoamFile { version 2.0; format ascii; class scalarField; object p; }"
                           "3(1 2.5 -3e-2)",
                           "p");
    EXPECT_EQ(oneLine.header().className, "scalarField");
    EXPECT_EQ(oneLine.readScalarList(), (std::vector<double>{1, 2.5, -3e-2}));
    FoamListReader none("2(4 5)", "bare");
    EXPECT_EQ(none.readLabelList(), (std::vector<FoamLabel>{4, 5}));
}

TEST(FoamListReader, AsciiListForms)
{
    const std::string body = "// a comment\n4\n(\n0\n1 /* inline */ 2\n-3\n)\n" // count, lines
                             "3(7 8 9)\n"                                       // inline
                             "( 10 11 )\n"                                      // no count
                             "5{42}\n"                                          // uniform
                             "0()\n";                                           // empty
    FoamListReader r(foamHeader("ascii", "labelList", "l") + body, "l");
    EXPECT_EQ(r.readLabelList(), (std::vector<FoamLabel>{0, 1, 2, -3}));
    EXPECT_EQ(r.readLabelList(), (std::vector<FoamLabel>{7, 8, 9}));
    EXPECT_EQ(r.readLabelList(), (std::vector<FoamLabel>{10, 11}));
    EXPECT_EQ(r.readLabelList(), (std::vector<FoamLabel>(5, 42)));
    EXPECT_TRUE(r.readLabelList().empty());
    EXPECT_TRUE(r.atEnd());

    FoamListReader v(foamHeader("ascii", "vectorField", "U") +
                         "2((0.1 0 0) (0 -0.2 1e3))\n4{(1 2 3)}\n(\n(+1 2 3)\n)",
                     "U");
    const std::vector<FoamVector> a = v.readVectorList();
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0], (FoamVector{0.1, 0, 0}));
    EXPECT_EQ(a[1], (FoamVector{0, -0.2, 1000}));
    EXPECT_EQ(v.readVectorList(), (std::vector<FoamVector>(4, FoamVector{1, 2, 3})));
    EXPECT_EQ(v.readVectorList(), (std::vector<FoamVector>{FoamVector{1, 2, 3}}));

    FoamListReader s(foamHeader("ascii", "scalarField", "rho") + "100{998.2}", "rho");
    EXPECT_EQ(s.readScalarList(), std::vector<double>(100, 998.2));
}

TEST(FoamListReader, ScalarsAreCorrectlyRounded)
{
    // from_chars is correctly rounded: the shortest round-trip text of a double reads back the
    // same double, bit for bit (what a binary file written from the ascii one holds).
    std::vector<double> values = {0.01269565217, 1.0 / 3.0, 6.02214076e23, -2.2250738585072014e-308,
                                  0.1 + 0.2};
    std::string text = std::to_string(values.size()) + "(";
    char buffer[64];
    for (double x : values)
    {
        std::snprintf(buffer, sizeof buffer, " %.17g", x);
        text += buffer;
    }
    FoamListReader r(text + ")", "s");
    EXPECT_EQ(r.readScalarList(), values);
}

TEST(FoamListReader, FaceListAsciiAndCompactBinary)
{
    FoamListReader ascii(foamHeader("ascii", "faceList", "faces") +
                             "3\n(\n4(1 25 241 217)\n3(0 1 2)\n(5 6 7 8 9)\n)\n",
                         "faces");
    const CompactFaceList a = ascii.readFaceList();
    EXPECT_EQ(a.size(), 3u);
    EXPECT_EQ(a.offsets, (std::vector<FoamLabel>{0, 4, 7, 12}));
    EXPECT_EQ(a.labels, (std::vector<FoamLabel>{1, 25, 241, 217, 0, 1, 2, 5, 6, 7, 8, 9}));

    // Binary faceCompactList: offsets list then labels list, raw int32 (foamFormatConvert's form).
    std::string bin = foamHeader("binary", "faceCompactList", "faces") + "4\n(";
    for (FoamLabel o : a.offsets)
    {
        appendRaw(bin, o);
    }
    bin += ")\n12\n(";
    for (FoamLabel l : a.labels)
    {
        appendRaw(bin, l);
    }
    bin += ")\n";
    FoamListReader binary(bin, "faces");
    const CompactFaceList b = binary.readFaceList();
    EXPECT_EQ(b.offsets, a.offsets);
    EXPECT_EQ(b.labels, a.labels);

    // A binary faceList (non-compact): each face `N(` raw labels `)`.
    std::string nonCompact = foamHeader("binary", "faceList", "faces") + "2\n(";
    nonCompact += "3(";
    for (FoamLabel l : {0, 1, 2})
    {
        appendRaw(nonCompact, l);
    }
    nonCompact += ")\n4(";
    for (FoamLabel l : {3, 4, 5, 6})
    {
        appendRaw(nonCompact, l);
    }
    nonCompact += ")\n)";
    FoamListReader nc(nonCompact, "faces");
    const CompactFaceList c = nc.readFaceList();
    EXPECT_EQ(c.offsets, (std::vector<FoamLabel>{0, 3, 7}));
    EXPECT_EQ(c.labels, (std::vector<FoamLabel>{0, 1, 2, 3, 4, 5, 6}));
}

TEST(FoamListReader, BinaryLists)
{
    std::string s = foamHeader("binary", "vectorField", "points") + "2\n(";
    for (double x : {0.0, 0.5, -1.25, 1e-300, 3.0, 7.0})
    {
        appendRaw(s, x);
    }
    s += ")\n3{";
    for (double x : {9.0, 8.0, 7.0})
    {
        appendRaw(s, x);
    }
    s += "}\n0()\n";
    FoamListReader r(s, "points");
    EXPECT_TRUE(r.header().binary());
    EXPECT_EQ(r.header().arch, "LSB;label=32;scalar=64");
    const std::vector<FoamVector> v = r.readVectorList();
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0], (FoamVector{0.0, 0.5, -1.25}));
    EXPECT_EQ(v[1], (FoamVector{1e-300, 3.0, 7.0}));
    EXPECT_EQ(r.readVectorList(), (std::vector<FoamVector>(3, FoamVector{9, 8, 7})));
    EXPECT_TRUE(r.readVectorList().empty());
    EXPECT_TRUE(r.atEnd());
}

TEST(FoamListReader, CloudPositionsAsciiAndBinary)
{
    // The ascii form of section 3, with and without the leading count.
    const std::string entries =
        "(\n(0.05 0.05 0.05) 0\n(0.55 0.25 0.05) 25\n(0.95 0.95 0.05) -1\n)";
    for (const std::string& body : {"3\n" + entries, entries})
    {
        FoamListReader r(foamHeader("ascii", "Cloud<passiveParticle>", "positions") + body,
                         "positions");
        const std::vector<CloudPosition> p = r.readCloudPositions();
        ASSERT_EQ(p.size(), 3u);
        EXPECT_EQ(p[1].position, (FoamVector{0.55, 0.25, 0.05}));
        EXPECT_EQ(p[1].cell, 25);
        EXPECT_EQ(p[2].cell, -1);
    }
    // Binary: `N\n(\n` then per particle `(` 3 float64 + int32 `)` and a newline.
    std::string bin = foamHeader("binary", "Cloud<passiveParticle>", "positions") + "2\n(\n";
    for (int i = 0; i < 2; ++i)
    {
        bin += "(";
        for (double x : {0.1 * i, 0.2, 0.3})
        {
            appendRaw(bin, x);
        }
        appendRaw(bin, static_cast<FoamLabel>(7 + i));
        bin += ")\n";
    }
    bin += ")\n";
    FoamListReader r(bin, "positions");
    const std::vector<CloudPosition> p = r.readCloudPositions();
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[1].position, (FoamVector{0.1, 0.2, 0.3}));
    EXPECT_EQ(p[0].cell, 7);
    EXPECT_EQ(p[1].cell, 8);
}

TEST(FoamListReader, FieldFileInternalField)
{
    const std::string text =
        foamHeader("ascii", "volVectorField", "C") +
        "dimensions      [0 1 0 0 0 0 0];\n\ninternalField   nonuniform List<vector> \n2\n(\n"
        "(0.00634783 0.00299994 0.0073)\n(0.0190435 0.00299993 0.0073)\n)\n;\n"
        "boundaryField\n{\n    leftWall { type calculated; value uniform (0 0 0); }\n}\n";
    FoamListReader r(text, "C");
    r.seekKeyword("internalField");
    EXPECT_EQ(r.readWord(), "nonuniform");
    EXPECT_EQ(r.readWord(), "List<vector>");
    const std::vector<FoamVector> c = r.readVectorList();
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[1], (FoamVector{0.0190435, 0.00299993, 0.0073}));
    r.expect(';');
    r.seekKeyword("boundaryField");
    EXPECT_EQ(r.peek(), '{');
    const FatalIOError e = ioErrorOf([&] { r.seekKeyword("missing"); });
    EXPECT_EQ(e.keyword(), "missing");
}

TEST(FoamListReader, GzippedFileIsTransparent)
{
    const auto dir = scour::test::freshDir("gzList");
    std::string text = foamHeader("ascii", "labelList", "owner") + "1000\n(\n";
    for (int i = 0; i < 1000; ++i)
    {
        text += std::to_string(i / 2) + "\n";
    }
    text += ")\n";
    writeFileAtomically(dir / "owner", text, true);
    FoamListReader r(dir / "owner");
    EXPECT_EQ(r.fileName(), (dir / "owner.gz").string());
    const std::vector<FoamLabel> l = r.readLabelList();
    ASSERT_EQ(l.size(), 1000u);
    EXPECT_EQ(l[999], 499);
    std::filesystem::remove_all(dir);
}

TEST(FoamListReader, UnsupportedArchIsAnError)
{
    for (const std::string arch :
         {"LSB;label=64;scalar=64", "LSB;label=32;scalar=32", "MSB;label=32;scalar=64"})
    {
        const std::string text = "FoamFile { version 2.0; format binary; class labelList; arch \"" +
                                 arch + "\"; object owner; }\n0()";
        const FatalIOError e = ioErrorOf([&] { FoamListReader r(text, "owner"); });
        EXPECT_EQ(e.keyword(), "arch");
        EXPECT_EQ(e.file(), "owner");
        EXPECT_TRUE(contains(e.message(), arch)) << e.what();
        EXPECT_TRUE(contains(e.message(), "LSB;label=32;scalar=64")) << e.what();
    }
    const FatalIOError e =
        ioErrorOf([&] { FoamListReader r("FoamFile { format ebcdic; }\n0()", "f"); });
    EXPECT_EQ(e.keyword(), "format");
}

TEST(FoamListReader, TruncatedBinaryListNamesSizes)
{
    const std::string header = foamHeader("binary", "vectorField", "points");
    std::string s = header + "4746\n(";
    for (int i = 0; i < 100; ++i)
    {
        appendRaw(s, 1.0 * i);
    }
    // "4746" is on the line after the header's last newline.
    const int countLine = 1 + static_cast<int>(std::count(header.begin(), header.end(), '\n'));
    const FatalIOError e = ioErrorOf(
        [&]
        {
            FoamListReader r(s, "constant/polyMesh/points");
            r.readVectorList();
        });
    EXPECT_EQ(e.file(), "constant/polyMesh/points");
    EXPECT_TRUE(contains(e.message(), "truncated binary list: expected 4746 entries of 24 bytes"))
        << e.what();
    EXPECT_EQ(e.line(), countLine);
    // Complete data but no closing ')': a wrong count or arch.
    std::string t = foamHeader("binary", "labelList", "owner") + "2\n(";
    for (FoamLabel l : {1, 2, 3})
    {
        appendRaw(t, l);
    }
    t += ")";
    const FatalIOError f = ioErrorOf(
        [&]
        {
            FoamListReader r(t, "owner");
            r.readLabelList();
        });
    EXPECT_TRUE(contains(f.message(), "does not end with ')'")) << f.what();
    // A huge count in a tiny file is a truncation error, not an allocation.
    const FatalIOError g = ioErrorOf(
        [&]
        {
            FoamListReader r(foamHeader("binary", "labelList", "owner") + "2000000000\n(abc)",
                             "owner");
            r.readLabelList();
        });
    EXPECT_TRUE(
        contains(g.message(), "truncated binary list: expected 2000000000 entries of 4 bytes"))
        << g.what();
}

TEST(FoamListReader, MalformedAsciiNamesFileAndLine)
{
    const std::string header = foamHeader("ascii", "labelList", "owner");
    const int h = static_cast<int>(std::count(header.begin(), header.end(), '\n'));
    struct Case
    {
        std::string body;
        int line; // of the error, counted from the end of the header
        std::string says;
    };
    const std::vector<Case> cases = {
        {"4\n(\n0\n1\nx\n2\n)\n", 5, "expected a label, found \"x\""},
        {"4\n(\n0\n1\n2.5\n2\n)\n", 5, "expected a label, found \"2.5\""},
        {"4\n(\n0\n1\n", 1, "truncated list: expected 4 label entries, the file ends after 2"},
        {"3\n(\n0\n1\n)\n", 5, "ends after 2"},
        {"3 [0 1 2]", 1, "expected '(' or '{' after the size"},
        {"2(0 1", 1, "expected ')'"},
        {"( 0 1 2", 1, "truncated label list: no closing ')'"},
        {"2(0 99999999999)", 1, "does not fit a 32-bit label"},
        {"2(0 1) /* open", 1, "unterminated /* comment"},
        {"word", 1, "expected a label list, found \"word\""},
    };
    for (const Case& c : cases)
    {
        const FatalIOError e = ioErrorOf(
            [&]
            {
                FoamListReader r(header + c.body, "constant/polyMesh/owner");
                r.readLabelList();
                r.atEnd();
            });
        EXPECT_EQ(e.file(), "constant/polyMesh/owner") << c.body;
        EXPECT_EQ(e.line(), h + c.line) << c.body << " -> " << e.what();
        EXPECT_TRUE(contains(e.message(), c.says)) << c.body << " -> " << e.what();
        EXPECT_TRUE(contains(std::string(e.what()), "FOAM FATAL IO ERROR")) << e.what();
    }
    // Out-of-range labels name the entry.
    const FatalIOError e = ioErrorOf(
        [&]
        {
            FoamListReader r(header + "3\n(\n0\n7\n1\n)", "owner");
            r.readLabelList(0, 5);
        });
    EXPECT_EQ(e.line(), h + 4);
    EXPECT_TRUE(contains(e.message(), "label 7 of entry 1 is out of the range [0, 5]")) << e.what();
    // Malformed faces, vectors and positions.
    const auto faceError = [&](const std::string& body)
    {
        return ioErrorOf(
            [&]
            {
                FoamListReader r(foamHeader("ascii", "faceList", "faces") + body, "faces");
                r.readFaceList(10);
            });
    };
    EXPECT_TRUE(contains(faceError("2(4(0 1 2 3) 4(0 1 2))").message(), "ends after 3"));
    EXPECT_TRUE(contains(faceError("1(3(0 1 11))").message(), "point label 11 of face 0"));
    EXPECT_TRUE(contains(faceError("3(3(0 1 2)").message(), "truncated face list"));
    const FatalIOError v = ioErrorOf(
        [&]
        {
            FoamListReader r(foamHeader("ascii", "vectorField", "points") + "1((0 1))", "points");
            r.readVectorList();
        });
    EXPECT_TRUE(contains(v.message(), "expected a scalar, found \")\"")) << v.what();
}

TEST(FoamListReader, MissingFileIsAnIOError)
{
    const FatalIOError e = ioErrorOf([] { FoamListReader r("/nonexistent/polyMesh/points"); });
    EXPECT_EQ(e.file(), "/nonexistent/polyMesh/points");
}

TEST(FoamListReader, LimitEntriesBoundsUniformLists)
{
    // A uniform list is the one form whose memory is not bounded by the file's bytes.
    FoamListReader r("2000000000{1.5}", "p");
    r.limitEntries(1000);
    const FatalIOError e = ioErrorOf([&] { r.readScalarList(); });
    EXPECT_TRUE(
        contains(e.message(), "list of 2000000000 entries is longer than the limit of 1000"))
        << e.what();
    FoamListReader ok("1000{1.5}", "p");
    ok.limitEntries(1000);
    EXPECT_EQ(ok.readScalarList().size(), 1000u);
}

TEST(FoamListReader, ScalarUnderflowIsZeroOverflowAnError)
{
    FoamListReader r("3(1e-400 -2e-500 4.9e-324)", "s");
    const std::vector<double> v = r.readScalarList();
    EXPECT_EQ(v[0], 0.0);
    EXPECT_EQ(v[1], 0.0);
    EXPECT_GT(v[2], 0.0); // the smallest denormal is representable
    const FatalIOError e = ioErrorOf(
        [&]
        {
            FoamListReader big("1(1e400)", "s");
            big.readScalarList();
        });
    EXPECT_TRUE(contains(e.message(), "out of the range of a 64-bit scalar")) << e.what();
}
