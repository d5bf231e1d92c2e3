#include "PostProcessingFiles.H"

#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace scour::functionObjects
{

namespace fs = std::filesystem;

namespace
{

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string general(double v, int precision)
{
    std::ostringstream os;
    os.precision(precision);
    os << v;
    return os.str();
}

std::string vectorText(const Point& p, int precision)
{
    return "(" + general(p[0], precision) + " " + general(p[1], precision) + " " +
           general(p[2], precision) + ")";
}

std::string left(const std::string& s, int width)
{
    std::string out = s;
    if (int(out.size()) < width)
    {
        out.append(std::size_t(width) - out.size(), ' ');
    }
    return out;
}

std::string right(const std::string& s, int width)
{
    if (int(s.size()) >= width)
    {
        return s;
    }
    return std::string(std::size_t(width) - s.size(), ' ') + s;
}

std::ofstream openTruncated(const fs::path& file)
{
    fs::create_directories(file.parent_path());
    std::ofstream os(file, std::ios::trunc);
    if (!os)
    {
        throw FatalError("cannot write \"" + file.string() + "\"");
    }
    return os;
}

// The lines of a file (".gz" fallback), without line ends.
std::vector<std::string> readLines(const fs::path& file)
{
    const FileContents c = readFileContents(file);
    std::vector<std::string> lines;
    std::istringstream in(c.bytes);
    std::string line;
    while (std::getline(in, line))
    {
        if (!line.empty() && line.back() == '\r')
        {
            line.pop_back();
        }
        lines.push_back(line);
    }
    return lines;
}

bool blank(const std::string& s)
{
    return s.find_first_not_of(" \t") == std::string::npos;
}

bool comment(const std::string& s)
{
    const std::size_t i = s.find_first_not_of(" \t");
    return i != std::string::npos && s[i] == '#';
}

std::optional<double> parseNumber(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
    {
        s.remove_suffix(1);
    }
    if (!s.empty() && s.front() == '+')
    {
        s.remove_prefix(1);
    }
    if (s.empty())
    {
        return std::nullopt;
    }
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec == std::errc::result_out_of_range)
    {
        // from_chars refuses values beyond double's range; OpenFOAM's -1e+300 is within it, but
        // a denormal like 1e-320 is reported out of range: read it as zero.
        return 0.0;
    }
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    {
        return std::nullopt;
    }
    return v;
}

// The numbers of a data row, where "(x y z)" groups count as one entry of three numbers.
struct RowEntry
{
    std::vector<double> numbers; // 1 for a scalar, 3 for a vector
};

std::vector<RowEntry> parseRow(const std::string& line, const fs::path& file, int lineNo)
{
    std::vector<RowEntry> entries;
    std::size_t i = 0;
    const auto isSpace = [](char c) { return c == ' ' || c == '\t'; };
    while (i < line.size())
    {
        while (i < line.size() && isSpace(line[i]))
        {
            ++i;
        }
        if (i >= line.size())
        {
            break;
        }
        if (line[i] == '(')
        {
            const std::size_t close = line.find(')', i);
            if (close == std::string::npos)
            {
                throw FatalIOError("unterminated vector \"(\"", file.string(), lineNo);
            }
            RowEntry e;
            std::istringstream vs(line.substr(i + 1, close - i - 1));
            std::string tok;
            while (vs >> tok)
            {
                const auto v = parseNumber(tok);
                if (!v)
                {
                    throw FatalIOError("expected a number in a vector, found \"" + tok + "\"",
                                       file.string(), lineNo);
                }
                e.numbers.push_back(*v);
            }
            if (e.numbers.size() != 3)
            {
                throw FatalIOError("a vector must have 3 components, found " +
                                       std::to_string(e.numbers.size()),
                                   file.string(), lineNo);
            }
            entries.push_back(std::move(e));
            i = close + 1;
            continue;
        }
        std::size_t j = i;
        while (j < line.size() && !isSpace(line[j]))
        {
            ++j;
        }
        const std::string tok = line.substr(i, j - i);
        const auto v = parseNumber(tok);
        if (!v)
        {
            throw FatalIOError("expected a number, found \"" + tok + "\"", file.string(), lineNo);
        }
        entries.push_back({{*v}});
        i = j;
    }
    return entries;
}

double missingToNaN(double v)
{
    return v <= 0.5 * probeMissingValue ? nan : v;
}

// "(x y z)" after "prefix" in a header line; nullopt when absent or malformed.
std::optional<Point> headerVector(const std::string& line, std::size_t from)
{
    const std::size_t open = line.find('(', from);
    const std::size_t close = line.find(')', open == std::string::npos ? from : open);
    if (open == std::string::npos || close == std::string::npos)
    {
        return std::nullopt;
    }
    std::istringstream vs(line.substr(open + 1, close - open - 1));
    Point p{};
    for (double& c : p)
    {
        std::string tok;
        if (!(vs >> tok))
        {
            return std::nullopt;
        }
        const auto v = parseNumber(tok);
        if (!v)
        {
            return std::nullopt;
        }
        c = *v;
    }
    return p;
}

} // namespace

