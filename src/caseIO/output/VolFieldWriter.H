#pragma once
// volScalarField and volVectorField files on a polyMesh, in the form OpenFOAM v1912 reads
// (openfoam-interop.md section 4): dimensions, internalField (nonuniform List<scalar|vector> in
// cell order, or uniform) and a boundaryField entry for every patch.  A missing patch entry is
// fatal for OpenFOAM ("Cannot find patchField entry"), so the patch list is required.
//
// Patch fields: constraint patches get their own type (empty -> "type empty;", symmetryPlane,
// symmetry, wedge, cyclic); every other patch (patch, wall, ...) gets the chosen generic type:
// zeroGradient, or calculated with "value uniform 0;" (calculated without a value is fatal).

#include "output/TimeDirectoryWriter.H"
#include "output/WriteOptions.H"

#include <array>
#include <string>
#include <vector>

namespace scour
{

// One patch of constant/polyMesh/boundary: its name and its type ("patch", "wall", "empty"...).
struct PatchInfo
{
    std::string name;
    std::string type;
};

enum class GenericPatchField
{
    zeroGradient,
    calculated
};

struct VolFieldOptions
{
    WriteOptions write;
    // The SI dimension exponents [kg m s K mol A cd].
    std::array<double, 7> dimensions{};
    GenericPatchField genericPatchField = GenericPatchField::zeroGradient;
    // The mesh's cell count: when non-zero, a nonuniform field must have exactly this many
    // values (OpenFOAM refuses a field whose size differs from nCells).
    std::size_t nCells = 0;
};

// Writes "<time>/<name>" (or ".gz") with one value per cell.  FatalError if the name is not a
// valid word, the values do not number options.nCells (when set), a patch type is "processor"
// (decomposed cases are not supported), a patch name is repeated or a value is not finite.
void writeVolScalarField(TimeDirectoryWriter& dir, const std::string& name,
                         const std::vector<PatchInfo>& patches,
                         const std::vector<double>& cellValues, const VolFieldOptions& options);
void writeVolVectorField(TimeDirectoryWriter& dir, const std::string& name,
                         const std::vector<PatchInfo>& patches,
                         const std::vector<std::array<double, 3>>& cellValues,
                         const VolFieldOptions& options);

// The same with "internalField uniform <value>".
void writeUniformVolScalarField(TimeDirectoryWriter& dir, const std::string& name,
                                const std::vector<PatchInfo>& patches, double value,
                                const VolFieldOptions& options);
void writeUniformVolVectorField(TimeDirectoryWriter& dir, const std::string& name,
                                const std::vector<PatchInfo>& patches,
                                const std::array<double, 3>& value, const VolFieldOptions& options);

// The text of such a file ("values" holds count*nComponents doubles, nullptr with uniform).
std::string volFieldText(const std::string& name, const std::string& location, int nComponents,
                         const std::vector<PatchInfo>& patches, const double* values,
                         std::size_t count, bool uniform, const VolFieldOptions& options);

} // namespace scour
