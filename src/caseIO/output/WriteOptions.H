#pragma once
// How a file is written: controlDict's writeFormat, writePrecision and writeCompression.

namespace scour
{

enum class StreamFormat
{
    ascii,
    binary
};

struct WriteOptions
{
    StreamFormat format = StreamFormat::ascii;
    // Significant digits of floating-point values in ascii files (controlDict writePrecision;
    // OpenFOAM's default is 6).  Binary files always hold the exact doubles.
    int precision = 6;
    // writeCompression on: files are written gzip-compressed as "<name>.gz", which every OpenFOAM
    // tool reads transparently (openfoam-interop.md sections 1 and 3).
    bool compress = false;
};

} // namespace scour
