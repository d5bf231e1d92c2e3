#include "mesh/PolyMesh.H"

#include "dictionary/Dictionary.H"
#include "dictionary/DictionaryValues.H"
#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace scour
{

namespace fs = std::filesystem;

namespace
{

// Guards the divisions of the geometry by areas and volumes (OpenFOAM's VSMALL).
constexpr double vSmall = 1e-300;

// "nCells:2268" in the owner/neighbour note; -1 when absent.
FoamLabel nCellsFromNote(const std::string& note)
{
    const std::size_t at = note.find("nCells:");
    if (at == std::string::npos)
    {
        return -1;
    }
    FoamLabel value = -1;
    const char* begin = note.data() + at + 7;
    const auto result = std::from_chars(begin, note.data() + note.size(), value);
    return result.ec == std::errc() ? value : -1;
}

// inGroups as a word list: "1(wall)", "(wall patch)", "0()", or with the "List<word>" prefix
// that OpenFOAM.org versions write (`inGroups List<word> 1(wall);`).
std::vector<std::string> readGroups(const Dictionary& patch)
{
    const Entry* entry = patch.findEntry("inGroups", false);
    if (!entry || entry->isDict())
    {
        return patch.getOrDefault<std::vector<std::string>>("inGroups", {});
    }
    std::vector<Token> tokens = entry->tokens();
    if (!tokens.empty() && tokens.front().isWord() && tokens.front().text() == "List<word>")
    {
        tokens.erase(tokens.begin());
    }
    // TokenCursor keeps references to its strings: they must outlive it.
    const std::string keyword = "inGroups";
    TokenCursor in(tokens, keyword, patch.name(), entry->pos());
    std::vector<std::string> groups;
    DictionaryValue<std::vector<std::string>>::read(in, groups);
    in.checkEnd();
    return groups;
}

// The patches of a polyBoundaryMesh, with the line of each patch name (for messages).  The file
// is a list `N ( name { ... } ... )` of patch dictionaries: the list's contents are parsed by
// the Dictionary reader as a dictionary of patches (in order), with everything outside the
// list blanked out so that its lines are those of the file.
std::vector<PolyPatch> readBoundary(FoamListReader& reader, std::vector<int>& lines)
{
    FoamLabel count = -1;
    if (reader.peek() != '(')
    {
        count = reader.readLabel();
        if (count < 0)
        {
            reader.fail("negative number of patches " + std::to_string(count));
        }
    }
    if (reader.peek() != '(')
    {
        reader.fail("expected '(' to open the boundary list");
    }
    const std::size_t open = reader.position(); // at the '('
    reader.skipBlock('(');
    const std::size_t close = reader.position() - 1;
    if (!reader.atEnd())
    {
        reader.fail("unexpected text after the boundary list");
    }
    std::string text = reader.bytes();
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        if ((i <= open || i >= close) && text[i] != '\n')
        {
            text[i] = ' ';
        }
    }
    const Dictionary patchDicts = Dictionary::parse(text, reader.fileName());
    std::vector<PolyPatch> patches;
    for (std::size_t i = 0; i < patchDicts.size(); ++i)
    {
        const Entry& entry = patchDicts.entry(i);
        if (!entry.isDict())
        {
            throw FatalIOError("expected a patch dictionary \"" + entry.keyword() + " { ... }\"",
                               reader.fileName(), entry.line(), entry.keyword());
        }
        const Dictionary& d = entry.dict();
        PolyPatch patch;
        patch.name = entry.keyword();
        patch.type = d.get<std::string>("type");
        patch.physicalType = d.getOrDefault<std::string>("physicalType", "");
        patch.inGroups = readGroups(d);
        patch.nFaces = d.getCheck<FoamLabel>("nFaces", nonNegative(), ">= 0");
        patch.startFace = d.getCheck<FoamLabel>("startFace", nonNegative(), ">= 0");
        patches.push_back(patch);
        lines.push_back(entry.line());
    }
    if (count >= 0 && static_cast<std::size_t>(count) != patches.size())
    {
        throw FatalIOError("the boundary list gives " + std::to_string(count) +
                               " patches but has " + std::to_string(patches.size()),
                           reader.fileName(), reader.lineOf(open));
    }
    return patches;
}

PolyMesh::Point toPoint(const FoamVector& v)
{
    return {v[0], v[1], v[2]};
}

} // namespace

std::vector<PolyPatch> readPolyBoundary(FoamListReader& reader)
{
    std::vector<int> lines;
    return readBoundary(reader, lines);
}