// ---- probes ---------------------------------------------------------------------------------

ProbesFileWriter::ProbesFileWriter(const fs::path& file, const std::vector<Point>& locations,
                                   const std::vector<bool>& found, int precision)
    : os_(openTruncated(file)), file_(file), precision_(precision), width_(precision + 7)
{
    for (std::size_t i = 0; i < locations.size(); ++i)
    {
        os_ << "# Probe " << i << ' ' << vectorText(locations[i], precision_);
        if (i < found.size() && !found[i])
        {
            os_ << "  # Not Found";
        }
        os_ << '\n';
    }
    os_ << '#' << right("Probe", width_ - 1);
    for (std::size_t i = 0; i < locations.size(); ++i)
    {
        os_ << ' ' << right(std::to_string(i), width_);
    }
    os_ << "\n#" << right("Time", width_ - 1) << '\n';
    os_.flush();
}

void ProbesFileWriter::writeScalars(double time, const std::vector<double>& values)
{
    os_ << right(general(time, precision_), width_);
    for (double v : values)
    {
        os_ << ' ' << right(general(v, precision_), width_);
    }
    os_ << '\n';
    os_.flush();
    if (!os_)
    {
        throw FatalError("cannot write \"" + file_.string() + "\"");
    }
}

void ProbesFileWriter::writeVectors(double time, const std::vector<Point>& values)
{
    os_ << right(general(time, precision_), width_);
    for (const Point& v : values)
    {
        os_ << ' ' << right(vectorText(v, precision_), width_);
    }
    os_ << '\n';
    os_.flush();
    if (!os_)
    {
        throw FatalError("cannot write \"" + file_.string() + "\"");
    }
}

// ---- interfaceHeight ------------------------------------------------------------------------

InterfaceHeight makeInterfaceHeight(double hB, double hLB, const Point& location, const Point& gHat)
{
    InterfaceHeight h;
    h.hB = hB;
    h.hL = hB - hLB;
    for (int k = 0; k < 3; ++k)
    {
        h.position[std::size_t(k)] = location[std::size_t(k)] - gHat[std::size_t(k)] * h.hL;
    }
    return h;
}

InterfaceHeightWriter::InterfaceHeightWriter(const fs::path& dir,
                                             const std::vector<Point>& locations, int precision)
    : height_(openTruncated(dir / "height.dat")), position_(openTruncated(dir / "position.dat")),
      dir_(dir), precision_(precision)
{
    // writeFile: charWidth = precision + 8; "# " + property in charWidth - 2; valueWidth(1)
    // = charWidth + 1 for the values.
    const int property = precision + 6;
    const int w = precision + 9;
    for (std::ofstream* os : {&height_, &position_})
    {
        for (std::size_t i = 0; i < locations.size(); ++i)
        {
            *os << "# " << left("Location " + std::to_string(i), property) << ": "
                << vectorText(locations[i], precision) << '\n';
        }
    }
    height_ << "# " << left("hB", property) << ": Interface height above the boundary\n";
    height_ << "# " << left("hL", property) << ": Interface height above the location\n";
    position_ << "# " << left("p", property) << ": Interface position\n";
    height_ << "# " << left("Location", property);
    position_ << "# " << left("Location", property);
    for (std::size_t i = 0; i < locations.size(); ++i)
    {
        height_ << left(std::to_string(i), w) << left(" ", w);
        position_ << left(std::to_string(i), w) << left(" ", w) << left(" ", w) << "  ";
    }
    height_ << "\n# " << left("Time", property);
    position_ << "\n# " << left("Time", property);
    for (std::size_t i = 0; i < locations.size(); ++i)
    {
        height_ << left("hB", w) << left("hL", w);
        position_ << left("p", w) << left(" ", w) << left(" ", w) << "  ";
    }
    height_ << '\n';
    position_ << '\n';
    height_.flush();
    position_.flush();
}

void InterfaceHeightWriter::write(const std::string& timeName,
                                  const std::vector<InterfaceHeight>& heights)
{
    const int w = precision_ + 9;
    height_ << timeName << '\t';
    position_ << timeName << '\t';
    for (const InterfaceHeight& h : heights)
    {
        height_ << left(general(h.hB, precision_), w) << left(general(h.hL, precision_), w);
        position_ << '(' << left(general(h.position[0], precision_), w)
                  << left(general(h.position[1], precision_), w)
                  << left(general(h.position[2], precision_), w - 1) << ") ";
    }
    height_ << '\n';
    position_ << '\n';
    height_.flush();
    position_.flush();
    if (!height_ || !position_)
    {
        throw FatalError("cannot write \"" + (dir_ / "height.dat").string() + "\"");
    }
}

