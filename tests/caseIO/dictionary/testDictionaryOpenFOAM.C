// The dictionary reader and writer against OpenFOAM v1912's own foamDictionary and tutorials.
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace scour;

namespace
{
const fs::path tutorials = "/usr/share/doc/openfoam-examples/examples";

struct Result
{
    int rc;
    std::string out;
};

// Runs an OpenFOAM utility in "dir" (OpenFOAM needs only WM_PROJECT_DIR; see interop doc 1).
Result run(const fs::path& dir, const std::string& command)
{
    const std::string full = "cd '" + dir.string() + "' && WM_PROJECT_DIR=/usr/share/openfoam " +
                             command + " 2>/dev/null";
    Result r{0, ""};
    FILE* p = popen(full.c_str(), "r");
    if (!p)
    {
        r.rc = -1;
        return r;
    }
    std::array<char, 65536> buffer{};
    std::size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), p)) > 0)
    {
        r.out.append(buffer.data(), n);
    }
    r.rc = pclose(p);
    return r;
}

fs::path freshDir(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("scourDictOF_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// foamDictionary writes scalars with 6 significant digits (IOstream's default precision), so
// numbers can only agree to a relative 5e-6; 1e-5 leaves a margin for the rounding of both.
bool sameNumber(double a, double b)
{
    return std::fabs(a - b) <= 1e-5 * std::max(std::fabs(a), std::fabs(b)) ||
           (std::fabs(a) < 1e-300 && std::fabs(b) < 1e-300);
}

// Compares two dictionaries entry by entry, token by token; returns "" or the first difference.
std::string compare(const Dictionary& a, const Dictionary& b, const std::string& path)
{
    if (a.keys() != b.keys())
    {
        std::string ka, kb;
        for (const auto& k : a.keys())
        {
            ka += k + " ";
        }
        for (const auto& k : b.keys())
        {
            kb += k + " ";
        }
        return path + ": keys differ: ours [" + ka + "] foamDictionary [" + kb + "]";
    }
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const Entry& x = a.entry(i);
        const Entry& y = b.entry(i);
        const std::string here = path + "/" + x.keyword();
        if (x.isDict() != y.isDict())
        {
            return here + ": dictionary in one, primitive in the other";
        }
        if (x.isDict())
        {
            const std::string d = compare(x.dict(), y.dict(), here);
            if (!d.empty())
            {
                return d;
            }
            continue;
        }
        if (x.tokens().size() != y.tokens().size())
        {
            return here + ": ours '" + tokensToString(x.tokens()) + "' foamDictionary '" +
                   tokensToString(y.tokens()) + "'";
        }
        for (std::size_t j = 0; j < x.tokens().size(); ++j)
        {
            const Token& s = x.tokens()[j];
            const Token& t = y.tokens()[j];
            const bool same =
                (s.isNumber() && t.isNumber()) ? sameNumber(s.number(), t.number()) : s == t;
            if (!same)
            {
                return here + ": token " + std::to_string(j) + " ours " + s.describe() +
                       " foamDictionary " + t.describe();
            }
        }
    }
    return "";
}

// Copies a tutorial case so that foamDictionary runs in a case folder ($FOAM_CASE, <case>,
// #includeFunc look-ups in system/) exactly as our reader resolves them.
fs::path copyCase(const std::string& tutorial, const std::string& tag)
{
    const fs::path dir = freshDir(tag);
    fs::copy(tutorials / tutorial, dir / "case", fs::copy_options::recursive);
    return dir / "case";
}
} // namespace

