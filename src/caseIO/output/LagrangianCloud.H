#pragma once
// A Lagrangian cloud (the SPH particles) written in exactly the form foamToVTK v1912 converts
// to a .vtp (openfoam-interop.md section 3, "Exact file set that works"):
//
//   <t>/uniform/lagrangian/<cloud>/cloudProperties   FoamFile header, "geometry positions;",
//                                                    processor0 { particleCount N; }
//   <t>/lagrangian/<cloud>/positions                 N entries "(x y z) celli"
//   <t>/lagrangian/<cloud>/<field>                   one labelField, scalarField, vectorField,
//                                                    sphericalTensorField, symmTensorField or
//                                                    tensorField per field, N values each
//
// The traps of that format are closed by construction: every field must have exactly size()
// values (foamToVTK does not check and writes a corrupt .vtp otherwise), write() refuses a cloud
// without fields (foamToVTK silently skips it), cloudProperties always says "geometry positions"
// (without it v1912 looks for barycentric "coordinates" and writes 0 points), and the owner
// cells are given by the caller (a wrong cell misplaces particles in non-convex meshes and -1
// makes foamToVTK search the whole mesh: 70 us per particle).

#include "output/TimeDirectoryWriter.H"
#include "output/WriteOptions.H"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace scour
{

class LagrangianCloud
{
public:
    enum class FieldKind
    {
        label,           // labelField, int32
        scalar,          // scalarField
        vector,          // vectorField (x y z)
        sphericalTensor, // sphericalTensorField (ii)
        symmTensor,      // symmTensorField (xx xy xz yy yz zz)
        tensor           // tensorField (xx xy xz yx yy yz zx zy zz)
    };

    struct Field
    {
        std::string name;
        FieldKind kind;
        std::vector<std::int32_t> labels; // kind label
        std::vector<double> values;       // other kinds: nComponents(kind) per particle
    };

    // "cells" are the owner-cell labels of the positions in the mesh foamToVTK will use (-1
    // only where unknown: foamToVTK then searches for the cell).  FatalError unless both lists
    // have the same length, the name is a valid word, every position is finite and every cell
    // label >= -1.
    LagrangianCloud(std::string name, std::vector<std::array<double, 3>> positions,
                    std::vector<std::int32_t> cells);

    const std::string& name() const { return name_; }
    std::size_t size() const { return positions_.size(); }
    const std::vector<std::array<double, 3>>& positions() const { return positions_; }
    const std::vector<std::int32_t>& cells() const { return cells_; }
    const std::vector<Field>& fields() const { return fields_; }

    // Each adds a field; FatalError if its length is not size(), if the name is not a valid
    // word, is "positions" or "coordinates", or is already used, or if a value is not finite.
    void addLabelField(const std::string& name, std::vector<std::int32_t> values);
    void addScalarField(const std::string& name, std::vector<double> values);
    void addVectorField(const std::string& name, const std::vector<std::array<double, 3>>& values);
    void addSphericalTensorField(const std::string& name, std::vector<double> values);
    void addSymmTensorField(const std::string& name,
                            const std::vector<std::array<double, 6>>& values);
    void addTensorField(const std::string& name, const std::vector<std::array<double, 9>>& values);

    // Writes cloudProperties, positions and every field into "dir" with the given format,
    // precision and compression (cloudProperties is always ascii and uncompressed, as OpenFOAM
    // writes it).  FatalError if the cloud has no field.
    void write(TimeDirectoryWriter& dir, const WriteOptions& options) const;

    static int nComponents(FieldKind kind);
    static const char* className(FieldKind kind);

private:
    void checkNewField(const std::string& fieldName, std::size_t length) const;
    void addFlatField(const std::string& fieldName, FieldKind kind, std::vector<double> values);

    std::string name_;
    std::vector<std::array<double, 3>> positions_;
    std::vector<std::int32_t> cells_;
    std::vector<Field> fields_;
};

} // namespace scour
