// Reading OpenFOAM dictionaries: entries, sub-dictionaries, and the directives and macros that
// OpenFOAM expands while it reads (written by hand after OpenFOAM's documented grammar; there is
// no library for it).  Everything is expanded eagerly, in reading order, as OpenFOAM does, so a
// macro sees only what was read before it.
#include "dictionary/Dictionary.H"
#include "dictionary/DictionaryLexer.H"
#include "dictionary/ExpressionEvaluator.H"

#include "errors/FatalError.H"
#include "streams/FileContents.H"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <optional>

namespace scour
{

namespace fs = std::filesystem;

namespace
{
// Bounds that keep hostile input from exhausting the stack or the memory.
constexpr int maxDepth = 100;                     // nested dictionaries and include levels
constexpr std::size_t maxBracketDepth = 1000;     // nested ( [ { inside one value
constexpr std::size_t expansionBudget = 1u << 20; // tokens created by macro copies

struct Conditional
{
    bool taken; // a branch of this #if has been taken
};

// One file (or string) being read.
struct Source
{
    DictionaryLexer& lexer;
    fs::path dir; // for relative #include paths
    bool topFile; // the file Dictionary::read was called for
    std::vector<Conditional> conditionals;
};

std::string dictionaryTokensText(const Dictionary& d)
{
    return d.toString();
}

class Reader
{
public:
    Reader(fs::path caseDir) : caseDir_(std::move(caseDir)) {}

    void readText(Dictionary& dict, std::string_view text,
                  const std::shared_ptr<const std::string>& file, const fs::path& dir, int depth,
                  bool topFile)
    {
        DictionaryLexer lexer(text, file);
        Source source{lexer, dir, topFile, {}};
        parseBody(dict, source, depth, false);
        if (!source.conditionals.empty())
        {
            fail("#if without #endif (premature end of file)", lexer.pos(), "");
        }
    }

private:
    [[noreturn]] static void fail(const std::string& message, const SourcePos& pos,
                                  const std::string& keyword)
    {
        throw FatalIOError(message, pos.fileName(), pos.line, keyword);
    }

    Dictionary::InputMode mode()
    {
        if (oneShot_)
        {
            const Dictionary::InputMode m = *oneShot_;
            oneShot_.reset();
            return m;
        }
        return mode_;
    }

    void charge(std::size_t tokens, const SourcePos& pos)
    {
        used_ += tokens;
        if (used_ > expansionBudget)
        {
            fail("macro expansion too large (more than " + std::to_string(expansionBudget) +
                     " tokens copied)",
                 pos, "");
        }
    }

    void addEntry(Dictionary& d, std::unique_ptr<Entry> e)
    {
        if (d.startLine() == 0)
        {
            d.setPos(e->pos());
        }
        const std::string key = e->keyword();
        d.add(std::move(e), mode());
    }

    // ---- the body of a dictionary ---------------------------------------------------------
    void parseBody(Dictionary& d, Source& s, int depth, bool inBraces)
    {
        if (depth > maxDepth)
        {
            fail("dictionaries or includes nested too deeply (more than " +
                     std::to_string(maxDepth) + " levels; an include cycle?)",
                 s.lexer.pos(), "");
        }
        Token t;
        for (;;)
        {
            if (!s.lexer.next(t))
            {
                if (inBraces)
                {
                    fail("premature end of file at line " + std::to_string(s.lexer.line()) +
                             ": missing '}' closing dictionary \"" + d.name() + "\"",
                         d.pos(), "");
                }
                return;
            }
            if (t.isPunctuation(';'))
            {
                continue;
            }
            if (t.isPunctuation('}'))
            {
                if (!inBraces)
                {
                    fail("unexpected '}' (no dictionary to close)", t.pos(), "");
                }
                d.setEndLine(t.line());
                return;
            }
            if (t.isDirective())
            {
                directive(d, s, t, depth);
            }
            else if (t.isVariable())
            {
                substituteKeyword(d, t);
            }
            else if (t.isWordOrString())
            {
                keywordEntry(d, s, t, depth);
            }
            else
            {
                fail("expected a keyword, found " + t.describe(), t.pos(), "");
            }
        }
    }

