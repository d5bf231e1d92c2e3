#pragma once
// A tiny 2-D case for the reliability tests, made without OpenFOAM's tools: a rectangular tank
// (3 layers of DBC wall particles, dp = 0.02 m) in the case plane x-z, water filling its
// lower part, written as the case folder scourSphFoam reads (controlDict, sphDict,
// sphProperties, g, and 0/ through sphCase's own cloud writer, without a mesh).  A run of a few
// hundred steps takes well under a second on one core.

#include "CaseAxes.H"
#include "SphCloud.H"
#include "core/ParticleType.H"
#include "output/TimeDirectoryWriter.H"
#include "setup/LatticeFill.H"
#include "streams/FileContents.H"
#include "time/TimeName.H"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace scour::test
{

namespace fs = std::filesystem;

struct TinyTank
{
    double dp = 0.02;
    double width = 0.2; // inner tank [0, width] x [0, height]
    double height = 0.2;
    double waterWidth = 0.2; // water [0, waterWidth] x [0, waterDepth]
    double waterDepth = 0.1;
    bool lid = false;        // walls on top too (a closed tank)
    std::string controlDict; // entries added to (or overriding) the defaults below
    std::string sphDict;     // entries added to the defaults below
    std::string sphProperties = "liquid { rho0 1000; coefSound 10; }\n";
    std::string gravity = "(0 0 -9.81)"; // constant/g value
    // Applied to the particles before they are written (e.g. a particle made fast).
    void (*edit)(sph::ParticleSet&) = nullptr;
};

inline std::string slurp(const fs::path& f)
{
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline std::string foamHeader(const std::string& cls, const std::string& location,
                              const std::string& object)
{
    return "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class " + cls +
           ";\n    location \"" + location + "\";\n    object " + object + ";\n}\n";
}

// The particles of the tank (engine coordinates = case coordinates x, z of the x-z plane).
inline sph::ParticleSet tinyTankParticles(const TinyTank& t)
{
    sph::ParticleSet ps;
    sph::fillBox(ps, {0, 0, 0}, {t.waterWidth, 0, t.waterDepth}, t.dp, 2, 1000, sph::kindFluid);
    sph::TankWalls walls;
    walls.zMax = t.lid;
    sph::addTankWalls(ps, {0, 0, 0}, {t.width, 0, t.height}, t.dp, 3, 2, 1000,
                      sph::kindFixedBoundary, walls);
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        ps.id[i] = std::uint32_t(i);
    }
    if (t.edit)
    {
        t.edit(ps);
    }
    return ps;
}

// Writes the case into "dir" (created afresh).
inline void writeTinyTank(const fs::path& dir, const TinyTank& t)
{
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    writeFileAtomically(dir / "system" / "controlDict",
                        foamHeader("dictionary", "system", "controlDict") +
                            "application scourSphFoam;\nstartFrom latestTime;\nstartTime 0;\n"
                            "stopAt endTime;\nendTime 0.02;\ndeltaT 1e-4;\n"
                            "writeControl timeStep;\nwriteInterval 1000000;\npurgeWrite 0;\n"
                            "writeFormat ascii;\nwritePrecision 10;\ntimeFormat general;\n"
                            "timePrecision 10;\nrunTimeModifiable no;\n" +
                            t.controlDict);
    writeFileAtomically(dir / "system" / "sphDict", foamHeader("dictionary", "system", "sphDict") +
                                                        "dimension 2;\nplane xz;\ndp " +
                                                        std::to_string(t.dp) + ";\nwriteVTK no;\n" +
                                                        t.sphDict);
    writeFileAtomically(dir / "constant" / "sphProperties",
                        foamHeader("dictionary", "constant", "sphProperties") + t.sphProperties);
    writeFileAtomically(dir / "constant" / "g",
                        foamHeader("uniformDimensionedVectorField", "constant", "g") +
                            "dimensions [0 1 -2 0 0 0 0];\nvalue " + t.gravity + ";\n");
    const sph::ParticleSet ps = tinyTankParticles(t);
    const sphCase::CaseAxes axes(2, sphCase::Plane::xz, 0.0);
    const double c0 = 10 * std::sqrt(9.81 * t.waterDepth);
    const sphCase::SphCloudData cloud = sphCase::fromEngine(ps, axes, 1000, c0 * c0 * 1000 / 7, 7);
    TimeDirectoryWriter w(dir, "0");
    sphCase::writeSphCloud(w, "sph", cloud, {}, WriteOptions{});
    w.commit();
}

// Runs scourSphFoam on "dir" on one thread; stdout and stderr into dir/<log>.  Returns the exit
// code (128 + signal when killed).
inline int runSolver(const fs::path& dir, const std::string& log = "log.scourSphFoam",
                     const std::string& args = "-threads 1")
{
    const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 " + SCOUR_SOLVER + " " +
                            args + " > " + log + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The time directories of a case (numeric names), sorted by value.
inline std::vector<std::string> timeDirectories(const fs::path& dir)
{
    std::vector<std::pair<double, std::string>> found;
    for (const auto& e : fs::directory_iterator(dir))
    {
        const std::string n = e.path().filename().string();
        if (e.is_directory())
        {
            if (const auto t = readTimeName(n))
            {
                found.emplace_back(*t, n);
            }
        }
    }
    std::sort(found.begin(), found.end());
    std::vector<std::string> names;
    for (const auto& f : found)
    {
        names.push_back(f.second);
    }
    return names;
}

} // namespace scour::test
