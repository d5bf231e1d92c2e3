#pragma once
// constant/polyMesh and its cell locator, kept together (the locator refers to the mesh).

#include "mesh/CellLocator.H"
#include "mesh/PolyMesh.H"

#include <memory>

namespace scour
{

struct CellLocatorHandle
{
    explicit CellLocatorHandle(const std::filesystem::path& polyMeshDir)
        : mesh(polyMeshDir), locator(mesh)
    {
    }
    PolyMesh mesh;
    CellLocator locator;
};

} // namespace scour
