// Lagrangian clouds written by LagrangianCloud, converted by the real foamToVTK v1912 and read
// back with VTK's XML reader: 100 000 particles on a 20x20x20 blockMesh box, ascii, binary and
// gzip-compressed.
#include "FoamTestCase.H"

#include "output/LagrangianCloud.H"
#include "output/TimeDirectoryWriter.H"
#include "output/UniformTimeWriter.H"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace scour;
using namespace scour::test;

namespace
{

constexpr int nCells1D = 20;
constexpr std::size_t nParticles = 100000;

struct Particles
{
    std::vector<std::array<double, 3>> positions;
    std::vector<std::int32_t> cells;
    std::vector<double> rho;
    std::vector<std::array<double, 3>> U;
    std::vector<std::int32_t> phase;
    std::vector<std::array<double, 6>> tau;
};

Particles makeParticles()
{
    Particles p;
    std::mt19937_64 rng(20261213);
    // Strictly inside the unit box: particles on the outer boundary are accepted too
    // (openfoam-interop.md section 3) but would only test foamToVTK's clamping.
    std::uniform_real_distribution<double> inside(1e-6, 1 - 1e-6);
    for (std::size_t n = 0; n < nParticles; ++n)
    {
        const std::array<double, 3> x{inside(rng), inside(rng), inside(rng)};
        p.positions.push_back(x);
        int ijk[3];
        for (int d = 0; d < 3; ++d)
        {
            ijk[d] = std::min(nCells1D - 1, static_cast<int>(x[d] * nCells1D));
        }
        // blockMesh's single-block cell numbering.
        p.cells.push_back(ijk[0] + nCells1D * (ijk[1] + nCells1D * ijk[2]));
        p.rho.push_back(998.2 + 3.0 * std::sin(17.0 * x[0]) * x[1]);
        p.U.push_back({x[1] - 0.5, 0.25 * x[2], -std::cos(x[0])});
        p.phase.push_back(static_cast<std::int32_t>(n % 3));
        p.tau.push_back({x[0], 2 * x[1], 3 * x[2], -x[0], -2 * x[1], -3 * x[2]});
    }
    return p;
}

// What foamToVTK reads from an ascii file written with "precision" digits.
double asciiValue(double v, int precision)
{
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, v);
    return std::strtod(buffer, nullptr);
}

// foamToVTK writes Float32 (openfoam-interop.md section 2): the converted value is the stored
// double rounded to float, i.e. within half a float32 ulp (2^-24 relative).  The tolerance is
// one ulp (2^-23 relative, plus 1e-30 for zeros) to cover foamToVTK's locating of a particle
// from its cell centre, whose double round-off (~1e-16) can move a value onto the next float.
void expectFloat32Near(double converted, double expected, const std::string& what)
{
    const double tol = std::ldexp(std::fabs(expected), -23) + 1e-30;
    ASSERT_NEAR(converted, expected, tol) << what;
}

class CloudThroughFoamToVTK : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        caseDir_ = new fs::path(freshDir("cloudFoamToVTK"));
        writeMinimalSystem(*caseDir_);
        writeBoxBlockMeshDict(
            *caseDir_, {0, 0, 0}, {1, 1, 1}, {nCells1D, nCells1D, nCells1D},
            {"walls wall", "walls wall", "walls wall", "walls wall", "walls wall", "walls wall"});
        ASSERT_EQ(runInCase(*caseDir_, "blockMesh"), 0) << logOf(*caseDir_, "blockMesh");
        particles_ = new Particles(makeParticles());
    }
    static void TearDownTestSuite()
    {
        fs::remove_all(*caseDir_);
        delete caseDir_;
        delete particles_;
    }

    // Writes the cloud at time "timeName" (index "index") and converts it; returns the .vtp.
    static fs::path writeAndConvert(const std::string& timeName, int index,
                                    const WriteOptions& options)
    {
        const Particles& p = *particles_;
        LagrangianCloud cloud("sph", p.positions, p.cells);
        cloud.addScalarField("rho", p.rho);
        cloud.addVectorField("U", p.U);
        cloud.addLabelField("phase", p.phase);
        cloud.addSymmTensorField("tau", p.tau);

        TimeDirectoryWriter dir(*caseDir_, timeName);
        UniformTime t;
        t.value = timeName;
        t.name = timeName;
        t.index = index;
        t.deltaT = 0.001;
        t.deltaT0 = 0.001;
        writeUniformTime(dir, t, options);
        cloud.write(dir, options);
        dir.commit();

        EXPECT_EQ(
            runInCase(*caseDir_, "foamToVTK -time " + timeName + " -no-internal -no-boundary"), 0)
            << logOf(*caseDir_, "foamToVTK");
        return *caseDir_ / "VTK/lagrangian/sph" / ("sph_" + std::to_string(index) + ".vtp");
    }

    // Reads the .vtp and compares every point and field value with what was written.
    static void checkVtp(const fs::path& vtp, int asciiPrecision)
    {
        ASSERT_TRUE(fs::exists(vtp)) << logOf(*caseDir_, "foamToVTK");
        vtkNew<vtkXMLPolyDataReader> reader;
        reader->SetFileName(vtp.c_str());
        reader->Update();
        vtkPolyData* data = reader->GetOutput();
        ASSERT_NE(data, nullptr);
        ASSERT_EQ(data->GetNumberOfPoints(), static_cast<vtkIdType>(nParticles));
        vtkPointData* pd = data->GetPointData();
        vtkDataArray* rho = pd->GetArray("rho");
        vtkDataArray* U = pd->GetArray("U");
        vtkDataArray* phase = pd->GetArray("phase");
        vtkDataArray* tau = pd->GetArray("tau");
        ASSERT_TRUE(rho && U && phase && tau);
        ASSERT_EQ(rho->GetNumberOfTuples(), static_cast<vtkIdType>(nParticles));
        ASSERT_EQ(U->GetNumberOfComponents(), 3);
        ASSERT_EQ(tau->GetNumberOfComponents(), 6);

        auto written = [asciiPrecision](double v)
        { return asciiPrecision > 0 ? asciiValue(v, asciiPrecision) : v; };
        // VTK orders symmetric tensors xx yy zz xy yz xz; foamToVTK reorders OpenFOAM's
        // xx xy xz yy yz zz accordingly.
        const int vtkOfFoam[6] = {0, 3, 5, 1, 4, 2};
        const Particles& p = *particles_;
        for (std::size_t n = 0; n < nParticles; ++n)
        {
            const auto i = static_cast<vtkIdType>(n);
            double x[3];
            data->GetPoint(i, x);
            for (int d = 0; d < 3; ++d)
            {
                expectFloat32Near(x[d], written(p.positions[n][d]), "point " + std::to_string(n));
                expectFloat32Near(U->GetComponent(i, d), written(p.U[n][d]),
                                  "U " + std::to_string(n));
            }
            expectFloat32Near(rho->GetComponent(i, 0), written(p.rho[n]),
                              "rho " + std::to_string(n));
            ASSERT_EQ(phase->GetComponent(i, 0), p.phase[n]) << n;
            for (int c = 0; c < 6; ++c)
            {
                expectFloat32Near(tau->GetComponent(i, vtkOfFoam[c]), written(p.tau[n][c]),
                                  "tau " + std::to_string(n));
            }
        }
    }

    static fs::path* caseDir_;
    static Particles* particles_;
};

