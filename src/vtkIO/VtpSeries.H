#pragma once
// The ".vtp.series" index of a time series of .vtp files, the JSON ParaView (5.5 and later)
// opens as one dataset with time steps, in the layout foamToVTK writes:
//   {
//     "file-series-version" : "1.0",
//     "files" : [
//       { "name" : "sph_0.vtp", "time" : 0 },
//       ...
//     ]
//   }
// Names are relative to the .series file.  A restarted run keeps the entries up to its start
// time and replaces the later ones.  Only this layout is read back (the files this class
// writes; a hand-edited file that does not parse is a FatalError rather than silently lost).

#include <filesystem>
#include <string>
#include <vector>

namespace scour::vtkIO
{

class VtpSeries
{
public:
    struct Item
    {
        std::string name;
        double time;
    };

    // Reads "file" when it exists.
    explicit VtpSeries(std::filesystem::path file);

    const std::vector<Item>& items() const { return items_; }
    // Drops the entries later than "time" (a restart from "time").
    void truncateAfter(double time);
    // Adds an entry (replacing one with the same name or the same time) in time order.
    void add(const std::string& name, double time);
    // Writes the file atomically.
    void write() const;

    static std::string text(const std::vector<Item>& items);

private:
    std::filesystem::path file_;
    std::vector<Item> items_;
};

} // namespace scour::vtkIO
