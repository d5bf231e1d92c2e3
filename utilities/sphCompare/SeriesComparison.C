#include "SeriesComparison.H"

#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace scour::compare
{

namespace fs = std::filesystem;

namespace
{

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void failAt(const Dictionary& dict, const std::string& key, const std::string& msg)
{
    const Entry& e = dict.lookupEntry(key);
    throw FatalIOError(msg, e.file(), e.line(), key);
}

std::string detectFormat(const fs::path& file)
{
    const std::string name = file.filename().string();
    const auto endsWith = [&](const std::string& s)
    { return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0; };
    if (endsWith("height.dat") || endsWith("height.dat.gz"))
    {
        return "interfaceHeight";
    }
    if (endsWith(".csv") || endsWith(".csv.gz"))
    {
        return "csv";
    }
    if (endsWith(".xy") || endsWith(".xy.gz"))
    {
        return "raw";
    }
    const std::string head = readFileContents(file).bytes.substr(0, 200);
    return head.rfind("# Probe ", 0) == 0 ? "probes" : "table";
}

// Column selection of a `columns` entry against the names (and indices) available.
std::vector<std::size_t> selectColumns(const Dictionary& dict, const std::string& key,
                                       const std::vector<std::string>& names, std::size_t count,
                                       const std::string& what)
{
    std::vector<std::size_t> chosen;
    if (!dict.found(key))
    {
        for (std::size_t i = 0; i < count; ++i)
        {
            chosen.push_back(i);
        }
        return chosen;
    }
    for (const Token& t : dict.get<std::vector<Token>>(key))
    {
        if (t.isLabel() && t.number() >= 0 && std::size_t(t.number()) < count)
        {
            chosen.push_back(std::size_t(t.number()));
            continue;
        }
        if (t.isWordOrString())
        {
            const auto it = std::find(names.begin(), names.end(), t.text());
            if (it != names.end())
            {
                chosen.push_back(std::size_t(it - names.begin()));
                continue;
            }
        }
        std::string valid;
        for (std::size_t i = 0; i < count; ++i)
        {
            valid += " " + std::to_string(i);
            if (i < names.size() && !names[i].empty())
            {
                valid += " (" + names[i] + ")";
            }
        }
        failAt(dict, key,
               "no " + what + " " + (t.isNumber() ? std::to_string(long(t.number())) : t.text()) +
                   "; valid:" + valid);
    }
    return chosen;
}

std::size_t csvColumn(const Dictionary& dict, const std::string& key, std::size_t deflt,
                      const std::vector<std::string>& header, std::size_t count)
{
    if (!dict.found(key))
    {
        return deflt;
    }
    const Token t = dict.get<Token>(key);
    if (t.isLabel() && t.number() >= 0 && std::size_t(t.number()) < count)
    {
        return std::size_t(t.number());
    }
    if (t.isWordOrString())
    {
        const auto it = std::find(header.begin(), header.end(), t.text());
        if (it != header.end())
        {
            return std::size_t(it - header.begin());
        }
    }
    failAt(dict, key,
           "no such column (give an index below " + std::to_string(count) + " or a header name)");
}

std::string pyList(const std::vector<double>& v)
{
    std::ostringstream os;
    os.precision(10);
    os << '[';
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        os << (i ? "," : "");
        if (std::isfinite(v[i]))
        {
            os << v[i];
        }
        else
        {
            os << "nan";
        }
    }
    os << ']';
    return os.str();
}

std::string pyString(const std::string& s)
{
    std::string out = "\"";
    for (char c : s)
    {
        if (c == '"' || c == '\\')
        {
            out += '\\';
        }
        out += c;
    }
    return out + "\"";
}

} // namespace

double interpolate(const Curve& c, double x)
{
    if (c.x.empty() || x < c.x.front() || x > c.x.back())
    {
        return nan;
    }
    const auto it = std::lower_bound(c.x.begin(), c.x.end(), x);
    const std::size_t j = std::size_t(it - c.x.begin());
    if (c.x[j] == x)
    {
        return c.y[j];
    }
    const std::size_t i = j - 1;
    const double w = (x - c.x[i]) / (c.x[j] - c.x[i]);
    return (1 - w) * c.y[i] + w * c.y[j];
}

