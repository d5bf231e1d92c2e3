#include "output/LagrangianCloud.H"

#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "output/FoamListWriter.H"

#include <cstring>

namespace scour
{

int LagrangianCloud::nComponents(FieldKind kind)
{
    switch (kind)
    {
    case FieldKind::label:
    case FieldKind::scalar:
    case FieldKind::sphericalTensor:
        return 1;
    case FieldKind::vector:
        return 3;
    case FieldKind::symmTensor:
        return 6;
    case FieldKind::tensor:
        return 9;
    }
    return 1;
}

const char* LagrangianCloud::className(FieldKind kind)
{
    switch (kind)
    {
    case FieldKind::label:
        return "labelField";
    case FieldKind::scalar:
        return "scalarField";
    case FieldKind::vector:
        return "vectorField";
    case FieldKind::sphericalTensor:
        return "sphericalTensorField";
    case FieldKind::symmTensor:
        return "symmTensorField";
    case FieldKind::tensor:
        return "tensorField";
    }
    return "scalarField";
}

LagrangianCloud::LagrangianCloud(std::string name, std::vector<std::array<double, 3>> positions,
                                 std::vector<std::int32_t> cells)
    : name_(std::move(name)), positions_(std::move(positions)), cells_(std::move(cells))
{
    if (!isValidFoamWord(name_))
    {
        throw FatalError("invalid cloud name \"" + name_ + "\"");
    }
    if (positions_.size() != cells_.size())
    {
        throw FatalError("cloud " + name_ + ": " + std::to_string(positions_.size()) +
                         " positions but " + std::to_string(cells_.size()) + " owner cells");
    }
    if (positions_.size() > static_cast<std::size_t>(INT32_MAX))
    {
        throw FatalError("cloud " + name_ + ": " + std::to_string(positions_.size()) +
                         " particles exceed OpenFOAM's 32-bit labels");
    }
    checkFinite(positions_.empty() ? nullptr : positions_[0].data(), positions_.size(), 3,
                "cloud " + name_ + " positions");
    for (std::size_t i = 0; i < cells_.size(); ++i)
    {
        if (cells_[i] < -1)
        {
            throw FatalError("cloud " + name_ + ": particle " + std::to_string(i) +
                             " has owner cell " + std::to_string(cells_[i]) +
                             " (a cell label or -1 expected)");
        }
    }
}

void LagrangianCloud::checkNewField(const std::string& fieldName, std::size_t length) const
{
    if (!isValidFoamWord(fieldName) || fieldName == "positions" || fieldName == "coordinates")
    {
        throw FatalError("cloud " + name_ + ": invalid field name \"" + fieldName + "\"");
    }
    for (const Field& f : fields_)
    {
        if (f.name == fieldName)
        {
            throw FatalError("cloud " + name_ + ": field " + fieldName + " is already defined");
        }
    }
    if (length != size())
    {
        throw FatalError("cloud " + name_ + ": field " + fieldName + " has " +
                         std::to_string(length) + " values for " + std::to_string(size()) +
                         " particles");
    }
}

void LagrangianCloud::addLabelField(const std::string& fieldName, std::vector<std::int32_t> values)
{
    checkNewField(fieldName, values.size());
    fields_.push_back(Field{fieldName, FieldKind::label, std::move(values), {}});
}

void LagrangianCloud::addFlatField(const std::string& fieldName, FieldKind kind,
                                   std::vector<double> values)
{
    const auto n = static_cast<std::size_t>(nComponents(kind));
    checkNewField(fieldName, values.size() / n);
    checkFinite(values.data(), size(), nComponents(kind), "cloud " + name_ + " field " + fieldName);
    fields_.push_back(Field{fieldName, kind, {}, std::move(values)});
}

namespace
{
static_assert(sizeof(std::array<double, 9>) == 9 * sizeof(double), "packed tensors expected");
static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double), "packed vectors expected");

template <std::size_t N> std::vector<double> flatten(const std::vector<std::array<double, N>>& v)
{
    std::vector<double> flat(v.size() * N);
    if (!v.empty())
    {
        std::memcpy(flat.data(), v.data(), flat.size() * sizeof(double));
    }
    return flat;
}
} // namespace

