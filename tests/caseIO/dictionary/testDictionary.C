// Dictionary reader and writer: grammar, directives, macros, typed look-ups, errors, writer.
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <gtest/gtest.h>
#include <zlib.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace scour;

namespace
{
fs::path freshDir(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("scourDict_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void writeText(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

// The FatalIOError thrown while parsing "text" (fails the test if none is thrown).
FatalIOError parseError(const std::string& text, const std::string& file = "/case/system/d")
{
    try
    {
        Dictionary::parse(text, file);
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return FatalIOError("none", "", 0);
}
} // namespace

TEST(Dictionary, PlainNestedDictionary)
{
    const Dictionary d = Dictionary::parse(R"(
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
// comment
application     interFoam; /* block
comment */
endTime 1.5;
writeInterval 20;
run yes;
sub { a 1; b (1 2 3); }
)",
                                           "/case/system/controlDict");
    EXPECT_EQ(d.get<std::string>("application"), "interFoam");
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 1.5);
    EXPECT_EQ(d.get<int>("writeInterval"), 20);
    EXPECT_TRUE(d.get<bool>("run"));
    EXPECT_EQ(d.subDict("sub").get<int>("a"), 1);
    EXPECT_EQ(d.subDict("sub").get<std::vector<int>>("b"), (std::vector<int>{1, 2, 3}));
    ASSERT_NE(d.header(), nullptr);
    EXPECT_EQ(d.header()->get<std::string>("object"), "controlDict");
    EXPECT_FALSE(d.found("FoamFile"));
    EXPECT_EQ(d.startLine(), 4);
    EXPECT_EQ(d.keys(),
              (std::vector<std::string>{"application", "endTime", "writeInterval", "run", "sub"}));
    EXPECT_EQ(d.getOrDefault<double>("missing", 2.5), 2.5);
    EXPECT_EQ(d.subDict("sub").name(), "/case/system/controlDict.sub");
    EXPECT_EQ(d.subDict("sub").startLine(), 9);
}

TEST(Dictionary, KeywordsWithParenthesesAndWordSequences)
{
    const Dictionary d = Dictionary::parse(R"(
divSchemes
{
    default none;
    div(rhoPhi,U)  Gauss linearUpwind grad(U);
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
)");
    const Dictionary& s = d.subDict("divSchemes");
    EXPECT_EQ(s.keys(), (std::vector<std::string>{"default", "div(rhoPhi,U)",
                                                  "div(((rho*nuEff)*dev2(T(grad(U)))))"}));
    const auto& t = s.tokens("div(rhoPhi,U)");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[2].text(), "grad(U)");
    EXPECT_EQ(t[2].line(), 5);
}

TEST(Dictionary, ListsAndFieldForms)
{
    const Dictionary d = Dictionary::parse(R"(
a 3(1 2 3);
b 4{0.5};
c (1.5 2.5);
e 0();
faces 2(4(1 25 241 217) 4(24 240 241 25));
dimensions [0 1 -2 0 0 0 0];
internalField uniform (0 0 0);
f nonuniform List<scalar> 3 (1 2 3);
v (1 -2 3e-3);
vs ((0 0 0) (1 1 1));
names (water air);
)");
    EXPECT_EQ(d.get<std::vector<int>>("a"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<double>>("b"), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
    EXPECT_EQ(d.get<std::vector<double>>("c"), (std::vector<double>{1.5, 2.5}));
    EXPECT_TRUE(d.get<std::vector<double>>("e").empty());
    EXPECT_EQ(d.get<std::vector<std::vector<int>>>("faces")[1],
              (std::vector<int>{24, 240, 241, 25}));
    EXPECT_EQ(d.tokens("dimensions").size(), 9u);
    EXPECT_EQ(d.tokens("f").size(), 8u);
    const Eigen::Vector3d v = d.get<Eigen::Vector3d>("v");
    EXPECT_EQ(v, Eigen::Vector3d(1, -2, 3e-3));
    EXPECT_EQ((d.get<std::vector<std::array<double, 3>>>("vs")[1]),
              (std::array<double, 3>{1, 1, 1}));
    EXPECT_EQ(d.get<std::vector<std::string>>("names"), (std::vector<std::string>{"water", "air"}));
}

TEST(Dictionary, TypedLookUpsAndSwitches)
{
    const Dictionary d = Dictionary::parse(R"(
a yes; b no; c on; d off; e true; f false; g y; h n; i none; j 1; k 0;
big 3000000000;
str "quoted string";
neg -4;
)");
    const char* trues[] = {"a", "c", "e", "g", "j"};
    const char* falses[] = {"b", "d", "f", "h", "i", "k"};
    for (const char* k : trues)
    {
        EXPECT_TRUE(d.get<bool>(k)) << k;
    }
    for (const char* k : falses)
    {
        EXPECT_FALSE(d.get<bool>(k)) << k;
    }
    EXPECT_EQ(d.get<long long>("big"), 3000000000LL);
    EXPECT_EQ(d.get<long>("neg"), -4);
    EXPECT_EQ(d.get<std::string>("str"), "quoted string");
    EXPECT_DOUBLE_EQ(d.get<double>("neg"), -4.0);
    // 3e9 does not fit a 32-bit int: a range error naming the keyword.
    try
    {
        d.get<int>("big");
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "big");
        EXPECT_EQ(e.line(), 3);
    }
}

TEST(Dictionary, WrongTypeNamesFileLineKeywordExpectedAndFound)
{
    const Dictionary d =
        Dictionary::parse("a 1;\n\nendTime abc;\nv (1 2);\nx 1 2;\n", "/case/system/controlDict");
    try
    {
        d.get<double>("endTime");
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), "/case/system/controlDict");
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.keyword(), "endTime");
        const std::string w = e.what();
        EXPECT_NE(w.find("expected scalar"), std::string::npos) << w;
        EXPECT_NE(w.find("found word 'abc'"), std::string::npos) << w;
    }
    EXPECT_THROW(d.get<Eigen::Vector3d>("v"), FatalIOError);
    EXPECT_THROW(d.get<int>("x"), FatalIOError); // excess tokens
    EXPECT_THROW(d.get<bool>("endTime"), FatalIOError);
    EXPECT_THROW(d.subDict("a"), FatalIOError);
}

