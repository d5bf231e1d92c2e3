// vtkIO: the .vtp read back by VTK's own reader (points exact, one vertex per point, arrays and
// TimeValue), and the .vtp.series index across a restart.

#include "PointCloudVtp.H"
#include "VtpSeries.H"
#include "errors/FatalError.H"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

using namespace scour::vtkIO;
namespace fs = std::filesystem;

TEST(VtkIO, PointCloudReadsBackExactly)
{
    const fs::path d = fs::temp_directory_path() / "scourVtkIO";
    fs::remove_all(d);
    PointCloud pc;
    pc.points = {{0.1, 0.2, 0.3}, {1.0 / 3.0, -2.5, 1e-9}};
    pc.time = 0.05;
    pc.addScalar("rho", {1000.25, 999.0 + 1.0 / 7.0});
    pc.addVector("U", {{1, 2, 3}, {4, 5, 6}});
    pc.addLabel("origId", {11, 12});
    EXPECT_THROW(pc.addScalar("p", {1.0}), scour::FatalError); // length checked
    writeVtp(d / "c_3.vtp", pc);
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName((d / "c_3.vtp").string().c_str());
    r->Update();
    vtkPolyData* out = r->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), 2);
    EXPECT_EQ(out->GetNumberOfVerts(), 2);
    double x[3];
    out->GetPoint(1, x);
    EXPECT_EQ(x[0], 1.0 / 3.0); // Float64: exact
    EXPECT_EQ(x[2], 1e-9);
    EXPECT_EQ(out->GetPointData()->GetArray("rho")->GetTuple1(1), 999.0 + 1.0 / 7.0);
    EXPECT_EQ(out->GetPointData()->GetArray("U")->GetComponent(1, 2), 6.0);
    EXPECT_EQ(out->GetPointData()->GetArray("origId")->GetTuple1(0), 11.0);
    EXPECT_EQ(out->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 0.05);
    fs::remove_all(d);
}

TEST(VtkIO, SeriesKeepsTimesUpToARestartAndReplacesLaterOnes)
{
    const fs::path d = fs::temp_directory_path() / "scourVtkIOSeries";
    fs::remove_all(d);
    fs::create_directories(d);
    {
        VtpSeries s(d / "sph.vtp.series");
        s.add("sph_0.vtp", 0);
        s.add("sph_10.vtp", 0.1);
        s.add("sph_20.vtp", 0.2);
        s.write();
    }
    VtpSeries s(d / "sph.vtp.series");
    ASSERT_EQ(s.items().size(), 3u);
    EXPECT_EQ(s.items()[1].name, "sph_10.vtp");
    EXPECT_EQ(s.items()[1].time, 0.1);
    s.truncateAfter(0.1); // restart from 0.1
    s.add("sph_21.vtp", 0.2);
    ASSERT_EQ(s.items().size(), 3u);
    EXPECT_EQ(s.items()[2].name, "sph_21.vtp");
    EXPECT_EQ(VtpSeries::text({{"a_1.vtp", 0.5}}),
              "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n"
              "    { \"name\" : \"a_1.vtp\", \"time\" : 0.5 }\n  ]\n}\n");
    fs::remove_all(d);
}