void LagrangianCloud::addScalarField(const std::string& fieldName, std::vector<double> values)
{
    addFlatField(fieldName, FieldKind::scalar, std::move(values));
}

void LagrangianCloud::addVectorField(const std::string& fieldName,
                                     const std::vector<std::array<double, 3>>& values)
{
    addFlatField(fieldName, FieldKind::vector, flatten(values));
}

void LagrangianCloud::addSphericalTensorField(const std::string& fieldName,
                                              std::vector<double> values)
{
    addFlatField(fieldName, FieldKind::sphericalTensor, std::move(values));
}

void LagrangianCloud::addSymmTensorField(const std::string& fieldName,
                                         const std::vector<std::array<double, 6>>& values)
{
    addFlatField(fieldName, FieldKind::symmTensor, flatten(values));
}

void LagrangianCloud::addTensorField(const std::string& fieldName,
                                     const std::vector<std::array<double, 9>>& values)
{
    addFlatField(fieldName, FieldKind::tensor, flatten(values));
}

void LagrangianCloud::write(TimeDirectoryWriter& dir, const WriteOptions& options) const
{
    if (fields_.empty())
    {
        // foamToVTK v1912 silently skips a cloud without field files.
        throw FatalError("cloud " + name_ + " has no field: foamToVTK needs at least one");
    }
    checkWriteOptions(options, "cloud " + name_);
    const std::string cloudDir = "lagrangian/" + name_;

    // cloudProperties: "geometry positions" makes v1912 read "positions" instead of the
    // barycentric "coordinates" file.
    {
        const std::string sub = "uniform/" + cloudDir;
        std::string text =
            foamFileHeader("dictionary", dir.location(sub), "cloudProperties", StreamFormat::ascii);
        text += foamEntry("geometry", "positions");
        text += "\nprocessor0\n{\n";
        text += foamEntry("particleCount", std::to_string(size()), 4);
        text += "}\n";
        text += foamFileFooter();
        dir.writeFile(sub + "/cloudProperties", text);
    }

    // positions: "(x y z) celli" per particle; binary: '(' 3 float64 + int32 ')' per particle,
    // one per line, as foamFormatConvert v1912 writes it.
    {
        std::string text = foamFileHeader("Cloud<passiveParticle>", dir.location(cloudDir),
                                          "positions", options.format);
        text += std::to_string(size());
        text += "\n(\n";
        if (options.format == StreamFormat::binary)
        {
            text.reserve(text.size() + size() * 31 + 64);
            for (std::size_t i = 0; i < size(); ++i)
            {
                text += '(';
                appendRaw(text, positions_[i].data(), 3 * sizeof(double));
                appendRaw(text, &cells_[i], sizeof(std::int32_t));
                text += ")\n";
            }
        }
        else
        {
            text.reserve(text.size() +
                         size() * static_cast<std::size_t>(3 * options.precision + 20));
            for (std::size_t i = 0; i < size(); ++i)
            {
                appendComponents(text, positions_[i].data(), 3, options.precision);
                text += ' ';
                text += std::to_string(cells_[i]);
                text += '\n';
            }
        }
        text += ")\n";
        text += foamFileFooter();
        dir.writeFile(cloudDir + "/positions", text, options.compress);
    }

    for (const Field& f : fields_)
    {
        std::string text =
            foamFileHeader(className(f.kind), dir.location(cloudDir), f.name, options.format);
        text += '\n';
        if (f.kind == FieldKind::label)
        {
            appendLabelList(text, f.labels.data(), f.labels.size(), options.format);
        }
        else
        {
            appendScalarList(text, f.values.data(), size(), nComponents(f.kind), options,
                             "cloud " + name_ + " field " + f.name,
                             f.kind == FieldKind::sphericalTensor);
        }
        text += '\n';
        text += foamFileFooter();
        dir.writeFile(cloudDir + "/" + f.name, text, options.compress);
    }
}

} // namespace scour
