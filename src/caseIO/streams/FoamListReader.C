#include "streams/FoamListReader.H"

#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <type_traits>

// Binary OpenFOAM files of arch "LSB;..." are read with memcpy, which is only right on a
// little-endian host (every platform ScourSPH builds for).
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "FoamListReader needs a little-endian host");

namespace scour
{

namespace
{

// The byte sizes of "LSB;label=32;scalar=64" entries.
constexpr std::size_t labelBytes = 4;
constexpr std::size_t scalarBytes = 8;
static_assert(sizeof(FoamLabel) == labelBytes && sizeof(double) == scalarBytes);
static_assert(sizeof(FoamVector) == 3 * scalarBytes, "FoamVector must be 3 packed doubles");
// A binary cloud position: (x y z) as 3 float64 then celli as int32, between '(' and ')'.
constexpr std::size_t positionBytes = 3 * scalarBytes + labelBytes;

inline bool isSpace(char c)
{
    return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Characters that end a word.
inline bool isDelimiter(char c)
{
    return isSpace(c) || c == ';' || c == '(' || c == ')' || c == '{' || c == '}' || c == '[' ||
           c == ']' || c == '"';
}

// Characters that end a number: those ending a word, and a comment's '/'.
inline bool isNumberEnd(char c)
{
    return isDelimiter(c) || c == '/';
}

std::string countText(std::int64_t n, const char* what)
{
    return std::to_string(n) + " " + what;
}

} // namespace

FoamListReader::FoamListReader(const std::filesystem::path& file)
{
    try
    {
        FileContents contents = readFileContents(file);
        bytes_ = std::move(contents.bytes);
        fileName_ = contents.path.string();
    }
    catch (const FatalError& e)
    {
        // A missing, unreadable or corrupt (gzip) file is an error of that file.
        throw FatalIOError(e.message(), file.string(), 0);
    }
    parseHeader();
}

FoamListReader::FoamListReader(std::string bytes, std::string fileName)
    : bytes_(std::move(bytes)), fileName_(std::move(fileName))
{
    parseHeader();
}

int FoamListReader::lineOf(std::size_t pos) const
{
    pos = std::min(pos, bytes_.size());
    return 1 + static_cast<int>(std::count(
                   bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

void FoamListReader::failAt(std::size_t pos, const std::string& message,
                            const std::string& keyword) const
{
    throw FatalIOError(message, fileName_, lineOf(pos), keyword);
}

void FoamListReader::fail(const std::string& message, const std::string& keyword) const
{
    failAt(pos_, message, keyword);
}

// What is at "pos", for messages: "the end of the file", or the next token in quotes.
static std::string describe(const std::string& bytes, std::size_t pos)
{
    if (pos >= bytes.size())
    {
        return "the end of the file";
    }
    std::size_t end = pos + 1;
    while (end < bytes.size() && end - pos < 24 && !isDelimiter(bytes[end]) &&
           !isDelimiter(bytes[pos]))
    {
        ++end;
    }
    std::string token = bytes.substr(pos, end - pos);
    for (char c : token)
    {
        if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
        {
            return "binary data";
        }
    }
    return "\"" + token + "\"";
}

void FoamListReader::skipSpace()
{
    const std::size_t n = bytes_.size();
    while (pos_ < n)
    {
        const char c = bytes_[pos_];
        if (isSpace(c))
        {
            ++pos_;
        }
        else if (c == '/' && pos_ + 1 < n && bytes_[pos_ + 1] == '/')
        {
            const std::size_t e = bytes_.find('\n', pos_ + 2);
            pos_ = e == std::string::npos ? n : e + 1;
        }
        else if (c == '/' && pos_ + 1 < n && bytes_[pos_ + 1] == '*')
        {
            const std::size_t e = bytes_.find("*/", pos_ + 2);
            if (e == std::string::npos)
            {
                fail("unterminated /* comment");
            }
            pos_ = e + 2;
        }
        else
        {
            return;
        }
    }
}

bool FoamListReader::atEnd()
{
    skipSpace();
    return pos_ >= bytes_.size();
}

char FoamListReader::peek()
{
    skipSpace();
    return pos_ < bytes_.size() ? bytes_[pos_] : '\0';
}

void FoamListReader::expect(char c)
{
    skipSpace();
    if (pos_ >= bytes_.size() || bytes_[pos_] != c)
    {
        fail(std::string("expected '") + c + "', found " + describe(bytes_, pos_));
    }
    ++pos_;
}

std::string FoamListReader::readWord()
{
    skipSpace();
    const std::size_t n = bytes_.size();
    if (pos_ < n && bytes_[pos_] == '"')
    {
        // A quoted string, returned without its quotes.
        std::string text;
        std::size_t i = pos_ + 1;
        for (; i < n && bytes_[i] != '"'; ++i)
        {
            if (bytes_[i] == '\\' && i + 1 < n)
            {
                ++i;
            }
            text += bytes_[i];
        }
        if (i >= n)
        {
            fail("unterminated string");
        }
        pos_ = i + 1;
        return text;
    }
    const std::size_t start = pos_;
    while (pos_ < n && !isDelimiter(bytes_[pos_]))
    {
        ++pos_;
    }
    if (pos_ == start)
    {
        fail("expected a word, found " + describe(bytes_, pos_));
    }
    return bytes_.substr(start, pos_ - start);
}

FoamLabel FoamListReader::readLabel()
{
    skipSpace();
    const char* begin = bytes_.data() + pos_;
    const char* end = bytes_.data() + bytes_.size();
    std::int64_t value = 0;
    const auto [next, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc() && (value < INT32_MIN || value > INT32_MAX)))
    {
        fail("label " + describe(bytes_, pos_) + " does not fit a 32-bit label (label=32)");
    }
    if (ec != std::errc() || (next < end && !isNumberEnd(*next)))
    {
        fail("expected a label, found " + describe(bytes_, pos_));
    }
    pos_ = static_cast<std::size_t>(next - bytes_.data());
    return static_cast<FoamLabel>(value);
}

double FoamListReader::readScalar()
{
    skipSpace();
    const char* begin = bytes_.data() + pos_;
    const char* end = bytes_.data() + bytes_.size();
    if (begin < end && *begin == '+')
    {
        ++begin; // from_chars takes no leading '+', OpenFOAM's reader does
    }
    double value = 0;
    const auto [next, ec] = std::from_chars(begin, end, value);
    if ((ec != std::errc() && ec != std::errc::result_out_of_range) ||
        (next < end && !isNumberEnd(*next)))
    {
        fail("expected a scalar, found " + describe(bytes_, pos_));
    }
    if (ec == std::errc::result_out_of_range)
    {
        // Too small for a double (e.g. 1e-400) reads as zero, as strtod and OpenFOAM read it;
        // too large (1e400) is an error.
        const std::string_view text(begin, static_cast<std::size_t>(next - begin));
        const std::size_t e = text.find_first_of("eE");
        if (e == std::string_view::npos || e + 1 >= text.size() || text[e + 1] != '-')
        {
            fail("scalar " + describe(bytes_, pos_) + " is out of the range of a 64-bit scalar");
        }
        value = *begin == '-' ? -0.0 : 0.0;
    }
    pos_ = static_cast<std::size_t>(next - bytes_.data());
    return value;
}

std::string FoamListReader::readValueText()
{
    skipSpace();
    const std::size_t start = pos_;
    const std::size_t n = bytes_.size();
    std::string text;
    int depth = 0;
    while (pos_ < n)
    {
        const char c = bytes_[pos_];
        if (c == '"')
        {
            const std::size_t close = bytes_.find('"', pos_ + 1);
            if (close == std::string::npos)
            {
                fail("unterminated string");
            }
            text.append(bytes_, pos_, close + 1 - pos_);
            pos_ = close + 1;
            continue;
        }
        if (c == '/' && pos_ + 1 < n && (bytes_[pos_ + 1] == '/' || bytes_[pos_ + 1] == '*'))
        {
            skipSpace();
            text += ' ';
            continue;
        }
        if (c == '(' || c == '{' || c == '[')
        {
            ++depth;
        }
        else if (c == ')' || c == '}' || c == ']')
        {
            if (--depth < 0)
            {
                fail(std::string("unbalanced '") + c + "'");
            }
        }
        else if (c == ';' && depth == 0)
        {
            ++pos_;
            while (!text.empty() && isSpace(text.back()))
            {
                text.pop_back();
            }
            return text;
        }
        text += c;
        ++pos_;
    }
    failAt(start, "missing ';' at the end of the entry");
}

void FoamListReader::skipBlock(char open)
{
    const char close = open == '(' ? ')' : open == '[' ? ']' : '}';
    expect(open);
    const std::size_t start = pos_ - 1;
    const std::size_t n = bytes_.size();
    int depth = 1;
    while (depth > 0)
    {
        skipSpace();
        if (pos_ >= n)
        {
            failAt(start,
                   std::string("unterminated '") + open + "' block: no closing '" + close + "'");
        }
        const char c = bytes_[pos_];
        if (c == '"')
        {
            readWord();
            continue;
        }
        depth += c == open ? 1 : c == close ? -1 : 0;
        ++pos_;
    }
}

void FoamListReader::parseHeader()
{
    pos_ = 0;
    skipSpace();
    const std::size_t start = pos_;
    if (bytes_.compare(pos_, 8, "FoamFile") != 0)
    {
        // No header: OpenFOAM warns and reads the body as ascii.
        pos_ = start;
        return;
    }
    pos_ += 8;
    expect('{');
    while (true)
    {
        skipSpace();
        if (pos_ >= bytes_.size())
        {
            failAt(start, "unterminated FoamFile header");
        }
        if (bytes_[pos_] == '}')
        {
            ++pos_;
            break;
        }
        const std::string key = readWord();
        std::string value = readValueText();
        if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
        {
            value = value.substr(1, value.size() - 2);
        }
        if (key == "format")
        {
            header_.format = value;
        }
        else if (key == "class")
        {
            header_.className = value;
        }
        else if (key == "object")
        {
            header_.object = value;
        }
        else if (key == "location")
        {
            header_.location = value;
        }
        else if (key == "note")
        {
            header_.note = value;
        }
        else if (key == "arch")
        {
            header_.arch = value;
        }
    }
    if (header_.format != "ascii" && header_.format != "binary")
    {
        failAt(start, "unknown format \"" + header_.format + "\" (expected ascii or binary)",
               "format");
    }
    if (header_.binary())
    {
        checkArch();
    }
}

void FoamListReader::checkArch()
{
    const std::string& arch = header_.arch;
    bool supported = true;
    std::size_t begin = 0;
    while (begin <= arch.size())
    {
        std::size_t end = arch.find(';', begin);
        if (end == std::string::npos)
        {
            end = arch.size();
        }
        const std::string item = arch.substr(begin, end - begin);
        if (item == "MSB" || (item.rfind("label=", 0) == 0 && item != "label=32") ||
            (item.rfind("scalar=", 0) == 0 && item != "scalar=64"))
        {
            supported = false;
        }
        begin = end + 1;
    }
    if (!supported)
    {
        failAt(0,
               "unsupported binary arch \"" + arch +
                   "\": ScourSPH reads binary files of arch \"LSB;label=32;scalar=64\" only "
                   "(little-endian, 32-bit labels, 64-bit scalars)",
               "arch");
    }
}

FoamListReader::Opener FoamListReader::readOpener(const char* what)
{
    skipSpace();
    Opener opener{-1, false, pos_};
    const std::size_t n = bytes_.size();
    if (pos_ < n && bytes_[pos_] >= '0' && bytes_[pos_] <= '9')
    {
        const FoamLabel count = readLabel();
        if (count > maxEntries_)
        {
            fail("list of " + std::to_string(count) + " entries is longer than the limit of " +
                 std::to_string(maxEntries_));
        }
        opener.count = count;
        skipSpace();
        if (pos_ < n && bytes_[pos_] == '(')
        {
            ++pos_;
            return opener;
        }
        if (pos_ < n && bytes_[pos_] == '{')
        {
            ++pos_;
            opener.uniform = true;
            return opener;
        }
        fail(std::string("expected '(' or '{' after the size of the ") + what + " list, found " +
             describe(bytes_, pos_));
    }
    if (pos_ < n && bytes_[pos_] == '(')
    {
        if (header_.binary())
        {
            fail(std::string("binary ") + what + " list without a size");
        }
        ++pos_;
        return opener;
    }
    fail(std::string("expected a ") + what + " list, found " + describe(bytes_, pos_));
}

void FoamListReader::readRaw(void* dest, std::size_t count, std::size_t entryBytes,
                             std::size_t listPos)
{
    const std::size_t need = count * entryBytes;
    if (bytes_.size() - pos_ < need)
    {
        failAt(listPos, "truncated binary list: expected " + std::to_string(count) +
                            " entries of " + std::to_string(entryBytes) + " bytes, the file has " +
                            std::to_string(bytes_.size() - pos_) + " bytes left");
    }
    if (need > 0)
    {
        std::memcpy(dest, bytes_.data() + pos_, need);
    }
    pos_ += need;
}

void FoamListReader::checkRawEnd(char close, const Opener& opener)
{
    if (pos_ >= bytes_.size() || bytes_[pos_] != close)
    {
        failAt(opener.pos,
               "binary list of " + std::to_string(opener.count) + " entries does not end with '" +
                   close + "' where expected (" +
                   (pos_ >= bytes_.size() ? "truncated file" : "wrong size, or another arch") +
                   ")");
    }
    ++pos_;
}

std::size_t FoamListReader::reserveFor(std::int64_t count, std::size_t minCharsPerEntry) const
{
    // Never trust a count for a huge allocation: the bytes left bound the entries present.
    const std::size_t bound = (bytes_.size() - pos_) / minCharsPerEntry + 1;
    return std::min(static_cast<std::size_t>(count), bound);
}

template <class T, class Parse>
std::vector<T> FoamListReader::readContiguousList(const char* what, Parse parseAscii)
{
    static_assert(std::is_trivially_copyable<T>::value, "raw binary entries");
    const Opener opener = readOpener(what);
    const bool binary = header_.binary();
    std::vector<T> list;
    if (opener.uniform)
    {
        T value{};
        if (binary)
        {
            readRaw(&value, 1, sizeof(T), opener.pos);
            checkRawEnd('}', opener);
        }
        else
        {
            value = parseAscii();
            expect('}');
        }
        list.assign(static_cast<std::size_t>(opener.count), value);
        return list;
    }
    if (binary)
    {
        // Check the size before allocating, so a corrupt count never allocates gigabytes.
        const std::size_t count = static_cast<std::size_t>(opener.count);
        if ((bytes_.size() - pos_) / sizeof(T) < count)
        {
            readRaw(nullptr, count, sizeof(T), opener.pos); // throws "truncated binary list"
        }
        list.resize(count);
        readRaw(list.data(), count, sizeof(T), opener.pos);
        checkRawEnd(')', opener);
        return list;
    }
    const std::size_t n = bytes_.size();
    if (opener.count >= 0)
    {
        list.reserve(reserveFor(opener.count, 2));
        for (std::int64_t i = 0; i < opener.count; ++i)
        {
            skipSpace();
            if (pos_ >= n)
            {
                failAt(opener.pos, "truncated list: expected " + countText(opener.count, what) +
                                       " entries, the file ends after " + std::to_string(i));
            }
            if (bytes_[pos_] == ')')
            {
                fail("list of " + countText(opener.count, what) + " entries ends after " +
                     std::to_string(i));
            }
            list.push_back(parseAscii());
        }
        expect(')');
    }
    else
    {
        while (true)
        {
            skipSpace();
            if (pos_ >= n)
            {
                failAt(opener.pos, std::string("truncated ") + what + " list: no closing ')'");
            }
            if (bytes_[pos_] == ')')
            {
                ++pos_;
                break;
            }
            list.push_back(parseAscii());
        }
    }
    return list;
}

std::vector<FoamLabel> FoamListReader::readLabelList(FoamLabel minLabel, FoamLabel maxLabel)
{
    const auto outOfRange = [&](FoamLabel value, std::size_t entry)
    {
        return "label " + std::to_string(value) + " of entry " + std::to_string(entry) +
               " is out of the range [" + std::to_string(minLabel) + ", " +
               std::to_string(maxLabel) + "]";
    };
    std::size_t entry = 0;
    std::vector<FoamLabel> list = readContiguousList<FoamLabel>(
        "label",
        [&]()
        {
            const FoamLabel value = readLabel();
            if (value < minLabel || value > maxLabel)
            {
                fail(outOfRange(value, entry)); // pos_ is at the end of the label: its line
            }
            ++entry;
            return value;
        });
    if (header_.binary())
    {
        for (std::size_t i = 0; i < list.size(); ++i)
        {
            if (list[i] < minLabel || list[i] > maxLabel)
            {
                fail(outOfRange(list[i], i) + " (binary list ending here)");
            }
        }
    }
    return list;
}

std::vector<double> FoamListReader::readScalarList()
{
    return readContiguousList<double>("scalar", [&]() { return readScalar(); });
}

FoamVector FoamListReader::readVectorAscii()
{
    expect('(');
    FoamVector v;
    v[0] = readScalar();
    v[1] = readScalar();
    v[2] = readScalar();
    expect(')');
    return v;
}

std::vector<FoamVector> FoamListReader::readVectorList()
{
    return readContiguousList<FoamVector>("vector", [&]() { return readVectorAscii(); });
}

std::vector<FoamSymmTensor> FoamListReader::readSymmTensorList()
{
    return readContiguousList<FoamSymmTensor>("symmTensor",
                                              [&]()
                                              {
                                                  expect('(');
                                                  FoamSymmTensor t;
                                                  for (double& c : t)
                                                  {
                                                      c = readScalar();
                                                  }
                                                  expect(')');
                                                  return t;
                                              });
}

CompactFaceList FoamListReader::readFaceList(FoamLabel maxPointLabel)
{
    CompactFaceList faces;
    if (header_.className == "faceCompactList")
    {
        const std::size_t offsetsPos = pos_;
        faces.offsets = readLabelList(0, INT32_MAX);
        faces.labels = readLabelList(0, maxPointLabel);
        bool ok = !faces.offsets.empty() && faces.offsets.front() == 0 &&
                  static_cast<std::size_t>(faces.offsets.back()) == faces.labels.size();
        for (std::size_t i = 1; ok && i < faces.offsets.size(); ++i)
        {
            ok = faces.offsets[i] >= faces.offsets[i - 1];
        }
        if (!ok)
        {
            skipSpace();
            failAt(offsetsPos, "faceCompactList offsets (" + std::to_string(faces.offsets.size()) +
                                   " entries) are not an increasing list from 0 to the number "
                                   "of point labels (" +
                                   std::to_string(faces.labels.size()) + ")");
        }
        return faces;
    }

    const Opener opener = readOpener("face");
    if (opener.uniform)
    {
        fail("a uniform face list is not a mesh face list");
    }
    const bool binary = header_.binary();
    const std::size_t n = bytes_.size();
    if (opener.count >= 0)
    {
        faces.offsets.reserve(reserveFor(opener.count, 4) + 1);
    }
    for (std::int64_t f = 0; opener.count < 0 || f < opener.count; ++f)
    {
        skipSpace();
        if (pos_ >= n)
        {
            failAt(opener.pos, "truncated face list: expected " +
                                   (opener.count >= 0 ? std::to_string(opener.count) : "more") +
                                   " faces, the file ends after " + std::to_string(f));
        }
        if (bytes_[pos_] == ')')
        {
            if (opener.count < 0)
            {
                break;
            }
            fail("face list of " + std::to_string(opener.count) + " faces ends after " +
                 std::to_string(f));
        }
        const std::size_t facePos = pos_;
        std::int64_t size = -1;
        if (bytes_[pos_] != '(')
        {
            size = readLabel();
            if (size < 0)
            {
                fail("negative face size " + std::to_string(size));
            }
        }
        if (binary)
        {
            if (size < 0)
            {
                fail("binary face without a size");
            }
            expect('(');
            const std::size_t start = faces.labels.size();
            if ((n - pos_) / labelBytes < static_cast<std::size_t>(size))
            {
                readRaw(nullptr, static_cast<std::size_t>(size), labelBytes, facePos);
            }
            faces.labels.resize(start + static_cast<std::size_t>(size));
            readRaw(faces.labels.data() + start, static_cast<std::size_t>(size), labelBytes,
                    facePos);
            if (pos_ >= n || bytes_[pos_] != ')')
            {
                failAt(facePos, "binary face " + std::to_string(f) + " of " + std::to_string(size) +
                                    " labels does not end with ')'");
            }
            ++pos_;
            for (std::size_t i = start; i < faces.labels.size(); ++i)
            {
                if (faces.labels[i] < 0 || faces.labels[i] > maxPointLabel)
                {
                    failAt(facePos, "point label " + std::to_string(faces.labels[i]) + " of face " +
                                        std::to_string(f) + " is out of the range [0, " +
                                        std::to_string(maxPointLabel) + "]");
                }
            }
        }
        else
        {
            expect('(');
            std::int64_t read = 0;
            while (size < 0 || read < size)
            {
                skipSpace();
                if (pos_ < n && bytes_[pos_] == ')' && size < 0)
                {
                    break;
                }
                if (pos_ >= n || bytes_[pos_] == ')')
                {
                    fail("face " + std::to_string(f) + " of " + std::to_string(size) +
                         " labels ends after " + std::to_string(read));
                }
                const FoamLabel label = readLabel();
                if (label < 0 || label > maxPointLabel)
                {
                    fail("point label " + std::to_string(label) + " of face " + std::to_string(f) +
                         " is out of the range [0, " + std::to_string(maxPointLabel) + "]");
                }
                faces.labels.push_back(label);
                ++read;
            }
            expect(')');
        }
        if (faces.labels.size() > static_cast<std::size_t>(INT32_MAX))
        {
            fail("more than 2^31 face labels do not fit label=32 offsets");
        }
        faces.offsets.push_back(static_cast<FoamLabel>(faces.labels.size()));
    }
    expect(')');
    return faces;
}

std::vector<CloudPosition> FoamListReader::readCloudPositions()
{
    const Opener opener = readOpener("position");
    if (opener.uniform)
    {
        fail("a uniform list is not a cloud positions list");
    }
    const bool binary = header_.binary();
    const std::size_t n = bytes_.size();
    std::vector<CloudPosition> list;
    if (opener.count >= 0)
    {
        list.reserve(reserveFor(opener.count, binary ? positionBytes + 2 : 9));
    }
    for (std::int64_t i = 0; opener.count < 0 || i < opener.count; ++i)
    {
        skipSpace();
        if (pos_ >= n)
        {
            failAt(opener.pos, "truncated positions list: expected " +
                                   (opener.count >= 0 ? std::to_string(opener.count) : "more") +
                                   " particles, the file ends after " + std::to_string(i));
        }
        if (bytes_[pos_] == ')')
        {
            if (opener.count < 0)
            {
                break;
            }
            fail("positions list of " + std::to_string(opener.count) + " particles ends after " +
                 std::to_string(i));
        }
        CloudPosition p{};
        if (binary)
        {
            const std::size_t at = pos_;
            expect('(');
            char raw[positionBytes];
            readRaw(raw, 1, positionBytes, at);
            std::memcpy(p.position.data(), raw, 3 * scalarBytes);
            std::memcpy(&p.cell, raw + 3 * scalarBytes, labelBytes);
            if (pos_ >= n || bytes_[pos_] != ')')
            {
                failAt(at, "binary particle " + std::to_string(i) +
                               " does not end with ')' after its 28 bytes");
            }
            ++pos_;
        }
        else
        {
            p.position = readVectorAscii();
            p.cell = readLabel();
        }
        list.push_back(p);
    }
    expect(')');
    return list;
}

void FoamListReader::seekKeyword(std::string_view keyword)
{
    int depth = 0;
    const std::size_t n = bytes_.size();
    while (true)
    {
        skipSpace();
        if (pos_ >= n)
        {
            fail("keyword " + std::string(keyword) + " is undefined", std::string(keyword));
        }
        const char c = bytes_[pos_];
        if (c == '{' || c == '(' || c == '[')
        {
            ++depth;
            ++pos_;
        }
        else if (c == '}' || c == ')' || c == ']')
        {
            --depth;
            ++pos_;
        }
        else if (c == ';')
        {
            ++pos_;
        }
        else
        {
            const bool quoted = c == '"';
            const std::string word = readWord();
            if (!quoted && depth == 0 && word == keyword)
            {
                return;
            }
        }
    }
}

} // namespace scour