std::vector<PolyPatch> readPolyBoundary(const fs::path& file)
{
    FoamListReader reader(file);
    return readPolyBoundary(reader);
}

fs::path PolyMesh::polyMeshDir(const fs::path& caseDir, const std::string& timeName)
{
    const fs::path timeDir = caseDir / timeName / "polyMesh";
    if (timeName != "constant" && fileOrGzExists(timeDir / "faces"))
    {
        return timeDir;
    }
    return caseDir / "constant" / "polyMesh";
}

PolyMesh::PolyMesh(const fs::path& polyMeshDir)
    : PolyMesh(polyMeshDir.string(),
               [&](const std::string& file) { return FoamListReader(polyMeshDir / file); })
{
}

PolyMesh::PolyMesh(const std::string& name,
                   const std::function<FoamListReader(const std::string&)>& open)
    : name_(name)
{
    {
        FoamListReader reader = open("points");
        const std::vector<FoamVector> points = reader.readVectorList();
        if (points.size() > static_cast<std::size_t>(INT32_MAX))
        {
            reader.fail("more points than 32-bit labels can address");
        }
        points_.resize(points.size());
        std::transform(points.begin(), points.end(), points_.begin(), toPoint);
        for (const Point& p : points_)
        {
            if (!p.allFinite())
            {
                reader.fail("a point coordinate is not finite");
            }
        }
    }
    {
        FoamListReader reader = open("faces");
        faces_ = reader.readFaceList(nPoints() - 1);
        for (std::size_t f = 0; f < faces_.size(); ++f)
        {
            if (faces_.offsets[f + 1] - faces_.offsets[f] < 3)
            {
                reader.fail("face " + std::to_string(f) + " has " +
                            std::to_string(faces_.offsets[f + 1] - faces_.offsets[f]) +
                            " points (a face needs at least 3)");
            }
        }
    }
    FoamLabel noteCells = -1;
    std::string ownerFile;
    {
        FoamListReader reader = open("owner");
        ownerFile = reader.fileName();
        noteCells = nCellsFromNote(reader.header().note);
        owner_ = reader.readLabelList(0, noteCells > 0 ? noteCells - 1 : INT32_MAX);
        if (owner_.size() != faces_.size())
        {
            reader.fail("owner has " + std::to_string(owner_.size()) + " entries but there are " +
                        std::to_string(faces_.size()) + " faces");
        }
    }
    {
        FoamListReader reader = open("neighbour");
        neighbour_ = reader.readLabelList(-1, noteCells > 0 ? noteCells - 1 : INT32_MAX);
        if (neighbour_.size() > faces_.size())
        {
            reader.fail("neighbour has " + std::to_string(neighbour_.size()) +
                        " entries, more than the " + std::to_string(faces_.size()) + " faces");
        }
        // Older meshes (e.g. the tutorials tank3D, sphereTransport) list a neighbour for every
        // face, -1 for the boundary faces; OpenFOAM takes the faces before the first -1 as the
        // internal ones, as here.
        const auto firstBoundary = std::find(neighbour_.begin(), neighbour_.end(), -1);
        if (std::find_if(firstBoundary, neighbour_.end(), [](FoamLabel c) { return c != -1; }) !=
            neighbour_.end())
        {
            reader.fail("neighbour has a cell after a -1 (boundary) entry: the internal faces "
                        "must come first");
        }
        neighbour_.erase(firstBoundary, neighbour_.end());
        for (std::size_t f = 0; f < neighbour_.size(); ++f)
        {
            if (neighbour_[f] == owner_[f])
            {
                reader.fail("internal face " + std::to_string(f) + " has cell " +
                            std::to_string(owner_[f]) + " as both owner and neighbour");
            }
        }
    }
    std::vector<int> patchLines;
    FoamListReader boundaryReader = open("boundary");
    patches_ = readBoundary(boundaryReader, patchLines);
    // The patches must cover the boundary faces [nInternalFaces, nFaces) in order.
    FoamLabel next = nInternalFaces();
    for (std::size_t i = 0; i < patches_.size(); ++i)
    {
        const PolyPatch& p = patches_[i];
        if (p.startFace != next)
        {
            throw FatalIOError("patch " + p.name + " starts at face " +
                                   std::to_string(p.startFace) + " but should start at " +
                                   std::to_string(next) +
                                   " (patches are contiguous after the internal faces)",
                               boundaryReader.fileName(), patchLines[i], "startFace");
        }
        if (p.nFaces > nFaces() - next)
        {
            throw FatalIOError("patch " + p.name + " (" + std::to_string(p.nFaces) +
                                   " faces from " + std::to_string(p.startFace) +
                                   ") runs past the last face " + std::to_string(nFaces() - 1),
                               boundaryReader.fileName(), patchLines[i], "nFaces");
        }
        next += p.nFaces;
    }
    if (next != nFaces())
    {
        throw FatalIOError("the patches cover faces " + std::to_string(nInternalFaces()) + " to " +
                               std::to_string(next - 1) + " but the mesh has " +
                               std::to_string(nFaces()) + " faces",
                           boundaryReader.fileName(), 0);
    }
    validate(ownerFile, noteCells);
    computeGeometry();
}