// Every dictionary with a FoamFile header under system/, constant/ and 0/ of the tutorials (not
// polyMesh or triSurface data, nor m4/template sources that scripts process first) is read
// without error, except: #codeStream/#calc files (the clear "unsupported directive" error), and
// files that OpenFOAM's foamDictionary rejects as well (fragments using macros of the file that
// includes them, includes of files that the tutorial scripts generate, top-level lists).
TEST(DictionaryOpenFOAM, EveryTutorialDictionaryParses)
{
    ASSERT_TRUE(fs::is_directory(tutorials)) << "openfoam-examples is not installed";
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(tutorials);
         it != fs::recursive_directory_iterator(); ++it)
    {
        if (!it->is_regular_file())
        {
            continue;
        }
        const std::string p = it->path().string();
        const std::string ext = it->path().extension().string();
        const bool inCaseDir =
            p.find("/system/") != std::string::npos || p.find("/constant/") != std::string::npos ||
            p.find("/0/") != std::string::npos || p.find("/0.orig/") != std::string::npos;
        if (!inCaseDir || p.find("/polyMesh/") != std::string::npos ||
            p.find("/triSurface/") != std::string::npos || ext == ".m4" || ext == ".template" ||
            p.find(".m4.gz") != std::string::npos)
        {
            continue;
        }
        fs::path file = it->path();
        if (ext == ".gz")
        {
            file.replace_extension(); // read "X" through the .gz fallback, as OpenFOAM does
        }
        std::string head;
        try
        {
            head = readFileContents(file).bytes.substr(0, 4000);
        }
        catch (const FatalError&)
        {
            continue;
        }
        // Plain list files (class vectorField etc., e.g. kinematicCloudPositions) are data
        // for the list readers, not dictionaries.
        static const std::regex listClass(
            R"(class\s+(scalar|vector|label|tensor|symmTensor|sphericalTensor)Field\s*;)");
        if (head.find("FoamFile") != std::string::npos && !std::regex_search(head, listClass))
        {
            files.push_back(file);
        }
    }
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());

    std::size_t ok = 0;
    std::size_t unsupported = 0;
    std::size_t rejectedByOpenFOAM = 0;
    std::vector<std::string> unexpected;
    const auto start = std::chrono::steady_clock::now();
    for (const fs::path& f : files)
    {
        try
        {
            Dictionary::read(f);
            ++ok;
        }
        catch (const FatalIOError& e)
        {
            const std::string what = e.what();
            if (what.find("unsupported directive #c") != std::string::npos)
            {
                EXPECT_NE(what.find("needs OpenFOAM's run-time compiler"), std::string::npos);
                EXPECT_GT(e.line(), 0);
                ++unsupported;
                continue;
            }
            // Only acceptable when OpenFOAM itself cannot read the file either.
            const Result r =
                run(fs::temp_directory_path(), "foamDictionary -expand '" + f.string() + "'");
            if (r.rc == 0)
            {
                unexpected.push_back(f.string() + ": " + what);
            }
            else
            {
                ++rejectedByOpenFOAM;
            }
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("tutorial dictionaries: %zu files, %zu read, %zu unsupported #codeStream/#calc, "
                "%zu rejected by foamDictionary too, %zu unexpected failures (%.2f s)\n",
                files.size(), ok, unsupported, rejectedByOpenFOAM, unexpected.size(), seconds);
    for (const auto& u : unexpected)
    {
        ADD_FAILURE() << u;
    }
    // Debian's v1912 tutorials: about 6400 such dictionaries and 7 #codeStream users.
    EXPECT_GT(files.size(), 5000u);
    EXPECT_GE(unsupported, 5u);
    EXPECT_LT(rejectedByOpenFOAM, 40u);
}

TEST(DictionaryOpenFOAM, IncludeFuncExpandsTheEtcFunctionObject)
{
    // Needs the etc tree of Debian's OpenFOAM (caseDicts/postProcessing).
    ASSERT_TRUE(fs::is_directory("/usr/share/openfoam/etc/caseDicts/postProcessing"));
    setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 1);
    const Dictionary d = Dictionary::parse("functions\n{\n    #includeFunc mag(U)\n"
                                           "    #includeFunc residuals\n}\n");
    const Dictionary& f = d.subDict("functions");
    ASSERT_TRUE(f.isDict("mag(U)"));
    EXPECT_EQ(f.subDict("mag(U)").get<std::string>("type"), "mag");
    EXPECT_EQ(f.subDict("mag(U)").get<std::string>("field"), "U");
    EXPECT_EQ(f.subDict("mag(U)").get<std::vector<std::string>>("fields"),
              std::vector<std::string>{"U"});
    EXPECT_EQ(f.subDict("residuals").get<std::string>("type"), "solverInfo");
}

