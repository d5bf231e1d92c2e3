#pragma once
// sphCompare's work: read time series (and profiles) from an SPH case, an Eulerian case and
// measurements, put them on common times, and give the RMS and maximum differences per probe.
//
// Time alignment: the differences of a series against the reference are taken at the
// reference's times inside the time range both cover (and inside timeRange when given), the
// series linearly interpolated there (between its two nearest samples).  Missing values (NaN,
// OpenFOAM's -1e+300) are left out, as are reference times where the series has none on either
// side.  Profiles (raw sets, CSV) are aligned the same way along their abscissa.

#include "PostProcessingFiles.H"

#include <filesystem>
#include <string>
#include <vector>

namespace scour
{
class Dictionary;
}

namespace scour::compare
{

using functionObjects::TimeSeries;

// A curve: x (time, or the abscissa of a profile) and y; NaN where missing.
struct Curve
{
    std::vector<double> x;
    std::vector<double> y;
};

// Linear interpolation of "c" at x (c.x increasing); NaN outside [x front, x back] or next to
// a missing value.
double interpolate(const Curve& c, double x);

struct Difference
{
    std::size_t samples = 0; // reference points compared
    double rms = 0;
    double max = 0;  // max |series - reference|
    double xMax = 0; // where it is
};

// The differences of "series" against "reference" at the reference's x inside the common range
// (and inside [lo, hi]).
Difference difference(const Curve& series, const Curve& reference, double lo = -1e300,
                      double hi = 1e300);

// One source of curves: a file and how to read it (a sub-dictionary of sphCompare's `series`
// or of a `profiles` entry):
//   file        "postProcessing/sphProbes/0/height.dat";  // relative to the case
//   format      interfaceHeight;  // interfaceHeight | probes | table | csv | raw
//                                 // (default: height.dat -> interfaceHeight, *.csv -> csv,
//                                 //  *.xy -> raw, a "# Probe" header -> probes, else table)
//   columns     (0 1 2);          // which curves: locations of height.dat, probe indices,
//                                 // value columns of a table, column indices or header names
//                                 // of a CSV (default: all)
//   quantity    hB;               // interfaceHeight: hB or hL
//   component   magnitude;        // probes of a vector field: x, y, z or magnitude
//   xColumn     0;                // csv and raw: the column of the time or abscissa
//   scale       1;                // values times scale (e.g. 0.001 for mm)
//   xScale      1;                // times (abscissae) times xScale
//   label       "ScourSPH";       // the legend (default: the entry's name)
struct Source
{
    std::string name;
    std::string label;
    std::filesystem::path file;
    std::vector<Curve> curves;
    std::vector<std::string> curveNames;
};

// Reads a source; FatalIOError at the entry for a bad entry or column, FatalIOError naming the
// data file and line for malformed data.
Source readSource(const std::string& name, const Dictionary& dict,
                  const std::filesystem::path& caseDir);

// system/sphCompare:
//   series    { sph { ... } interFoam { ... } measured { ... } }  // time series
//   reference interFoam;        // default: the first series
//   profiles  { bed { reference interFoam; xlabel "x [m]"; ylabel "z [m]";
//                     sph { ... } interFoam { ... } } }                      // optional
//   timeRange (0 0.4);          // optional
//   probeNames ("x = 0.1 m" "x = 0.2 m");  // panel titles (default "probe <i>")
//   ylabel    "water level [m]";
//   plots     yes;              // PNG with matplotlib
struct Comparison
{
    std::vector<Source> series;
    std::size_t reference = 0;
    struct Profile
    {
        std::string name;
        std::vector<Source> sources;
        std::size_t reference = 0;
        std::string xlabel = "x [m]"; // the profile's own `xlabel` and `ylabel` entries
        std::string ylabel = "value";
    };
    std::vector<Profile> profiles;
    double tLo = -1e300;
    double tHi = 1e300;
    std::vector<std::string> probeNames;
    std::string ylabel = "value";
    bool plots = true;
};

Comparison readComparison(const std::filesystem::path& dictFile,
                          const std::filesystem::path& caseDir);

// One row of the table.
struct TableRow
{
    std::string group; // "series" or the profile's name
    std::string curve; // the probe (curve) name
    std::string source;
    std::string reference;
    Difference d;
};

std::vector<TableRow> differences(const Comparison& c);

// The table: a commented header, then one TAB-separated row per series and probe.
void writeDifferences(const std::filesystem::path& file, const std::vector<TableRow>& rows);

// A matplotlib script (Agg backend, no display needed) with the data inline that draws
// the time series panel per probe and each profile side by side into "png".
std::string plotScript(const Comparison& c, const std::filesystem::path& png);

} // namespace scour::compare
