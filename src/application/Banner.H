#pragma once
// The header every OpenFOAM application prints (Exec, Date, Time, Host, PID, Case, nProcs), with
// ScourSPH's name in the box, so logs look like the ones OpenFOAM users read every day.

#include <iosfwd>

namespace scour
{

class ArgList;

void printBanner(std::ostream& os, const ArgList& args, int nProcs = 1);

// The separator line OpenFOAM prints after the header and at the end of a run.
void printSeparator(std::ostream& os);

} // namespace scour
