#pragma once
// "<time>/uniform/time": the time state OpenFOAM restarts from and foamToVTK takes its file
// index from (openfoam-interop.md section 2: without it separate foamToVTK runs overwrite each
// other's "_0" files).

#include "output/TimeDirectoryWriter.H"
#include "output/WriteOptions.H"

#include <cstdint>
#include <string>

namespace scour
{

struct UniformTime
{
    // The time value as OpenFOAM writes it: formatted with the case's timeFormat at 18
    // significant digits (e.g. "0.0100000000000000002"); TimeControl::uniformTime() fills it.
    std::string value;
    std::string name;       // the time directory name
    std::int64_t index = 0; // the time-step index
    double deltaT = 0;      // the last time step
    double deltaT0 = 0;     // the one before it
};

// The file's text (always ascii, as OpenFOAM writes it); deltaT and deltaT0 are written with
// "precision" significant digits (writePrecision).
std::string uniformTimeText(const UniformTime& time, const std::string& location, int precision);

// Writes "uniform/time" into "dir" (never compressed: OpenFOAM writes this file uncompressed).
void writeUniformTime(TimeDirectoryWriter& dir, const UniformTime& time,
                      const WriteOptions& options);

} // namespace scour