TEST(Dictionary, MissingKeywordMessageIsOpenFOAMs)
{
    std::string text = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                       "    object controlDict;\n}\n";
    while (std::count(text.begin(), text.end(), '\n') < 16)
    {
        text += "\n";
    }
    text += "application interFoam;\nsub\n{\n    x 1;\n}\n";
    const Dictionary d = Dictionary::parse(text, "/full/path/system/controlDict");
    try
    {
        d.get<double>("endTime");
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_STREQ(e.what(), "--> FOAM FATAL IO ERROR: keyword endTime is undefined in "
                               "dictionary \"/full/path/system/controlDict\" at line 17");
        EXPECT_EQ(e.keyword(), "endTime");
    }
    try
    {
        d.subDict("sub").get<int>("y");
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_STREQ(e.what(), "--> FOAM FATAL IO ERROR: keyword y is undefined in dictionary "
                               "\"/full/path/system/controlDict.sub\" at line 19");
    }
}

TEST(Dictionary, GetCheckRejectsOutOfRange)
{
    const Dictionary d = Dictionary::parse("deltaT -0.1;\nn 5;\nfmt ascii;\n");
    EXPECT_EQ(d.getCheck<int>("n", between(1, 10), "in [1, 10]"), 5);
    EXPECT_EQ(d.getCheck<std::string>("fmt", oneOf({"ascii", "binary"}), "ascii or binary"),
              "ascii");
    try
    {
        d.getCheck<double>("deltaT", positive(), "> 0");
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 1);
        EXPECT_EQ(e.keyword(), "deltaT");
        EXPECT_NE(std::string(e.what()).find("expected > 0"), std::string::npos);
    }
    EXPECT_DOUBLE_EQ(d.getCheckOrDefault<double>("other", 2.0, positive(), "> 0"), 2.0);
}

