#include "dictionary/KeyPattern.H"

#include "errors/FatalError.H"

#include <algorithm>

namespace scour
{

std::shared_ptr<const std::regex>
compileKeyPattern(const std::string& pattern, const SourcePos& pos, const std::string& keyword)
{
    // std::regex compiles recursively: bound the pattern so that hostile input cannot exhaust
    // the stack (real keys are short, e.g. "(U|k|epsilon).*").
    int depth = 0;
    int maxDepth = 0;
    for (const char c : pattern)
    {
        if (c == '(')
        {
            maxDepth = std::max(maxDepth, ++depth);
        }
        else if (c == ')')
        {
            --depth;
        }
    }
    // Back-reference numbers and {n,m} counts are parsed by std::regex without an overflow
    // check, and large counts expand into huge automata: allow at most 3 digits there.
    bool badCount = false;
    for (std::size_t i = 0; i < pattern.size(); ++i)
    {
        const bool counted = pattern[i] == '{' || (pattern[i] == '\\' && i + 1 < pattern.size() &&
                                                   pattern[i + 1] >= '0' && pattern[i + 1] <= '9');
        if (!counted)
        {
            continue;
        }
        std::size_t digits = 0;
        for (std::size_t j = i + 1; j < pattern.size() && digits <= 3; ++j)
        {
            const char c = pattern[j];
            if (c >= '0' && c <= '9')
            {
                ++digits;
            }
            else if (c == ',' && pattern[i] == '{')
            {
                digits = 0;
            }
            else
            {
                break;
            }
        }
        badCount = badCount || digits > 3;
    }
    // Each quantifier multiplies std::regex's work: real keys have a few.
    const auto quantifiers =
        std::count_if(pattern.begin(), pattern.end(),
                      [](char c) { return c == '?' || c == '*' || c == '+' || c == '{'; });
    if (pattern.size() > 1000 || maxDepth > 32 || badCount || quantifiers > 32)
    {
        throw FatalIOError("regular expression key \"" + pattern.substr(0, 40) +
                               "...\" is too long, too complex or has a too large count",
                           pos.fileName(), pos.line, keyword);
    }
    try
    {
        // A leading "(?i)" makes the match case-insensitive, as in OpenFOAM's regExp.
        if (pattern.rfind("(?i)", 0) == 0)
        {
            return std::make_shared<const std::regex>(pattern.substr(4),
                                                      std::regex::ECMAScript | std::regex::icase);
        }
        return std::make_shared<const std::regex>(pattern, std::regex::ECMAScript);
    }
    catch (const std::regex_error& e)
    {
        throw FatalIOError("invalid regular expression key \"" + pattern + "\": " + e.what(),
                           pos.fileName(), pos.line, keyword);
    }
}

} // namespace scour