// ---- readers --------------------------------------------------------------------------------

TimeSeries readProbesFile(const fs::path& file, int component)
{
    const std::vector<std::string> lines = readLines(file);
    TimeSeries s;
    for (std::size_t n = 0; n < lines.size(); ++n)
    {
        const std::string& line = lines[n];
        const int lineNo = int(n + 1);
        if (blank(line))
        {
            continue;
        }
        if (comment(line))
        {
            const std::size_t at = line.find("# Probe ");
            if (at != std::string::npos && s.times.empty())
            {
                if (const auto p = headerVector(line, at + 8))
                {
                    s.locations.push_back(*p);
                }
            }
            continue;
        }
        const std::vector<RowEntry> row = parseRow(line, file, lineNo);
        if (row.empty() || row[0].numbers.size() != 1)
        {
            throw FatalIOError("a probes row must start with the time", file.string(), lineNo);
        }
        const std::size_t nProbes = row.size() - 1;
        if (s.columns.empty())
        {
            if (!s.locations.empty() && s.locations.size() != nProbes)
            {
                throw FatalIOError("the header lists " + std::to_string(s.locations.size()) +
                                       " probes, the row " + std::to_string(nProbes),
                                   file.string(), lineNo);
            }
            for (std::size_t i = 0; i < nProbes; ++i)
            {
                s.columns.push_back(std::to_string(i));
            }
            s.values.assign(nProbes, {});
        }
        else if (nProbes != s.columns.size())
        {
            throw FatalIOError("expected " + std::to_string(s.columns.size()) +
                                   " probe values, found " + std::to_string(nProbes),
                               file.string(), lineNo);
        }
        s.times.push_back(row[0].numbers[0]);
        for (std::size_t i = 0; i < nProbes; ++i)
        {
            const std::vector<double>& v = row[i + 1].numbers;
            double value = 0;
            if (v.size() == 1)
            {
                value = missingToNaN(v[0]);
            }
            else if (component >= 0 && component < 3)
            {
                value = missingToNaN(v[std::size_t(component)]);
            }
            else
            {
                value = std::isnan(missingToNaN(v[0]))
                            ? nan
                            : std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            }
            s.values[i].push_back(value);
        }
    }
    if (s.times.empty())
    {
        throw FatalIOError("no data rows in the probes file", file.string(), int(lines.size()));
    }
    return s;
}

TimeSeries readInterfaceHeightFile(const fs::path& file)
{
    const std::vector<std::string> lines = readLines(file);
    TimeSeries s;
    for (std::size_t n = 0; n < lines.size(); ++n)
    {
        const std::string& line = lines[n];
        const int lineNo = int(n + 1);
        if (blank(line))
        {
            continue;
        }
        if (comment(line))
        {
            const std::size_t at = line.find("# Location ");
            if (at != std::string::npos && line.find(':') != std::string::npos && s.times.empty())
            {
                const auto p = headerVector(line, line.find(':'));
                if (!p)
                {
                    throw FatalIOError("malformed location header \"" + line + "\"", file.string(),
                                       lineNo);
                }
                s.locations.push_back(*p);
            }
            continue;
        }
        if (s.locations.empty())
        {
            throw FatalIOError("no \"# Location N : (x y z)\" header before the data "
                               "(not an interfaceHeight height.dat file)",
                               file.string(), lineNo);
        }
        if (s.columns.empty())
        {
            for (std::size_t i = 0; i < s.locations.size(); ++i)
            {
                s.columns.push_back("hB " + std::to_string(i));
                s.columns.push_back("hL " + std::to_string(i));
            }
            s.values.assign(s.columns.size(), {});
        }
        const std::vector<RowEntry> row = parseRow(line, file, lineNo);
        if (row.size() != s.columns.size() + 1)
        {
            throw FatalIOError("expected the time and " + std::to_string(s.columns.size()) +
                                   " heights, found " + std::to_string(row.size()) + " values",
                               file.string(), lineNo);
        }
        s.times.push_back(row[0].numbers[0]);
        for (std::size_t c = 0; c < s.columns.size(); ++c)
        {
            if (row[c + 1].numbers.size() != 1)
            {
                throw FatalIOError("a height must be a number", file.string(), lineNo);
            }
            s.values[c].push_back(row[c + 1].numbers[0]);
        }
    }
    if (s.times.empty())
    {
        throw FatalIOError("no data rows in the height file", file.string(), int(lines.size()));
    }
    return s;
}

