#pragma once
// The bodies of OpenFOAM lists of primitives, in both stream formats, appended to a string:
//   ascii:  "N\n(\nv0\nv1\n...\n)"          vectors and tensors as "(x y z)"
//   binary: "N\n(" raw little-endian data ")"   (int32 labels, float64 scalars, no separators)
// The binary layout is the one foamFormatConvert v1912 writes (checked byte by byte, see
// openfoam-interop.md sections 3 and 5).  Non-finite values are refused: OpenFOAM cannot read
// "nan" or "inf" back, so a file holding them would be unreadable.

#include "output/WriteOptions.H"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace scour
{

// Appends a scalar in OpenFOAM's ascii form: the shortest "%g" rendering with "precision"
// significant digits (what an std::ostream with that precision prints).
void appendScalar(std::string& out, double value, int precision);

// Appends "(c0 c1 ... cn-1)".
void appendComponents(std::string& out, const double* components, int nComponents, int precision);

// Appends the list "N\n(...)" of "count" elements of "nComponents" doubles each (stored one
// element after the other).  nComponents == 1 writes bare scalars in ascii unless
// "parenthesise" is set (sphericalTensor, which OpenFOAM writes as "(ii)").
// "what" names the data in the error raised for a non-finite value.
void appendScalarList(std::string& out, const double* data, std::size_t count, int nComponents,
                      const WriteOptions& options, std::string_view what,
                      bool parenthesise = false);

// Appends the list "N\n(...)" of int32 labels.
void appendLabelList(std::string& out, const std::int32_t* data, std::size_t count,
                     StreamFormat format);

// Appends "n" raw bytes.
void appendRaw(std::string& out, const void* data, std::size_t n);

// Beyond 17 significant digits a double prints no new information; 30 leaves room for users who
// ask for more, as OpenFOAM accepts any writePrecision.
inline constexpr int maxWritePrecision = 30;

// FatalError naming "what" unless 1 <= options.precision <= maxWritePrecision.
void checkWriteOptions(const WriteOptions& options, std::string_view what);

// FatalError naming "what" and the element index if any of the values is NaN or infinite.
void checkFinite(const double* data, std::size_t n, int nComponents, std::string_view what);

} // namespace scour