fs::path* CloudThroughFoamToVTK::caseDir_ = nullptr;
Particles* CloudThroughFoamToVTK::particles_ = nullptr;

} // namespace

TEST_F(CloudThroughFoamToVTK, BinaryCloudConvertsExactly)
{
    WriteOptions options;
    options.format = StreamFormat::binary;
    const fs::path vtp = writeAndConvert("0.5", 500, options);
    EXPECT_TRUE(fs::exists(*caseDir_ / "0.5/lagrangian/sph/positions"));
    checkVtp(vtp, 0);
}

TEST_F(CloudThroughFoamToVTK, AsciiCloudKeepsWritePrecision)
{
    // 5 significant digits: the converted values are the 5-digit decimals, not the doubles
    // (checked below to differ by far more than float32 round-off for some particle).
    WriteOptions options;
    options.format = StreamFormat::ascii;
    options.precision = 5;
    const fs::path vtp = writeAndConvert("0.6", 600, options);
    checkVtp(vtp, 5);
    const Particles& p = *particles_;
    double largest = 0;
    for (std::size_t n = 0; n < 1000; ++n)
    {
        largest = std::max(largest, std::fabs(asciiValue(p.rho[n], 5) - p.rho[n]));
    }
    EXPECT_GT(largest, 1e-3); // 5 digits of ~1000: rounding steps of 0.01
}

TEST_F(CloudThroughFoamToVTK, CompressedAsciiCloudConverts)
{
    WriteOptions options;
    options.precision = 10;
    options.compress = true;
    const fs::path vtp = writeAndConvert("0.7", 700, options);
    EXPECT_TRUE(fs::exists(*caseDir_ / "0.7/lagrangian/sph/positions.gz"));
    EXPECT_TRUE(fs::exists(*caseDir_ / "0.7/lagrangian/sph/U.gz"));
    EXPECT_FALSE(fs::exists(*caseDir_ / "0.7/lagrangian/sph/positions"));
    checkVtp(vtp, 10);
}

TEST_F(CloudThroughFoamToVTK, CompressedBinaryCloudConverts)
{
    WriteOptions options;
    options.format = StreamFormat::binary;
    options.compress = true;
    const fs::path vtp = writeAndConvert("0.8", 800, options);
    EXPECT_TRUE(fs::exists(*caseDir_ / "0.8/lagrangian/sph/rho.gz"));
    checkVtp(vtp, 0);
}

TEST_F(CloudThroughFoamToVTK, EmptyCloudConvertsToZeroPoints)
{
    // All particles gone (e.g. out through an outlet): "0()" lists, which foamToVTK converts to
    // a .vtp with no points and empty arrays.
    LagrangianCloud cloud("sph", {}, {});
    cloud.addScalarField("rho", {});
    cloud.addVectorField("U", {});
    TimeDirectoryWriter dir(*caseDir_, "0.9");
    writeUniformTime(dir, UniformTime{"0.9", "0.9", 900, 0.001, 0.001}, WriteOptions{});
    WriteOptions binary;
    binary.format = StreamFormat::binary;
    cloud.write(dir, binary);
    dir.commit();
    ASSERT_EQ(runInCase(*caseDir_, "foamToVTK -time 0.9 -no-internal -no-boundary"), 0)
        << logOf(*caseDir_, "foamToVTK");
    const fs::path vtp = *caseDir_ / "VTK/lagrangian/sph/sph_900.vtp";
    ASSERT_TRUE(fs::exists(vtp)) << logOf(*caseDir_, "foamToVTK");
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(vtp.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
    vtkDataArray* rho = reader->GetOutput()->GetPointData()->GetArray("rho");
    ASSERT_NE(rho, nullptr);
    EXPECT_EQ(rho->GetNumberOfTuples(), 0);
}
