#pragma once
// Quoted dictionary keys ("alpha.water.*", "(U|k|epsilon).*") as regular expressions.  OpenFOAM
// v1912 matches them with POSIX extended regular expressions (regExpPosix); so does this, through
// the C library's regcomp/regexec, which (unlike std::regex's backtracking) takes polynomial time
// on any pattern without back-references: a hostile key cannot hang a reader (found by the
// dictionary fuzzer with std::regex on a nested quantifier).

#include "dictionary/Token.H"

#include <regex.h>

#include <memory>
#include <string>

namespace scour
{

class KeyPattern
{
public:
    // FatalIOError at pos naming "keyword" when the pattern is invalid, too long, or uses
    // back-references.  A leading "(?i)" makes it case-insensitive, as in OpenFOAM's regExp.
    KeyPattern(const std::string& pattern, const SourcePos& pos, const std::string& keyword);
    ~KeyPattern();
    KeyPattern(const KeyPattern&) = delete;
    KeyPattern& operator=(const KeyPattern&) = delete;

    // True when the pattern matches the whole of "key".
    bool matches(const std::string& key) const;

private:
    regex_t compiled_;
};

std::shared_ptr<const KeyPattern>
compileKeyPattern(const std::string& pattern, const SourcePos& pos, const std::string& keyword);

} // namespace scour
