#pragma once
// The water level of an Eulerian (interFoam) case in the definition of OpenFOAM's
// interfaceHeight function object, which v1912 lacks: at each location, the line through it
// along gravity across the whole mesh, and
//     hB = integral of alpha dl along the line from the boundary below (the bed) up,
//     hL = hB - (height of the location above the bed),   position = location - gHat hL.
// (OpenFOAM-dev src/functionObjects/field/interfaceHeight; the same layout in ESI v2006+.)
//
// Two ways to get alpha along the line:
//   mesh   the cell values of <t>/<alpha> read through caseIO: the integral of the cell-wise
//          constant volume fraction along the line, exact up to the located cell boundaries
//          (bisected to 1e-10 of the line length); needs no OpenFOAM binary;
//   sets   the raw output of OpenFOAM's `sets` function object (interpolationScheme cellPoint,
//          the lines of setsDictionary() below, run with `postProcess -func <name>Sets`), with
//          the trapezoid rule between consecutive samples, as interfaceHeight integrates.
// Both give hB within about a cell height of each other at a sharp interface (cellPoint
// interpolation spreads a cell-wise jump over one cell).

#include "PostProcessingFiles.H"
#include "mesh/CellLocator.H"
#include "mesh/PolyMesh.H"

#include <filesystem>
#include <string>
#include <vector>

namespace scour::interfaceHeight
{

using functionObjects::InterfaceHeight;
using functionObjects::Point;

// system/<name>: the interfaceHeight entries.
//   alpha       alpha.water;          // the volume-fraction field (default alpha.water)
//   liquid      true;                 // alpha is the liquid's (false: hB = length - integral)
//   locations   ((0.1 0.1 0.0073));   // the gauges
//   direction   (0 -1 0);             // default: constant/g
//   source      mesh;                 // mesh | sets
//   nPoints     1000;                 // sample points per line of the sets dictionary
struct Spec
{
    std::string name;
    std::string alpha = "alpha.water";
    bool liquid = true;
    std::vector<Point> locations;
    Point gHat{0, -1, 0};
    std::string source = "mesh";
    int nPoints = 1000;
};

// Reads "dictFile" (FatalIOError naming file, line and keyword for a bad entry); gravity from
// <caseDir>/constant/g when there is no `direction`.
Spec readSpec(const std::filesystem::path& dictFile, const std::filesystem::path& caseDir);

// The line through "location" along gHat across the mesh's bounding box, from the bottom
// (start, the bed side) to the top.  With "inset" both ends are moved 1e-6 of the box size
// inside: a point on the boundary makes OpenFOAM's sets warn "Particle initialised with a
// location outside of the mesh" (the lines of setsDictionary).
struct GaugeLine
{
    Point start{};
    Point end{};
    double length() const;
};
GaugeLine gaugeLine(const PolyMesh& mesh, const Point& location, const Point& gHat,
                    bool inset = false);

// The integrals along a line: of the length inside the mesh, of alpha times length, and the
// height of the location above the first point inside the mesh (hLB); found = false when the
// line misses the mesh.
struct LineIntegral
{
    double length = 0;
    double lengthAlpha = 0;
    double hLB = 0;
    bool found = false;
};

// mesh: "alpha" holds one value per cell.
LineIntegral integrateCells(const CellLocator& locator, const std::vector<double>& alpha,
                            const GaugeLine& line, const Point& location);

// sets: rows (distance along the line from its start, alpha) of a raw `axis distance` set;
// the samples OpenFOAM dropped (outside the mesh, e.g. through an obstacle) split the line:
// consecutive samples further apart than 1.5 times the smallest spacing are not integrated across.
LineIntegral integrateSamples(const std::vector<std::vector<double>>& rows, const GaugeLine& line,
                              const Point& location);

InterfaceHeight toInterfaceHeight(const LineIntegral& integral, bool liquid, const Point& location,
                                  const Point& gHat);

// The text of system/<name>Sets: a `sets` function (raw, axis distance, cellPoint) with one
// uniform line "location<i>" per location.
std::string setsDictionary(const Spec& spec, const PolyMesh& mesh);

// The internal field of a volScalarField file (uniform or nonuniform List<scalar>); FatalIOError
// when its size is not nCells.
std::vector<double> readCellField(const std::filesystem::path& file, std::size_t nCells);

// The whole utility: heights at every selected time into
// <caseDir>/postProcessing/<spec.name>/<first time>/height.dat and position.dat.  Returns the
// number of times written.
struct RunOptions
{
    std::vector<std::string> times; // time directory names, in order
    int precision = 6;
};
std::size_t writeInterfaceHeights(const std::filesystem::path& caseDir, const Spec& spec,
                                  const RunOptions& options, std::ostream& log);

} // namespace scour::interfaceHeight
