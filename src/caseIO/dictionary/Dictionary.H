#pragma once
// An OpenFOAM dictionary: an ordered list of entries "keyword value;" or "keyword { ... }",
// read from a case file with OpenFOAM's grammar and directives, looked up with typed getters, and
// written back in a form OpenFOAM's own tools read.  See DictionaryValues.H for the value types.
//
//   const Dictionary controlDict = Dictionary::read(caseDir / "system" / "controlDict");
//   const double endTime = controlDict.get<double>("endTime");
//   const int every = controlDict.getOrDefault<int>("writeInterval", 1);
//   const double dt = controlDict.getCheck<double>("deltaT", positive(), "> 0");
//   const Dictionary& p = Dictionary::read(fvSolution).subDict("solvers").subDict("p");
//
// Errors (all FatalIOError, in OpenFOAM's style, naming file, line and keyword):
//   * a missing keyword: `keyword endTime is undefined in dictionary "/case/system/controlDict"
//     at line 17`, where the line is the dictionary's startLine(): for a file, the line of its
//     first entry after the FoamFile header (as OpenFOAM's "from line N to line M" starts); for a
//     sub-dictionary, the line of its opening '{'.  Sub-dictionaries are named like OpenFOAM's,
//     "/case/system/fvSolution.solvers.p".
//   * a value of the wrong type names the entry's file and line, the keyword, what was expected
//     and the token found.
//
// Reading expands what OpenFOAM expands when it reads (so the result equals
// `foamDictionary -expand`): #include, #sinclude/#includeIfPresent, #includeEtc, #includeFunc,
// #inputMode, #default/#overwrite/#warn/#error/#merge, #remove, #eval, #if/#ifeq/#else/#endif,
// $macros ($a, $a.b, $:a.b, ${a.b}, ${/a}, ${../a}, $..a, $../a) and sibling-dictionary copies.
// #calc and #codeStream are refused with a FatalIOError (they need OpenFOAM's run-time compiler).

