#include "output/TimeDirectoryWriter.H"

#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "streams/FileContents.H"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace scour
{

namespace fs = std::filesystem;

namespace
{

// Flushes a directory's entries (new files, renames) to disk: without it a power loss after
// commit() could leave the rename durable but not the files it points to.
void syncDirectory(const fs::path& dir)
{
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0)
    {
        throw FatalError("cannot open directory \"" + dir.string() +
                         "\" to sync it: " + std::strerror(errno));
    }
    const int status = ::fsync(fd);
    const int reason = errno;
    ::close(fd);
    if (status != 0 && reason != EINVAL) // EINVAL: the file system cannot sync directories
    {
        throw FatalError("cannot sync directory \"" + dir.string() +
                         "\": " + std::strerror(reason));
    }
}

// Fault injection for the tests of docs/reliability.md: with SCOUR_KILL_AT_FILE=n in the
// environment, the n-th file written through a TimeDirectoryWriter in this process is left
// half-written and the process killed with SIGKILL, as a crash in the middle of a write would.
void killHereIfAsked(const fs::path& file, std::string_view bytes)
{
    static const long at = []
    {
        const char* e = std::getenv("SCOUR_KILL_AT_FILE");
        return e ? std::atol(e) : 0L;
    }();
    static long count = 0;
    if (at > 0 && ++count == at)
    {
        std::FILE* out = std::fopen(file.c_str(), "wb");
        if (out)
        {
            std::fwrite(bytes.data(), 1, bytes.size() / 2, out);
            std::fclose(out);
        }
        std::raise(SIGKILL);
    }
}

bool isPlainRelativePath(const fs::path& p)
{
    if (p.empty() || p.is_absolute())
    {
        return false;
    }
    for (const fs::path& part : p)
    {
        if (part == ".." || part == "." || part.empty())
        {
            return false;
        }
    }
    return true;
}

} // namespace

TimeDirectoryWriter::TimeDirectoryWriter(fs::path caseDir, std::string timeName)
    : caseDir_(std::move(caseDir)), timeName_(std::move(timeName))
{
    if (!isValidFoamWord(timeName_) || timeName_ == "." || timeName_ == "..")
    {
        throw FatalError("invalid time directory name \"" + timeName_ + "\"");
    }
    std::error_code ec;
    if (!fs::is_directory(caseDir_, ec))
    {
        throw FatalError("cannot write time " + timeName_ + ": case directory \"" +
                         caseDir_.string() + "\" does not exist");
    }
    staging_ = caseDir_ / ("." + timeName_ + ".writing");
    fs::remove_all(staging_, ec); // left over by a crash while writing this time before
    if (ec)
    {
        throw FatalError("cannot remove the stale temporary directory \"" + staging_.string() +
                         "\": " + ec.message());
    }
    if (!fs::create_directory(staging_, ec) || ec)
    {
        throw FatalError("cannot create the temporary directory \"" + staging_.string() +
                         "\": " + (ec ? ec.message() : std::string("it already exists")));
    }
}

TimeDirectoryWriter::~TimeDirectoryWriter()
{
    if (!committed_)
    {
        std::error_code ignored;
        fs::remove_all(staging_, ignored);
    }
}

std::string TimeDirectoryWriter::location(std::string_view subDir) const
{
    if (subDir.empty())
    {
        return timeName_;
    }
    return timeName_ + "/" + std::string(subDir);
}

void TimeDirectoryWriter::writeFile(const fs::path& relativePath, std::string_view bytes,
                                    bool compress)
{
    if (committed_)
    {
        throw FatalError("cannot write \"" + relativePath.string() + "\": time directory \"" +
                         targetDir().string() + "\" is already committed");
    }
    if (!isPlainRelativePath(relativePath))
    {
        throw FatalError("invalid file name \"" + relativePath.string() +
                         "\" inside time directory " + timeName_);
    }
    const fs::path file = staging_ / relativePath;
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    if (ec)
    {
        throw FatalError("cannot create directory \"" + file.parent_path().string() +
                         "\" while writing time " + timeName_ + ": " + ec.message() +
                         writeFailureHint(ec.value()));
    }
    killHereIfAsked(file, bytes);
    writeFileAtomically(file, bytes, compress);
}

std::vector<std::string> removeStaleStagingDirectories(const fs::path& caseDir)
{
    std::vector<std::string> removed;
    std::error_code ec;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec))
    {
        const std::string name = it->path().filename().string();
        const std::string suffix = ".writing";
        if (name.size() > suffix.size() + 1 && name.front() == '.' &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
            it->is_directory(ec))
        {
            removed.push_back(name);
        }
    }
    for (const std::string& name : removed)
    {
        fs::remove_all(caseDir / name, ec);
        if (ec)
        {
            throw FatalError("cannot remove the stale temporary directory \"" +
                             (caseDir / name).string() + "\": " + ec.message());
        }
    }
    return removed;
}

void TimeDirectoryWriter::commit()
{
    if (committed_)
    {
        return;
    }
    // Make the staged tree durable before it becomes visible.
    std::error_code ec;
    for (fs::recursive_directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
    {
        if (it->is_directory(ec))
        {
            syncDirectory(it->path());
        }
    }
    if (ec)
    {
        throw FatalError("cannot list \"" + staging_.string() + "\": " + ec.message());
    }
    syncDirectory(staging_);

    const fs::path target = targetDir();
    const fs::file_status status = fs::symlink_status(target, ec);
    if (!fs::exists(status))
    {
        if (std::rename(staging_.c_str(), target.c_str()) != 0)
        {
            throw FatalError("cannot rename \"" + staging_.string() + "\" to \"" + target.string() +
                             "\": " + std::strerror(errno));
        }
    }
    else if (fs::is_directory(status))
    {
        // Atomic swap: at every instant "<case>/<timeName>" is either the old or the new tree.
        if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0)
        {
            fs::remove_all(staging_, ec); // now the old tree
        }
        else if (errno == EINVAL || errno == ENOSYS)
        {
            // File systems without RENAME_EXCHANGE: move the old tree aside first.  A crash
            // between the two renames leaves the old tree in ".<timeName>.replaced".
            const fs::path aside = caseDir_ / ("." + timeName_ + ".replaced");
            fs::remove_all(aside, ec);
            if (std::rename(target.c_str(), aside.c_str()) != 0)
            {
                throw FatalError("cannot move the existing \"" + target.string() +
                                 "\" aside: " + std::strerror(errno));
            }
            if (std::rename(staging_.c_str(), target.c_str()) != 0)
            {
                const int reason = errno;
                std::rename(aside.c_str(), target.c_str());
                throw FatalError("cannot rename \"" + staging_.string() + "\" to \"" +
                                 target.string() + "\": " + std::strerror(reason));
            }
            fs::remove_all(aside, ec);
        }
        else
        {
            throw FatalError("cannot replace \"" + target.string() + "\" by \"" +
                             staging_.string() + "\": " + std::strerror(errno));
        }
    }
    else
    {
        throw FatalError("cannot write time directory \"" + target.string() +
                         "\": a file that is not a directory has that name");
    }
    committed_ = true;
    syncDirectory(caseDir_);
}

} // namespace scour
