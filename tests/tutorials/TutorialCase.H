#pragma once
// The validation tutorials of tutorials/ run as a user runs them: a copy of the case folder (with
// tutorials/RunFunctions beside it) in a temporary directory, its Allrun with the applications of
// this build on PATH, then the particles of its written time directories read back
// (sphCase::readSphCloud) for the tests to measure against the analytical solutions and the data.
// The tutorials' validate.py (matplotlib) is not run here (Allrun -noValidation): the tests
// compute the same numbers in C++.

#include "SphCloud.H"
#include "SphTestCases.H" // readValidationCsv (tests/sph)
#include "core/ParticleType.H"
#include "time/TimeList.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace scour::testing
{

// A fresh copy of tutorials/<name> (and tutorials/RunFunctions, sphValidation.py) under the
// temporary directory, cleaned with its Allclean in case the source folder was run.
inline std::filesystem::path copyTutorial(const std::string& name)
{
    namespace fs = std::filesystem;
    const fs::path source = fs::path(SCOUR_SOURCE_DIR) / "tutorials";
    const fs::path root =
        fs::temp_directory_path() / ("scourTutorial_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "tutorials");
    fs::copy(source / name, root / "tutorials" / name, fs::copy_options::recursive);
    for (const char* f : {"RunFunctions", "sphValidation.py"})
    {
        fs::copy_file(source / f, root / "tutorials" / f);
    }
    const fs::path dir = root / "tutorials" / name;
    const std::string clean = "cd '" + dir.string() + "' && ./Allclean";
    EXPECT_EQ(std::system(clean.c_str()), 0);
    return dir;
}

// Removes the temporary copy of copyTutorial unless the test has failed (its logs and time
// directories are then left for a look).
inline void removeTutorialCopy(const std::filesystem::path& dir)
{
    if (!::testing::Test::HasFailure())
    {
        std::filesystem::remove_all(dir.parent_path().parent_path());
    }
}

// Runs the case's Allrun with `options`, the applications of this build first on PATH, output in
// log.Allrun; returns its exit status (the log's tail is printed when it fails).
inline int runAllrun(const std::filesystem::path& dir, const std::string& options)
{
    namespace fs = std::filesystem;
    std::string path;
    for (const char* app : {SCOUR_SOLVER, SCOUR_CREATE_PARTICLES, SCOUR_SPHPROBES})
    {
        path += fs::path(app).parent_path().string() + ":";
    }
    const std::string cmd = "cd '" + dir.string() + "' && PATH='" + path +
                            "'\"$PATH\" OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive ./Allrun " +
                            options + " > log.Allrun 2>&1";
    const int status = std::system(cmd.c_str());
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    if (rc != 0)
    {
        const std::string tail = "tail -30 '" + (dir / "log.Allrun").string() + "'";
        EXPECT_EQ(std::system(tail.c_str()), 0);
    }
    return rc;
}

// The written times of the case (time value, cloud), in order.
inline std::vector<std::pair<double, sphCase::SphCloudData>>
readWrittenTimes(const std::filesystem::path& dir, const std::string& cloud = "sph")
{
    std::vector<std::pair<double, sphCase::SphCloudData>> out;
    for (const TimeInstant& t : listTimes(dir))
    {
        out.emplace_back(t.value, sphCase::readSphCloud(dir / t.name, cloud));
    }
    return out;
}

// The cloud of the written time nearest t (which must be within 1e-9 t of it).
inline const sphCase::SphCloudData&
cloudAt(const std::vector<std::pair<double, sphCase::SphCloudData>>& times, double t)
{
    const auto best = std::min_element(times.begin(), times.end(),
                                       [t](const auto& a, const auto& b)
                                       { return std::fabs(a.first - t) < std::fabs(b.first - t); });
    EXPECT_NEAR(best->first, t, 1e-9 * t);
    return best->second;
}

// One row of fluid particles (a row of the initial lattice, at (k + 1/2) dp along `axis`): the
// mean position along the axis, the mean x velocity and the mean strain rate (multiphase).
struct ParticleRow
{
    double y = 0, u = 0, strainRate = 0;
    int count = 0;
};

inline std::vector<ParticleRow> particleRows(const sphCase::SphCloudData& c, double dp, int axis)
{
    std::map<long, ParticleRow> rows;
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        if (!sph::isFluid(std::uint32_t(c.type[i])))
        {
            continue;
        }
        const double y = c.position[i][std::size_t(axis)];
        ParticleRow& r = rows[std::lround(y / dp - 0.5)];
        r.y += y;
        r.u += c.velocity[i][0];
        r.strainRate += c.strainRate.empty() ? 0.0 : c.strainRate[i];
        ++r.count;
    }
    std::vector<ParticleRow> out;
    for (auto& [k, r] : rows)
    {
        r.y /= r.count;
        r.u /= r.count;
        r.strainRate /= r.count;
        out.push_back(r);
    }
    return out;
}

// The profile of the rows at height y: the quadratic through the three rows nearest y (as
// tests/sph/testSphPhysics.C and the tutorials' validate.py do).
inline double profileAt(const std::vector<ParticleRow>& r, double y)
{
    std::size_t k = 1;
    while (k + 2 < r.size() && r[k].y < y)
    {
        ++k;
    }
    const double za = r[k - 1].y, zb = r[k].y, zc = r[k + 1].y;
    const double la = (y - zb) * (y - zc) / ((za - zb) * (za - zc));
    const double lb = (y - za) * (y - zc) / ((zb - za) * (zb - zc));
    const double lc = (y - za) * (y - zb) / ((zc - za) * (zc - zb));
    return la * r[k - 1].u + lb * r[k].u + lc * r[k + 1].u;
}

// The number of fluid particles of a cloud.
inline std::size_t fluidCount(const sphCase::SphCloudData& c)
{
    return std::size_t(std::count_if(c.type.begin(), c.type.end(),
                                     [](std::int32_t t)
                                     { return sph::isFluid(std::uint32_t(t)); }));
}

// The number of particles the run excluded, from the run summary at the end of log.scourSphFoam
// ("particles excluded     = N"); -1 when the line is missing.
inline long excludedParticles(const std::filesystem::path& dir)
{
    std::ifstream in(dir / "log.scourSphFoam");
    std::string line;
    long n = -1;
    while (std::getline(in, line))
    {
        const std::size_t k = line.find("particles excluded");
        if (k != std::string::npos)
        {
            n = std::stol(line.substr(line.find('=', k) + 1));
        }
    }
    return n;
}

// The relative L2 error sqrt(sum (u - u_exact)^2 / sum u_exact^2) of the rows' profile against
// the column `col` of a validation table (column y_m), over the interior table points 0 < y < L
// (the wall values are boundary conditions, not SPH results).
inline double tableProfileError(const std::vector<ParticleRow>& rows, const sph::test::Csv& csv,
                                const std::string& col)
{
    const std::size_t cy = csv.column("y_m"), cu = csv.column(col);
    const double L = csv.rows.back()[cy];
    double num = 0, den = 0;
    for (const std::vector<double>& r : csv.rows)
    {
        const double y = r[cy];
        if (y <= 0 || y >= L)
        {
            continue;
        }
        const double e = profileAt(rows, y) - r[cu];
        num += e * e;
        den += r[cu] * r[cu];
    }
    return std::sqrt(num / den);
}

} // namespace scour::testing