Difference difference(const Curve& series, const Curve& reference, double lo, double hi)
{
    Difference d;
    double sum = 0;
    for (std::size_t k = 0; k < reference.x.size(); ++k)
    {
        const double x = reference.x[k];
        if (x < lo || x > hi || !std::isfinite(reference.y[k]))
        {
            continue;
        }
        const double v = interpolate(series, x);
        if (!std::isfinite(v))
        {
            continue;
        }
        const double e = std::fabs(v - reference.y[k]);
        sum += e * e;
        if (d.samples == 0 || e > d.max)
        {
            d.max = e;
            d.xMax = x;
        }
        ++d.samples;
    }
    d.rms = d.samples ? std::sqrt(sum / double(d.samples)) : nan;
    if (d.samples == 0)
    {
        d.max = nan;
    }
    return d;
}

Source readSource(const std::string& name, const Dictionary& dict, const fs::path& caseDir)
{
    dict.checkKeywords({"file", "format", "columns", "quantity", "component", "xColumn", "scale",
                        "xScale", "label"});
    Source s;
    s.name = name;
    s.label = dict.getOrDefault<std::string>("label", name);
    const fs::path given = dict.get<std::string>("file");
    s.file = given.is_absolute() ? given : caseDir / given;
    if (!fileOrGzExists(s.file))
    {
        failAt(dict, "file", "cannot find \"" + s.file.string() + "\"");
    }
    const std::string format =
        dict.found("format")
            ? dict.getCheck<std::string>(
                  "format", oneOf({"interfaceHeight", "probes", "table", "csv", "raw"}),
                  "interfaceHeight, probes, table, csv or raw")
            : detectFormat(s.file);
    const double scale = dict.getOrDefault<double>("scale", 1.0);
    const double xScale = dict.getOrDefault<double>("xScale", 1.0);

    // Everything becomes (x, columns, names).
    std::vector<double> x;
    std::vector<std::vector<double>> columns;
    std::vector<std::string> names;
    std::string what = "column";
    if (format == "interfaceHeight")
    {
        const TimeSeries t = functionObjects::readInterfaceHeightFile(s.file);
        const int offset = dict.getCheckOrDefault<std::string>(
                               "quantity", "hB", oneOf({"hB", "hL"}), "hB or hL") == "hB"
                               ? 0
                               : 1;
        x = t.times;
        for (std::size_t i = 0; i < t.locations.size(); ++i)
        {
            columns.push_back(t.values[2 * i + std::size_t(offset)]);
            names.push_back(std::to_string(i));
        }
        what = "location";
    }
    else if (format == "probes")
    {
        const std::string comp = dict.getCheckOrDefault<std::string>(
            "component", "magnitude", oneOf({"x", "y", "z", "magnitude"}), "x, y, z or magnitude");
        const int c = comp == "x" ? 0 : comp == "y" ? 1 : comp == "z" ? 2 : 3;
        const TimeSeries t = functionObjects::readProbesFile(s.file, c);
        x = t.times;
        columns = t.values;
        names = t.columns;
        what = "probe";
    }
    else if (format == "table")
    {
        const TimeSeries t = functionObjects::readTimeTable(s.file);
        x = t.times;
        columns = t.values;
        names = t.columns;
    }
    else
    {
        std::vector<std::vector<double>> rows;
        std::vector<std::string> header;
        if (format == "csv")
        {
            functionObjects::CsvTable t = functionObjects::readCsvFile(s.file);
            rows = std::move(t.rows);
            header = std::move(t.header);
        }
        else
        {
            rows = functionObjects::readRawSetFile(s.file);
            if (rows.empty())
            {
                failAt(dict, "file", "no data in \"" + s.file.string() + "\"");
            }
        }
        const std::size_t n = rows.front().size();
        const std::size_t xc = csvColumn(dict, "xColumn", 0, header, n);
        for (const auto& r : rows)
        {
            x.push_back(r[xc]);
        }
        for (std::size_t c = 0; c < n; ++c)
        {
            if (c == xc)
            {
                continue;
            }
            std::vector<double> col;
            for (const auto& r : rows)
            {
                col.push_back(r[c]);
            }
            columns.push_back(std::move(col));
            names.push_back(c < header.size() ? header[c] : std::to_string(c));
        }
        // `columns` of a CSV/raw file are file columns: map them to the value columns.
        if (dict.found("columns"))
        {
            std::vector<std::string> fileNames(n);
            for (std::size_t c = 0; c < n; ++c)
            {
                fileNames[c] = c < header.size() ? header[c] : "";
            }
            std::vector<std::vector<double>> picked;
            std::vector<std::string> pickedNames;
            for (std::size_t c : selectColumns(dict, "columns", fileNames, n, "column"))
            {
                if (c == xc)
                {
                    failAt(dict, "columns", "column " + std::to_string(c) + " is the xColumn");
                }
                const std::size_t v = c < xc ? c : c - 1;
                picked.push_back(columns[v]);
                pickedNames.push_back(names[v]);
            }
            columns = std::move(picked);
            names = std::move(pickedNames);
        }
    }
    std::vector<std::size_t> chosen;
    if (format == "csv" || format == "raw")
    {
        for (std::size_t i = 0; i < columns.size(); ++i)
        {
            chosen.push_back(i);
        }
    }
    else
    {
        chosen = selectColumns(dict, "columns", names, columns.size(), what);
    }
    // Sort by x (CSV data need not be in order) and scale.
    std::vector<std::size_t> order(x.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    for (std::size_t c : chosen)
    {
        Curve curve;
        for (std::size_t i : order)
        {
            if (!curve.x.empty() && x[i] * xScale == curve.x.back())
            {
                continue; // a repeated time (a restarted run) keeps its first value
            }
            curve.x.push_back(x[i] * xScale);
            curve.y.push_back(columns[c][i] * scale);
        }
        s.curves.push_back(std::move(curve));
        s.curveNames.push_back(names[c]);
    }
    return s;
}

Comparison readComparison(const fs::path& dictFile, const fs::path& caseDir)
{
    const Dictionary dict = Dictionary::read(dictFile);
    dict.checkKeywords(
        {"series", "reference", "profiles", "timeRange", "probeNames", "ylabel", "plots"});
    Comparison c;
    const auto readGroup = [&](const Dictionary& group, const std::string& groupKey,
                               std::vector<Source>& sources, std::size_t& reference,
                               const Dictionary& refDict)
    {
        for (const std::string& k : group.keys(false))
        {
            if (k == "reference" || k == "xlabel" || k == "ylabel")
            {
                continue;
            }
            if (!group.isDict(k))
            {
                failAt(group, k, k + " must be a dictionary { file ...; }");
            }
            sources.push_back(readSource(k, group.subDict(k), caseDir));
        }
        if (sources.size() < 2)
        {
            failAt(dict, groupKey, "give at least two sources to compare");
        }
        reference = 0;
        if (refDict.found("reference"))
        {
            const std::string r = refDict.get<std::string>("reference");
            const auto it = std::find_if(sources.begin(), sources.end(),
                                         [&](const Source& s) { return s.name == r; });
            if (it == sources.end())
            {
                failAt(refDict, "reference", "no source named " + r);
            }
            reference = std::size_t(it - sources.begin());
        }
        for (const Source& s : sources)
        {
            if (s.curves.size() != sources[reference].curves.size())
            {
                failAt(group, s.name,
                       s.name + " has " + std::to_string(s.curves.size()) + " curves, " +
                           sources[reference].name + " " +
                           std::to_string(sources[reference].curves.size()) +
                           ": select matching columns");
            }
        }
    };
    if (!dict.isDict("series"))
    {
        if (dict.found("series"))
        {
            failAt(dict, "series", "series must be a dictionary { name { file ...; } ... }");
        }
    }
    else
    {
        readGroup(dict.subDict("series"), "series", c.series, c.reference, dict);
    }
    if (const Dictionary* profiles = dict.findDict("profiles"))
    {
        for (const std::string& k : profiles->keys(false))
        {
            Comparison::Profile p;
            p.name = k;
            const Dictionary& pd = profiles->subDict(k);
            readGroup(pd, "profiles", p.sources, p.reference, pd);
            p.xlabel = pd.getOrDefault<std::string>("xlabel", p.xlabel);
            p.ylabel = pd.getOrDefault<std::string>("ylabel", p.ylabel);
            c.profiles.push_back(std::move(p));
        }
    }
    if (c.series.empty() && c.profiles.empty())
    {
        throw FatalIOError("nothing to compare: give series and/or profiles", dictFile.string(),
                           dict.startLine(), "series");
    }
    if (dict.found("timeRange"))
    {
        const auto r = dict.get<std::array<double, 2>>("timeRange");
        if (!(r[1] > r[0]))
        {
            failAt(dict, "timeRange", "timeRange (t0 t1) needs t1 > t0");
        }
        c.tLo = r[0];
        c.tHi = r[1];
    }
    c.probeNames = dict.getOrDefault<std::vector<std::string>>("probeNames", {});
    c.ylabel = dict.getOrDefault<std::string>("ylabel", c.ylabel);
    c.plots = dict.getOrDefault<bool>("plots", true);
    return c;
}

std::vector<TableRow> differences(const Comparison& c)
{
    std::vector<TableRow> rows;
    const auto group = [&](const std::string& name, const std::vector<Source>& sources,
                           std::size_t ref, double lo, double hi)
    {
        const Source& r = sources[ref];
        for (std::size_t k = 0; k < r.curves.size(); ++k)
        {
            for (std::size_t s = 0; s < sources.size(); ++s)
            {
                if (s == ref)
                {
                    continue;
                }
                rows.push_back({name, r.curveNames[k], sources[s].name, r.name,
                                difference(sources[s].curves[k], r.curves[k], lo, hi)});
            }
        }
    };
    if (!c.series.empty())
    {
        group("series", c.series, c.reference, c.tLo, c.tHi);
    }
    for (const auto& p : c.profiles)
    {
        group(p.name, p.sources, p.reference, -1e300, 1e300);
    }
    return rows;
}

void writeDifferences(const fs::path& file, const std::vector<TableRow>& rows)
{
    std::ostringstream os;
    os.precision(6);
    os << "# sphCompare: differences against the reference, at the reference's samples inside "
          "the common range\n"
          "# (the other series linearly interpolated there)\n";
    os << "# group\tprobe\tseries\treference\tsamples\trms\tmax\tat\n";
    for (const TableRow& r : rows)
    {
        os << r.group << '\t' << r.curve << '\t' << r.source << '\t' << r.reference << '\t'
           << r.d.samples << '\t' << r.d.rms << '\t' << r.d.max << '\t' << r.d.xMax << '\n';
    }
    fs::create_directories(file.parent_path());
    writeFileAtomically(file, os.str());
}

std::string plotScript(const Comparison& c, const fs::path& png)
{
    std::ostringstream py;
    py << "# Written by sphCompare: rerun with /usr/bin/python3 to redraw.\n"
          "import math\n"
          "import matplotlib\n"
          "matplotlib.use(\"Agg\")\n"
          "import matplotlib.pyplot as plt\n\n"
          "nan = float(\"nan\")  # missing values: gaps in the curves\n"
          "panels = []  # (title, xlabel, ylabel, [(label, x, y, style)])\n";
    const char* styles[] = {"\"-\"", "\"--\"", "\"o\"", "\"-.\"", "\":\""};
    const auto addPanels = [&](const std::vector<Source>& sources, std::size_t ref,
                               const std::string& group, const std::string& xlabel,
                               const std::string& ylabel, const std::vector<std::string>& names)
    {
        const std::size_t n = sources[ref].curves.size();
        for (std::size_t k = 0; k < n; ++k)
        {
            // Series: the probe names (default "probe <i>"); a profile: its name, with the
            // curve's when it has several.
            std::string title = k < names.size() ? names[k] : "probe " + sources[ref].curveNames[k];
            if (!group.empty())
            {
                title = n == 1 ? group : group + ": " + sources[ref].curveNames[k];
            }
            py << "panels.append((" << pyString(title) << ", " << pyString(xlabel) << ", "
               << pyString(ylabel) << ", [\n";
            for (std::size_t s = 0; s < sources.size(); ++s)
            {
                // Measured data (CSV) as markers, computed series as lines.
                const bool measured = sources[s].file.extension() == ".csv";
                py << "    (" << pyString(sources[s].label) << ", "
                   << pyList(sources[s].curves[k].x) << ", " << pyList(sources[s].curves[k].y)
                   << ", " << (measured ? styles[2] : styles[s % 2]) << "),\n";
            }
            py << "]))\n";
        }
    };
    if (!c.series.empty())
    {
        addPanels(c.series, c.reference, "", "time [s]", c.ylabel, c.probeNames);
    }
    for (const auto& p : c.profiles)
    {
        addPanels(p.sources, p.reference, p.name, p.xlabel, p.ylabel, {});
    }
    py << "\nn = len(panels)\n"
          "cols = min(n, 3)\n"
          "rows = int(math.ceil(n / cols))\n"
          "fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 3.8 * rows), squeeze=False)\n"
          "for i, (title, xl, yl, curves) in enumerate(panels):\n"
          "    ax = axes[i // cols][i % cols]\n"
          "    for label, x, y, style in curves:\n"
          "        if style == \"o\":\n"
          "            ax.plot(x, y, style, label=label, markersize=4, mfc=\"none\")\n"
          "        else:\n"
          "            ax.plot(x, y, style, label=label)\n"
          "    ax.set_title(title)\n"
          "    ax.set_xlabel(xl)\n"
          "    ax.set_ylabel(yl)\n"
          "    ax.grid(True, alpha=0.3)\n"
          "    ax.legend(fontsize=\"small\")\n"
          "for j in range(n, rows * cols):\n"
          "    axes[j // cols][j % cols].axis(\"off\")\n"
          "fig.tight_layout()\n"
          "fig.savefig("
       << pyString(png.string()) << ", dpi=100)\n";
    return py.str();
}

} // namespace scour::compare