#include "dictionary/Token.H"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace scour
{

class KeyPattern; // dictionary/KeyPattern.H

class Dictionary;

// One entry: a keyword (a literal word, or a regular expression when the key was quoted) with
// either a token stream (a primitive entry) or a sub-dictionary.
class Entry
{
public:
    Entry(std::string keyword, bool isPattern, std::vector<Token> tokens, SourcePos pos);
    Entry(std::string keyword, bool isPattern, std::unique_ptr<Dictionary> dict, SourcePos pos);
    Entry(const Entry& other);
    Entry& operator=(const Entry& other) = delete;
    ~Entry();

    const std::string& keyword() const { return keyword_; }
    // True for a quoted key ("alpha.water.*"), matched as a POSIX extended regex against look-ups
    // (as OpenFOAM).
    bool isPattern() const { return pattern_; }
    bool isDict() const { return dict_ != nullptr; }

    // The sub-dictionary; FatalIOError when the entry is primitive.
    const Dictionary& dict() const;
    Dictionary& dict();
    // The value tokens of a primitive entry (empty for a dictionary entry).
    const std::vector<Token>& tokens() const { return tokens_; }
    std::vector<Token>& tokens() { return tokens_; }

    const SourcePos& pos() const { return pos_; }
    const std::string& file() const { return pos_.fileName(); }
    int line() const { return pos_.line; }

    // True when "key" equals the keyword or, for a pattern, the regex matches all of "key".
    bool matches(const std::string& key) const;

private:
    friend class Dictionary;
    std::string keyword_;
    bool pattern_ = false;
    std::shared_ptr<const KeyPattern> regex_;
    std::vector<Token> tokens_;
    std::unique_ptr<Dictionary> dict_;
    SourcePos pos_;
};

// Reads the values of a primitive entry's tokens for the typed getters; see DictionaryValues.H.
class TokenCursor
{
public:
    // "context" describes the entry for errors: keyword, dictionary name and entry position.
    TokenCursor(const std::vector<Token>& tokens, const std::string& keyword,
                const std::string& dictName, SourcePos entryPos);

    bool atEnd() const { return at_ >= tokens_.size(); }
    // The next token without consuming it; FatalIOError at the end ("expected <what>").
    const Token& peek(const char* expected) const;
    // Consumes and returns the next token; FatalIOError at the end.
    const Token& next(const char* expected);
    // Consumes the next token, which must be the punctuation c.
    void expect(char c);
    // FatalIOError "wrong token type ... expected <expected>, found <token>".
    [[noreturn]] void wrongType(const char* expected, const Token& found) const;
    [[noreturn]] void fail(const std::string& message, const SourcePos& pos) const;
    // FatalIOError unless every token was used ("excess tokens").
    void checkEnd() const;

    const std::string& keyword() const { return keyword_; }

private:
    const std::vector<Token>& tokens_;
    std::size_t at_ = 0;
    const std::string& keyword_;
    const std::string& dictName_;
    SourcePos entryPos_;
};

class Dictionary
{
public:
    // An empty dictionary named "name" (used as the file name in errors).
    explicit Dictionary(std::string name = "");
    Dictionary(const Dictionary& other);
    Dictionary(Dictionary&& other) noexcept;
    Dictionary& operator=(const Dictionary& other);
    Dictionary& operator=(Dictionary&& other) noexcept;
    ~Dictionary();

    // ---- Reading --------------------------------------------------------------------------
    // Reads a dictionary file (or "file.gz"), expanding directives and macros.  FatalIOError on
    // malformed input, naming file and line.  The dictionary is named by the absolute path.
    static Dictionary read(const std::filesystem::path& file);
    // Parses "text" as if it were the file "fileName" (relative #include paths are resolved
    // from fileName's directory).
    static Dictionary parse(std::string_view text, const std::string& fileName = "<string>");

    // ---- Identity -------------------------------------------------------------------------
    // Full name: the file path for a file, "<parent name>.<keyword>" for a sub-dictionary.
    const std::string& name() const { return name_; }
    // The file the dictionary (its opening) was read from.
    const std::string& file() const { return pos_.fileName(); }
    const SourcePos& pos() const { return pos_; }
    int startLine() const { return pos_.line; }
    int endLine() const { return endLine_; }
    const Dictionary* parent() const { return parent_; }
    const Dictionary& topDict() const;
    // The FoamFile header of a file, or nullptr (the header is not one of the entries).
    const Dictionary* header() const { return header_.get(); }
    void setHeader(const Dictionary& header);

    // ---- Entries --------------------------------------------------------------------------
    std::size_t size() const { return entries_.size(); }
    bool empty() const { return entries_.empty(); }
    // The i-th entry in order of insertion.
    const Entry& entry(std::size_t i) const { return *entries_[i]; }
    // All keywords in order (patterns included, as written).
    std::vector<std::string> keys(bool includePatterns = true) const;

    // Finds an entry: the literal keyword first, then the patterns from the last inserted to the
    // first (as OpenFOAM does).  nullptr when absent.  Does not search parent dictionaries.
    const Entry* findEntry(const std::string& key, bool patternMatch = true) const;
    Entry* findEntry(const std::string& key, bool patternMatch = true);
    // As findEntry, FatalIOError "keyword <key> is undefined in dictionary ..." when absent.
    const Entry& lookupEntry(const std::string& key, bool patternMatch = true) const;
    // FatalIOError "<message> in dictionary "<name>"" at the file and line of entry "key" (of
    // this dictionary when the entry is absent): the one way a reader rejects an entry's value.
    [[noreturn]] void failAt(const std::string& key, const std::string& message) const;
    bool found(const std::string& key, bool patternMatch = true) const
    {
        return findEntry(key, patternMatch) != nullptr;
    }
    // A scoped look-up as $macros do: "a", "a.b", ".a" (this), "..a" (parent), ":a.b" (top),
    // "/a/b" (top), "../a", "a/b".  The first component is also searched in parent dictionaries.
    const Entry* findScoped(const std::string& scopedKey) const;

    bool isDict(const std::string& key) const;
    const Dictionary* findDict(const std::string& key) const;
    Dictionary* findDict(const std::string& key);
    // FatalIOError when absent or not a dictionary.
    const Dictionary& subDict(const std::string& key) const;
    Dictionary& subDict(const std::string& key);
    // Raw token access to a primitive entry (FatalIOError when absent or a dictionary).
    const std::vector<Token>& tokens(const std::string& key) const;

    // ---- Typed look-ups (types: DictionaryValues.H) ----------------------------------------
    template <class T> T get(const std::string& key) const;
    template <class T> T getOrDefault(const std::string& key, const T& deflt) const;
    template <class T> bool readIfPresent(const std::string& key, T& value) const;
    // get<T>, then FatalIOError "... out of range: <validRange>" unless valid(value).
    template <class T, class Pred>
    T getCheck(const std::string& key, Pred valid, const std::string& validRange) const;
    template <class T, class Pred>
    T getCheckOrDefault(const std::string& key, const T& deflt, Pred valid,
                        const std::string& validRange) const;

    // Rejects the first keyword not in "allowed" (patterns and FoamFile are not checked) with
    // "unknown keyword 'endTme' in dictionary "..."; did you mean 'endTime'?" (the closest by
    // Levenshtein distance), at the entry's line.
    void checkKeywords(const std::vector<std::string>& allowed) const;
    // For dictionaries other programs read too (controlDict): a keyword in neither "read" nor
    // "otherValid" is only rejected, as checkKeywords does, when it lies within "maxDistance"
    // edits of a keyword in "read" (a misspelling of an entry this program reads); the rest
    // are left to the other programs.
    void checkMisspelt(const std::vector<std::string>& read,
                       const std::vector<std::string>& otherValid, std::size_t maxDistance) const;

    // ---- Building -------------------------------------------------------------------------
    // Adds or replaces (in place) a primitive entry.
    Entry& set(const std::string& key, std::vector<Token> tokens);
    template <class T> Entry& set(const std::string& key, const T& value);
    // Adds or replaces a sub-dictionary entry (a copy of "dict").
    Dictionary& setDict(const std::string& key, const Dictionary& dict);
    // The sub-dictionary "key", created empty when absent.
    Dictionary& subDictOrAdd(const std::string& key);
    // Removes the literal keyword (or, with patternMatch, all keys the regex "key" matches);
    // returns the number removed.
    std::size_t remove(const std::string& key, bool patternMatch = false);
    // Merges "other" into this dictionary: sub-dictionaries are merged, others replaced.
    void merge(const Dictionary& other);

    // ---- Writing --------------------------------------------------------------------------
    // The entries as OpenFOAM writes them (no header), scalars with "precision" significant
    // digits (0: shortest round-trip text).
    std::string toString(int precision = 0) const;
    // A whole file: OpenFOAM's banner, a FoamFile header (the stored header() if any, else
    // version 2.0, format ascii, the given class/location/object) and the entries.
    std::string toFileString(const std::string& className = "dictionary",
                             const std::string& object = "", const std::string& location = "",
                             int precision = 0) const;
    // Writes toFileString() atomically (streams/FileContents.H); object defaults to the
    // file name.
    void write(const std::filesystem::path& file, const std::string& className = "dictionary",
               const std::string& location = "", int precision = 0, bool compress = false) const;

    // ---- Internals used by the reader -----------------------------------------------------
    enum class InputMode
    {
        Merge,
        Overwrite,
        Protect,
        Warn,
        Error
    };
    // Adds an entry according to the input mode (merge: sub-dictionaries merge, others are
    // replaced in place).
    void add(std::unique_ptr<Entry> entry, InputMode mode = InputMode::Merge);
    void setName(std::string name);
    void setPos(SourcePos pos) { pos_ = std::move(pos); }
    void setEndLine(int line) { endLine_ = line; }
    void setParent(const Dictionary* parent) { parent_ = parent; }
    [[noreturn]] void failMissing(const std::string& key) const;

private:
    void reparentChildren();
    void rebuildIndex();
    Entry* findLiteral(const std::string& key) const;
    const Entry* findUp(const std::string& key, bool recursive) const;
    const Entry* findDotScoped(const std::string& key, bool recursive) const;
    const Entry* findSlashScoped(const std::string& key) const;
    void writeEntries(std::string& out, int indent, int precision) const;

    std::string name_;
    SourcePos pos_;
    int endLine_ = 0;
    const Dictionary* parent_ = nullptr;
    std::unique_ptr<Dictionary> header_;
    std::vector<std::unique_ptr<Entry>> entries_;
    std::unordered_map<std::string, Entry*> index_;
    std::vector<Entry*> patterns_; // in order of insertion
};

// Writes a primitive entry's tokens the way OpenFOAM does ("(0 0 0)", "3(1 2 3)", ...).
std::string tokensToString(const std::vector<Token>& tokens, int precision = 0);

// Predicates for getCheck.
inline auto positive()
{
    return [](double v) { return v > 0; };
}
inline auto nonNegative()
{
    return [](double v) { return v >= 0; };
}
inline auto between(double lo, double hi)
{
    return [lo, hi](double v) { return v >= lo && v <= hi; };
}
inline auto oneOf(std::vector<std::string> values)
{
    return [values](const std::string& v)
    {
        for (const auto& a : values)
        {
            if (a == v)
            {
                return true;
            }
        }
        return false;
    };
}

} // namespace scour