    void keywordEntry(Dictionary& d, Source& s, const Token& keyTok, int depth)
    {
        const std::string& key = keyTok.text();
        Token n;
        if (!s.lexer.next(n))
        {
            fail("premature end of file after keyword '" + key + "' (missing value and ';')",
                 keyTok.pos(), key);
        }
        if (n.isPunctuation('{'))
        {
            auto sub = std::make_unique<Dictionary>(d.name() + "." + key);
            sub->setPos(n.pos());
            sub->setParent(&d);
            parseBody(*sub, s, depth + 1, true);
            if (key == "FoamFile" && !keyTok.isString() && !d.parent())
            {
                // The header is not an entry (OpenFOAM drops it, also from included files).
                if (s.topFile && !d.header())
                {
                    d.setHeader(*sub);
                }
                return;
            }
            addEntry(d,
                     std::make_unique<Entry>(key, keyTok.isString(), std::move(sub), keyTok.pos()));
            return;
        }
        std::unique_ptr<Dictionary> copied;
        std::vector<Token> tokens = readValue(d, s, keyTok, n, copied);
        if (copied)
        {
            copied->setPos(keyTok.pos());
            addEntry(d, std::make_unique<Entry>(key, keyTok.isString(), std::move(copied),
                                                keyTok.pos()));
            return;
        }
        addEntry(d,
                 std::make_unique<Entry>(key, keyTok.isString(), std::move(tokens), keyTok.pos()));
    }

    // ---- values -------------------------------------------------------------------------
    std::vector<Token> readValue(Dictionary& d, Source& s, const Token& keyTok, Token tok,
                                 std::unique_ptr<Dictionary>& copied)
    {
        const std::string& key = keyTok.text();
        std::vector<Token> out;
        std::vector<Token> open; // the unclosed ( [ {
        bool have = true;
        bool firstRaw = true;
        for (;;)
        {
            if (!have && !s.lexer.next(tok))
            {
                const SourcePos& last = out.empty() ? keyTok.pos() : out.back().pos();
                if (!open.empty())
                {
                    fail("premature end of file in entry '" + key + "': '" +
                             std::string(1, open.back().punctuation()) + "' opened at line " +
                             std::to_string(open.back().line()) + " is not closed",
                         open.back().pos(), key);
                }
                fail("premature end of file in entry '" + key + "' (missing ';')", last, key);
            }
            have = false;
            const bool isFirst = firstRaw;
            firstRaw = false;
            if (tok.isPunctuation())
            {
                const char c = tok.punctuation();
                if (c == ';' && open.empty())
                {
                    break;
                }
                // Only () and {} must balance, as in OpenFOAM: dimension sets such as
                // [kg/m^3] hold words like "m^3]".
                if (c == '(' || c == '{')
                {
                    if (open.size() >= maxBracketDepth)
                    {
                        fail("lists nested too deeply in entry '" + key + "'", tok.pos(), key);
                    }
                    open.push_back(tok);
                }
                else if (c == ')' || c == '}')
                {
                    if (open.empty())
                    {
                        if (c == '}')
                        {
                            const SourcePos& last = out.empty() ? keyTok.pos() : out.back().pos();
                            fail("missing ';' after entry '" + key + "' (found '}')", last, key);
                        }
                        fail(std::string("unbalanced '") + c + "' in entry '" + key + "'",
                             tok.pos(), key);
                    }
                    const char o = open.back().punctuation();
                    const char want = o == '(' ? ')' : '}';
                    if (c != want)
                    {
                        fail(std::string("'") + c + "' does not match '" + o + "' opened at line " +
                                 std::to_string(open.back().line()) + " in entry '" + key + "'",
                             tok.pos(), key);
                    }
                    open.pop_back();
                }
                out.push_back(std::move(tok));
            }
            else if (tok.isVariable())
            {
                const Entry* e = resolve(d, tok, key);
                if (!e)
                {
                    out.push_back(environmentToken(d, tok, key));
                }
                else if (e->isDict())
                {
                    Token after;
                    const bool more = s.lexer.next(after);
                    if (isFirst && more && after.isPunctuation(';'))
                    {
                        charge(e->dict().size() + 1, tok.pos());
                        copied = std::make_unique<Dictionary>(e->dict());
                        return {};
                    }
                    // A dictionary inside a value: its tokens in braces.
                    const std::string text = dictionaryTokensText(e->dict());
                    DictionaryLexer sub(text, tok.pos().file);
                    out.push_back(Token::makePunctuation('{', tok.pos()));
                    Token x;
                    while (sub.next(x))
                    {
                        x.setPos(tok.pos());
                        out.push_back(std::move(x));
                    }
                    out.push_back(Token::makePunctuation('}', tok.pos()));
                    charge(out.size(), tok.pos());
                    if (more)
                    {
                        tok = std::move(after);
                        have = true;
                    }
                }
                else
                {
                    charge(e->tokens().size(), tok.pos());
                    for (const Token& x : e->tokens())
                    {
                        out.push_back(x);
                        out.back().setPos(tok.pos());
                    }
                }
            }
            else if (tok.isDirective())
            {
                valueDirective(d, s, tok, key, out);
            }
            else
            {
                out.push_back(std::move(tok));
            }
        }
        checkListSizes(out, key);
        return out;
    }

