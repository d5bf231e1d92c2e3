// volScalarField / volVectorField files written by the library, read back by the real
// OpenFOAM v1912 tools: `postProcess -func probes` at known cells and foamToVTK, in ascii,
// binary and compressed ascii, with zeroGradient and calculated patch fields.
#include "FoamTestCase.H"

#include "output/TimeDirectoryWriter.H"
#include "output/UniformTimeWriter.H"
#include "output/VolFieldWriter.H"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>

using namespace scour;
using namespace scour::test;

namespace
{

// 20 x 10 x 1 cells on [0,2] x [0,1] x [0,0.1]: a 2-D case with an empty patch.
constexpr int nx = 20, ny = 10;
constexpr int nCells = nx * ny;
const std::vector<PatchInfo> patches{
    {"walls", "wall"}, {"bottom", "wall"}, {"top", "patch"}, {"frontAndBack", "empty"}};

double alphaOf(int i, int j)
{
    return 0.1234567891234 * (i + 1) + 0.00987654321 * j * j;
}
std::array<double, 3> UOf(int i, int j)
{
    return {std::sin(0.3 * i), std::cos(0.7 * j), 0.001 * (i + nx * j)};
}

// The cells probed, and their centres.
const std::vector<std::array<int, 2>> probedCells{{0, 0}, {17, 2}, {3, 6}, {19, 9}};
std::array<double, 3> centre(int i, int j)
{
    return {0.1 * (i + 0.5), 0.1 * (j + 0.5), 0.05};
}

// Rows of a probes output file: time, then nComponents values per probe.
std::vector<std::vector<double>> readProbeRows(const fs::path& file)
{
    std::vector<std::vector<double>> rows;
    std::istringstream in(readText(file));
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::replace(line.begin(), line.end(), '(', ' ');
        std::replace(line.begin(), line.end(), ')', ' ');
        std::istringstream values(line);
        std::vector<double> row;
        double v;
        while (values >> v)
        {
            row.push_back(v);
        }
        rows.push_back(row);
    }
    return rows;
}

