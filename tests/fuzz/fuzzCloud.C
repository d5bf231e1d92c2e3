// libFuzzer target: arbitrary bytes through the SPH cloud reader (sphCase::readSphCloud, what
// scourSphFoam reads at its start time) and its mapping onto the engine (toEngine).  Any input
// must end in a cloud or a FatalIOError / FatalError, never a crash, a sanitizer report or a
// huge allocation.
//   The first byte chooses the layout (even: the lagrangian cloud <t>/lagrangian/sph, as a
//   hand-made 0/ has it; odd: uniform/lagrangian/sph/sphParticles, the exact restart state);
//   the rest is split at "\n@@\n" into that layout's files, in the order of the names below,
//   written into a scratch time directory (a missing or empty part: the file is absent).
// Seeds: tests/fuzz/corpus/cloud (a small cloud in both layouts, ascii and binary, and malformed
// variants).
#include "CaseAxes.H"
#include "SphCloud.H"
#include "errors/FatalError.H"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace
{

const std::vector<std::string> lagrangianFiles = {"positions", "U",      "rho",   "mass",
                                                  "type",      "origId", "phase", "ghostOffset"};
const std::vector<std::string> sphParticlesFiles = {
    "positions", "U",         "rho",         "mass",   "ghostOffset",  "phase",     "origId",
    "type",      "previousU", "previousRho", "stress", "porePressure", "muApparent"};

// A scratch time directory of this process, emptied for every input.
const fs::path& scratch()
{
    static const fs::path dir =
        fs::temp_directory_path() / ("scourFuzzCloud_" + std::to_string(getpid())) / "0";
    return dir;
}

void writeBytes(const fs::path& file, const std::string& bytes)
{
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (out)
    {
        std::fwrite(bytes.data(), 1, bytes.size(), out);
        std::fclose(out);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0)
    {
        return 0;
    }
    const bool restartLayout = (data[0] & 1) != 0;
    const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);
    const fs::path& time = scratch();
    std::error_code ec;
    fs::remove_all(time, ec);
    const fs::path dir = restartLayout ? time / "uniform" / "lagrangian" / "sph" / "sphParticles"
                                       : time / "lagrangian" / "sph";
    fs::create_directories(dir, ec);
    const std::vector<std::string>& names = restartLayout ? sphParticlesFiles : lagrangianFiles;
    const std::string separator = "\n@@\n";
    std::size_t begin = 0;
    for (const std::string& name : names)
    {
        const std::size_t at = input.find(separator, begin);
        const std::string part =
            input.substr(begin, at == std::string::npos ? std::string::npos : at - begin);
        if (!part.empty())
        {
            writeBytes(dir / name, part);
        }
        if (at == std::string::npos)
        {
            break;
        }
        begin = at + separator.size();
    }
    try
    {
        // At most 2^16 particles: a corrupt count must fail, not allocate gigabytes.
        const scour::sphCase::SphCloudData cloud =
            scour::sphCase::readSphCloud(time, "sph", 1 << 16);
        scour::sphCase::CaseAxes axes(2, scour::sphCase::Plane::xy);
        scour::sphCase::toEngine(cloud, axes);
        scour::sphCase::CaseAxes axes3(3, scour::sphCase::Plane::xy);
        scour::sphCase::toEngine(cloud, axes3);
    }
    catch (const scour::FatalIOError&)
    {
    }
    catch (const scour::FatalError&)
    {
    }
    return 0;
}
