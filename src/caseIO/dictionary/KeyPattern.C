#include "dictionary/KeyPattern.H"

#include "errors/FatalError.H"

#include <algorithm>

namespace scour
{

namespace
{

// The position after the bracket expression whose '[' is just before "at" (p.size() when it is
// not closed): a ']' first, or after '^', is a member; [:class:] and the like hold no ']'; a
// backslash inside is an ordinary member (POSIX), not an escape.
std::size_t afterBracketExpression(const std::string& p, std::size_t at)
{
    if (at < p.size() && p[at] == '^')
    {
        ++at;
    }
    if (at < p.size() && p[at] == ']')
    {
        ++at;
    }
    while (at < p.size() && p[at] != ']')
    {
        if (p[at] == '[' && at + 1 < p.size() &&
            (p[at + 1] == ':' || p[at + 1] == '.' || p[at + 1] == '='))
        {
            const std::size_t close = p.find(']', at + 2);
            at = close == std::string::npos ? p.size() : close;
        }
        at += at < p.size() ? 1 : 0;
    }
    return at < p.size() ? at + 1 : at;
}

// Why the parentheses of a key do not balance ("" when they do), counted outside bracket
// expressions and escapes.  glibc reads a ')' without its '(' as closing the "^(" that anchors
// the key (below): "x)|y" would match every keyword that starts with x.
std::string unbalancedParentheses(const std::string& p)
{
    int depth = 0;
    for (std::size_t at = 0; at < p.size();)
    {
        const char c = p[at++];
        if (c == '\\')
        {
            at += at < p.size() ? 1 : 0;
        }
        else if (c == '[')
        {
            at = afterBracketExpression(p, at);
        }
        else if (c == '(')
        {
            ++depth;
        }
        else if (c == ')' && --depth < 0)
        {
            return "a ')' without its '(' (write \\) or [)] for the character)";
        }
    }
    return depth > 0 ? "a '(' without its ')'" : "";
}

// The size of the tree regcomp builds for an extended regular expression, written by hand (no
// library estimates it): a recursive descent over alternation, concatenation, quantified atoms
// and groups, where x+ counts 2 |x| + 1, x{n,m} counts max(n, m, 1) |x| and x* or x? |x| + 1.
// It also measures how deeply quantifiers nest (a* is 1, (a*)* 2, ((a*)*){0,15} 3): regcomp's
// epsilon closures grow far faster than the tree where they nest deeper. A group with an empty
// branch, "()" or "(|a)", matches the empty string as a* does and counts as one quantifier: the
// fuzzer's "(()*){35}" made regcomp run for minutes.  And it tells whether a count {n,m} is
// applied to something that can match the empty string: "(()|()){70}" takes regcomp 0.3 s
// (seconds under AddressSanitizer, growing with the count), as "(a*){0,100}" 30 ms.
// Malformed patterns are left to regcomp, which reports them.
class PatternSize
{
public:
    explicit PatternSize(const std::string& p) : p_(p) { nodes_ = alternation(); }
    double nodes() const { return nodes_; }
    int quantifierNesting() const { return deepest_; }
    // A count {n,m} applied to something that already nests two quantifiers, ((a*)*){0,15}.
    bool countsNestedQuantifiers() const { return countsNested_; }
    // A count {n,m} applied to something that can match the empty string, (a|){2} or (a?){3}.
    bool countsEmptyMatch() const { return countsEmptyMatch_; }

private:
    const std::string& p_;
    std::size_t pos_ = 0;
    int depth_ = 0; // open groups: a ')' outside any is an ordinary character (glibc's ERE)
    double nodes_ = 0;
    int atomNesting_ = 0;      // the quantifier nesting inside the atom just read
    int groupNesting_ = 0;     // the deepest nesting in the group being read
    bool emptyBranch_ = false; // the group being read has an empty branch
    bool nullable_ = false;    // the construct just read can match the empty string
    int deepest_ = 0;
    bool countsNested_ = false;
    bool countsEmptyMatch_ = false;