TEST(Dictionary, CheckKeywordsSuggestsNearest)
{
    const Dictionary d = Dictionary::parse("endTime 1;\n\nendTme 2;\n", "/case/system/controlDict");
    try
    {
        d.checkKeywords({"startTime", "endTime", "deltaT", "writeInterval"});
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.keyword(), "endTme");
        EXPECT_NE(std::string(e.what()).find("unknown keyword 'endTme' in dictionary "
                                             "\"/case/system/controlDict\"; did you mean "
                                             "'endTime'?"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_NO_THROW(d.checkKeywords({"endTime", "endTme"}));
}

TEST(Dictionary, RegexKeysLastInsertedWins)
{
    const Dictionary d = Dictionary::parse(R"(
solvers
{
    ".*"            { solver a; }
    "alpha.water.*" { solver b; }
    "(U|k)Final"    { solver c; }
    "U.*"           { solver d; }
    p               { solver e; }
}
)");
    const Dictionary& s = d.subDict("solvers");
    EXPECT_EQ(s.subDict("alpha.water").get<std::string>("solver"), "b");
    EXPECT_EQ(s.subDict("UFinal").get<std::string>("solver"), "d"); // "U.*" is the later match
    EXPECT_EQ(s.subDict("kFinal").get<std::string>("solver"), "c");
    EXPECT_EQ(s.subDict("p").get<std::string>("solver"), "e"); // the literal key first
    // Quantifiers nested 3 deep are still keys (KeyPattern refuses 4, and counts of nested ones).
    const Dictionary nested = Dictionary::parse("\"(((U|k)*)*)+Final{1,2}\" 3;\n");
    EXPECT_EQ(nested.get<int>("UkUFinal"), 3);
    EXPECT_EQ(s.subDict("T").get<std::string>("solver"), "a");
    EXPECT_TRUE(s.findEntry("alpha.water.*")->isPattern());
    EXPECT_EQ(s.findEntry("T", false), nullptr);
}

// Found by fuzz_dictionary: with std::regex (backtracking) a nested quantifier took minutes on
// a 40-character look-up.  The POSIX matcher is polynomial: the whole look-up series must take
// well under a second (measured ~1 ms; 2 s leaves room for a loaded sanitizer build).
TEST(Dictionary, QuantifiedKeysOfRealCasesCompile)
{
    // The expansion bound refuses only what regcomp would blow up: keys as OpenFOAM cases
    // write them, and moderate counts, still compile and match.
    const Dictionary d = Dictionary::parse("\"(U|k|epsilon|omega)Final\" 1;\n\"p_rgh.*\" 2;\n"
                                           "\"a{2,5}b+[[:digit:]]?\" 3;\n\"(x+y+)+z\" 4;\n"
                                           "\"T(|_0)\" 5;\n\"(a|bc){2}d\" 6;\n");
    EXPECT_EQ(d.get<int>("kFinal"), 1);
    EXPECT_EQ(d.get<int>("p_rghFinal"), 2);
    EXPECT_EQ(d.get<int>("aaabb7"), 3);
    EXPECT_EQ(d.get<int>("xxyxyz"), 4);
    EXPECT_EQ(d.get<int>("T"), 5); // an empty branch, unquantified: a key (KeyPattern)
    EXPECT_EQ(d.get<int>("T_0"), 5);
    EXPECT_EQ(d.get<int>("abcd"), 6); // a count of a group that cannot match the empty string
}

TEST(Dictionary, NestedQuantifierKeysMatchInPolynomialTime)
{
    const Dictionary d =
        Dictionary::parse("\"((a*)*)*b\" 1;\n\"(a|aa|a*)*c\" 2;\n\"(?i)U.*\" 3;\n");
    const auto start = std::chrono::steady_clock::now();
    const std::string many(40, 'a');
    EXPECT_EQ(d.findEntry(many + "d"), nullptr);
    EXPECT_EQ(d.get<int>(many + "b"), 1);
    EXPECT_EQ(d.get<int>(many + "c"), 2);
    EXPECT_EQ(d.get<int>("uFinal"), 3); // (?i): case-insensitive, as OpenFOAM's regExp
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 2.0);
}

// A key is compiled as "^(" + key + ")$", and glibc reads a ')' without its '(' as closing that
// anchoring group ("x)|y" matched every keyword that starts with x): unbalanced parentheses,
// counted outside bracket expressions and escapes, are refused with the file, line and key.
TEST(Dictionary, UnbalancedParenthesesInRegexKeysAreRefused)
{
    const FatalIOError e = parseError("a 1;\n\"x)|y\" 2;\n", "/case/system/fvSchemes");
    EXPECT_EQ(e.file(), "/case/system/fvSchemes");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "x)|y");
    EXPECT_EQ(std::string(e.what()),
              "--> FOAM FATAL IO ERROR: invalid regular expression key \"x)|y\": unbalanced "
              "parentheses: a ')' without its '(' (write \\) or [)] for the character) in file "
              "\"/case/system/fvSchemes\" at line 2");
    struct Case
    {
        std::string key; // as written in the file, between the quotes
        const char* why; // a part of the message
    };
    const Case cases[] = {
        {"(a", "a '(' without its ')'"},
        {"((U|k)Final", "a '(' without its ')'"},
        {"a)(b", "a ')' without its '('"},
        {"[(]x)", "a ')' without its '('"},  // the '(' of the bracket expression is a character
        {"\\(x)", "a ')' without its '('"},  // so is an escaped one
        {"(?i)x)", "a ')' without its '('"}, // after the case-insensitive prefix
        {"[[:alpha:]])", "a ')' without its '('"}, // a class's ']' does not close the bracket
        // The fuzzer's finds with an unmatched ')' (MalformedInputGivesErrorAtTheRightLine's
        // table) are refused for it now; their balanced forms still by the bounds on the
        // expansion and the nesting.
        {"((a.)*){0,135}){0,15}", "unbalanced parentheses"},
        {"(((a.)*){0,135}){0,15}", "beyond 1000 nodes"},
        {"(((a.)*){0,2}){0,15}", "a count {n,m} of nested quantifiers"},
        {"(1)|1" + std::string(90, '+') + ")|uu{", "unbalanced parentheses"},
        {"(1)|1" + std::string(90, '+') + "|uu", "beyond 1000 nodes"},
    };
    for (const Case& c : cases)
    {
        SCOPED_TRACE(c.key);
        const FatalIOError f = parseError("a 1;\n\n\"" + c.key + "\" 1;\n");
        EXPECT_EQ(f.line(), 3);
        EXPECT_EQ(f.keyword(), c.key);
        EXPECT_NE(f.message().find(c.why), std::string::npos) << f.what();
    }
    // Balanced keys with the character ')' (or '(') in a bracket expression or escaped: accepted,
    // and they match the character, only there.
    const Dictionary d = Dictionary::parse("\"f[)](a|b)\" 1;\n\"g\\)(c|d)\\(\" 2;\n"
                                           "\"[]()]+\" 3;\n\"(?i)h[^)]\\)\" 4;\n");
    EXPECT_EQ(d.get<int>("f)a"), 1);
    EXPECT_EQ(d.get<int>("f)b"), 1);
    EXPECT_EQ(d.findEntry("fa"), nullptr);
    EXPECT_EQ(d.findEntry("f)"), nullptr);
    EXPECT_EQ(d.get<int>("g)c("), 2);
    EXPECT_EQ(d.get<int>("g)d("), 2);
    EXPECT_EQ(d.findEntry("g)c"), nullptr);
    EXPECT_EQ(d.findEntry("gc("), nullptr);
    EXPECT_EQ(d.get<int>("()"), 3);
    EXPECT_EQ(d.get<int>(")]("), 3);
    EXPECT_EQ(d.findEntry("(x)"), nullptr);
    EXPECT_EQ(d.get<int>("Hx)"), 4);
    EXPECT_EQ(d.findEntry("h))"), nullptr);
}

