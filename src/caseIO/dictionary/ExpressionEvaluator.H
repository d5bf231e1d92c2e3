#pragma once
// The scalar expressions of #eval (written by hand: a small recursive-descent parser; OpenFOAM's
// own expression library is not available).  Grammar, from lowest to highest precedence:
//   expr   := term (('+' | '-') term)*
//   term   := unary (('*' | '/' | '%') unary)*
//   unary  := ('-' | '+') unary | power
//   power  := primary ('^' unary)?            (right-associative, binds tighter than unary minus
//                                              on its left: -2^2 = -4)
//   primary:= number | '(' expr ')' | name '(' args ')' | constant
// Functions: pi() sqrt sin cos tan asin acos atan atan2 sinh cosh tanh exp log log10 pow mag
// abs min max floor ceil round sign degToRad radToDeg.  Constants: pi, e.
// Macros are expanded by the reader before evaluation.

#include <string>

namespace scour
{

// Evaluates "expression"; FatalIOError (at file:line) on a syntax error or unknown function.
double evaluateExpression(const std::string& expression, const std::string& file, int line);

} // namespace scour
