#include "dictionary/KeyPattern.H"

#include "errors/FatalError.H"

#include <algorithm>

namespace scour
{

KeyPattern::KeyPattern(const std::string& pattern, const SourcePos& pos, const std::string& keyword)
{
    const auto fail = [&](const std::string& why)
    {
        throw FatalIOError("invalid regular expression key \"" + pattern.substr(0, 40) +
                               (pattern.size() > 40 ? "...\": " : "\": ") + why,
                           pos.fileName(), pos.line, keyword);
    };
    if (pattern.size() > 1000)
    {
        fail("longer than 1000 characters");
    }
    for (std::size_t i = 0; i + 1 < pattern.size(); ++i)
    {
        // Back-references are the one construct for which regexec backtracks; no OpenFOAM key
        // uses them.
        if (pattern[i] == '\\' && pattern[i + 1] >= '1' && pattern[i + 1] <= '9')
        {
            fail("back-references (\\1 ... \\9) are not supported in keys");
        }
        if (pattern[i] == '\\')
        {
            ++i; // an escaped backslash is not the start of a back-reference
        }
    }
    // regcomp expands {n,m} by copying its operand: bound the product of the counts (as if all
    // were nested), which keeps the automaton small; real keys have none.
    double expansion = 1;
    for (std::size_t i = 0; i < pattern.size(); ++i)
    {
        if (pattern[i] != '{')
        {
            continue;
        }
        double largest = 0, value = 0;
        for (std::size_t j = i + 1; j < pattern.size() && pattern[j] != '}'; ++j)
        {
            if (pattern[j] >= '0' && pattern[j] <= '9')
            {
                value = 10 * value + (pattern[j] - '0');
                largest = std::max(largest, value);
            }
            else
            {
                value = 0;
            }
        }
        expansion *= std::max(1.0, largest);
    }
    if (expansion > 1e4)
    {
        fail("its {n,m} counts would expand it beyond 10000 copies");
    }
    int flags = REG_EXTENDED | REG_NOSUB;
    std::string body = pattern;
    if (body.rfind("(?i)", 0) == 0)
    {
        flags |= REG_ICASE;
        body = body.substr(4);
    }
    // Anchored: a key pattern matches the whole look-up keyword.
    const std::string anchored = "^(" + body + ")$";
    const int rc = regcomp(&compiled_, anchored.c_str(), flags);
    if (rc != 0)
    {
        char message[256];
        regerror(rc, &compiled_, message, sizeof message);
        regfree(&compiled_);
        fail(message);
    }
}

KeyPattern::~KeyPattern()
{
    regfree(&compiled_);
}

bool KeyPattern::matches(const std::string& key) const
{
    // regexec reads a C string: a keyword with an embedded NUL never matches.
    if (key.find('\0') != std::string::npos)
    {
        return false;
    }
    return regexec(&compiled_, key.c_str(), 0, nullptr, 0) == 0;
}

std::shared_ptr<const KeyPattern>
compileKeyPattern(const std::string& pattern, const SourcePos& pos, const std::string& keyword)
{
    return std::make_shared<const KeyPattern>(pattern, pos, keyword);
}

} // namespace scour
