// The sampling library: the Shepard interpolation and kernel sums against brute force and exact
// values, the phase fraction in the bulk, at a free surface and at a wall, interface heights of a
// flat layer, the time selection and the case reader.

#include "CloudFields.H"
#include "InterfaceHeight.H"
#include "ParticleSampler.H"
#include "PhaseFraction.H"
#include "SamplingCase.H"
#include "TimeSelector.H"
#include "VerticalProfile.H"
#include "errors/FatalError.H"
#include "output/TimeDirectoryWriter.H"
#include "streams/FileContents.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unistd.h>

using namespace scour;
using namespace scour::sampling;
namespace fs = std::filesystem;

namespace
{

using Points = std::vector<std::array<double, 3>>;

// A square lattice of spacing dp in the x-y plane (z = zPlane): particle centres at
// ((i + 1/2) dp, (j + 1/2) dp) for 0 <= i < nx, 0 <= j < ny.
Points lattice2(int nx, int ny, double dp, double zPlane = 0.05, double y0 = 0)
{
    Points p;
    for (int j = 0; j < ny; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            p.push_back({(i + 0.5) * dp, y0 + (j + 0.5) * dp, zPlane});
        }
    }
    return p;
}

const double dp = 0.01;

} // namespace

TEST(ParticleSampler, kernelSumsAndShepardMatchBruteForce)
{
    // 3-D random cloud, random volumes and groups; points inside, at the border and far outside.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const SamplingKernel kernel(3, sph::KernelType::WendlandC2, 0.05, 1.3);
    Points x;
    std::vector<double> v;
    std::vector<int> g;
    std::vector<double> f;
    for (int i = 0; i < 3000; ++i)
    {
        x.push_back({u(rng), 0.5 * u(rng), 0.3 * u(rng)});
        v.push_back(1e-4 * (0.5 + u(rng)));
        g.push_back(int(3 * u(rng)));
        f.push_back(std::sin(7 * x.back()[0]) + x.back()[2]);
    }
    const ParticleSampler sampler(x, v, kernel, g, 3);
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 400; ++i)
    {
        pts.emplace_back(1.4 * u(rng) - 0.2, 0.8 * u(rng) - 0.15, 0.6 * u(rng) - 0.15);
    }
    pts.emplace_back(5, 5, 5);
    const ParticleField field = ParticleField::scalar("f", f);
    const std::uint32_t mask = 0b011; // groups 0 and 1
    const Interpolation r = sampler.interpolate(pts, {&field}, mask, -7.0);
    for (std::size_t p = 0; p < pts.size(); ++p)
    {
        double s[3] = {0, 0, 0}, num = 0, den = 0;
        for (std::size_t j = 0; j < x.size(); ++j)
        {
            const double d = (Eigen::Vector3d(x[j][0], x[j][1], x[j][2]) - pts[p]).norm();
            const double vw = v[j] * kernel.value(d);
            s[g[j]] += vw;
            if (g[j] < 2)
            {
                num += vw * f[j];
                den += vw;
            }
        }
        for (int k = 0; k < 3; ++k)
        {
            // Round-off of sums of ~100 terms of similar size.
            EXPECT_NEAR(r.kernelSum(p, k), s[k], 1e-12 * (1 + s[k])) << p << " group " << k;
        }
        EXPECT_NEAR(r.value(0, p), den > 0 ? num / den : -7.0, 1e-12) << p;
    }
    // The far point has no neighbour: the empty value.
    EXPECT_EQ(r.value(0, pts.size() - 1), -7.0);
    EXPECT_EQ(r.kernelSum(pts.size() - 1), 0.0);
}