TEST(Dictionary, MacrosAndScopes)
{
    const Dictionary d = Dictionary::parse(R"(
endTime 10;
a 2;
sub { x 3; deep { y 4; } }
vector (1 $a 3);
m1 $a;
m2 $sub.x;
m3 ${sub.deep.y};
m4 ${/endTime};
inner
{
    z $:sub.deep.y;
    w $..a;
    u ${../a};
    v $../a;
    q $a;
}
solvers
{
    p_rgh { solver PCG; tolerance 1e-7; relTol 0.05; }
    p_rghFinal { $p_rgh; relTol 0; }
}
copy $sub;
)");
    EXPECT_EQ(d.get<std::vector<int>>("vector"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.get<int>("m1"), 2);
    EXPECT_EQ(d.get<int>("m2"), 3);
    EXPECT_EQ(d.get<int>("m3"), 4);
    EXPECT_EQ(d.get<int>("m4"), 10);
    const Dictionary& in = d.subDict("inner");
    EXPECT_EQ(in.get<int>("z"), 4);
    EXPECT_EQ(in.get<int>("w"), 2);
    EXPECT_EQ(in.get<int>("u"), 2);
    EXPECT_EQ(in.get<int>("v"), 2);
    EXPECT_EQ(in.get<int>("q"), 2); // unscoped names are also searched in parents
    const Dictionary& f = d.subDict("solvers").subDict("p_rghFinal");
    EXPECT_EQ(f.keys(), (std::vector<std::string>{"solver", "tolerance", "relTol"}));
    EXPECT_EQ(f.get<double>("relTol"), 0.0);
    EXPECT_EQ(f.get<double>("tolerance"), 1e-7);
    EXPECT_EQ(d.subDict("copy").subDict("deep").get<int>("y"), 4);
    EXPECT_EQ(d.subDict("copy").name(), "<string>.copy");
}

TEST(Dictionary, EvalExpressions)
{
    const Dictionary d = Dictionary::parse(R"D(
r 0.5;
angle 30;
a #eval{ 2*$r + pi() };
b #eval{ -2^2 };
c #eval{ sqrt(16) + pow(2, 3) - mag(-1) + min(3, 1) * max(1, 4) };
e #eval{ sin(degToRad($angle)) };
f #eval "radToDeg(pi()) / (1 + 1)";
g #eval #{ 0.1 * $r #};
h #eval{ exp(log(3)) + cos(0) + tan(0) };
k (0 #eval{ -1.0*$r } 1);
)D");
    EXPECT_DOUBLE_EQ(d.get<double>("a"), 1.0 + M_PI);
    EXPECT_DOUBLE_EQ(d.get<double>("b"), -4.0);
    EXPECT_DOUBLE_EQ(d.get<double>("c"), 4 + 8 - 1 + 4);
    EXPECT_NEAR(d.get<double>("e"), 0.5, 1e-15);
    EXPECT_DOUBLE_EQ(d.get<double>("f"), 90.0);
    EXPECT_DOUBLE_EQ(d.get<double>("g"), 0.05);
    EXPECT_NEAR(d.get<double>("h"), 4.0, 1e-14);
    EXPECT_EQ((d.get<std::array<double, 3>>("k")), (std::array<double, 3>{0, -0.5, 1}));
    EXPECT_EQ(parseError("a 1;\nb #eval{ 2 * foo(1) };\n").line(), 2);
    EXPECT_EQ(parseError("a #eval{ (1 + 2 };\n").line(), 1);
}

TEST(Dictionary, InputModesAndRemove)
{
    const Dictionary d = Dictionary::parse(R"(
a 1;
s { x 1; y 2; }
a 2;
s { y 3; z 4; }
#inputMode protect
a 3;
#inputMode overwrite
s { w 5; }
#inputMode default
b 1; c 2; "tmp.*" 3; tmpA 1; tmpB 2;
#remove b
#remove ("c" "tmp.*")
)");
    EXPECT_EQ(d.get<int>("a"), 2);
    EXPECT_EQ(d.subDict("s").keys(), (std::vector<std::string>{"w"}));
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "s"}));
    const FatalIOError e = parseError("a 1;\n#inputMode error\na 2;\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.keyword(), "a");
}