PolyMesh::PolyMesh(std::vector<Point> points, CompactFaceList faces, std::vector<FoamLabel> owner,
                   std::vector<FoamLabel> neighbour, std::vector<PolyPatch> patches,
                   const std::string& name)
    : name_(name), points_(std::move(points)), faces_(std::move(faces)), owner_(std::move(owner)),
      neighbour_(std::move(neighbour)), patches_(std::move(patches))
{
    const auto failMesh = [&](const std::string& message)
    { throw FatalIOError(message, name_, 0); };
    if (faces_.offsets.empty() || faces_.offsets.front() != 0 ||
        static_cast<std::size_t>(faces_.offsets.back()) != faces_.labels.size())
    {
        failMesh("inconsistent face offsets");
    }
    for (std::size_t f = 0; f < faces_.size(); ++f)
    {
        if (faces_.offsets[f + 1] - faces_.offsets[f] < 3)
        {
            failMesh("face " + std::to_string(f) + " has fewer than 3 points");
        }
    }
    for (FoamLabel l : faces_.labels)
    {
        if (l < 0 || l >= nPoints())
        {
            failMesh("point label " + std::to_string(l) + " out of range");
        }
    }
    if (owner_.size() != faces_.size() || neighbour_.size() > faces_.size())
    {
        failMesh("owner/neighbour sizes do not match the faces");
    }
    FoamLabel next = nInternalFaces();
    for (const PolyPatch& p : patches_)
    {
        if (p.startFace != next || p.nFaces < 0 || p.nFaces > nFaces() - next)
        {
            failMesh("patch " + p.name + " is not contiguous with the previous faces");
        }
        next += p.nFaces;
    }
    if (next != nFaces())
    {
        failMesh("the patches do not cover the boundary faces");
    }
    validate(name_, -1);
    computeGeometry();
}

int PolyMesh::findPatch(const std::string& patchName) const
{
    for (std::size_t i = 0; i < patches_.size(); ++i)
    {
        if (patches_[i].name == patchName)
        {
            return static_cast<int>(i);
        }
    }
    return -1;
}

void PolyMesh::validate(const std::string& ownerFile, FoamLabel nCellsFromNote)
{
    FoamLabel maxCell = -1;
    for (FoamLabel c : owner_)
    {
        if (c < 0)
        {
            throw FatalIOError("negative owner cell " + std::to_string(c), ownerFile, 0);
        }
        maxCell = std::max(maxCell, c);
    }
    for (FoamLabel c : neighbour_)
    {
        if (c < 0)
        {
            throw FatalIOError("negative neighbour cell " + std::to_string(c), ownerFile, 0);
        }
        maxCell = std::max(maxCell, c);
    }
    if (nCellsFromNote > maxCell + 1)
    {
        // Checked before allocating per cell: a corrupt note must not ask for gigabytes.
        throw FatalIOError("the note gives nCells " + std::to_string(nCellsFromNote) +
                               " but owner and neighbour address " + std::to_string(maxCell + 1) +
                               " cells",
                           ownerFile, 0, "note");
    }
    // Every cell is closed by at least 4 faces and a face closes at most 2 cells: a larger cell
    // label is corrupt (checked before allocating per cell).
    const std::size_t maxCells = (owner_.size() + neighbour_.size()) / 4;
    if (static_cast<std::size_t>(maxCell) + 1 > maxCells)
    {
        throw FatalIOError("owner and neighbour address cell " + std::to_string(maxCell) +
                               " but their " + std::to_string(owner_.size() + neighbour_.size()) +
                               " entries can close at most " + std::to_string(maxCells) +
                               " cells of 4 or more faces",
                           ownerFile, 0);
    }
    nCells_ = maxCell + 1;

    // Cell-to-face addressing; every cell must be closed by at least 4 faces (a tetrahedron).
    cellFaceOffsets_.assign(static_cast<std::size_t>(nCells_) + 1, 0);
    for (FoamLabel c : owner_)
    {
        ++cellFaceOffsets_[c + 1];
    }
    for (FoamLabel c : neighbour_)
    {
        ++cellFaceOffsets_[c + 1];
    }
    for (FoamLabel c = 0; c < nCells_; ++c)
    {
        if (cellFaceOffsets_[c + 1] < 4)
        {
            throw FatalIOError("cell " + std::to_string(c) + " has " +
                                   std::to_string(cellFaceOffsets_[c + 1]) +
                                   " faces (a cell needs at least 4): inconsistent owner and "
                                   "neighbour",
                               ownerFile, 0);
        }
        cellFaceOffsets_[c + 1] += cellFaceOffsets_[c];
    }
    cellFaces_.resize(static_cast<std::size_t>(cellFaceOffsets_.back()));
    std::vector<FoamLabel> fill(cellFaceOffsets_.begin(), cellFaceOffsets_.end() - 1);
    for (FoamLabel f = 0; f < nFaces(); ++f)
    {
        cellFaces_[fill[owner_[f]]++] = f;
        if (f < nInternalFaces())
        {
            cellFaces_[fill[neighbour_[f]]++] = f;
        }
    }
}