    // Skips one list element starting at i; returns the index after it.
    static std::size_t skipGroup(const std::vector<Token>& t, std::size_t i)
    {
        int depth = 0;
        for (; i < t.size(); ++i)
        {
            const Token& x = t[i];
            if (x.isPunctuation('(') || x.isPunctuation('[') || x.isPunctuation('{'))
            {
                ++depth;
            }
            else if (x.isPunctuation(')') || x.isPunctuation(']') || x.isPunctuation('}'))
            {
                if (--depth == 0)
                {
                    return i + 1;
                }
            }
        }
        return i;
    }

    static bool opens(const Token& x)
    {
        return x.isPunctuation('(') || x.isPunctuation('[') || x.isPunctuation('{');
    }

    // Checks "N(...)" (no blank between N and '(') and "List<T> N (...)": the number of elements
    // must be N.  Elements are single tokens, bracketed groups, "M(...)"/"M{...}" sub-lists and
    // "name {...}" dictionaries.
    static void checkListSizes(const std::vector<Token>& t, const std::string& key)
    {
        for (std::size_t i = 0; i + 1 < t.size(); ++i)
        {
            if (!t[i].isLabel() || !t[i + 1].isPunctuation('('))
            {
                continue;
            }
            const bool typed = i > 0 && t[i - 1].isWord() && t[i - 1].text().rfind("List<", 0) == 0;
            if (t[i + 1].spaced() && !typed)
            {
                continue;
            }
            long long count = 0;
            std::size_t j = i + 2;
            while (j < t.size() && !t[j].isPunctuation(')'))
            {
                if (opens(t[j]))
                {
                    j = skipGroup(t, j);
                }
                else if ((t[j].isLabel() || t[j].isWord()) && j + 1 < t.size() && opens(t[j + 1]) &&
                         (t[j].isWord() ? t[j + 1].isPunctuation('{') : true))
                {
                    j = skipGroup(t, j + 1);
                }
                else
                {
                    ++j;
                }
                ++count;
            }
            if (count != t[i].labelValue())
            {
                fail("list size " + std::to_string(t[i].labelValue()) + " in entry '" + key +
                         "' does not match the " + std::to_string(count) + " elements read",
                     t[i].pos(), key);
            }
        }
    }

    // ---- macros ---------------------------------------------------------------------------
    // The name of a $variable without '$' and braces; "${a${b}}" has its inner variables
    // expanded first (OpenFOAM's recursive substitution).
    std::string variableName(const Dictionary& d, const Token& var)
    {
        std::string name = var.text().substr(1);
        if (name.size() >= 2 && name.front() == '{' && name.back() == '}')
        {
            name = name.substr(1, name.size() - 2);
            if (name.find('$') != std::string::npos)
            {
                name = expandString(d, name, var.pos(), true);
            }
        }
        return name;
    }

    const Entry* resolve(const Dictionary& d, const Token& var, const std::string& key)
    {
        const std::string name = variableName(d, var);
        if (name.empty())
        {
            fail("empty variable name " + var.text(), var.pos(), key);
        }
        return d.findScoped(name);
    }

    std::optional<std::string> special(const std::string& name) const
    {
        if (name == "FOAM_CASE")
        {
            return caseDir_.string();
        }
        if (name == "FOAM_CASENAME")
        {
            return caseDir_.filename().string();
        }
        if (name == "FOAM_EXECUTABLE" && !std::getenv("FOAM_EXECUTABLE"))
        {
            // OpenFOAM applications set it to their own name.
            return std::string("scourSPH");
        }
        if (const char* v = std::getenv(name.c_str()))
        {
            return std::string(v);
        }
        if (name == "WM_PROJECT_DIR" || name == "FOAM_ETC")
        {
            const fs::path etc = etcDir();
            if (!etc.empty())
            {
                return name == "FOAM_ETC" ? etc.string() : etc.parent_path().string();
            }
        }
        return std::nullopt;
    }

    Token environmentToken(const Dictionary& d, const Token& var, const std::string& key)
    {
        const std::string name = variableName(d, var);
        const std::optional<std::string> value = special(name);
        if (!value)
        {
            fail("undefined variable " + var.text() + " in dictionary \"" + d.name() + "\"",
                 var.pos(), key.empty() ? name : key);
        }
        Token t = isValidWord(*value) ? Token::makeWord(*value) : Token::makeString(*value);
        t.setPos(var.pos());
        return t;
    }

    void substituteKeyword(Dictionary& d, const Token& var)
    {
        const Entry* e = resolve(d, var, "");
        if (!e)
        {
            // OpenFOAM ignores an undefined $variable used as a keyword (e.g. the tutorials'
            // "${_${FOAM_EXECUTABLE}};" selecting optional settings).
            return;
        }
        if (!e->isDict())
        {
            fail("variable " + var.text() + " used as a keyword is not a dictionary", var.pos(),
                 variableName(d, var));
        }
        const Dictionary copy(e->dict());
        charge(copy.size() + 1, var.pos());
        for (std::size_t i = 0; i < copy.size(); ++i)
        {
            addEntry(d, std::make_unique<Entry>(copy.entry(i)));
        }
    }