TEST(ParticleSampler, shepardIsExactForConstantsEverywhereAndLinearFieldsInTheLatticeInterior)
{
    // Constant fields: exact (to round-off) at every point with a neighbour, edges included
    // (zeroth-order consistency of the normalisation).  Linear fields: exact only where the
    // neighbours are symmetric about the point, i.e. at lattice nodes and cell centres more than
    // 2h from the lattice's edge; that is what is asserted.  The 2-D kernel ignores z.
    const SamplingKernel kernel(2, sph::KernelType::WendlandC2, dp, 1.5, 2);
    const Points x = lattice2(30, 30, dp);
    std::vector<double> vol(x.size(), dp * dp);
    std::vector<std::array<double, 3>> lin;
    std::vector<double> one(x.size(), 3.25);
    for (const auto& p : x)
    {
        lin.push_back({2 + 5 * p[0] - 3 * p[1], -p[0], 7 * p[1]});
    }
    const ParticleSampler sampler(x, vol, kernel);
    const ParticleField c = ParticleField::scalar("c", one);
    const ParticleField l = ParticleField::vector("l", lin);

    std::vector<Eigen::Vector3d> edge;
    for (double s = -0.02; s < 0.33; s += 0.0137)
    {
        edge.emplace_back(s, 0.003, -1.0); // along and beyond the bottom edge, any z
    }
    const Interpolation re = sampler.interpolate(edge, {&c});
    for (std::size_t p = 0; p < edge.size(); ++p)
    {
        if (re.kernelSum(p) > 0)
        {
            EXPECT_NEAR(re.value(0, p), 3.25, 1e-14 * 3.25 * 4) << edge[p].transpose();
        }
    }

    std::vector<Eigen::Vector3d> interior;
    for (int j = 4; j <= 25; ++j)
    {
        for (int i = 4; i <= 25; ++i)
        {
            interior.emplace_back((i + 0.5) * dp, (j + 0.5) * dp, 0.9);  // nodes
            interior.emplace_back((i + 1.0) * dp, (j + 1.0) * dp, -0.4); // cell centres
        }
    }
    const Interpolation ri = sampler.interpolate(interior, {&l});
    for (std::size_t p = 0; p < interior.size(); ++p)
    {
        const Eigen::Vector3d& q = interior[p];
        const double exact[3] = {2 + 5 * q[0] - 3 * q[1], -q[0], 7 * q[1]};
        for (int a = 0; a < 3; ++a)
        {
            // Round-off: terms of magnitude ~3, ~30 neighbours.
            EXPECT_NEAR(ri.value(0, p, a), exact[a], 1e-13) << q.transpose() << " comp " << a;
        }
    }
    // At the lattice's edge the first moment of the weights does not vanish: the linear field
    // is off by O(h |grad f|) there (here l_z = 7 y at y = 0, above 10 % of 7 dp), which is why
    // linear exactness is asserted in the interior only.
    const Interpolation rb = sampler.interpolate({Eigen::Vector3d(0.15, 0.0, 0)}, {&l});
    EXPECT_GT(std::abs(rb.value(0, 0, 2) - 0.0), 0.1 * 7 * dp);
}

