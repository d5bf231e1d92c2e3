#pragma once
// The files OpenFOAM's sampling function objects write under postProcessing/, written and read
// in their exact layouts so that ScourSPH's output sits beside OpenFOAM's and one reader serves
// both (sphCompare, foamInterfaceHeight):
//
//   probes (v1912, openfoam-interop.md section 4)   postProcessing/<name>/<t0>/<field>
//       # Probe 0 (0.1 0.02 0.0073)
//       # Probe 1 (0.3 0.1 0.0073)  # Not Found
//       #       Probe             0             1
//       #        Time
//                 0.5             1       -1e+300
//     columns w = writePrecision + 7 wide, right-justified, one space before each probe column;
//     vectors "(x y z)" padded before the "("; a missing value is -1e+300.
//
//   interfaceHeight (OpenFOAM-dev and ESI v2006+, absent from v1912)
//                                     postProcessing/<name>/<t0>/height.dat and position.dat
//       # Location 0  : (0.1 0.3 0.0073)
//       # hB          : Interface height above the boundary
//       # hL          : Interface height above the location
//       # Location    0              <blank>
//       # Time        hB             hL
//       0.05<TAB>0.279936       -0.0200639
//     (writeFile's layout: "# " and the property left-justified to writePrecision + 6, ": ";
//     values left-justified to writePrecision + 9; the time name then a TAB.)  position.dat has
//     "# p           : Interface position" and rows "<t><TAB>(x<pad>y<pad>z<pad>) " per location.
//
//   sets, setFormat raw                postProcessing/<name>/<t>/<set>_<f1>_<f2>.xy
//       one row per sample point: the axis coordinate(s), then the values, separated by " \t".
//
//   volFieldValue / fieldMinMax style  postProcessing/<name>/<t0>/<file>.dat
//       "# Key : value" lines, then "# Time <TAB>col1 <TAB>col2"; rows TAB separated.

#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace scour::functionObjects
{

using Point = std::array<double, 3>;

// The value OpenFOAM's probes write where there is none (a probe outside the mesh); the
// readers turn it into "missing".
inline constexpr double probeMissingValue = -1e300;

// -------------------------------------------------------------------------------------------
// Writers: the header on construction (the file is truncated), then one row per call.

class ProbesFileWriter
{
public:
    // "found[i]" false marks probe i "# Not Found" (its values should be probeMissingValue).
    ProbesFileWriter(const std::filesystem::path& file, const std::vector<Point>& locations,
                     const std::vector<bool>& found, int precision);
    void writeScalars(double time, const std::vector<double>& values);
    void writeVectors(double time, const std::vector<Point>& values);

private:
    std::ofstream os_;
    std::filesystem::path file_;
    int precision_;
    int width_;
};

// The result of one location of interfaceHeight.
struct InterfaceHeight
{
    double hB = 0;    // interface height above the boundary (the bed below the location)
    double hL = 0;    // interface height above the location: hB - (location above the bed)
    Point position{}; // the interface on the line: location - gHat hL
};

// hL and the position from hB, the height of the location above the boundary (hLB) and the
// unit gravity direction, as interfaceHeight computes them.
InterfaceHeight makeInterfaceHeight(double hB, double hLB, const Point& location,
                                    const Point& gHat);

class InterfaceHeightWriter
{
public:
    // Writes the headers of <dir>/height.dat and <dir>/position.dat (creating dir).
    InterfaceHeightWriter(const std::filesystem::path& dir, const std::vector<Point>& locations,
                          int precision);
    void write(const std::string& timeName, const std::vector<InterfaceHeight>& heights);

private:
    std::ofstream height_;
    std::ofstream position_;
    std::filesystem::path dir_;
    int precision_;
};

// -------------------------------------------------------------------------------------------
// Readers.  Every malformed line is a FatalIOError naming the file and line.

// A time series table: times[k], and values[c][k] for column c (NaN where missing).
struct TimeSeries
{
    std::vector<std::string> columns; // column names (probe index, "hB 0", field names)
    std::vector<double> times;
    std::vector<std::vector<double>> values;
    std::vector<Point> locations; // when the file gives them (probes, interfaceHeight)
    std::size_t size() const { return times.size(); }
};

// probes: one column per probe ("0", "1", ...); for a vector field, "component" 0, 1, 2 picks
// x, y or z and 3 (the default) the magnitude.  -1e+300 reads as missing.
TimeSeries readProbesFile(const std::filesystem::path& file, int component = 3);

// interfaceHeight height.dat: columns "hB 0", "hL 0", "hB 1", ...
TimeSeries readInterfaceHeightFile(const std::filesystem::path& file);

// Any "#"-commented table of numbers with the time first (volFieldValue, fieldMinMax without
// locations, surfaceFieldValue): the column names from the last comment line before the data
// ("# Time <TAB>volIntegrate(alpha.water)").
TimeSeries readTimeTable(const std::filesystem::path& file);

// A raw sets file: rows of numbers ("x \t v1 \t v2 ..."); rows[k][c].
std::vector<std::vector<double>> readRawSetFile(const std::filesystem::path& file);

// A CSV file of numbers: lines starting with '#' are comments, the first non-comment line is
// the header when it is not all numbers; separators ',' ';' or TAB; empty cells are missing.
struct CsvTable
{
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
};
CsvTable readCsvFile(const std::filesystem::path& file);

} // namespace scour::functionObjects