#include "dictionary/DictionaryValues.H"

namespace scour
{

template <class T> T Dictionary::get(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    if (e.isDict())
    {
        TokenCursor cursor(e.tokens(), e.keyword(), name_, e.pos());
        cursor.fail("entry '" + key + "' is a dictionary, expected " +
                        DictionaryValue<T>::typeName() + " in dictionary \"" + name_ + "\"",
                    e.pos());
    }
    TokenCursor cursor(e.tokens(), key, name_, e.pos());
    T value{};
    DictionaryValue<T>::read(cursor, value);
    cursor.checkEnd();
    return value;
}

template <class T> T Dictionary::getOrDefault(const std::string& key, const T& deflt) const
{
    return found(key) ? get<T>(key) : deflt;
}

template <class T> bool Dictionary::readIfPresent(const std::string& key, T& value) const
{
    if (!found(key))
    {
        return false;
    }
    value = get<T>(key);
    return true;
}

template <class T, class Pred>
T Dictionary::getCheck(const std::string& key, Pred valid, const std::string& validRange) const
{
    T value = get<T>(key);
    if (!valid(value))
    {
        const Entry& e = lookupEntry(key);
        TokenCursor cursor(e.tokens(), key, name_, e.pos());
        cursor.fail("entry '" + key + "' in dictionary \"" + name_ + "\" has the value " +
                        tokensToString(e.tokens()) + ", out of range: expected " + validRange,
                    e.pos());
    }
    return value;
}

template <class T, class Pred>
T Dictionary::getCheckOrDefault(const std::string& key, const T& deflt, Pred valid,
                                const std::string& validRange) const
{
    return found(key) ? getCheck<T>(key, valid, validRange) : deflt;
}

template <class T> Entry& Dictionary::set(const std::string& key, const T& value)
{
    std::vector<Token> tokens;
    DictionaryValue<T>::write(tokens, value);
    return set(key, std::move(tokens));
}

} // namespace scour
