#pragma once
// Compiling quoted dictionary keys ("alpha.water.*") into regular expressions, with the bounds
// that keep std::regex from overflowing or exhausting the stack on hostile input.

#include "dictionary/Token.H"

#include <memory>
#include <regex>
#include <string>

namespace scour
{

// The ECMAScript regex of a key ("(?i)" prefix: case-insensitive); FatalIOError at pos when it
// is invalid, too long, too complex or has too large counts.
std::shared_ptr<const std::regex>
compileKeyPattern(const std::string& pattern, const SourcePos& pos, const std::string& keyword);

} // namespace scour