class VolFieldsThroughOpenFOAM : public ::testing::Test
{
protected:
    void SetUp() override
    {
        caseDir_ = freshDir("volFields");
        // writePrecision 15: probes print 15 significant digits (column width 22).
        writeMinimalSystem(caseDir_, "writePrecision 15;\n");
        writeBoxBlockMeshDict(caseDir_, {0, 0, 0}, {2, 1, 0.1}, {nx, ny, 1},
                              {"walls wall", "walls wall", "bottom wall", "top patch",
                               "frontAndBack empty", "frontAndBack empty"});
        ASSERT_EQ(runInCase(caseDir_, "blockMesh"), 0) << logOf(caseDir_, "blockMesh");
        std::string probes = dictHeader("probes") +
                             "type probes;\nlibs (\"libsampling.so\");\nwriteControl timeStep;\n"
                             "writeInterval 1;\nfields (alpha U);\nprobeLocations\n(\n";
        for (const auto& c : probedCells)
        {
            const auto x = centre(c[0], c[1]);
            probes += "    (" + std::to_string(x[0]) + ' ' + std::to_string(x[1]) + ' ' +
                      std::to_string(x[2]) + ")\n";
        }
        writeText(caseDir_ / "system/probes", probes + ");\n");
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                alpha_.push_back(alphaOf(i, j));
                U_.push_back(UOf(i, j));
            }
        }
    }
    void TearDown() override { fs::remove_all(caseDir_); }

    void writeTime(const std::string& name, int index, const VolFieldOptions& options)
    {
        TimeDirectoryWriter dir(caseDir_, name);
        UniformTime t{name, name, index, 0.1, 0.1};
        writeUniformTime(dir, t, options.write);
        writeVolScalarField(dir, "alpha", patches, alpha_, options);
        VolFieldOptions vector = options;
        vector.dimensions = {0, 1, -1, 0, 0, 0, 0};
        writeVolVectorField(dir, "U", patches, U_, vector);
        dir.commit();
    }

    // Probe values at every time must be the cell values (a probe takes its cell's value,
    // openfoam-interop.md section 4).  Tolerance 1e-13 relative: the ascii files hold 15
    // significant digits and the probes print 15, so each step rounds by at most 5e-15.
    void checkProbes(const std::vector<double>& times)
    {
        ASSERT_EQ(runInCase(caseDir_, "postProcess -func probes"), 0)
            << logOf(caseDir_, "postProcess");
        const fs::path dir = caseDir_ / "postProcessing/probes" / formatTimeOf(times.front());
        const auto alphaRows = readProbeRows(dir / "alpha");
        const auto URows = readProbeRows(dir / "U");
        ASSERT_EQ(alphaRows.size(), times.size()) << logOf(caseDir_, "postProcess");
        ASSERT_EQ(URows.size(), times.size());
        for (std::size_t r = 0; r < times.size(); ++r)
        {
            ASSERT_EQ(alphaRows[r].size(), 1 + probedCells.size());
            ASSERT_EQ(URows[r].size(), 1 + 3 * probedCells.size());
            EXPECT_DOUBLE_EQ(alphaRows[r][0], times[r]);
            for (std::size_t p = 0; p < probedCells.size(); ++p)
            {
                const int i = probedCells[p][0], j = probedCells[p][1];
                const double a = alphaOf(i, j);
                EXPECT_NEAR(alphaRows[r][1 + p], a, 1e-13 * std::fabs(a)) << "probe " << p;
                const auto u = UOf(i, j);
                for (int d = 0; d < 3; ++d)
                {
                    EXPECT_NEAR(URows[r][1 + 3 * p + static_cast<std::size_t>(d)], u[d],
                                1e-13 * std::max(std::fabs(u[d]), 1e-3))
                        << "probe " << p << " component " << d;
                }
            }
        }
    }

    static std::string formatTimeOf(double t)
    {
        std::ostringstream s;
        s << t;
        return s.str();
    }

    // foamToVTK output is Float32: values within one float32 ulp (2^-23 relative).
    static void expectFloat32Near(double converted, double expected, const std::string& what)
    {
        EXPECT_NEAR(converted, expected, std::ldexp(std::fabs(expected), -23) + 1e-30) << what;
    }

    fs::path vtkDir(int index) const
    {
        return caseDir_ / "VTK" / (caseDir_.filename().string() + "_" + std::to_string(index));
    }

    void convertAndCheckInternal(const std::string& time, int index)
    {
        ASSERT_EQ(runInCase(caseDir_, "foamToVTK -time " + time +
                                          " -no-lagrangian -no-point-data -fields '(alpha U)'"),
                  0)
            << logOf(caseDir_, "foamToVTK");
        const fs::path vtu = vtkDir(index) / "internal.vtu";
        ASSERT_TRUE(fs::exists(vtu)) << logOf(caseDir_, "foamToVTK");
        vtkNew<vtkXMLUnstructuredGridReader> reader;
        reader->SetFileName(vtu.c_str());
        reader->Update();
        vtkUnstructuredGrid* grid = reader->GetOutput();
        ASSERT_EQ(grid->GetNumberOfCells(), nCells);
        vtkDataArray* alpha = grid->GetCellData()->GetArray("alpha");
        vtkDataArray* U = grid->GetCellData()->GetArray("U");
        ASSERT_TRUE(alpha && U);
        // A hex mesh is converted cell by cell in OpenFOAM's cell order.
        for (vtkIdType c = 0; c < nCells; ++c)
        {
            const auto n = static_cast<std::size_t>(c);
            expectFloat32Near(alpha->GetComponent(c, 0), alpha_[n], "alpha " + std::to_string(c));
            for (int d = 0; d < 3; ++d)
            {
                expectFloat32Near(U->GetComponent(c, d), U_[n][static_cast<std::size_t>(d)],
                                  "U " + std::to_string(c));
            }
        }
    }

    // The alpha values foamToVTK puts on the faces of patch "top".
    std::vector<double> topPatchAlpha(int index) const
    {
        vtkNew<vtkXMLPolyDataReader> reader;
        const fs::path vtp = vtkDir(index) / "boundary/top.vtp";
        reader->SetFileName(vtp.c_str());
        reader->Update();
        vtkDataArray* a = reader->GetOutput()->GetCellData()->GetArray("alpha");
        std::vector<double> values;
        for (vtkIdType f = 0; a && f < a->GetNumberOfTuples(); ++f)
        {
            values.push_back(a->GetComponent(f, 0));
        }
        std::sort(values.begin(), values.end());
        return values;
    }

    fs::path caseDir_;
    std::vector<double> alpha_;
    std::vector<std::array<double, 3>> U_;
};

} // namespace

TEST_F(VolFieldsThroughOpenFOAM, ProbesReadAsciiBinaryAndCompressedFields)
{
    VolFieldOptions ascii;
    ascii.write.precision = 15;
    ascii.nCells = nCells;
    writeTime("1", 10, ascii);
    VolFieldOptions binary;
    binary.write.format = StreamFormat::binary;
    binary.genericPatchField = GenericPatchField::calculated;
    writeTime("2", 20, binary);
    VolFieldOptions compressed = ascii;
    compressed.write.compress = true;
    writeTime("3", 30, compressed);
    ASSERT_TRUE(fs::exists(caseDir_ / "3/alpha.gz"));
    checkProbes({1, 2, 3});
}

TEST_F(VolFieldsThroughOpenFOAM, FoamToVTKConvertsTheFieldsAndPatchValues)
{
    VolFieldOptions ascii;
    ascii.write.precision = 15;
    writeTime("1", 10, ascii);
    convertAndCheckInternal("1", 10);
    // zeroGradient: each top face carries the value of the cell below it (row j = ny-1).
    std::vector<double> topRow;
    for (int i = 0; i < nx; ++i)
    {
        topRow.push_back(alphaOf(i, ny - 1));
    }
    std::sort(topRow.begin(), topRow.end());
    const std::vector<double> top = topPatchAlpha(10);
    ASSERT_EQ(top.size(), topRow.size());
    for (std::size_t f = 0; f < top.size(); ++f)
    {
        expectFloat32Near(top[f], topRow[f], "top face " + std::to_string(f));
    }

    VolFieldOptions binary;
    binary.write.format = StreamFormat::binary;
    binary.genericPatchField = GenericPatchField::calculated;
    writeTime("2", 20, binary);
    convertAndCheckInternal("2", 20);
    // calculated with "value uniform 0": the top faces carry 0.
    EXPECT_EQ(topPatchAlpha(20), std::vector<double>(nx, 0.0));
}