    // Expands $var, ${var} and <case>/<system>/<constant>/<etc> in a file name or expression.
    std::string expandString(const Dictionary& d, const std::string& text, const SourcePos& pos,
                             bool forExpression)
    {
        std::string out;
        for (std::size_t i = 0; i < text.size();)
        {
            const char c = text[i];
            if (c == '$' && i + 1 < text.size())
            {
                std::string name;
                std::size_t j = i + 1;
                if (text[j] == '{')
                {
                    const std::size_t close = text.find('}', j);
                    if (close == std::string::npos)
                    {
                        fail("unterminated ${ in \"" + text + "\"", pos, "");
                    }
                    name = text.substr(j + 1, close - j - 1);
                    j = close + 1;
                }
                else
                {
                    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) ||
                                               text[j] == '_' || text[j] == '.' || text[j] == ':'))
                    {
                        ++j;
                    }
                    name = text.substr(i + 1, j - i - 1);
                    while (!name.empty() && name.back() == '.')
                    {
                        name.pop_back();
                        --j;
                    }
                }
                if (name.empty())
                {
                    out += c;
                    ++i;
                    continue;
                }
                const Entry* e = d.findScoped(name);
                if (e && !e->isDict())
                {
                    out += tokensToString(e->tokens());
                }
                else if (const std::optional<std::string> v = special(name); v && !e)
                {
                    out += *v;
                }
                else
                {
                    fail("undefined variable $" + name + " in \"" + text + "\"", pos, name);
                }
                i = j;
            }
            else if (c == '<' && !forExpression)
            {
                const std::size_t close = text.find('>', i);
                const std::string tag =
                    close == std::string::npos ? "" : text.substr(i + 1, close - i - 1);
                if (tag == "case" || tag == "system" || tag == "constant")
                {
                    out += (tag == "case" ? caseDir_ : caseDir_ / tag).string();
                    i = close + 1;
                }
                else if (tag == "etc")
                {
                    out += etcDir().string();
                    i = close + 1;
                }
                else
                {
                    out += c;
                    ++i;
                }
            }
            else
            {
                out += c;
                ++i;
            }
        }
        return out;
    }

    // ---- directives -----------------------------------------------------------------------
    [[noreturn]] static void unsupported(const Token& t)
    {
        fail("unsupported directive " + t.text() +
                 " (needs OpenFOAM's run-time compiler, which Debian's OpenFOAM cannot run "
                 "either)",
             t.pos(), t.text());
    }

    Token nextToken(Source& s, const Token& after, const char* what)
    {
        Token t;
        if (!s.lexer.next(t))
        {
            fail("premature end of file after " + after.text() + ": expected " + what, after.pos(),
                 after.text());
        }
        return t;
    }

    std::string fileNameArgument(Dictionary& d, Source& s, const Token& directiveTok)
    {
        const Token t = nextToken(s, directiveTok, "a file name");
        if (!t.isWordOrString())
        {
            fail(directiveTok.text() + ": expected a file name, found " + t.describe(), t.pos(),
                 directiveTok.text());
        }
        return expandString(d, t.text(), t.pos(), false);
    }

    static fs::path etcDir()
    {
        if (const char* dir = std::getenv("WM_PROJECT_DIR"); dir && *dir)
        {
            return fs::path(dir) / "etc";
        }
        const fs::path fallback = "/usr/share/openfoam/etc";
        std::error_code ec;
        return fs::is_directory(fallback, ec) ? fallback : fs::path();
    }

    void includeFile(Dictionary& d, const fs::path& path, const Token& at, int depth, bool optional)
    {
        if (!fileOrGzExists(path))
        {
            if (optional)
            {
                return;
            }
            fail(at.text() + ": cannot open include file \"" + path.string() + "\"", at.pos(),
                 at.text());
        }
        const fs::path normal = path.lexically_normal();
        if (std::find(stack_.begin(), stack_.end(), normal) != stack_.end())
        {
            fail(at.text() + ": include cycle: \"" + normal.string() + "\" includes itself",
                 at.pos(), at.text());
        }
        if (depth + 1 > maxDepth)
        {
            fail("includes nested too deeply", at.pos(), at.text());
        }
        FileContents contents;
        try
        {
            contents = readFileContents(path);
        }
        catch (const FatalError& e)
        {
            fail(at.text() + ": " + e.message(), at.pos(), at.text());
        }
        const auto file = std::make_shared<const std::string>(contents.path.string());
        stack_.push_back(normal);
        readText(d, contents.bytes, file, contents.path.parent_path(), depth + 1, false);
        stack_.pop_back();
    }

    fs::path resolveInclude(const std::string& name, const Source& s) const
    {
        const fs::path p(name);
        return p.is_absolute() ? p : s.dir / p;
    }

    void directive(Dictionary& d, Source& s, const Token& t, int depth)
    {
        const std::string& name = t.text();
        if (name == "#include" || name == "#sinclude" || name == "#includeIfPresent")
        {
            const std::string file = fileNameArgument(d, s, t);
            includeFile(d, resolveInclude(file, s), t, depth, name != "#include");
        }
        else if (name == "#includeEtc" || name == "#sincludeEtc")
        {
            const std::string file = fileNameArgument(d, s, t);
            const fs::path etc = etcDir();
            const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : etc / file;
            if (etc.empty() && !fs::path(file).is_absolute())
            {
                if (name == "#sincludeEtc")
                {
                    return;
                }
                fail("#includeEtc: no OpenFOAM etc directory (set WM_PROJECT_DIR)", t.pos(), name);
            }
            includeFile(d, path, t, depth, name == "#sincludeEtc");
        }
        else if (name == "#includeFunc")
        {
            includeFunc(d, s, t, depth);
        }
        else if (name == "#inputMode")
        {
            const Token m = nextToken(s, t, "an input mode");
            const std::string& w = m.text();
            if (w == "merge" || w == "default")
            {
                mode_ = Dictionary::InputMode::Merge;
            }
            else if (w == "overwrite")
            {
                mode_ = Dictionary::InputMode::Overwrite;
            }
            else if (w == "protect")
            {
                mode_ = Dictionary::InputMode::Protect;
            }
            else if (w == "warn")
            {
                mode_ = Dictionary::InputMode::Warn;
            }
            else if (w == "error")
            {
                mode_ = Dictionary::InputMode::Error;
            }
            else
            {
                fail("#inputMode: unknown mode " + m.describe() +
                         " (expected merge, overwrite, protect, warn, error or default)",
                     m.pos(), name);
            }
        }
        else if (name == "#default")
        {
            oneShot_ = Dictionary::InputMode::Protect;
        }
        else if (name == "#overwrite")
        {
            oneShot_ = Dictionary::InputMode::Overwrite;
        }
        else if (name == "#merge")
        {
            oneShot_ = Dictionary::InputMode::Merge;
        }
        else if (name == "#warn")
        {
            oneShot_ = Dictionary::InputMode::Warn;
        }
        else if (name == "#error")
        {
            oneShot_ = Dictionary::InputMode::Error;
        }
        else if (name == "#remove")
        {
            removeDirective(d, s, t);
        }
        else if (name == "#if" || name == "#ifeq")
        {
            const bool value = name == "#if" ? ifCondition(d, s, t) : ifeqCondition(d, s, t);
            s.conditionals.push_back({value});
            if (!value)
            {
                skipBranch(d, s, t);
            }
        }
        else if (name == "#else" || name == "#elif")
        {
            if (s.conditionals.empty())
            {
                fail(name + " without #if", t.pos(), name);
            }
            if (name == "#elif")
            {
                // The condition is read (and ignored): an earlier branch was taken.
                nextToken(s, t, "a condition");
            }
            // The branch before was taken: skip to #endif.
            skipToEndif(s, t);
            s.conditionals.pop_back();
        }
        else if (name == "#endif")
        {
            if (s.conditionals.empty())
            {
                fail("#endif without #if", t.pos(), name);
            }
            s.conditionals.pop_back();
        }
        else if (name == "#calc" || name == "#codeStream")
        {
            unsupported(t);
        }
        else
        {
            fail("unknown directive " + name, t.pos(), name);
        }
    }

    void removeDirective(Dictionary& d, Source& s, const Token& t)
    {
        std::vector<Token> keys;
        const Token first = nextToken(s, t, "a keyword or a list of keywords");
        if (first.isPunctuation('('))
        {
            for (;;)
            {
                Token k = nextToken(s, t, "')'");
                if (k.isPunctuation(')'))
                {
                    break;
                }
                keys.push_back(std::move(k));
            }
        }
        else
        {
            keys.push_back(first);
        }
        for (const Token& k : keys)
        {
            if (!k.isWordOrString())
            {
                fail("#remove: expected a keyword, found " + k.describe(), k.pos(), "#remove");
            }
            d.remove(k.text(), k.isString());
        }
    }

    // The value of a condition token: a switch word, a number, or a $variable holding one.
    bool truth(const Dictionary& d, const Token& t, const std::string& directiveName)
    {
        Token v = t;
        if (t.isVariable())
        {
            const Entry* e = resolve(d, t, directiveName);
            if (e && !e->isDict() && e->tokens().size() == 1)
            {
                v = e->tokens().front();
            }
            else if (!e)
            {
                v = environmentToken(d, t, directiveName);
            }
            else
            {
                fail(directiveName + ": " + t.text() + " is not a single value", t.pos(),
                     directiveName);
            }
        }
        if (v.isNumber())
        {
            return v.number() != 0;
        }
        if (v.isWordOrString())
        {
            static const char* const trueNames[] = {"yes", "on", "true", "y", "t"};
            static const char* const falseNames[] = {"no", "off", "false", "n", "f", "none", ""};
            for (const char* n : trueNames)
            {
                if (v.text() == n)
                {
                    return true;
                }
            }
            for (const char* n : falseNames)
            {
                if (v.text() == n)
                {
                    return false;
                }
            }
        }
        fail(directiveName + ": cannot use " + v.describe() + " as a condition", t.pos(),
             directiveName);
    }

    bool ifCondition(Dictionary& d, Source& s, const Token& t)
    {
        Token c = nextToken(s, t, "a condition");
        if (c.isDirective() && c.text() == "#eval")
        {
            std::vector<Token> value;
            valueDirective(d, s, c, "#if", value);
            return value.front().number() != 0;
        }
        return truth(d, c, t.text());
    }

    Token expandedValue(const Dictionary& d, const Token& t, const std::string& directiveName)
    {
        if (!t.isVariable())
        {
            return t;
        }
        const Entry* e = resolve(d, t, directiveName);
        if (!e)
        {
            return environmentToken(d, t, directiveName);
        }
        if (e->isDict() || e->tokens().size() != 1)
        {
            fail(directiveName + ": " + t.text() + " is not a single value", t.pos(),
                 directiveName);
        }
        return e->tokens().front();
    }

    bool ifeqCondition(Dictionary& d, Source& s, const Token& t)
    {
        const Token a = expandedValue(d, nextToken(s, t, "two values"), t.text());
        const Token b = expandedValue(d, nextToken(s, t, "two values"), t.text());
        if (a.isNumber() && b.isNumber())
        {
            return a.number() == b.number();
        }
        return a.toString() == b.toString() ||
               (a.isWordOrString() && b.isWordOrString() && a.text() == b.text());
    }

    // After a false condition: skips tokens to the matching #else (whose branch is then read),
    // #elif (whose condition is tested) or #endif.
    void skipBranch(Dictionary& d, Source& s, const Token& start)
    {
        int nested = 0;
        Token t;
        for (;;)
        {
            if (!s.lexer.next(t))
            {
                fail(start.text() + " without #endif (premature end of file)", start.pos(),
                     start.text());
            }
            if (!t.isDirective())
            {
                continue;
            }
            const std::string& n = t.text();
            if (n == "#if" || n == "#ifeq")
            {
                ++nested;
            }
            else if (n == "#endif")
            {
                if (nested == 0)
                {
                    s.conditionals.pop_back();
                    return;
                }
                --nested;
            }
            else if (nested == 0 && n == "#else")
            {
                return;
            }
            else if (nested == 0 && n == "#elif")
            {
                if (ifCondition(d, s, t))
                {
                    return;
                }
            }
        }
    }

    static void skipToEndif(Source& s, const Token& start)
    {
        int nested = 0;
        Token t;
        for (;;)
        {
            if (!s.lexer.next(t))
            {
                fail(start.text() + " without #endif (premature end of file)", start.pos(),
                     start.text());
            }
            if (!t.isDirective())
            {
                continue;
            }
            if (t.text() == "#if" || t.text() == "#ifeq")
            {
                ++nested;
            }
            else if (t.text() == "#endif")
            {
                if (nested == 0)
                {
                    return;
                }
                --nested;
            }
        }
    }

    void valueDirective(Dictionary& d, Source& s, const Token& t, const std::string& key,
                        std::vector<Token>& out)
    {
        const std::string& name = t.text();
        if (name == "#eval")
        {
            std::string text;
            int line = t.line();
            if (!s.lexer.readBracedText(text, line))
            {
                const Token e = nextToken(s, t, "an expression");
                if (!(e.isVerbatim() || e.isString()))
                {
                    fail("#eval: expected {expression}, \"expression\" or #{expression#}, found " +
                             e.describe(),
                         e.pos(), key);
                }
                text = e.text();
            }
            const std::string expanded = expandString(d, text, t.pos(), true);
            const double v = evaluateExpression(expanded, t.file(), t.line());
            out.push_back(Token::makeScalar(v, t.pos()));
            return;
        }
        if (name == "#calc" || name == "#codeStream")
        {
            unsupported(t);
        }
        if (name == "#include" || name == "#sinclude" || name == "#includeIfPresent" ||
            name == "#includeEtc")
        {
            // An include inside a value inserts the file's tokens (e.g. "value #include "faces";").
            const std::string file = fileNameArgument(d, s, t);
            fs::path path = name == "#includeEtc" ? etcDir() / file : resolveInclude(file, s);
            includeTokens(d, path, t, key, name == "#sinclude" || name == "#includeIfPresent", out,
                          0);
            return;
        }
        fail("directive " + name + " is not allowed in the value of entry '" + key + "'", t.pos(),
             key);
    }

    void includeTokens(const Dictionary& d, const fs::path& path, const Token& at,
                       const std::string& key, bool optional, std::vector<Token>& out, int depth)
    {
        if (!fileOrGzExists(path))
        {
            if (optional)
            {
                return;
            }
            fail(at.text() + ": cannot open include file \"" + path.string() + "\"", at.pos(), key);
        }
        if (depth > 16)
        {
            fail(at.text() + ": includes inside a value nested too deeply (an include cycle?)",
                 at.pos(), key);
        }
        FileContents contents;
        try
        {
            contents = readFileContents(path);
        }
        catch (const FatalError& e)
        {
            fail(at.text() + ": " + e.message(), at.pos(), key);
        }
        const auto file = std::make_shared<const std::string>(contents.path.string());
        DictionaryLexer lexer(contents.bytes, file);
        Token x;
        while (lexer.next(x))
        {
            if (x.isVariable())
            {
                const Entry* e = resolve(d, x, key);
                if (!e)
                {
                    out.push_back(environmentToken(d, x, key));
                }
                else if (!e->isDict())
                {
                    charge(e->tokens().size(), x.pos());
                    out.insert(out.end(), e->tokens().begin(), e->tokens().end());
                }
                else
                {
                    fail("dictionary variable " + x.text() + " inside an included value", x.pos(),
                         key);
                }
            }
            else if (x.isDirective() && x.text() == "#include")
            {
                Token f;
                if (!lexer.next(f) || !f.isWordOrString())
                {
                    fail("#include: expected a file name", x.pos(), key);
                }
                includeTokens(
                    d, contents.path.parent_path() / expandString(d, f.text(), f.pos(), false), x,
                    key, false, out, depth + 1);
            }
            else
            {
                charge(1, x.pos());
                out.push_back(std::move(x));
            }
        }
    }

    // #includeFunc name(arg1, arg2, key=value): the function object dictionary from the case's
    // system/ directory or etc/caseDicts/postProcessing, with its field(s) set from the
    // positional arguments and the named arguments set as entries, merged in as "name(args)".
    void includeFunc(Dictionary& d, Source& s, const Token& t, int depth)
    {
        const Token arg = nextToken(s, t, "a function name");
        if (!arg.isWordOrString())
        {
            fail("#includeFunc: expected a function name, found " + arg.describe(), arg.pos(),
                 t.text());
        }
        const std::string& nameArgs = arg.text();
        const std::size_t paren = nameArgs.find('(');
        const std::string funcName = nameArgs.substr(0, paren);
        std::vector<std::string> args;
        std::vector<std::pair<std::string, std::string>> named;
        if (paren != std::string::npos)
        {
            const std::size_t close = nameArgs.rfind(')');
            if (close == std::string::npos || close < paren)
            {
                fail("#includeFunc: missing ')' in " + nameArgs, arg.pos(), t.text());
            }
            const std::string inner = nameArgs.substr(paren + 1, close - paren - 1);
            int nest = 0;
            std::string cur;
            auto flush = [&]()
            {
                const auto b = cur.find_first_not_of(" \t\n");
                const auto e = cur.find_last_not_of(" \t\n");
                const std::string a = b == std::string::npos ? "" : cur.substr(b, e - b + 1);
                if (!a.empty())
                {
                    const std::size_t eq = a.find('=');
                    if (eq != std::string::npos)
                    {
                        named.emplace_back(a.substr(0, eq), a.substr(eq + 1));
                    }
                    else
                    {
                        args.push_back(a);
                    }
                }
                cur.clear();
            };
            for (const char c : inner)
            {
                if (c == '(')
                {
                    ++nest;
                }
                else if (c == ')')
                {
                    --nest;
                }
                if (c == ',' && nest == 0)
                {
                    flush();
                }
                else
                {
                    cur += c;
                }
            }
            flush();
        }
        const fs::path file = findFunctionFile(funcName);
        if (file.empty())
        {
            fail("#includeFunc: cannot find the function object file '" + funcName +
                     "' in the case's system/ or in etc/caseDicts/postProcessing",
                 arg.pos(), t.text());
        }
        FileContents contents = readFileContents(file);
        Dictionary funcDict(contents.path.string());
        {
            const auto fileName = std::make_shared<const std::string>(contents.path.string());
            Reader sub(caseDir_);
            sub.stack_ = stack_;
            sub.readText(funcDict, contents.bytes, fileName, contents.path.parent_path(), depth + 1,
                         false);
        }
        auto words = [&](const std::string& text)
        {
            std::vector<Token> toks;
            DictionaryLexer lx(text, arg.pos().file);
            Token x;
            while (lx.next(x))
            {
                x.setPos(arg.pos());
                toks.push_back(std::move(x));
            }
            return toks;
        };
        // A word list as OpenFOAM writes one: "N(a b ...)".
        auto listOf = [&](const std::vector<std::string>& items)
        {
            Token open = Token::makePunctuation('(', arg.pos());
            open.setSpaced(false);
            std::vector<Token> toks{
                Token::makeLabel(static_cast<long long>(items.size()), arg.pos()), open};
            for (const auto& a : items)
            {
                for (Token& x : words(a))
                {
                    toks.push_back(std::move(x));
                }
            }
            toks.push_back(Token::makePunctuation(')', arg.pos()));
            return toks;
        };
        // As OpenFOAM v1912: one argument sets both "field" and "fields", several set "fields".
        if (args.size() == 1)
        {
            funcDict.set("field", words(args[0]));
        }
        if (!args.empty())
        {
            funcDict.set("fields", listOf(args));
        }
        for (const auto& [k, v] : named)
        {
            const std::string text = k + " " + v + ";";
            Dictionary one = Dictionary::parse(text, arg.file());
            for (std::size_t i = 0; i < one.size(); ++i)
            {
                funcDict.add(std::make_unique<Entry>(one.entry(i)),
                             Dictionary::InputMode::Overwrite);
            }
        }
        // The entry name is the call with the characters a word cannot hold removed.
        std::string entryName;
        for (const char c : nameArgs)
        {
            if (!(c == ' ' || c == '\t' || c == '\n' || c == '"' || c == '\'' || c == '/' ||
                  c == ';' || c == '{' || c == '}'))
            {
                entryName += c;
            }
        }
        funcDict.setPos(arg.pos());
        addEntry(d, std::make_unique<Entry>(entryName, false,
                                            std::make_unique<Dictionary>(std::move(funcDict)),
                                            arg.pos()));
    }

    fs::path findFunctionFile(const std::string& funcName) const
    {
        std::error_code ec;
        if (funcName.empty() || funcName.find('/') != std::string::npos)
        {
            return {};
        }
        const fs::path inCase = caseDir_ / "system" / funcName;
        if (fs::is_regular_file(inCase, ec))
        {
            return inCase;
        }
        const fs::path root = etcDir() / "caseDicts" / "postProcessing";
        if (etcDir().empty() || !fs::is_directory(root, ec))
        {
            return {};
        }
        for (fs::recursive_directory_iterator it(root, ec), end; it != end; it.increment(ec))
        {
            if (ec)
            {
                break;
            }
            if (it->path().filename() == funcName && it->is_regular_file(ec))
            {
                return it->path();
            }
        }
        return {};
    }

    fs::path caseDir_;
    Dictionary::InputMode mode_ = Dictionary::InputMode::Merge;
    std::optional<Dictionary::InputMode> oneShot_;
    std::size_t used_ = 0;
    std::vector<fs::path> stack_;
};