// The expansion of directives and macros equals foamDictionary -expand's.
TEST(DictionaryOpenFOAM, ExpandedResultEqualsFoamDictionaryExpand)
{
    struct Sample
    {
        const char* tutorial;
        const char* file;
        const char* what;
    };
    const Sample samples[] = {
        {"multiphase/interFoam/laminar/damBreak/damBreak", "system/fvSolution",
         "regex keys, $p_rgh copies"},
        {"multiphase/interFoam/laminar/damBreak/damBreak", "system/fvSchemes", "fvSchemes"},
        {"multiphase/interFoam/laminar/damBreak/damBreak", "system/controlDict", "controlDict"},
        {"multiphase/interFoam/laminar/damBreak/damBreak", "constant/transportProperties",
         "phases and sub-dictionaries"},
        {"multiphase/interFoam/laminar/damBreak/damBreak", "constant/g", "dimension set"},
        {"multiphase/interFoam/laminar/damBreak/damBreak", "system/blockMeshDict",
         "blockMeshDict lists"},
        {"incompressible/pisoFoam/LES/pitzDaily", "system/controlDict", "#includeFunc"},
        {"incompressible/simpleFoam/pitzDaily", "system/controlDict", "#includeFunc streamlines"},
        {"incompressible/simpleFoam/pipeCyclic", "system/blockMeshDict", "#eval"},
        {"incompressible/pimpleFoam/LES/channel395DFSEM", "system/controlDict",
         "#eval with ${/endTime}"},
        {"incompressible/pimpleFoam/LES/channel395DFSEM", "system/blockMeshDict", "#eval"},
        {"incompressible/simpleFoam/rotorDisk", "system/blockMeshDict", "$:scoped macros"},
        {"incompressible/simpleFoam/windAroundBuildings", "system/blockMeshDict",
         "$:scoped macros"},
        {"incompressible/simpleFoam/pitzDaily", "0/U", "#includeEtc setConstraintTypes"},
        {"incompressible/simpleFoam/pitzDaily", "0/nut", "field with $internalField"},
        {"incompressible/lumpedPointMotion/building/steady", "system/controlDict",
         "${_${FOAM_EXECUTABLE}} and #remove"},
        {"incompressible/lumpedPointMotion/building/steady", "system/fvSolution",
         "#remove and regex"},
        {"incompressible/pimpleFoam/LES/decayIsoTurb", "constant/turbulenceProperties",
         "${:$LESModel}"},
        {"incompressible/pimpleFoam/RAS/TJunctionArrheniusBirdCarreauTransport",
         "system/controlDict", "$....rhoInf parent scopes"},
        {"lagrangian/reactingParcelFoam/verticalChannelLTS", "system/fvSolution",
         "duplicate keys merged, undefined keyword macro ignored"},
        {"electromagnetics/mhdFoam/hartmann", "system/controlDict", "#sinclude"},
        {"compressible/sonicFoam/laminar/shockTube", "system/controlDict", "#includeFunc"},
        {"incompressible/simpleFoam/simpleCar", "0/U", "#include of initialConditions"},
    };
    int compared = 0;
    for (const Sample& s : samples)
    {
        SCOPED_TRACE(std::string(s.tutorial) + "/" + s.file + " (" + s.what + ")");
        const fs::path caseDir = copyCase(s.tutorial, "expand" + std::to_string(compared));
        const Result r = run(caseDir, std::string("foamDictionary -expand ") + s.file);
        ASSERT_EQ(r.rc, 0) << r.out;
        const Dictionary theirs = Dictionary::parse(r.out, (caseDir / "expanded").string());
        const Dictionary ours = Dictionary::read(caseDir / s.file);
        EXPECT_EQ(compare(ours, theirs, s.file), "");
        ++compared;
        fs::remove_all(caseDir.parent_path());
    }
    EXPECT_GE(compared, 15);
}

// What the writer produces is read back by foamDictionary with the same values.
TEST(DictionaryOpenFOAM, WriterRoundTripThroughFoamDictionary)
{
    const fs::path dir = freshDir("writer");
    fs::create_directories(dir / "system");
    Dictionary d("test");
    d.set("endTime", 0.1);
    d.set("third", 1.0 / 3.0);
    d.set("tiny", 1.234567890123e-300);
    d.set("count", 42);
    d.set("flag", true);
    d.set("name", std::string("a name with spaces"));
    d.set("word", std::string("interFoam"));
    d.set("g", Eigen::Vector3d(0, -9.81, 0));
    d.set("list", std::vector<double>{1.5, 2.5, -3.25e-7});
    d.set("regexKey", std::vector<Token>{Token::makeWord("div(phi,U)")});
    Dictionary& sub = d.subDictOrAdd("solvers");
    sub.set("solver", std::string("PCG"));
    sub.subDictOrAdd("p").set("tolerance", 1e-7);
    d.write(dir / "system" / "testDict", "dictionary", "system");

    // foamDictionary -value prints an entry's value as OpenFOAM read it (full precision is
    // lost only in its output formatting, hence sameNumber).
    auto value = [&](const std::string& key)
    {
        const Result r = run(dir, "foamDictionary -entry " + key + " -value system/testDict");
        EXPECT_EQ(r.rc, 0) << key;
        std::string v = r.out;
        while (!v.empty() && (v.back() == '\n' || v.back() == ' '))
        {
            v.pop_back();
        }
        return v;
    };
    EXPECT_TRUE(sameNumber(std::stod(value("endTime")), 0.1));
    EXPECT_TRUE(sameNumber(std::stod(value("third")), 1.0 / 3.0));
    EXPECT_TRUE(sameNumber(std::stod(value("tiny")), 1.234567890123e-300));
    EXPECT_EQ(value("count"), "42");
    EXPECT_EQ(value("flag"), "true");
    EXPECT_EQ(value("name"), "\"a name with spaces\"");
    EXPECT_EQ(value("word"), "interFoam");
    EXPECT_EQ(value("solvers/solver"), "PCG");
    EXPECT_TRUE(sameNumber(std::stod(value("solvers/p/tolerance")), 1e-7));

    // The whole file, expanded and re-read by our reader, equals what we wrote.
    const Result r = run(dir, "foamDictionary -expand system/testDict");
    ASSERT_EQ(r.rc, 0);
    const Dictionary back = Dictionary::parse(r.out, (dir / "expanded").string());
    EXPECT_EQ(compare(d, back, "testDict"), "");
    ASSERT_NE(back.header(), nullptr);
    EXPECT_EQ(back.header()->get<std::string>("object"), "testDict");
    fs::remove_all(dir);
}
