#pragma once
// Fast reader of OpenFOAM list files: polyMesh points/faces/owner/neighbour, lagrangian cloud
// fields and positions, and the list part of field files (internalField nonuniform List<T>).
//
// What it reads (see ../shared/docs/openfoam-interop.md sections 3 and 5):
//   * the FoamFile header (format ascii|binary, class, arch, object, location, note); comments
//     `//` and `/* */` anywhere between tokens;
//   * lists as `N ( ... )`, `N(...)`, `( ... )` without a count (ascii), the uniform `N{v}` and the
//     empty `0()`; entries labels, scalars, vectors `(x y z)`, faces `N(a b c)`, cloud positions
//     `(x y z) celli`;
//   * binary lists: raw little-endian data right after `(` and up to `)`, for the only layout
//     Debian's OpenFOAM writes, arch "LSB;label=32;scalar=64"; any other arch is a FatalIOError;
//   * faceCompactList (two lists: offsets then point labels), ascii or binary;
//   * `X.gz` transparently (streams/FileContents.H).
//
// Numbers are parsed by hand with std::from_chars on the file's bytes, with no token objects, so a
// list is read at tens of millions of entries per second.  Every malformed or truncated input ends
// in a FatalIOError naming the file and line; nothing reads past the end of the bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace scour
{

// A label of a "label=32" file.
using FoamLabel = std::int32_t;
// An OpenFOAM vector (x y z) of a "scalar=64" file.
using FoamVector = std::array<double, 3>;
using FoamSymmTensor = std::array<double, 6>; // xx xy xz yy yz zz

// The entries of a FoamFile header that the readers need.
struct FoamFileHeader
{
    std::string format = "ascii"; // "ascii" or "binary"
    std::string className;        // e.g. labelList, faceCompactList, volVectorField
    std::string object;
    std::string location;
    std::string note; // the owner/neighbour "nPoints:.. nCells:.." note, empty when absent
    std::string arch; // empty when absent (then the native LSB;label=32;scalar=64 is assumed)
    bool binary() const { return format == "binary"; }
};

// Faces in compact form: face f has the point labels labels[offsets[f]] .. labels[offsets[f+1]-1].
struct CompactFaceList
{
    std::vector<FoamLabel> offsets{0};
    std::vector<FoamLabel> labels;
    std::size_t size() const { return offsets.size() - 1; }
};

// One entry `(x y z) celli` of a lagrangian `positions` file (the pre-1706 compatibility layout).
struct CloudPosition
{
    FoamVector position;
    FoamLabel cell;
};

class FoamListReader
{
public:
    // Reads "file" (or "file.gz") and its FoamFile header.
    explicit FoamListReader(const std::filesystem::path& file);
    // Reads bytes already in memory; fileName is used in error messages only.
    FoamListReader(std::string bytes, std::string fileName);

    const FoamFileHeader& header() const { return header_; }

    // Lists longer than this are a FatalIOError (default: the label=32 limit).  Only a uniform
    // list `N{v}` allocates more than its bytes; callers that know the size to expect (or a
    // fuzzer) bound the memory a corrupt count can ask for with it.
    void limitEntries(std::int64_t maxEntries) { maxEntries_ = maxEntries; }
    const std::string& fileName() const { return fileName_; }

    // The next list in the file.  Labels are checked against [minLabel, maxLabel]
    // (a FatalIOError names the offending entry).
    std::vector<FoamLabel> readLabelList(FoamLabel minLabel = INT32_MIN,
                                         FoamLabel maxLabel = INT32_MAX);
    std::vector<double> readScalarList();
    std::vector<FoamVector> readVectorList();
    std::vector<FoamSymmTensor> readSymmTensorList(); // symmTensorField entries
    // A faceList (`N(a b c ...)` entries) or, when the header's class is faceCompactList, the two
    // lists offsets and labels.  Point labels are checked against [0, maxPointLabel].
    CompactFaceList readFaceList(FoamLabel maxPointLabel = INT32_MAX);
    // A Cloud `positions` list: `(x y z) celli` entries (binary: `(` 3 float64 + int32 `)`).
    std::vector<CloudPosition> readCloudPositions();

    // Field files: moves past the next top-level keyword (brace depth 0) from the current
    // position, e.g. seekKeyword("internalField") then readWord() == "nonuniform".
    void seekKeyword(std::string_view keyword);
    // Small token readers for the dictionary-like parts (the polyMesh boundary file, field files).
    std::string readWord(); // a word: up to white space or one of ;(){}[]"
    FoamLabel readLabel();  // an ascii label
    double readScalar();    // an ascii scalar
    void expect(char c);    // the next non-blank character must be c
    char peek();            // the next non-blank character ('\0' at the end of the input)
    bool atEnd();           // only white space and comments are left
    // Skips a `{ ... }` block, or `( ... )` or `[ ... ]` for open '(' or '[' (nested blocks,
    // strings and comments included).
    void skipBlock(char open = '{');
    // The bytes read (decompressed) and the current offset into them.
    const std::string& bytes() const { return bytes_; }
    std::size_t position() const { return pos_; }
    // The raw text of the entry value up to (not including) the next ';' at bracket depth 0;
    // the ';' is consumed.
    std::string readValueText();

    // The 1-based line of the current position.
    int line() const { return lineOf(pos_); }
    // The 1-based line of the byte offset "pos".
    int lineOf(std::size_t pos) const;
    // Throws FatalIOError "message" with the file name and the current line.
    [[noreturn]] void fail(const std::string& message, const std::string& keyword = "") const;

private:
    void parseHeader();
    void checkArch();
    void skipSpace();
    [[noreturn]] void failAt(std::size_t pos, const std::string& message,
                             const std::string& keyword = "") const;

    // The list opener: returns the count (-1 when none) and whether it is uniform (`N{`).
    struct Opener
    {
        std::int64_t count;
        bool uniform;
        std::size_t pos; // where the list starts, for error messages
    };
    Opener readOpener(const char* what);
    void readRaw(void* dest, std::size_t count, std::size_t entryBytes, std::size_t listPos);
    void checkRawEnd(char close, const Opener& opener);
    std::size_t reserveFor(std::int64_t count, std::size_t minCharsPerEntry) const;

    template <class T, class Parse>
    std::vector<T> readContiguousList(const char* what, Parse parseAscii);
    FoamVector readVectorAscii();

    std::string bytes_;
    std::string fileName_;
    std::size_t pos_ = 0;
    FoamFileHeader header_;
    std::int64_t maxEntries_ = INT32_MAX;
};

} // namespace scour
