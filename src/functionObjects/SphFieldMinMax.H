#pragma once
// sphFieldMinMax: minimum and maximum of particle fields over the fluid particles, with the
// position of the particle that has them, in the layout of OpenFOAM's fieldMinMax
// (postProcessing/<name>/<startTime>/fieldMinMax.dat, checked against interFoam v1912):
//   # Field minima and maxima
//   # Time        <TAB>field         <TAB>min           <TAB>location(min) <TAB>max ...
//   0.00119048    <TAB>mag(U)        <TAB>0.000000e+00<TAB>(x y z)<TAB>1.322912e+00<TAB>(x y z)
// Columns are left-justified to writePrecision + 8 characters, values in scientific notation
// with writePrecision digits.  Entries:
//   fields      (U p rho);         // any of U p rho mass (default: all four)
//   mode        magnitude;         // magnitude | component (vectors: mag(U), or U.x U.y U.z)
//   location    yes;               // write the location columns
// It also logs "sphFieldMinMax <name> write:" with the values, as OpenFOAM does.

#include "FunctionObject.H"

namespace scour::functionObjects
{

class SphFieldMinMax final : public FunctionObject
{
public:
    SphFieldMinMax(const std::string& name, const Dictionary& dict, const RunContext& context);
    std::string type() const override { return "sphFieldMinMax"; }

private:
    void write(const StepInfo& step, CloudAccess& cloud, std::ostream& log) override;

    std::vector<std::string> fields_;
    bool magnitude_ = true;
    bool location_ = true;
    bool headerWritten_ = false;
};

} // namespace scour::functionObjects