TimeSeries readTimeTable(const fs::path& file)
{
    const std::vector<std::string> lines = readLines(file);
    TimeSeries s;
    std::string lastComment;
    for (std::size_t n = 0; n < lines.size(); ++n)
    {
        const std::string& line = lines[n];
        const int lineNo = int(n + 1);
        if (blank(line))
        {
            continue;
        }
        if (comment(line))
        {
            if (s.times.empty())
            {
                lastComment = line.substr(line.find('#') + 1);
            }
            continue;
        }
        const std::vector<RowEntry> row = parseRow(line, file, lineNo);
        if (s.columns.empty())
        {
            // Names from the header: TAB separated when it has TABs, else blank separated.
            std::vector<std::string> names;
            const char sep = lastComment.find('\t') != std::string::npos ? '\t' : ' ';
            std::istringstream hs(lastComment);
            std::string name;
            while (std::getline(hs, name, sep))
            {
                const std::size_t b = name.find_first_not_of(" \t");
                if (b == std::string::npos)
                {
                    continue;
                }
                names.push_back(name.substr(b, name.find_last_not_of(" \t") - b + 1));
            }
            for (std::size_t c = 1; c < row.size(); ++c)
            {
                s.columns.push_back(names.size() == row.size() ? names[c] : std::to_string(c));
            }
            s.values.assign(s.columns.size(), {});
        }
        if (row.size() != s.columns.size() + 1)
        {
            throw FatalIOError("expected " + std::to_string(s.columns.size() + 1) +
                                   " columns, found " + std::to_string(row.size()),
                               file.string(), lineNo);
        }
        s.times.push_back(row[0].numbers[0]);
        for (std::size_t c = 0; c < s.columns.size(); ++c)
        {
            const std::vector<double>& v = row[c + 1].numbers;
            s.values[c].push_back(
                v.size() == 1 ? v[0] : std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
        }
    }
    if (s.times.empty())
    {
        throw FatalIOError("no data rows", file.string(), int(lines.size()));
    }
    return s;
}

std::vector<std::vector<double>> readRawSetFile(const fs::path& file)
{
    const std::vector<std::string> lines = readLines(file);
    std::vector<std::vector<double>> rows;
    for (std::size_t n = 0; n < lines.size(); ++n)
    {
        if (blank(lines[n]) || comment(lines[n]))
        {
            continue;
        }
        std::vector<double> row;
        for (const RowEntry& e : parseRow(lines[n], file, int(n + 1)))
        {
            row.insert(row.end(), e.numbers.begin(), e.numbers.end());
        }
        if (!rows.empty() && row.size() != rows.front().size())
        {
            throw FatalIOError("expected " + std::to_string(rows.front().size()) +
                                   " columns, found " + std::to_string(row.size()),
                               file.string(), int(n + 1));
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

CsvTable readCsvFile(const fs::path& file)
{
    const std::vector<std::string> lines = readLines(file);
    CsvTable t;
    std::size_t nColumns = 0;
    for (std::size_t n = 0; n < lines.size(); ++n)
    {
        const std::string& line = lines[n];
        const int lineNo = int(n + 1);
        if (blank(line) || comment(line))
        {
            continue;
        }
        const char sep = line.find(',') != std::string::npos   ? ','
                         : line.find(';') != std::string::npos ? ';'
                                                               : '\t';
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream ls(line);
        while (std::getline(ls, cell, sep))
        {
            cells.push_back(cell);
        }
        if (!line.empty() && line.back() == sep)
        {
            cells.emplace_back();
        }
        std::vector<double> row;
        bool allNumbers = true;
        for (const std::string& c : cells)
        {
            if (blank(c))
            {
                row.push_back(nan);
                continue;
            }
            const auto v = parseNumber(c);
            if (!v)
            {
                allNumbers = false;
                break;
            }
            row.push_back(*v);
        }
        if (!allNumbers)
        {
            if (t.header.empty() && t.rows.empty())
            {
                for (const std::string& c : cells)
                {
                    const std::size_t b = c.find_first_not_of(" \t\"");
                    const std::size_t e = c.find_last_not_of(" \t\"");
                    t.header.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
                }
                nColumns = t.header.size();
                continue;
            }
            throw FatalIOError("not a number in CSV row: \"" + line + "\"", file.string(), lineNo);
        }
        if (nColumns == 0)
        {
            nColumns = row.size();
        }
        if (row.size() != nColumns)
        {
            throw FatalIOError("expected " + std::to_string(nColumns) + " CSV columns, found " +
                                   std::to_string(row.size()),
                               file.string(), lineNo);
        }
        t.rows.push_back(std::move(row));
    }
    if (t.rows.empty())
    {
        throw FatalIOError("no data rows in the CSV file", file.string(), int(lines.size()));
    }
    return t;
}

} // namespace scour::functionObjects