TEST(PhaseFraction, bulkSurfaceAndWall)
{
    // A water layer 20 dp deep over 3 layers of wall particles, 2-D, Wendland, coefh 1.5.
    const SamplingKernel kernel(2, sph::KernelType::WendlandC2, dp, 1.5, 2);
    const double ref = referenceKernelSum(kernel);
    // The lattice sum of a normalised kernel is 1 to within its quadrature error (h = 1.5 dp:
    // 0.9969; 0.975 at the coarsest coefh 1).
    EXPECT_NEAR(ref, 1.0, 1e-2);
    Points x = lattice2(60, 20, dp);
    std::vector<int> g(x.size(), waterGroup);
    const Points wall = lattice2(60, 3, dp, 0.05, -3 * dp);
    x.insert(x.end(), wall.begin(), wall.end());
    g.resize(x.size(), boundaryGroup);
    const std::vector<double> vol(x.size(), dp * dp);
    const ParticleSampler sampler(x, vol, kernel, g, nPhaseGroups);

    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 200; ++i) // bulk: more than 2h from the surface and the sides
    {
        pts.emplace_back(0.05 + 0.5 * u(rng), 0.03 + 0.13 * u(rng), 0);
    }
    for (int i = 0; i < 50; ++i) // just above the wall surface y = 0
    {
        pts.emplace_back(0.05 + 0.5 * u(rng), 0.0005 + 0.003 * u(rng), 0);
    }
    for (int i = 0; i < 50; ++i) // the free surface y = 20 dp (half a spacing above the top row)
    {
        pts.emplace_back(0.05 + 0.5 * u(rng), 20 * dp, 0);
    }
    const Interpolation r = sampler.interpolate(pts, {}, fluidGroupsMask);
    const auto alpha = [&](std::size_t p)
    {
        const double sw = r.kernelSum(p, waterGroup);
        return phaseFraction(sw, sw, r.kernelSum(p, boundaryGroup), ref);
    };
    for (std::size_t p = 0; p < 200; ++p)
    {
        // S_ref is the minimum of the lattice sum over node, edge and face points; elsewhere
        // in the lattice the sum exceeds it (by up to 0.8 % at h = 1.5 dp, clipped to alpha 1)
        // or falls short by less than 1e-3 (measured over coefh 1 to 2, both kernels, 2-D and
        // 3-D: at most 3.2e-4).
        EXPECT_NEAR(alpha(p), 1.0, 1e-3) << pts[p].transpose();
    }
    for (std::size_t p = 200; p < 250; ++p)
    {
        // The wall particles fill what the fluid leaves empty: S_w + S_b ~ S_ref, both lattices
        // being the same; the tolerance is the ripple again.
        EXPECT_NEAR(alpha(p), 1.0, 2e-3) << pts[p].transpose();
    }
    for (std::size_t p = 250; p < 300; ++p)
    {
        // The half-space sum of a lattice at its edge: 0.5 up to the discrete sum's error at
        // the cut (measured 0.5000 to 0.5012 at h = 1.5 dp, at most 0.512 for coefh 1 to 2).
        EXPECT_NEAR(alpha(p), 0.5, 0.01) << pts[p].transpose();
    }
    // Beyond the wall surface (S_boundary >= S_ref/2): no fluid, however close the fluid's
    // particles are (PhaseFraction.H).
    const Interpolation rw = sampler.interpolate(
        {Eigen::Vector3d(0.3, -0.02, 0), Eigen::Vector3d(0.3, -0.1 * dp, 0)}, {});
    for (std::size_t p = 0; p < 2; ++p)
    {
        EXPECT_GT(rw.kernelSum(p, waterGroup), 0.0);
        EXPECT_EQ(phaseFraction(rw.kernelSum(p, waterGroup), rw.kernelSum(p, waterGroup),
                                rw.kernelSum(p, boundaryGroup), ref),
                  0.0);
    }
}

TEST(InterfaceHeight, crossingAndIntegralOfProfiles)
{
    const std::vector<double> s{0, 1, 2, 3, 4};
    // Wall (0), fluid (1, 1), surface, air.
    const std::vector<double> a{0, 1, 1, 0.25, 0};
    EXPECT_DOUBLE_EQ(*crossingHeight(s, a), 2 + 0.5 / 0.75);
    EXPECT_DOUBLE_EQ(*lowestCrossing(s, a), 0.5);
    EXPECT_DOUBLE_EQ(integratedHeight(s, a), 0.5 + 1 + 0.625 + 0.125);
    EXPECT_FALSE(crossingHeight(s, {0, 0.1, 0.2, 0.1, 0}).has_value());
    EXPECT_DOUBLE_EQ(*crossingHeight(s, {1, 1, 1, 1, 1}), 4.0);
    EXPECT_THROW(crossingHeight({0, 1, 1}, {0, 0, 0}), FatalError);
}

