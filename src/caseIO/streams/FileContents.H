#pragma once
// Whole-file reading and atomic writing, with OpenFOAM's transparent gzip handling:
// reading "X" falls back to "X.gz" when "X" is absent, exactly as OpenFOAM does.

#include <filesystem>
#include <string>
#include <string_view>

namespace scour
{

struct FileContents
{
    std::filesystem::path path; // the file actually read (may end in .gz)
    std::string bytes;          // decompressed contents
};

// True when "file" or "file.gz" exists.
bool fileOrGzExists(const std::filesystem::path& file);

// Reads "file" (or "file.gz", or "file" itself if it is gzip-compressed); FatalError if neither
// can be read or the compressed data is corrupt.
FileContents readFileContents(const std::filesystem::path& file);

// Writes "bytes" to "file" atomically: to a temporary file in the same directory, flushed to disk,
// then renamed over "file", so a crash or a full disk never leaves a half-written "file".
// With compress=true writes gzip data to "file.gz" instead (and removes a stale uncompressed
// "file"). FatalError (naming the file and the system's reason) on any failure; the temporary is
// removed.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes,
                         bool compress = false);

// What to do about a failed write with errno "reason", as a sentence that follows the system's
// message: a full disk or quota (ENOSPC, EDQUOT), a file-size limit (EFBIG: ulimit -f); empty
// for other reasons.
std::string writeFailureHint(int reason);

} // namespace scour
