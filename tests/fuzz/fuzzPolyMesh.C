// libFuzzer target: arbitrary bytes through the polyMesh readers.  Any input must end in a
// result or a FatalIOError, never a crash, a sanitizer report or a huge allocation.
//   1. the whole input as one list file, read by each FoamListReader list reader and as a
//      polyMesh boundary file;
//   2. the input split at "\n@@\n" into points, faces, owner, neighbour and boundary: a
//      PolyMesh, then a CellLocator that locates the cell centres.
// Seeds: tests/fuzz/corpus/polyMesh (small ascii and binary meshes in the split form, lists).
#include "errors/FatalError.H"
#include "mesh/CellLocator.H"
#include "mesh/PolyMesh.H"
#include "streams/FoamListReader.H"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace
{

// Bounds the memory of a uniform list N{v} with a corrupt N.
constexpr std::int64_t maxEntries = 1 << 16;

scour::FoamListReader reader(const std::string& bytes, const std::string& name)
{
    scour::FoamListReader r(bytes, name);
    r.limitEntries(maxEntries);
    return r;
}

void readAsEachKind(const std::string& input)
{
    for (int kind = 0; kind < 6; ++kind)
    {
        try
        {
            scour::FoamListReader r = reader(input, "list");
            switch (kind)
            {
            case 0:
                r.readLabelList(0, 1000);
                break;
            case 1:
                r.readScalarList();
                break;
            case 2:
                r.readVectorList();
                break;
            case 3:
                r.readFaceList(1000);
                break;
            case 4:
                r.readCloudPositions();
                break;
            default:
                scour::readPolyBoundary(r);
                break;
            }
            r.atEnd();
        }
        catch (const scour::FatalIOError&)
        {
        }
    }
}

void readAsMesh(const std::string& input)
{
    const std::string separator = "\n@@\n";
    std::vector<std::string> parts;
    std::size_t begin = 0;
    while (parts.size() < 4)
    {
        const std::size_t at = input.find(separator, begin);
        if (at == std::string::npos)
        {
            return;
        }
        parts.push_back(input.substr(begin, at - begin));
        begin = at + separator.size();
    }
    parts.push_back(input.substr(begin));
    const std::vector<std::string> names = {"points", "faces", "owner", "neighbour", "boundary"};
    try
    {
        const scour::PolyMesh mesh("fuzz",
                                   [&](const std::string& name)
                                   {
                                       for (std::size_t i = 0; i < names.size(); ++i)
                                       {
                                           if (names[i] == name)
                                           {
                                               return reader(parts[i], name);
                                           }
                                       }
                                       return reader("", name);
                                   });
        const scour::CellLocator locator(mesh);
        for (const auto& c : mesh.cellCentres())
        {
            locator.findCell(c);
        }
        const std::vector<scour::FoamLabel> cells = locator.findCells(mesh.points());
        locator.outside(mesh.points(), cells);
    }
    catch (const scour::FatalIOError&)
    {
    }
    catch (const scour::FatalError&) // the locator's refusal of a pathological mesh
    {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string input(reinterpret_cast<const char*>(data), size);
    readAsEachKind(input);
    readAsMesh(input);
    return 0;
}