TEST(Dictionary, Conditionals)
{
    const Dictionary d = Dictionary::parse(R"(
flag true;
model kEqn;
#if $flag
a 1;
#else
a 2;
#endif
#if 0
b 1;
#elif 1
b 3;
#else
b 2;
#endif
#ifeq $model kEqn
c 1;
#if false
#if true
nested 1;
#endif
#endif
#else
c 2;
#endif
)");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 3);
    EXPECT_EQ(d.get<int>("c"), 1);
    EXPECT_FALSE(d.found("nested"));
    EXPECT_EQ(parseError("#if true\na 1;\n").line(), 3);
    EXPECT_EQ(parseError("a 1;\n#endif\n").line(), 2);
}

TEST(Dictionary, IncludesRememberTheirFile)
{
    const fs::path dir = freshDir("include");
    writeText(dir / "system" / "common", "nu 1e-6;\nrho 1000;\n");
    writeText(dir / "system" / "bad", "\n\nx 1 }\n");
    writeText(dir / "etc" / "caseDicts" / "mine", "fromEtc 7;\n");
    {
        // A gzipped include read through the .gz fallback.
        gzFile gz = gzopen((dir / "system" / "zipped.gz").c_str(), "wb");
        const std::string z = "zipped 3;\n";
        gzwrite(gz, z.data(), static_cast<unsigned>(z.size()));
        gzclose(gz);
    }
    writeText(dir / "system" / "main", "FoamFile { class dictionary; }\n#include \"common\"\n"
                                       "#include \"$FOAM_CASE/system/zipped\"\n"
                                       "#sinclude \"doesNotExist\"\n"
                                       "#includeIfPresent \"<system>/doesNotExist\"\n"
                                       "#includeEtc \"caseDicts/mine\"\n"
                                       "mu #eval{ $nu * $rho };\n");
    setenv("WM_PROJECT_DIR", dir.c_str(), 1);
    const Dictionary d = Dictionary::read(dir / "system" / "main");
    setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 1);
    EXPECT_DOUBLE_EQ(d.get<double>("mu"), 1e-3);
    EXPECT_EQ(d.get<int>("zipped"), 3);
    EXPECT_EQ(d.get<int>("fromEtc"), 7);
    EXPECT_EQ(d.findEntry("rho")->file(), (dir / "system" / "common").string());
    EXPECT_EQ(d.findEntry("rho")->line(), 2);
    EXPECT_EQ(d.tokens("rho")[0].file(), (dir / "system" / "common").string());
    EXPECT_EQ(d.findEntry("mu")->file(), (dir / "system" / "main").string());

    // An error inside an include names the included file and its line.
    writeText(dir / "system" / "main2", "a 1;\n#include \"bad\"\n");
    try
    {
        Dictionary::read(dir / "system" / "main2");
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), (dir / "system" / "bad").string());
        EXPECT_EQ(e.line(), 3);
    }
    // Include cycles are errors, not infinite recursion.
    writeText(dir / "system" / "cycleA", "a 1;\n#include \"cycleB\"\n");
    writeText(dir / "system" / "cycleB", "b 1;\n#include \"cycleA\"\n");
    try
    {
        Dictionary::read(dir / "system" / "cycleA");
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_NE(std::string(e.what()).find("include cycle"), std::string::npos);
        EXPECT_EQ(e.line(), 2);
    }
    // A missing #include (not #sinclude) is an error at its line.
    writeText(dir / "system" / "main3", "a 1;\n\n#include \"missing\"\n");
    EXPECT_THROW(Dictionary::read(dir / "system" / "main3"), FatalIOError);
    // A name the file system cannot even examine (a component over NAME_MAX, 255 bytes on
    // Linux) is a missing file: an error at its line for #include, skipped for #sinclude, never
    // an escaping std::filesystem exception (found by fuzz_dictionary).
    const std::string tooLong(300, 'T');
    writeText(dir / "system" / "main4", "a 1;\n#include \"" + tooLong + "\"\n");
    try
    {
        Dictionary::read(dir / "system" / "main4");
        ADD_FAILURE();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 2);
    }
    writeText(dir / "system" / "main5", "a 1;\n#sincludeEtc \"" + tooLong + "\"\nb 2;\n");
    EXPECT_EQ(Dictionary::read(dir / "system" / "main5").get<int>("b"), 2);
    fs::remove_all(dir);
}

