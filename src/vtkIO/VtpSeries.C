#include "VtpSeries.H"

#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <algorithm>
#include <cstdio>
#include <regex>

namespace scour::vtkIO
{

namespace fs = std::filesystem;

VtpSeries::VtpSeries(fs::path file) : file_(std::move(file))
{
    if (!fs::exists(file_))
    {
        return;
    }
    const std::string t = readFileContents(file_).bytes;
    const std::regex entry(
        R"rx(\{\s*"name"\s*:\s*"([^"]+)"\s*,\s*"time"\s*:\s*([-+0-9.eE]+)\s*\})rx");
    for (auto it = std::sregex_iterator(t.begin(), t.end(), entry); it != std::sregex_iterator();
         ++it)
    {
        items_.push_back(Item{(*it)[1].str(), std::stod((*it)[2].str())});
    }
    if (items_.empty() && t.find("\"files\"") == std::string::npos)
    {
        throw FatalError("cannot read the VTK series index \"" + file_.string() + "\"");
    }
}

void VtpSeries::truncateAfter(double time)
{
    items_.erase(std::remove_if(items_.begin(), items_.end(),
                                [time](const Item& i) { return i.time > time; }),
                 items_.end());
}

void VtpSeries::add(const std::string& name, double time)
{
    items_.erase(std::remove_if(items_.begin(), items_.end(),
                                [&](const Item& i) { return i.name == name || i.time == time; }),
                 items_.end());
    items_.push_back(Item{name, time});
    std::stable_sort(items_.begin(), items_.end(),
                     [](const Item& a, const Item& b) { return a.time < b.time; });
}

std::string VtpSeries::text(const std::vector<Item>& items)
{
    std::string s = "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t k = 0; k < items.size(); ++k)
    {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", items[k].time);
        s += "    { \"name\" : \"" + items[k].name + "\", \"time\" : " + buf + " }";
        s += k + 1 < items.size() ? ",\n" : "\n";
    }
    s += "  ]\n}\n";
    return s;
}

void VtpSeries::write() const
{
    writeFileAtomically(file_, text(items_));
}

} // namespace scour::vtkIO
