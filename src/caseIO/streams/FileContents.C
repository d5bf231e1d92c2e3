#include "streams/FileContents.H"

#include "errors/FatalError.H"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace scour
{

namespace fs = std::filesystem;

// A path that cannot even be examined (a component over NAME_MAX, a loop of links, no
// permission) is a file that is not there: the throwing overloads of std::filesystem would
// escape the callers' FatalIOError reports (found by fuzz_dictionary: #sincludeEtc of a 300-byte
// name terminated the reader).
static bool isRegularFile(const fs::path& file)
{
    std::error_code ec;
    return fs::is_regular_file(file, ec);
}

bool fileOrGzExists(const fs::path& file)
{
    return isRegularFile(file) || isRegularFile(fs::path(file.string() + ".gz"));
}

static bool isGzipped(const std::string& bytes)
{
    return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
           static_cast<unsigned char>(bytes[1]) == 0x8b;
}

static std::string gunzip(const std::string& compressed, const fs::path& file)
{
    z_stream zs{};
    // 15 + 32: accept gzip and zlib headers automatically.
    if (inflateInit2(&zs, 15 + 32) != Z_OK)
    {
        throw FatalError("cannot initialise zlib to read \"" + file.string() + "\"");
    }
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
    zs.avail_in = static_cast<uInt>(compressed.size());
    std::string out;
    char buffer[1 << 16];
    int status = Z_OK;
    while (status != Z_STREAM_END)
    {
        zs.next_out = reinterpret_cast<Bytef*>(buffer);
        zs.avail_out = sizeof(buffer);
        status = inflate(&zs, Z_NO_FLUSH);
        if (status != Z_OK && status != Z_STREAM_END)
        {
            inflateEnd(&zs);
            throw FatalError("corrupt or truncated gzip data in \"" + file.string() + "\"");
        }
        out.append(buffer, sizeof(buffer) - zs.avail_out);
        if (status == Z_OK && zs.avail_in == 0 && zs.avail_out != 0)
        {
            inflateEnd(&zs);
            throw FatalError("truncated gzip data in \"" + file.string() + "\"");
        }
    }
    inflateEnd(&zs);
    return out;
}

static std::string gzipBytes(std::string_view bytes, const fs::path& file)
{
    z_stream zs{};
    // 15 + 16: write a gzip (not zlib) header, as OpenFOAM's writeCompression does.
    if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
        Z_OK)
    {
        throw FatalError("cannot initialise zlib to write \"" + file.string() + "\"");
    }
    std::string out(deflateBound(&zs, static_cast<uLong>(bytes.size())), '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    zs.avail_in = static_cast<uInt>(bytes.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    const int status = deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    if (status != Z_STREAM_END)
    {
        throw FatalError("gzip compression failed for \"" + file.string() + "\"");
    }
    return out;
}

FileContents readFileContents(const fs::path& file)
{
    fs::path actual = file;
    if (!isRegularFile(actual))
    {
        const fs::path gz(file.string() + ".gz");
        if (isRegularFile(gz))
        {
            actual = gz;
        }
        else
        {
            throw FatalError("cannot open file \"" + file.string() + "\": no such file");
        }
    }
    std::ifstream in(actual, std::ios::binary);
    if (!in)
    {
        throw FatalError("cannot open file \"" + actual.string() + "\": " + std::strerror(errno));
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    FileContents result{actual, ss.str()};
    if (isGzipped(result.bytes))
    {
        result.bytes = gunzip(result.bytes, actual);
    }
    return result;
}

std::string writeFailureHint(int reason)
{
    if (reason == ENOSPC || reason == EDQUOT)
    {
        return ". The disk (or the quota) is full: free space and run again; the file was "
               "written to a temporary and is left out whole, the earlier one is unchanged";
    }
    if (reason == EFBIG)
    {
        return ". The file is larger than the file-size limit of this process (ulimit -f, "
               "RLIMIT_FSIZE) or of the file system: raise the limit, or write binary or "
               "compressed (writeFormat, writeCompression); the file was left out whole, the "
               "earlier one is unchanged";
    }
    return "";
}

void writeFileAtomically(const fs::path& file, std::string_view bytes, bool compress)
{
    const fs::path target = compress ? fs::path(file.string() + ".gz") : file;
    const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp" +
                                                       std::to_string(getpid()));
    std::string compressed;
    if (compress)
    {
        compressed = gzipBytes(bytes, target);
        bytes = compressed;
    }

    FILE* out = std::fopen(temporary.c_str(), "wb");
    if (!out)
    {
        throw FatalError("cannot write file \"" + target.string() + "\": " + std::strerror(errno));
    }
    const size_t written = std::fwrite(bytes.data(), 1, bytes.size(), out);
    const int writeErrno = errno;
    const bool flushed = std::fflush(out) == 0 && fsync(fileno(out)) == 0;
    const int flushErrno = errno;
    const bool closed = std::fclose(out) == 0;
    if (written != bytes.size() || !flushed || !closed)
    {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        const int reason = written != bytes.size() ? writeErrno : flushErrno;
        throw FatalError("cannot write file \"" + target.string() + "\" (" +
                         std::to_string(bytes.size()) + " bytes): " + std::strerror(reason) +
                         writeFailureHint(reason));
    }
    std::error_code ec;
    fs::rename(temporary, target, ec);
    if (ec)
    {
        fs::remove(temporary, ec);
        throw FatalError("cannot rename the temporary file onto \"" + target.string() +
                         "\": " + ec.message());
    }
    if (compress)
    {
        fs::remove(file, ec); // a stale uncompressed copy would shadow the .gz for OpenFOAM
    }
}

} // namespace scour
