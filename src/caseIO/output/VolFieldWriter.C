#include "output/VolFieldWriter.H"

#include "errors/FatalError.H"
#include "output/FoamFileHeader.H"
#include "output/FoamListWriter.H"

#include <set>

namespace scour
{

namespace
{

bool isConstraintType(const std::string& type)
{
    // Constraint patch types whose patch field must have the same type and needs no value.
    return type == "empty" || type == "symmetryPlane" || type == "symmetry" || type == "wedge" ||
           type == "cyclic";
}

std::string zeroValue(int nComponents)
{
    return nComponents == 1 ? "0" : "(0 0 0)";
}

} // namespace

std::string volFieldText(const std::string& name, const std::string& location, int nComponents,
                         const std::vector<PatchInfo>& patches, const double* values,
                         std::size_t count, bool uniform, const VolFieldOptions& options)
{
    const std::string what = "field " + name;
    if (!isValidFoamWord(name))
    {
        throw FatalError("invalid field name \"" + name + "\"");
    }
    checkWriteOptions(options.write, what);
    if (!uniform && options.nCells != 0 && count != options.nCells)
    {
        throw FatalError(what + ": " + std::to_string(count) + " values for a mesh of " +
                         std::to_string(options.nCells) + " cells");
    }
    const bool isScalar = nComponents == 1;

    std::string text = foamFileHeader(isScalar ? "volScalarField" : "volVectorField", location,
                                      name, options.write.format);
    std::string dims = "[";
    for (std::size_t i = 0; i < options.dimensions.size(); ++i)
    {
        if (i)
        {
            dims += ' ';
        }
        appendScalar(dims, options.dimensions[i], 17);
    }
    dims += ']';
    text += foamEntry("dimensions", dims) + "\n";

    if (uniform)
    {
        std::string value = "uniform ";
        checkFinite(values, 1, nComponents, what);
        if (isScalar)
        {
            appendScalar(value, values[0], options.write.precision);
        }
        else
        {
            appendComponents(value, values, nComponents, options.write.precision);
        }
        text += foamEntry("internalField", value);
    }
    else
    {
        text += "internalField   nonuniform ";
        text += isScalar ? "List<scalar>" : "List<vector>";
        text += " \n";
        appendScalarList(text, values, count, nComponents, options.write, what);
        text += ";\n";
    }

    text += "\nboundaryField\n{\n";
    std::set<std::string> seen;
    for (const PatchInfo& patch : patches)
    {
        if (!isValidFoamWord(patch.name) || !seen.insert(patch.name).second)
        {
            throw FatalError(what + ": invalid or repeated patch name \"" + patch.name + "\"");
        }
        if (patch.type == "processor" || patch.type == "processorCyclic")
        {
            throw FatalError(what + ": patch " + patch.name + " is of type " + patch.type +
                             "; decomposed cases are not supported");
        }
        text += "    " + patch.name + "\n    {\n";
        if (isConstraintType(patch.type))
        {
            text += foamEntry("type", patch.type, 8);
        }
        else if (options.genericPatchField == GenericPatchField::zeroGradient)
        {
            text += foamEntry("type", "zeroGradient", 8);
        }
        else
        {
            text += foamEntry("type", "calculated", 8);
            text += foamEntry("value", "uniform " + zeroValue(nComponents), 8);
        }
        text += "    }\n";
    }
    text += "}\n";
    text += foamFileFooter();
    return text;
}

void writeVolScalarField(TimeDirectoryWriter& dir, const std::string& name,
                         const std::vector<PatchInfo>& patches,
                         const std::vector<double>& cellValues, const VolFieldOptions& options)
{
    dir.writeFile(name,
                  volFieldText(name, dir.location(), 1, patches, cellValues.data(),
                               cellValues.size(), false, options),
                  options.write.compress);
}

void writeVolVectorField(TimeDirectoryWriter& dir, const std::string& name,
                         const std::vector<PatchInfo>& patches,
                         const std::vector<std::array<double, 3>>& cellValues,
                         const VolFieldOptions& options)
{
    static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double), "packed vectors expected");
    dir.writeFile(name,
                  volFieldText(name, dir.location(), 3, patches,
                               cellValues.empty() ? nullptr : cellValues[0].data(),
                               cellValues.size(), false, options),
                  options.write.compress);
}

void writeUniformVolScalarField(TimeDirectoryWriter& dir, const std::string& name,
                                const std::vector<PatchInfo>& patches, double value,
                                const VolFieldOptions& options)
{
    dir.writeFile(name, volFieldText(name, dir.location(), 1, patches, &value, 1, true, options),
                  options.write.compress);
}

void writeUniformVolVectorField(TimeDirectoryWriter& dir, const std::string& name,
                                const std::vector<PatchInfo>& patches,
                                const std::array<double, 3>& value, const VolFieldOptions& options)
{
    dir.writeFile(name,
                  volFieldText(name, dir.location(), 3, patches, value.data(), 1, true, options),
                  options.write.compress);
}

} // namespace scour
