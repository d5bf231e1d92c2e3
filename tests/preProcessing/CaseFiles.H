#pragma once
// Small case folders for the sphCreateParticles tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace scour::testing
{

inline std::filesystem::path freshCase(const std::string& name)
{
    const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                    ("scourParticles_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d / "system");
    std::filesystem::create_directories(d / "constant");
    return d;
}

inline void writeText(const std::filesystem::path& file, const std::string& text)
{
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

inline std::string readText(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string header(const std::string& object)
{
    return "FoamFile { version 2.0; format ascii; class dictionary; object " + object + "; }\n";
}

// The contents of every file under "dir" (relative path -> bytes), to check it is untouched.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir)
{
    std::map<std::string, std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    {
        if (e.is_regular_file())
        {
            files[std::filesystem::relative(e.path(), dir).generic_string()] = readText(e.path());
        }
    }
    return files;
}

} // namespace scour::testing
