#pragma once
// Writes one whole time directory "<case>/<timeName>" as a single transaction.
//
// Every file goes into a hidden sibling "<case>/.<timeName>.writing" first; commit() syncs it to
// disk and renames it into place (an existing "<case>/<timeName>" is swapped out atomically with
// renameat2(RENAME_EXCHANGE) and then deleted).  A crash or an error before commit() therefore
// never leaves a half-written time directory: OpenFOAM tools and listTimes() only see directories
// whose names read as numbers, and ".0.5.writing" is not one.  A writer destroyed without
// commit() removes its staging directory, and a stale one left by a crash is removed when the
// same time is written again.
//
// Usage:
//   TimeDirectoryWriter dir(caseDir, time.timeName());
//   writeUniformTime(dir, time.uniformTime(), options);
//   cloud.write(dir, options);
//   dir.commit();

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace scour
{

class TimeDirectoryWriter
{
public:
    // FatalError if caseDir is not a directory or timeName is not a plain directory name.
    TimeDirectoryWriter(std::filesystem::path caseDir, std::string timeName);
    ~TimeDirectoryWriter();
    TimeDirectoryWriter(const TimeDirectoryWriter&) = delete;
    TimeDirectoryWriter& operator=(const TimeDirectoryWriter&) = delete;

    const std::filesystem::path& caseDir() const { return caseDir_; }
    const std::string& timeName() const { return timeName_; }
    // Where the files are written until commit().
    const std::filesystem::path& stagingDir() const { return staging_; }
    // The final directory "<case>/<timeName>".
    std::filesystem::path targetDir() const { return caseDir_ / timeName_; }

    // The FoamFile "location" of a file in sub-directory "subDir" of this time: "<timeName>" or
    // "<timeName>/<subDir>".
    std::string location(std::string_view subDir = {}) const;

    // Writes "relativePath" (e.g. "lagrangian/sph/positions") inside the time directory, creating
    // the sub-directories; gzip-compressed as "<path>.gz" when "compress".  FatalError on any
    // failure or after commit().
    void writeFile(const std::filesystem::path& relativePath, std::string_view bytes,
                   bool compress = false);

    // Moves the directory into place (see above).  FatalError on failure, in which case any
    // existing "<case>/<timeName>" is left as it was.
    void commit();

    bool committed() const { return committed_; }

private:
    std::filesystem::path caseDir_;
    std::string timeName_;
    std::filesystem::path staging_;
    bool committed_ = false;
};

// Removes the staging directories ".<time>.writing" of "caseDir" that a killed writer left
// behind (a staging directory is never a complete time: commit() renames it) and returns their
// names.  Only for a case no other process is writing into.
std::vector<std::string> removeStaleStagingDirectories(const std::filesystem::path& caseDir);

} // namespace scour