void PolyMesh::computeGeometry()
{
    const FoamLabel nF = nFaces();
    faceCentres_.resize(nF);
    faceAreas_.resize(nF);
    for (FoamLabel f = 0; f < nF; ++f)
    {
        const FoamLabel* fp = facePoints(f);
        const FoamLabel n = faceSize(f);
        if (n == 3)
        {
            const Point& a = points_[fp[0]];
            const Point& b = points_[fp[1]];
            const Point& c = points_[fp[2]];
            faceCentres_[f] = (a + b + c) / 3.0;
            faceAreas_[f] = 0.5 * (b - a).cross(c - a);
            continue;
        }
        Point estimate = Point::Zero();
        for (FoamLabel i = 0; i < n; ++i)
        {
            estimate += points_[fp[i]];
        }
        estimate /= static_cast<double>(n);
        Point sumN = Point::Zero();
        Point sumAc = Point::Zero();
        double sumA = 0;
        for (FoamLabel i = 0; i < n; ++i)
        {
            const Point& p = points_[fp[i]];
            const Point& q = points_[fp[(i + 1) % n]];
            const Point normal = (q - p).cross(estimate - p);
            const double a = normal.norm();
            sumN += normal;
            sumA += a;
            sumAc += a * (p + q + estimate);
        }
        faceCentres_[f] = sumA < vSmall ? estimate : Point(sumAc / (3.0 * sumA));
        faceAreas_[f] = 0.5 * sumN;
    }

    const FoamLabel nC = nCells_;
    std::vector<Point> estimate(nC, Point::Zero());
    for (FoamLabel c = 0; c < nC; ++c)
    {
        for (FoamLabel i = cellFaceOffsets_[c]; i < cellFaceOffsets_[c + 1]; ++i)
        {
            estimate[c] += faceCentres_[cellFaces_[i]];
        }
        estimate[c] /= static_cast<double>(cellFaceOffsets_[c + 1] - cellFaceOffsets_[c]);
    }
    cellCentres_.assign(nC, Point::Zero());
    cellVolumes_.assign(nC, 0.0);
    const auto addPyramid = [&](FoamLabel c, FoamLabel f, double sign)
    {
        // Three times the pyramid volume (face f, apex at the estimate); clamped as OpenFOAM
        // does so a folded face never gives a negative weight.
        const double pyr3Vol =
            std::max(sign * faceAreas_[f].dot(faceCentres_[f] - estimate[c]), vSmall);
        cellCentres_[c] += pyr3Vol * (0.75 * faceCentres_[f] + 0.25 * estimate[c]);
        cellVolumes_[c] += pyr3Vol;
    };
    for (FoamLabel f = 0; f < nF; ++f)
    {
        addPyramid(owner_[f], f, 1.0);
        if (f < nInternalFaces())
        {
            addPyramid(neighbour_[f], f, -1.0);
        }
    }
    for (FoamLabel c = 0; c < nC; ++c)
    {
        cellCentres_[c] = std::abs(cellVolumes_[c]) > vSmall
                              ? Point(cellCentres_[c] / cellVolumes_[c])
                              : estimate[c];
        cellVolumes_[c] /= 3.0;
    }

    if (points_.empty())
    {
        bounds_ = BoundBox{};
        return;
    }
    bounds_.min = points_.front();
    bounds_.max = points_.front();
    for (const Point& p : points_)
    {
        bounds_.min = bounds_.min.cwiseMin(p);
        bounds_.max = bounds_.max.cwiseMax(p);
    }
}

} // namespace scour
