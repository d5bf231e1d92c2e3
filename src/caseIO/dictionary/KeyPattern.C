#include "dictionary/KeyPattern.H"

#include "errors/FatalError.H"

#include <algorithm>

namespace scour
{

namespace
{

// The size of the tree regcomp builds for an extended regular expression, written by hand (no
// library estimates it): a recursive descent over alternation, concatenation, quantified atoms
// and groups, where x+ counts 2 |x| + 1, x{n,m} counts max(n, m, 1) |x| and x* or x? |x| + 1.
// Malformed patterns are left to regcomp, which reports them.
class PatternSize
{
public:
    explicit PatternSize(const std::string& p) : p_(p) {}
    double nodes() { return alternation(); }

private:
    const std::string& p_;
    std::size_t pos_ = 0;
    int depth_ = 0; // open groups: a ')' outside any is an ordinary character (glibc's ERE)

    bool more() const { return pos_ < p_.size(); }
    double alternation()
    {
        double n = concatenation();
        while (more() && p_[pos_] == '|')
        {
            ++pos_;
            n += concatenation() + 1;
        }
        return n;
    }
    double concatenation()
    {
        double n = 0;
        while (more() && p_[pos_] != '|' && !(p_[pos_] == ')' && depth_ > 0))
        {
            n += quantified();
        }
        return n;
    }
    double quantified()
    {
        double n = atom();
        while (more())
        {
            const char c = p_[pos_];
            if (c == '*' || c == '?')
            {
                n += 1;
                ++pos_;
            }
            else if (c == '+')
            {
                n = 2 * n + 1;
                ++pos_;
            }
            else if (c == '{')
            {
                double largest = 1, value = 0;
                for (++pos_; more() && p_[pos_] != '}'; ++pos_)
                {
                    value = p_[pos_] >= '0' && p_[pos_] <= '9' ? 10 * value + (p_[pos_] - '0') : 0;
                    largest = std::max(largest, value);
                }
                pos_ += more() ? 1 : 0;
                n *= largest;
            }
            else
            {
                break;
            }
            n = std::min(n, 1e30); // no overflow; far above any bound
        }
        return n;
    }
    double atom()
    {
        const char c = p_[pos_++];
        if (c == '\\')
        {
            pos_ += more() ? 1 : 0;
        }
        else if (c == '[')
        {
            // A bracket expression is one node: skip to its closing ']' (a ']' first, or after
            // '^', is a member; [:class:] and the like hold no ']').
            if (more() && p_[pos_] == '^')
            {
                ++pos_;
            }
            if (more() && p_[pos_] == ']')
            {
                ++pos_;
            }
            while (more() && p_[pos_] != ']')
            {
                if (p_[pos_] == '[' && pos_ + 1 < p_.size() &&
                    (p_[pos_ + 1] == ':' || p_[pos_ + 1] == '.' || p_[pos_ + 1] == '='))
                {
                    const std::size_t close = p_.find(']', pos_ + 2);
                    pos_ = close == std::string::npos ? p_.size() : close;
                }
                ++pos_;
            }
            pos_ += more() ? 1 : 0;
        }
        else if (c == '(')
        {
            ++depth_;
            const double n = alternation() + 1;
            --depth_;
            pos_ += more() ? 1 : 0; // the ')'
            return n;
        }
        return 1;
    }
};

} // namespace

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
    // regcomp expands x+ into x x* and x{n,m} into m copies of x, nested ones multiplied (the
    // fuzzer found "1++++...": each + doubles the tree, gigabytes by 30 of them), so the size of
    // the expanded tree is estimated first (PatternSize below) and bounded: "x{1,9999}" still made
    // regexec take 1.5 GB; the keys of real cases have tens of nodes.
    if (PatternSize(pattern).nodes() > 1e3)
    {
        fail("its quantifiers (+, {n,m}) would expand it beyond 1000 nodes");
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