TEST(Dictionary, UnsupportedDirectivesAreClearErrors)
{
    for (const char* text : {"a 1;\n\nb #calc \"$a*2\";\n", "a 1;\n\n#codeStream { code #{ #}; }\n",
                             "a 1;\n\nb #codeStream { code #{ os << 1; #}; };\n"})
    {
        const FatalIOError e = parseError(text, "/case/system/blockMeshDict");
        EXPECT_EQ(e.line(), 3) << text;
        EXPECT_EQ(e.file(), "/case/system/blockMeshDict");
        EXPECT_NE(std::string(e.what()).find("unsupported directive #c"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("(needs OpenFOAM's run-time compiler, which "
                                             "Debian's OpenFOAM cannot run either)"),
                  std::string::npos)
            << e.what();
    }
    // Verbatim code blocks of coded boundary conditions are fine (they are only strings).
    const Dictionary d = Dictionary::parse("code\n#{\n    x = 1; // } {\n#};\n");
    EXPECT_TRUE(d.tokens("code")[0].isVerbatim());
}

// Each malformed snippet gives a FatalIOError at the line of the fault (never a crash).
TEST(Dictionary, MalformedInputGivesErrorAtTheRightLine)
{
    struct Case
    {
        std::string text;
        int line;
        const char* keyword; // "" when none applies
        const char* what;
    };
    const Case cases[] = {
        {"a 1;\nsub\n{\n    b 2;\n", 3, "", "missing '}' (line of the '{')"},
        {"a 1;\n}\n", 2, "", "unmatched '}'"},
        {"a (1 2;\nb 3;\n", 1, "a", "unclosed '(' (line of the '(')"},
        {"a 1;\nb (1 2));\n", 2, "b", "unbalanced ')'"},
        {"a 1;\nb (1 2};\n", 2, "b", "')' expected, '}' found"},
        {"s\n{\n    a 1\n}\n", 3, "a", "missing ';' before '}'"},
        {"a 1;\nb 2", 2, "b", "missing ';' at end of file"},
        {"a 1;\nb", 2, "b", "keyword at end of file"},
        {"a 1;\nb 3(1 2);\n", 2, "b", "list size 3, 2 elements"},
        {"a 1;\nb 2((1 2) (3 4) (5 6));\n", 2, "b", "list size 2, 3 elements"},
        {"f nonuniform List<scalar> 3\n(\n1\n2\n);\n", 1, "f", "field list size"},
        {"a 1;\n/* unterminated\ncomment\n", 2, "", "unterminated comment"},
        {"a 1;\nb \"unterminated;\n", 2, "", "unterminated string"},
        {"a 1;\nb \"abc", 2, "", "string at end of file"},
        {"a 1;\n#foo bar\n", 2, "#foo", "unknown directive"},
        {"a 1;\nb $undefined;\n", 2, "b", "undefined variable"},
        {"a 1;\nb 1.2.3;\n", 2, "", "bad number"},
        {"a 1;\n\n(1 2);\n", 3, "", "list where a keyword is expected"},
        {"a 1;\ncode #{ never closed\n", 2, "", "unterminated verbatim"},
        {"a 1;\n\"(unclosed\" 1;\n", 2, "(unclosed", "invalid regex"},
        {"a 1;\n#include\n", 2, "#include", "include without a file name"},
        {"a 1;\nb #eval{ 1 +\n", 2, "", "unterminated #eval braces"},
        {"a 1;\nb ${a;\n", 2, "", "unterminated ${"},
        {"a 1;\n#inputMode sometimes\n", 2, "#inputMode", "unknown input mode"},
        {"a 1;\n#remove (b\n", 2, "#remove", "unterminated #remove list"},
        {"a 1;\nb 'x';\n", 2, "", "single quote"},
        // Found by fuzz_dictionary: std::regex overflows on long back-reference numbers.
        {"a 1;\n\"(1)\\55555555555555555555\" 1;\n", 2, "", "huge regex back-reference"},
        {"a 1;\n\"x{1000000}\" 1;\n", 2, "", "huge regex count"},
        {"a 1;\n\"x{1,9999}\" 1;\n", 2, "", "regex interval whose automaton takes gigabytes"},
        // Found by fuzz_dictionary: regcomp doubles its tree for each stacked or nested '+'.
        {"a 1;\n\"(1)|1" + std::string(90, '+') + ")|uu{\" 1;\n", 2, "", "stacked '+'"},
        {"a 1;\n\"(1)\\(G1)|1" + std::string(90, '+') + "\" 1;\n", 2, "",
         "stacked '+' after an unmatched ')'"},
        {"a 1;\n\"" + std::string(30, '(') + "a" +
             []
             {
                 std::string s;
                 for (int i = 0; i < 30; ++i)
                 {
                     s += "+)";
                 }
                 return s;
             }() +
             "\" 1;\n",
         2, "", "nested '+'"},
        // Found by fuzz_dictionary: regcomp's epsilon closures take minutes where quantifiers
        // nest 4 deep (160 nodes), and seconds for a count of nested ones.
        {"a 1;\n\"(((a*)*){0,15}){0,15}\" 1;\n", 2, "", "quantifiers nested 4 deep"},
        {"a 1;\n\"x((a*)*){0,15}y\" 1;\n", 2, "", "a count of nested quantifiers"},
        // ... and minutes for "(()*){35}": an empty group matches the empty string as a* does,
        // so that ()* nests two quantifiers (as does a group with an empty branch).
        {"a 1;\n\"(()*){35}\" 1;\n", 2, "(()*){35}", "a count of a quantified empty group"},
        {"a 1;\n\"((|a)+){16}\" 1;\n", 2, "((|a)+){16}", "a count of a group with an empty branch"},
        // ... and "(()|()){70}" 0.3 s (seconds under AddressSanitizer, more for larger counts): a
        // count of anything that can match the empty string is refused.
        {"a 1;\n\"(()|()){70}\" 1;\n", 2, "(()|()){70}", "a count of empty alternatives"},
        {"a 1;\n\"x(a?){3}\" 1;\n", 2, "x(a?){3}", "a count of an optional atom"},
        {"a 1;\n\"(a*){0,100}\" 1;\n", 2, "(a*){0,100}", "a count of a starred atom"},
        {"a 1;\n\"(b{0,2}){5}\" 1;\n", 2, "(b{0,2}){5}", "a count of a count from 0"},
        {"a 1;\n\"(\\b){9}\" 1;\n", 2, "(\\b){9}", "a count of a word boundary"},
        // ... and an unmatched ')' that closed the anchoring group, so that the count after it
        // repeated the whole key: "((a.)*){0,135}){0,15}" took gigabytes (now refused for the
        // unbalanced parentheses, as the two stacked '+' above: see
        // UnbalancedParenthesesInRegexKeysAreRefused).
        {"a 1;\n\"((a.)*){0,135}){0,15}\" 1;\n", 2, "", "a count after an unmatched ')'"},
    };
    for (const Case& c : cases)
    {
        SCOPED_TRACE(c.what);
        const FatalIOError e = parseError(c.text);
        EXPECT_EQ(e.line(), c.line) << e.what();
        EXPECT_EQ(e.file(), "/case/system/d") << e.what();
        if (*c.keyword)
        {
            EXPECT_EQ(e.keyword(), c.keyword) << e.what();
        }
    }
}

TEST(Dictionary, DeepNestingAndMacroBombsAreBounded)
{
    std::string deep;
    for (int i = 0; i < 5000; ++i)
    {
        deep += "a{";
    }
    EXPECT_THROW(Dictionary::parse(deep), FatalIOError);
    std::string lists = "a ";
    for (int i = 0; i < 100000; ++i)
    {
        lists += "(";
    }
    EXPECT_THROW(Dictionary::parse(lists), FatalIOError);
    // Each line doubles the previous list: 2^40 tokens if unbounded.
    std::string bomb = "m0 (1 1);\n";
    for (int i = 1; i <= 40; ++i)
    {
        bomb += "m" + std::to_string(i) + " ($m" + std::to_string(i - 1) + " $m" +
                std::to_string(i - 1) + ");\n";
    }
    EXPECT_THROW(Dictionary::parse(bomb), FatalIOError);
    // The same with dictionary copies, as values and as keyword macros.
    std::string dictBomb = "d0 { a (1 2 3); }\n";
    std::string keyBomb = "d0 { a (1 2 3); }\n";
    for (int i = 1; i <= 60; ++i)
    {
        const std::string p = "d" + std::to_string(i - 1);
        dictBomb += "d" + std::to_string(i) + " { x $" + p + "; y $" + p + "; }\n";
        keyBomb += "d" + std::to_string(i) + " { x { $" + p + "; } y { $" + p + "; } }\n";
    }
    EXPECT_THROW(Dictionary::parse(dictBomb), FatalIOError);
    EXPECT_THROW(Dictionary::parse(keyBomb), FatalIOError);
}

TEST(Dictionary, WriterRoundTripsThroughTheReader)
{
    Dictionary d("test");
    d.set("third", 1.0 / 3.0);
    d.set("big", 6.02214076e23);
    d.set("one", 1.0);
    d.set("n", -7);
    d.set("flag", false);
    d.set("word", std::string("interFoam"));
    d.set("text", std::string("has \"quotes\" and spaces"));
    d.set("v", Eigen::Vector3d(0.1, -9.81, 1e-300));
    d.set("list", std::vector<std::string>{"water", "air"});
    d.subDictOrAdd("sub").set("x", 2.5);
    d.subDictOrAdd("sub").subDictOrAdd("deeper").set("y", std::vector<int>{1, 2});
    d.set("raw", Dictionary::parse("x hex (0 1 2) 3(1 2 3) 2{0.5} [0 1 -1 0 0 0 0];").tokens("x"));
    const std::string text = d.toFileString("dictionary", "test", "system");
    EXPECT_NE(text.find("FoamFile\n{\n    version         2;"), std::string::npos) << text;
    EXPECT_NE(text.find("\nsub\n{\n    x               2.5;\n    deeper\n    {\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("raw             hex (0 1 2) 3(1 2 3) 2{0.5} [0 1 -1 0 0 0 0];"),
              std::string::npos)
        << text;
    const Dictionary back = Dictionary::parse(text);
    EXPECT_EQ(back.get<double>("third"), 1.0 / 3.0); // shortest round-trip text: exact
    EXPECT_EQ(back.get<double>("big"), 6.02214076e23);
    EXPECT_EQ(back.get<int>("n"), -7);
    EXPECT_FALSE(back.get<bool>("flag"));
    EXPECT_EQ(back.get<std::string>("text"), "has \"quotes\" and spaces");
    EXPECT_EQ(back.get<Eigen::Vector3d>("v"), Eigen::Vector3d(0.1, -9.81, 1e-300));
    EXPECT_EQ(back.get<std::vector<std::string>>("list"),
              (std::vector<std::string>{"water", "air"}));
    EXPECT_EQ(back.subDict("sub").subDict("deeper").get<std::vector<int>>("y"),
              (std::vector<int>{1, 2}));
    EXPECT_EQ(back.tokens("raw").size(), d.tokens("raw").size());
    EXPECT_EQ(back.header()->get<std::string>("location"), "system");
    EXPECT_EQ(formatScalar(1.0 / 3.0, 6), "0.333333");

    const fs::path dir = freshDir("writer");
    d.write(dir / "testDict", "dictionary", "", 0, true);
    EXPECT_TRUE(fs::exists(dir / "testDict.gz"));
    EXPECT_EQ(Dictionary::read(dir / "testDict").get<double>("third"), 1.0 / 3.0);
    fs::remove_all(dir);
}

// Parsing a 1 MB dictionary takes well under a second: measured in process CPU time (the
// machines running the tests are shared, wall time is not ours); typically ~0.1 s.
TEST(Dictionary, OneMegabyteParsesQuickly)
{
    std::string text;
    int i = 0;
    while (text.size() < (1u << 20))
    {
        text += "entry" + std::to_string(i) + " { type fixedValue; value uniform (" +
                std::to_string(i) + " 0.5 -1e-3); list 3(1 2 3); }\n";
        ++i;
    }
    const std::clock_t start = std::clock();
    const Dictionary d = Dictionary::parse(text);
    const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    EXPECT_EQ(d.size(), static_cast<std::size_t>(i));
    EXPECT_LT(seconds, 1.0);
    std::printf("1 MB dictionary (%d sub-dictionaries) parsed in %.3f s\n", i, seconds);
}
