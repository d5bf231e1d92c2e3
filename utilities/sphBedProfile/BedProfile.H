#pragma once
// sphBedProfile: the sediment bed elevation, the water surface and the water depth along sample
// lines, per selected time, from the SPH cloud (sampling/VerticalProfile.H: one vertical column
// through each sample point, against gravity).  Output, per time t and set s, as OpenFOAM
// v1912's sets function object writes them (the scalar fields of one set share a file, named
// after them in alphabetical order):
//   postProcessing/<name>/<t>/<s>_bedElevation_waterDepth_waterSurface.xy    raw: no header,
//       the axis coordinate(s) then the values, separated by " \t"
//   postProcessing/<name>/<t>/<s>_bedElevation_waterDepth_waterSurface.csv   csv: a header line
//       "<axis>,bedElevation,waterDepth,waterSurface", values separated by ","
// Values are printed with controlDict's writePrecision significant digits.  A sample point
// whose column holds no fluid is left out (as OpenFOAM's sets leave out points outside the
// mesh).
//
// system/sphBedProfileDict:
//   name       sphBedProfile;   // the postProcessing sub-directory (default sphBedProfile)
//   method     crossing;        // crossing (alpha = 0.5, default) | integral
//   resolution 0.25;            // vertical sampling step of the columns, in dp (default 0.25)
//   sets
//   (
//       centreline { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 100; }
//       gauges     { type cloud; axis xyz; points ((0.2 0 0) (0.4 0 0)); }
//   );
// Set types: uniform (start, end, nPoints >= 2) and cloud (points); axis: x, y, z, distance
// (from the first point) or xyz, as OpenFOAM's.

#include "TimeSelector.H"

#include <Eigen/Core>

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace scour
{
class Dictionary;
}

namespace scour::bedProfile
{

enum class Axis
{
    x,
    y,
    z,
    distance,
    xyz
};

struct SampleSet
{
    std::string name;
    Axis axis = Axis::distance;
    std::vector<Eigen::Vector3d> points;
};

struct Settings
{
    std::string name = "sphBedProfile";
    bool integral = false;
    double resolution = 0.25;
    std::vector<SampleSet> sets;
};

// FatalIOError naming the entry for anything malformed or unknown.
Settings readSettings(const Dictionary& dict);

// The coordinate(s) of point k of a set on its axis, as OpenFOAM's raw writer prints them.
std::vector<double> axisCoordinates(const SampleSet& set, std::size_t k);
std::vector<std::string> axisNames(Axis axis);

struct Options
{
    std::filesystem::path caseDir;
    std::filesystem::path dictFile; // empty: <case>/system/sphBedProfileDict
    sampling::TimeSelection times;
};

// Writes the files of every selected time; returns the number of times processed.
int run(const Options& options, std::ostream& log);

} // namespace scour::bedProfile
