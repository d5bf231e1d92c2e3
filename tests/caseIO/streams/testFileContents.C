// Whole-file reading with OpenFOAM's gzip fallback, and atomic writes.
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace scour;

namespace
{
fs::path freshDir(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("scourTest_" + name + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}
} // namespace

TEST(FileContents, CompressedRoundTripThroughGzFallback)
{
    const fs::path dir = freshDir("gz");
    std::string text;
    for (int i = 0; i < 20000; ++i)
    {
        text += std::to_string(i * 7) + "\n";
    }
    writeFileAtomically(dir / "points", text, true);
    EXPECT_FALSE(fs::exists(dir / "points"));
    ASSERT_TRUE(fs::exists(dir / "points.gz"));
    EXPECT_LT(fs::file_size(dir / "points.gz"), text.size() / 2); // really compressed
    const FileContents read = readFileContents(dir / "points");
    EXPECT_EQ(read.path, dir / "points.gz");
    EXPECT_EQ(read.bytes, text);
    // The same data read by zlib's own reader: the file is real gzip, as OpenFOAM expects.
    gzFile gz = gzopen((dir / "points.gz").c_str(), "rb");
    ASSERT_NE(gz, nullptr);
    std::string viaZlib(text.size() + 10, '\0');
    const int n = gzread(gz, viaZlib.data(), static_cast<unsigned>(viaZlib.size()));
    gzclose(gz);
    EXPECT_EQ(viaZlib.substr(0, static_cast<size_t>(n)), text);
    fs::remove_all(dir);
}

TEST(FileContents, TruncatedGzipIsAnError)
{
    const fs::path dir = freshDir("trunc");
    writeFileAtomically(dir / "f", std::string(100000, 'x') + "tail", true);
    const auto size = fs::file_size(dir / "f.gz");
    fs::resize_file(dir / "f.gz", size / 2);
    EXPECT_THROW(readFileContents(dir / "f"), FatalError);
    fs::remove_all(dir);
}

TEST(FileContents, MissingFileNamesTheFile)
{
    try
    {
        readFileContents("/nonexistent/dir/controlDict");
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/controlDict"), std::string::npos);
        EXPECT_EQ(std::string(e.what()).rfind("--> FOAM FATAL ERROR: ", 0), 0u);
    }
}

TEST(FileContents, FailedWriteKeepsTheOldFileAndLeavesNoTemporary)
{
    const fs::path dir = freshDir("keep");
    writeFileAtomically(dir / "U", "old contents");
    // A directory where the temporary file would go makes the write fail part-way.
    const fs::path blocker = dir / (".U.tmp" + std::to_string(::getpid()));
    fs::create_directory(blocker);
    EXPECT_THROW(writeFileAtomically(dir / "U", "new contents"), FatalError);
    EXPECT_EQ(readFileContents(dir / "U").bytes, "old contents");
    fs::remove(blocker);
    writeFileAtomically(dir / "U", "new contents");
    EXPECT_EQ(readFileContents(dir / "U").bytes, "new contents");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    fs::remove_all(dir);
}