// The case directory of a file: the nearest ancestor directory that has a system/ folder, else
// the parent of the file's directory (system/controlDict -> the case).
fs::path caseDirectoryOf(const fs::path& file)
{
    std::error_code ec;
    const fs::path dir = file.parent_path();
    for (fs::path p = dir; !p.empty(); p = p.parent_path())
    {
        if (fs::is_directory(p / "system", ec))
        {
            return p;
        }
        if (p == p.root_path())
        {
            break;
        }
    }
    return dir.parent_path();
}
} // namespace

Dictionary Dictionary::read(const fs::path& file)
{
    const fs::path path = fs::absolute(file).lexically_normal();
    FileContents contents = readFileContents(path);
    Dictionary dict(path.string());
    const std::string used =
        contents.path.string() == path.string() ? path.string() : contents.path.string();
    const auto name = std::make_shared<const std::string>(used);
    Reader reader(caseDirectoryOf(path));
    reader.readText(dict, contents.bytes, name, path.parent_path(), 0, true);
    if (dict.startLine() == 0)
    {
        dict.setPos(SourcePos{name, 1});
    }
    return dict;
}

Dictionary Dictionary::parse(std::string_view text, const std::string& fileName)
{
    Dictionary dict(fileName);
    const auto name = std::make_shared<const std::string>(fileName);
    const fs::path path(fileName);
    Reader reader(caseDirectoryOf(fs::absolute(path)));
    reader.readText(dict, text, name, fs::absolute(path).parent_path(), 0, true);
    if (dict.startLine() == 0)
    {
        dict.setPos(SourcePos{name, 1});
    }
    return dict;
}

} // namespace scour
