#pragma once
// Test helpers shared by the caseIO output and time tests that run Debian's OpenFOAM v1912
// binaries: temporary case folders, the minimal system/ files the tools need
// (openfoam-interop.md section 3: controlDict with deltaT and writeInterval, fvSchemes with the
// six empty sub-dictionaries, fvSolution), single-block blockMesh boxes, and running a tool.

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace scour::test
{

namespace fs = std::filesystem;

inline fs::path freshDir(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("scourTest_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

inline void writeText(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
    ASSERT_TRUE(out.good()) << "cannot write " << file;
}

inline std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline std::string dictHeader(const std::string& object, const std::string& cls = "dictionary")
{
    return "FoamFile { version 2.0; format ascii; class " + cls + "; object " + object + "; }\n";
}

// system/controlDict (with "extra" entries appended), fvSchemes and fvSolution.
inline void writeMinimalSystem(const fs::path& caseDir, const std::string& extra = "")
{
    writeText(caseDir / "system/controlDict",
              dictHeader("controlDict") + "deltaT 0.001;\nwriteInterval 1;\n" + extra);
    writeText(caseDir / "system/fvSchemes", dictHeader("fvSchemes") +
                                                "ddtSchemes {} gradSchemes {} divSchemes {} "
                                                "laplacianSchemes {} interpolationSchemes {} "
                                                "snGradSchemes {}\n");
    writeText(caseDir / "system/fvSolution", dictHeader("fvSolution"));
}

// A single-block box [lo, hi] with n cells per direction.  blockMesh numbers the cells of one
// block i + nx*(j + ny*k).  Patches: xMin/xMax/yMin/yMax/zMin/zMax faces get the names and types
// given ("name type", e.g. {"walls wall", "walls wall", "bottom wall", "top patch",
// "frontAndBack empty", "frontAndBack empty"}); faces sharing a name form one patch.
inline void writeBoxBlockMeshDict(const fs::path& caseDir, const std::array<double, 3>& lo,
                                  const std::array<double, 3>& hi, const std::array<int, 3>& n,
                                  const std::array<std::string, 6>& patchOfSide)
{
    std::ostringstream d;
    d.precision(17);
    d << dictHeader("blockMeshDict") << "vertices\n(\n";
    const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    for (const auto& c : corner)
    {
        d << "    (" << (c[0] ? hi[0] : lo[0]) << ' ' << (c[1] ? hi[1] : lo[1]) << ' '
          << (c[2] ? hi[2] : lo[2]) << ")\n";
    }
    d << ");\nblocks ( hex (0 1 2 3 4 5 6 7) (" << n[0] << ' ' << n[1] << ' ' << n[2]
      << ") simpleGrading (1 1 1) );\n";
    // Faces of the hex, outward normals: xMin, xMax, yMin, yMax, zMin, zMax.
    const char* faces[6] = {"(0 4 7 3)", "(1 2 6 5)", "(0 1 5 4)",
                            "(3 7 6 2)", "(0 3 2 1)", "(4 5 6 7)"};
    d << "boundary\n(\n";
    std::array<bool, 6> done{};
    for (int s = 0; s < 6; ++s)
    {
        if (done[s])
        {
            continue;
        }
        std::istringstream spec(patchOfSide[s]);
        std::string name, type;
        spec >> name >> type;
        d << "    " << name << " { type " << type << "; faces (";
        for (int t = s; t < 6; ++t)
        {
            std::istringstream other(patchOfSide[t]);
            std::string otherName;
            other >> otherName;
            if (otherName == name)
            {
                d << ' ' << faces[t];
                done[t] = true;
            }
        }
        d << " ); }\n";
    }
    d << ");\n";
    writeText(caseDir / "system/blockMeshDict", d.str());
}

// Runs "command" in caseDir with WM_PROJECT_DIR set (the one variable Debian's OpenFOAM needs),
// output appended to caseDir/log.<tool>; returns the exit status.
inline int runInCase(const fs::path& caseDir, const std::string& command)
{
    const std::string tool = command.substr(0, command.find(' '));
    const std::string line = "cd '" + caseDir.string() +
                             "' && WM_PROJECT_DIR=/usr/share/openfoam " + command + " >> log." +
                             tool + " 2>&1";
    const int status = std::system(line.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string logOf(const fs::path& caseDir, const std::string& tool)
{
    return readText(caseDir / ("log." + tool));
}

} // namespace scour::test