TEST(VerticalProfile, flatLayersGiveFloorBedAndSurfaceWithinHalfASpacing)
{
    // Wall below y = 0, sediment 0 < y < 8 dp, water 8 dp < y < 20 dp: floor 0, bed 8 dp,
    // surface 20 dp, by both methods, within dp/2 (the brief's tolerance; the discrete kernel
    // sums at a cut are symmetric to a few percent of dp, see PhaseFraction.bulkSurfaceAndWall).
    for (const sph::KernelType type : {sph::KernelType::WendlandC2, sph::KernelType::CubicSpline})
    {
        const SamplingKernel kernel(2, type, dp, 1.3, 2);
        const double ref = referenceKernelSum(kernel);
        Points x = lattice2(40, 3, dp, 0.05, -3 * dp);
        std::vector<int> g(x.size(), boundaryGroup);
        const Points sed = lattice2(40, 8, dp);
        x.insert(x.end(), sed.begin(), sed.end());
        g.resize(x.size(), sedimentGroup);
        const Points water = lattice2(40, 12, dp, 0.05, 8 * dp);
        x.insert(x.end(), water.begin(), water.end());
        g.resize(x.size(), waterGroup);
        const ParticleSampler sampler(x, std::vector<double>(x.size(), dp * dp), kernel, g,
                                      nPhaseGroups);
        const std::vector<VerticalProfile> cols =
            sampleColumns(sampler, {Eigen::Vector3d(0.13, 0.5, 0), Eigen::Vector3d(0.2, 0, 0.1)},
                          Eigen::Vector3d(0, 1, 0), -0.05, 0.3, dp / 8, ref);
        for (const VerticalProfile& col : cols)
        {
            for (const HeightMethod m : {HeightMethod::crossing, HeightMethod::integral})
            {
                const ColumnLevels l = columnLevels(col, m);
                ASSERT_TRUE(l.wet);
                EXPECT_NEAR(l.floor, 0.0, dp / 2);
                EXPECT_NEAR(l.bed, 8 * dp, dp / 2);
                EXPECT_NEAR(l.surface, 20 * dp, dp / 2);
            }
        }
        // A dry column (beside the particles) has no levels.
        const std::vector<VerticalProfile> dry =
            sampleColumns(sampler, {Eigen::Vector3d(0.9, 0, 0)}, Eigen::Vector3d(0, 1, 0), -0.05,
                          0.3, dp / 8, ref);
        EXPECT_FALSE(columnLevels(dry[0], HeightMethod::crossing).wet);
    }
}

TEST(TimeSelector, rangesValuesLatestAndNoZero)
{
    std::vector<TimeInstant> t;
    for (const char* n : {"0", "0.1", "0.2", "0.30000000000000004", "1"})
    {
        t.push_back({std::stod(n), n});
    }
    const auto names = [&](const TimeSelection& s)
    {
        std::string out;
        for (const TimeInstant& i : selectTimes(t, s))
        {
            out += i.name + " ";
        }
        return out;
    };
    EXPECT_EQ(names({}), "0 0.1 0.2 0.30000000000000004 1 ");
    EXPECT_EQ(names({std::nullopt, true, false}), "1 ");
    EXPECT_EQ(names({std::nullopt, false, true}), "0.1 0.2 0.30000000000000004 1 ");
    EXPECT_EQ(names({"0.1:0.3", false, false}), "0.1 0.2 ");
    EXPECT_EQ(names({":0.1,0.3", false, true}), "0.1 0.30000000000000004 ");
    EXPECT_EQ(names({"0.19 0.5:", true, false}), "0.2 1 ");
    EXPECT_EQ(names({"0", false, true}), "0 "); // named explicitly: kept despite -noZero
    EXPECT_THROW(names({"0.1:x", false, false}), FatalError);
    EXPECT_THROW(names({":", false, false}), FatalError);
}

TEST(SamplingCase, readsKernelPlaneGravityAndPhaseTypes)
{
    const fs::path dir =
        fs::temp_directory_path() / ("scourSamplingCase_" + std::to_string(getpid()));
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    writeFileAtomically(
        dir / "system" / "sphDict",
        "dimension 2; plane xz; dp 0.02; coefh 1.2; kernel cubicSpline; cloud bed;\n");
    writeFileAtomically(dir / "constant" / "g",
                        "dimensions [0 1 -2 0 0 0 0]; value (0 0 -9.81);\n");
    writeFileAtomically(
        dir / "constant" / "sphProperties",
        "phases (water sand);\nwater { rho0 1000; }\nsand { type sediment; rho0 2650; }\n");
    const SamplingCase c = readSamplingCase(dir);
    EXPECT_EQ(c.dimension, 2);
    EXPECT_EQ(c.normalAxis, 1); // plane xz: y is normal
    EXPECT_DOUBLE_EQ(c.kernel().h(), 0.024);
    EXPECT_EQ(c.kernel().type(), sph::KernelType::CubicSpline);
    EXPECT_EQ(c.cloudName, "bed");
    EXPECT_EQ(c.up(), Eigen::Vector3d(0, 0, 1));
    ASSERT_EQ(c.phaseTypes.size(), 2u);
    EXPECT_EQ(c.phaseTypes[0], "liquid");
    EXPECT_EQ(c.phaseTypes[1], "sediment");

    sphCase::SphCloudData cloud;
    cloud.position = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    cloud.phase = {0, 1, 0};
    cloud.type = {0, 0, 1};
    cloud.mass = {2, 2, 2};
    cloud.density = {1000, 2000, 1000};
    EXPECT_EQ(particleGroups(cloud, c),
              (std::vector<int>{waterGroup, sedimentGroup, boundaryGroup}));
    EXPECT_EQ(particleVolumes(cloud), (std::vector<double>{0.002, 0.001, 0.002}));
    cloud.phase[0] = 2;
    EXPECT_THROW(particleGroups(cloud, c), FatalError);

    writeFileAtomically(dir / "constant" / "sphProperties",
                        "phases (water);\nwater\n{\n    type mud;\n}\n");
    try
    {
        readSamplingCase(dir);
        FAIL() << "type mud accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "type");
        EXPECT_EQ(e.line(), 4);
    }
    fs::remove_all(dir);
}

