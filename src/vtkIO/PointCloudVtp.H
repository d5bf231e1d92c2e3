#pragma once
// A particle cloud as VTK XML PolyData: one point and one vertex cell per particle (so ParaView
// shows them with any representation), point data arrays (Float64 for scalars and vectors,
// Int32 for labels: exact, unlike foamToVTK's Float32) and the time as field data TimeValue.
// Written by vtkXMLPolyDataWriter in appended raw binary with zlib compression, into a
// temporary file renamed into place, so a reader never sees a half-written file.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace scour::vtkIO
{

struct PointCloud
{
    struct Field
    {
        std::string name;
        int nComponents = 1;        // 1 or 3 (or any)
        std::vector<double> values; // nComponents per point (empty for a label field)
        std::vector<std::int32_t> labels;
    };

    std::vector<std::array<double, 3>> points;
    std::vector<Field> fields;
    double time = 0;

    // FatalError unless the length matches the number of points.
    void addScalar(const std::string& name, std::vector<double> values);
    void addVector(const std::string& name, const std::vector<std::array<double, 3>>& values);
    void addLabel(const std::string& name, std::vector<std::int32_t> values);
};

// False in a build without VTK (VTK not found or SCOUR_ENABLE_VTK=OFF at configure time), where
// writeVtp raises a FatalError saying so (callers check this first: scourSphFoam's writeVTK).
bool vtpWriterBuilt();

// FatalError when VTK fails to write.
void writeVtp(const std::filesystem::path& file, const PointCloud& cloud);

} // namespace scour::vtkIO
