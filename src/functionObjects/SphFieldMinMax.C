#include "SphFieldMinMax.H"

#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

namespace scour::functionObjects
{

namespace fs = std::filesystem;

SphFieldMinMax::SphFieldMinMax(const std::string& name, const Dictionary& dict,
                               const RunContext& context)
    : FunctionObject(name, dict, context, {"fields", "mode", "location"})
{
    fields_ = dict.getOrDefault<std::vector<std::string>>("fields", {"U", "p", "rho", "mass"});
    for (const std::string& f : fields_)
    {
        if (f != "U" && f != "p" && f != "rho" && f != "mass")
        {
            const Entry& e = dict.lookupEntry("fields");
            throw FatalIOError("sphFieldMinMax " + name + ": unknown field " + f +
                                   " (valid: U p rho mass)",
                               e.file(), e.line(), "fields");
        }
    }
    magnitude_ =
        dict.getCheckOrDefault<std::string>("mode", "magnitude", oneOf({"magnitude", "component"}),
                                            "magnitude or component") == "magnitude";
    location_ = dict.getOrDefault<bool>("location", true);
}

namespace
{

std::string padded(const std::string& s, int width)
{
    std::string out = s;
    if (int(out.size()) < width)
    {
        out.append(std::size_t(width) - out.size(), ' ');
    }
    return out;
}

std::string sci(double v, int precision)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*e", precision, v);
    return buf;
}

std::string general(double v, int precision)
{
    std::ostringstream os;
    os.precision(precision);
    os << v;
    return os.str();
}

} // namespace

void SphFieldMinMax::write(const StepInfo& step, CloudAccess& access, std::ostream& log)
{
    const sphCase::SphCloudData& c = access.cloud();
    const int prec = context().writePrecision;
    const int w = prec + 8; // OpenFOAM's writeFile::charWidth()

    // (label, per-particle value getter)
    struct Series
    {
        std::string label;
        std::function<double(std::size_t)> value;
    };
    std::vector<Series> series;
    for (const std::string& f : fields_)
    {
        if (f == "U")
        {
            if (magnitude_)
            {
                series.push_back({"mag(U)", [&c](std::size_t i)
                                  {
                                      const auto& u = c.velocity[i];
                                      return std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
                                  }});
            }
            else
            {
                for (std::size_t k = 0; k < 3; ++k)
                {
                    series.push_back({std::string("U.") + "xyz"[k],
                                      [&c, k](std::size_t i) { return c.velocity[i][k]; }});
                }
            }
        }
        else if (f == "p")
        {
            series.push_back(
                {"p", [&c](std::size_t i) { return c.pressure.empty() ? 0.0 : c.pressure[i]; }});
        }
        else if (f == "rho")
        {
            series.push_back({"rho", [&c](std::size_t i) { return c.density[i]; }});
        }
        else
        {
            series.push_back({"mass", [&c](std::size_t i) { return c.mass[i]; }});
        }
    }

    const fs::path dir = outputDir();
    fs::create_directories(dir);
    const fs::path file = dir / "fieldMinMax.dat";
    std::ofstream os(file, headerWritten_ ? std::ios::app : std::ios::trunc);
    if (!os)
    {
        throw FatalError("sphFieldMinMax " + name() + ": cannot write \"" + file.string() + "\"");
    }
    if (!headerWritten_)
    {
        os << "# Field minima and maxima\n";
        os << padded("# Time", w) << '\t' << padded("field", w) << '\t' << padded("min", w);
        if (location_)
        {
            os << '\t' << padded("location(min)", w);
        }
        os << '\t' << padded("max", w);
        if (location_)
        {
            os << '\t' << padded("location(max)", w);
        }
        os << '\n';
        headerWritten_ = true;
    }
    const auto loc = [&](std::size_t i)
    {
        const auto& x = c.position[i];
        return "(" + sci(x[0], prec) + " " + sci(x[1], prec) + " " + sci(x[2], prec) + ")";
    };
    log << "sphFieldMinMax " << name() << " write:\n";
    for (const Series& s : series)
    {
        bool any = false;
        std::size_t iMin = 0, iMax = 0;
        double vMin = 0, vMax = 0;
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            if (c.type[i] != 0) // fluid particles only
            {
                continue;
            }
            const double v = s.value(i);
            if (!any || v < vMin)
            {
                vMin = v;
                iMin = i;
            }
            if (!any || v > vMax)
            {
                vMax = v;
                iMax = i;
            }
            any = true;
        }
        if (!any)
        {
            log << "    no fluid particle\n";
            continue;
        }
        os << padded(general(step.time, prec), w) << '\t' << padded(s.label, w) << '\t'
           << sci(vMin, prec);
        if (location_)
        {
            os << '\t' << loc(iMin);
        }
        os << '\t' << sci(vMax, prec);
        if (location_)
        {
            os << '\t' << loc(iMax);
        }
        os << '\n';
        log << "    min(" << s.label << ") = " << general(vMin, prec) << " of particle "
            << c.origId[iMin] << " at location " << loc(iMin) << '\n'
            << "    max(" << s.label << ") = " << general(vMax, prec) << " of particle "
            << c.origId[iMax] << " at location " << loc(iMax) << '\n';
    }
    log << '\n';
}

} // namespace scour::functionObjects