    bool more() const { return pos_ < p_.size(); }
    double alternation()
    {
        double n = concatenation();
        bool nullable = nullable_;
        while (more() && p_[pos_] == '|')
        {
            ++pos_;
            n += concatenation() + 1;
            nullable = nullable || nullable_;
        }
        nullable_ = nullable;
        return n;
    }
    double concatenation()
    {
        double n = 0;
        bool empty = true, nullable = true;
        while (more() && p_[pos_] != '|' && !(p_[pos_] == ')' && depth_ > 0))
        {
            n += quantified();
            empty = false;
            nullable = nullable && nullable_;
        }
        emptyBranch_ = emptyBranch_ || empty;
        nullable_ = nullable;
        return n;
    }
    double quantified()
    {
        double n = atom();
        int nesting = atomNesting_;
        bool nullable = nullable_;
        while (more())
        {
            const char c = p_[pos_];
            if (c == '{' && nesting >= 2)
            {
                countsNested_ = true;
            }
            if (c == '{' && nullable)
            {
                countsEmptyMatch_ = true;
            }
            if (c == '*' || c == '?' || c == '+' || c == '{')
            {
                ++nesting;
            }
            if (c == '*' || c == '?')
            {
                n += 1;
                ++pos_;
                nullable = true;
            }
            else if (c == '+')
            {
                n = 2 * n + 1;
                ++pos_;
            }
            else if (c == '{')
            {
                double largest = 1, value = 0, least = -1;
                for (++pos_; more() && p_[pos_] != '}'; ++pos_)
                {
                    least = p_[pos_] == ',' && least < 0 ? value : least;
                    value = p_[pos_] >= '0' && p_[pos_] <= '9' ? 10 * value + (p_[pos_] - '0') : 0;
                    largest = std::max(largest, value);
                }
                least = least < 0 ? value : least;
                pos_ += more() ? 1 : 0;
                n *= largest;
                nullable = nullable || least == 0; // x{0,m} matches the empty string
            }
            else
            {
                break;
            }
            n = std::min(n, 1e30); // no overflow; far above any bound
        }
        groupNesting_ = std::max(groupNesting_, nesting);
        deepest_ = std::max(deepest_, nesting);
        nullable_ = nullable;
        return n;
    }
    double atom()
    {
        atomNesting_ = 0;
        const char c = p_[pos_++];
        // The anchors and glibc's word boundaries (\b \B \< \> \` \') match the empty string.
        nullable_ = c == '^' || c == '$';
        if (c == '\\')
        {
            nullable_ = more() && std::string("bB<>`'").find(p_[pos_]) != std::string::npos;
            pos_ += more() ? 1 : 0;
        }
        else if (c == '[')
        {
            pos_ = afterBracketExpression(p_, pos_); // one node
        }
        else if (c == '(')
        {
            const int outer = groupNesting_;
            const bool outerEmptyBranch = emptyBranch_;
            groupNesting_ = 0;
            emptyBranch_ = false;
            ++depth_;
            const double n = alternation() + 1;
            --depth_;
            pos_ += more() ? 1 : 0; // the ')'
            atomNesting_ = std::max(groupNesting_, emptyBranch_ ? 1 : 0);
            groupNesting_ = outer;
            emptyBranch_ = outerEmptyBranch;
            return n; // nullable_: the group's alternation's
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
    int flags = REG_EXTENDED | REG_NOSUB;
    std::string body = pattern;
    if (body.rfind("(?i)", 0) == 0)
    {
        flags |= REG_ICASE;
        body = body.substr(4);
    }
    const std::string unbalanced = unbalancedParentheses(body);
    if (!unbalanced.empty())
    {
        fail("unbalanced parentheses: " + unbalanced);
    }
    // Anchored: a key pattern matches the whole look-up keyword.
    const std::string anchored = "^(" + body + ")$";
    // regcomp expands x+ into x x* and x{n,m} into m copies of x, nested ones multiplied (the
    // fuzzer found "1++++...": each + doubles the tree, gigabytes by 30 of them), so the size of
    // the expanded tree is estimated first (PatternSize below) and bounded: "x{1,9999}" still made
    // regexec take 1.5 GB; the keys of real cases have tens of nodes.
    // The size is that of the anchored pattern, which regcomp compiles: an unmatched ')' in the key
    // closes the anchoring group there, so that a count after it repeats everything before (the
    // fuzzer's "((a.)*){0,135}){0,15}").
    const PatternSize size(anchored);
    if (size.nodes() > 1e3)
    {
        fail("its quantifiers (+, {n,m}) would expand it beyond 1000 nodes");
    }
    // The fuzzer found "(((a*)*){0,15}){0,15}": 160 nodes, but regcomp computes its epsilon
    // closures for minutes (glibc 2.36), and "((a*)*){0,15}" within a long key still 0.2 s
    // (20 s under AddressSanitizer), where "((a*)*)*b" takes microseconds: counts of nested
    // quantifiers and nesting beyond 3 are refused; the keys of real cases nest at most 1
    // ("(U|k).*").
    if (size.quantifierNesting() > 3 || size.countsNestedQuantifiers())
    {
        fail("quantifiers nested more than 3 deep, or a count {n,m} of nested quantifiers (as "
             "in ((a*)*){2}), are not supported in keys");
    }
    if (size.countsEmptyMatch())
    {
        fail("a count {n,m} of something that can match the empty string (as (a|){2}, (a?){3} or "
             "(()*){4}) is not supported in keys");
    }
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
