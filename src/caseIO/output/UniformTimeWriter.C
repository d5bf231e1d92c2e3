#include "output/UniformTimeWriter.H"

#include "output/FoamFileHeader.H"
#include "output/FoamListWriter.H"

namespace scour
{

std::string uniformTimeText(const UniformTime& time, const std::string& location, int precision)
{
    std::string text = foamFileHeader("dictionary", location, "time", StreamFormat::ascii);
    auto scalarText = [precision](double v)
    {
        std::string s;
        appendScalar(s, v, precision);
        return s;
    };
    text += foamEntry("value", time.value) + "\n";
    text += foamEntry("name", "\"" + time.name + "\"") + "\n";
    text += foamEntry("index", std::to_string(time.index)) + "\n";
    text += foamEntry("deltaT", scalarText(time.deltaT)) + "\n";
    text += foamEntry("deltaT0", scalarText(time.deltaT0));
    text += foamFileFooter();
    return text;
}

void writeUniformTime(TimeDirectoryWriter& dir, const UniformTime& time,
                      const WriteOptions& options)
{
    checkWriteOptions(options, "uniform/time");
    checkFinite(&time.deltaT, 1, 1, "uniform/time deltaT");
    checkFinite(&time.deltaT0, 1, 1, "uniform/time deltaT0");
    dir.writeFile("uniform/time",
                  uniformTimeText(time, dir.location("uniform"), options.precision));
}

} // namespace scour
