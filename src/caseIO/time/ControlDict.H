#pragma once
// Builds TimeSettings from system/controlDict with OpenFOAM v1912's keywords and defaults
// (Time::setControls and Time::readDict).  Errors are FatalIOErrors naming the file, the line
// and the keyword, e.g.
//   --> FOAM FATAL IO ERROR: keyword deltaT is undefined in dictionary "/case/system/controlDict"
//   --> FOAM FATAL IO ERROR: writeInterval < 1 for writeControl timeStep ... at line 23
// Where OpenFOAM only warns about an unknown timeFormat and carries on with general, ScourSPH
// refuses it: a misspelt format would otherwise silently rename every time directory.

#include "time/TimeSettings.H"

#include <filesystem>

namespace scour
{

class Dictionary;

TimeSettings readTimeSettings(const Dictionary& controlDict);

// Reads "<caseDir>/system/controlDict" and builds the settings.
TimeSettings readTimeSettings(const std::filesystem::path& caseDir);

} // namespace scour
