#pragma once
// The text that opens and closes every file OpenFOAM writes: the banner comment, the FoamFile
// header dictionary and the separator lines.  OpenFOAM's readers only require the FoamFile
// dictionary (openfoam-interop.md section 3: without it foamToVTK ignores a cloudProperties file);
// the banner and separators are written so that our files look like the ones OpenFOAM writes.

#include "output/WriteOptions.H"

#include <string>
#include <string_view>

namespace scour
{

// The architecture string of Debian's OpenFOAM v1912 (32-bit labels, double scalars): binary
// files must carry it, and their raw data must have exactly that layout.
inline constexpr std::string_view foamBinaryArch = "LSB;label=32;scalar=64";

// The banner comment block (7 lines, each ending in a newline).
std::string foamBanner();

// The FoamFile header dictionary (version 2.0, format, arch when binary, class, location when
// not empty, object), preceded by the banner and followed by the "// * * *" separator line and
// one blank line: what OpenFOAM writes before a file's entries.
std::string foamFileHeader(std::string_view className, std::string_view location,
                           std::string_view object, StreamFormat format);

// The closing "// ****" line OpenFOAM ends its files with (preceded by two newlines).
std::string foamFileFooter();

// A dictionary entry "keyword<padding>value;" with the keyword padded to 16 columns, the way
// OpenFOAM aligns its entries (the value is written as given).
std::string foamEntry(std::string_view keyword, std::string_view value, int indent = 0);

// True when "name" can be written as an OpenFOAM word (file, field, cloud and patch names):
// not empty, no whitespace, no quotes, no ; { } ( ) [ ] / \ and no control characters.
bool isValidFoamWord(std::string_view name);

} // namespace scour