TEST(CloudFields, ownFieldsSphParticlesAndLagrangianFieldsMatchedByOrigId)
{
    const fs::path dir =
        fs::temp_directory_path() / ("scourCloudFields_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    sphCase::SphCloudData c;
    for (int i = 0; i < 5; ++i)
    {
        c.position.push_back({0.1 * i, 0, 0});
        c.velocity.push_back({double(i), 0, -1});
        c.density.push_back(1000 + i);
        c.pressure.push_back(100.0 * i);
        c.mass.push_back(1);
        c.phase.push_back(0);
        c.origId.push_back(40 - 3 * i); // ids need not be positions in the list
        c.type.push_back(i == 4 ? 1 : 0);
        c.ghostOffset.push_back({0, 0, 0});
    }
    {
        TimeDirectoryWriter w(dir, "0");
        // Particles 1 and 4 outside the mesh (cell -1): not in the lagrangian cloud, so the
        // lagrangian p knows only particles 0, 2 and 3.
        sphCase::writeSphCloud(w, "sph", c, {7, -1, 3, 5, -1}, WriteOptions{});
        w.commit();
    }
    const sphCase::SphCloudData r = sphCase::readSphCloud(dir / "0", "sph");
    const ParticleField U = readParticleField(dir / "0", "sph", r, "U");
    ASSERT_EQ(U.nComponents, 3);
    EXPECT_EQ(U.values[3 * 2], 2.0);
    const ParticleField type = readParticleField(dir / "0", "sph", r, "type");
    EXPECT_EQ(type.values[4], 1.0);
    const ParticleField p = readParticleField(dir / "0", "sph", r, "p");
    ASSERT_EQ(p.values.size(), 5u);
    EXPECT_EQ(p.values[0], 0.0);
    EXPECT_TRUE(std::isnan(p.values[1]));
    EXPECT_EQ(p.values[2], 200.0);
    EXPECT_EQ(p.values[3], 300.0);
    EXPECT_TRUE(std::isnan(p.values[4]));
    EXPECT_TRUE(particleFieldExists(dir / "0", "sph", "p"));
    EXPECT_FALSE(particleFieldExists(dir / "0", "sph", "vorticity"));
    EXPECT_THROW(readParticleField(dir / "0", "sph", r, "vorticity"), FatalError);

    // The sampler leaves the NaN particles out of p's Shepard sums only: at x = 0.1 (particle 1,
    // no p) with a support reaching particles 0 to 2 (2h = 0.18 m), p is the mean of particles 0
    // and 2 weighted by V W, while rho's mean counts particle 1.
    const SamplingKernel kernel(3, sph::KernelType::WendlandC2, 0.1, 0.9);
    const ParticleSampler sampler(r.position, particleVolumes(r), kernel);
    const ParticleField rho = readParticleField(dir / "0", "sph", r, "rho");
    const Interpolation s = sampler.interpolate({Eigen::Vector3d(0.1, 0, 0)}, {&p, &rho});
    const double w0 = kernel.value(0.1) / 1000, w1 = kernel.value(0) / 1001,
                 w2 = kernel.value(0.1) / 1002;
    EXPECT_NEAR(s.value(0, 0), 200 * w2 / (w0 + w2), 1e-9);
    EXPECT_NEAR(s.value(1, 0), (1000 * w0 + 1001 * w1 + 1002 * w2) / (w0 + w1 + w2), 1e-9);
    fs::remove_all(dir);
}
