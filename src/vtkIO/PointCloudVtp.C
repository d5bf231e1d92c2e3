#include "PointCloudVtp.H"

#include "errors/FatalError.H"

#ifdef SCOUR_HAVE_VTK
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <unistd.h>
#endif

namespace scour::vtkIO
{

namespace fs = std::filesystem;

namespace
{
void checkLength(std::size_t got, std::size_t want, const std::string& name)
{
    if (got != want)
    {
        throw FatalError("VTK point cloud: field " + name + " has " + std::to_string(got) +
                         " values for " + std::to_string(want) + " points");
    }
}
} // namespace

void PointCloud::addScalar(const std::string& name, std::vector<double> values)
{
    checkLength(values.size(), points.size(), name);
    fields.push_back(Field{name, 1, std::move(values), {}});
}

void PointCloud::addVector(const std::string& name,
                           const std::vector<std::array<double, 3>>& values)
{
    checkLength(values.size(), points.size(), name);
    Field f{name, 3, {}, {}};
    f.values.reserve(3 * values.size());
    for (const auto& v : values)
    {
        f.values.insert(f.values.end(), v.begin(), v.end());
    }
    fields.push_back(std::move(f));
}

void PointCloud::addLabel(const std::string& name, std::vector<std::int32_t> values)
{
    checkLength(values.size(), points.size(), name);
    fields.push_back(Field{name, 1, {}, std::move(values)});
}

bool vtpWriterBuilt()
{
#ifdef SCOUR_HAVE_VTK
    return true;
#else
    return false;
#endif
}

#ifndef SCOUR_HAVE_VTK
void writeVtp(const fs::path& file, const PointCloud&)
{
    throw FatalError("cannot write \"" + file.string() +
                     "\": this ScourSPH was built without VTK (VTK not found or "
                     "SCOUR_ENABLE_VTK=OFF at configure time); foamToVTK -lagrangian converts "
                     "the time directories instead");
}
#else
void writeVtp(const fs::path& file, const PointCloud& cloud)
{
    const vtkIdType n = static_cast<vtkIdType>(cloud.points.size());
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        const auto& x = cloud.points[std::size_t(i)];
        points->SetPoint(i, x[0], x[1], x[2]);
    }
    // One vertex per point: offsets 0..n, connectivity 0..n-1.
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);

    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetVerts(verts);
    for (const PointCloud::Field& f : cloud.fields)
    {
        if (f.values.empty() && (n == 0 || !f.labels.empty()))
        {
            vtkNew<vtkIntArray> a;
            a->SetName(f.name.c_str());
            a->SetNumberOfComponents(1);
            a->SetNumberOfTuples(n);
            for (vtkIdType i = 0; i < n; ++i)
            {
                a->SetValue(i, f.labels[std::size_t(i)]);
            }
            poly->GetPointData()->AddArray(a);
        }
        else
        {
            vtkNew<vtkDoubleArray> a;
            a->SetName(f.name.c_str());
            a->SetNumberOfComponents(f.nComponents);
            a->SetNumberOfTuples(n);
            for (vtkIdType i = 0; i < n * f.nComponents; ++i)
            {
                a->SetValue(i, f.values[std::size_t(i)]);
            }
            poly->GetPointData()->AddArray(a);
        }
    }
    vtkNew<vtkDoubleArray> time;
    time->SetName("TimeValue");
    time->SetNumberOfTuples(1);
    time->SetValue(0, cloud.time);
    poly->GetFieldData()->AddArray(time);

    fs::create_directories(file.parent_path());
    const fs::path tmp =
        file.parent_path() / ("." + file.filename().string() + "." + std::to_string(getpid()));
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(tmp.string().c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetHeaderTypeToUInt64();
    if (writer->Write() != 1)
    {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw FatalError("VTK: cannot write \"" + file.string() + "\"");
    }
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec)
    {
        throw FatalError("VTK: cannot rename \"" + tmp.string() + "\" to \"" + file.string() +
                         "\": " + ec.message());
    }
}
#endif

} // namespace scour::vtkIO
