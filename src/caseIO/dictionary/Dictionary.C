#include "dictionary/Dictionary.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <iostream>

namespace scour
{

// ---- Entry -----------------------------------------------------------------------------------

namespace
{
std::shared_ptr<const std::regex> compilePattern(const std::string& pattern, const SourcePos& pos,
                                                 const std::string& keyword)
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
    if (pattern.size() > 1000 || maxDepth > 32)
    {
        throw FatalIOError("regular expression key \"" + pattern.substr(0, 40) +
                               "...\" is too long or too deeply nested",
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
} // namespace

Entry::Entry(std::string keyword, bool isPattern, std::vector<Token> tokens, SourcePos pos)
    : keyword_(std::move(keyword)), pattern_(isPattern), tokens_(std::move(tokens)),
      pos_(std::move(pos))
{
    if (pattern_)
    {
        regex_ = compilePattern(keyword_, pos_, keyword_);
    }
}

Entry::Entry(std::string keyword, bool isPattern, std::unique_ptr<Dictionary> dict, SourcePos pos)
    : keyword_(std::move(keyword)), pattern_(isPattern), dict_(std::move(dict)),
      pos_(std::move(pos))
{
    if (pattern_)
    {
        regex_ = compilePattern(keyword_, pos_, keyword_);
    }
}

Entry::Entry(const Entry& other)
    : keyword_(other.keyword_), pattern_(other.pattern_), regex_(other.regex_),
      tokens_(other.tokens_),
      dict_(other.dict_ ? std::make_unique<Dictionary>(*other.dict_) : nullptr), pos_(other.pos_)
{
}

Entry::~Entry() = default;

const Dictionary& Entry::dict() const
{
    if (!dict_)
    {
        throw FatalIOError("entry '" + keyword_ + "' is not a dictionary", file(), line(),
                           keyword_);
    }
    return *dict_;
}

Dictionary& Entry::dict()
{
    return const_cast<Dictionary&>(static_cast<const Entry*>(this)->dict());
}

bool Entry::matches(const std::string& key) const
{
    if (key == keyword_)
    {
        return true;
    }
    return pattern_ && regex_ && std::regex_match(key, *regex_);
}

// ---- TokenCursor -----------------------------------------------------------------------------

TokenCursor::TokenCursor(const std::vector<Token>& tokens, const std::string& keyword,
                         const std::string& dictName, SourcePos entryPos)
    : tokens_(tokens), keyword_(keyword), dictName_(dictName), entryPos_(std::move(entryPos))
{
}

void TokenCursor::fail(const std::string& message, const SourcePos& pos) const
{
    const SourcePos& where = pos.line > 0 ? pos : entryPos_;
    throw FatalIOError(message, where.fileName(), where.line, keyword_);
}

const Token& TokenCursor::peek(const char* expected) const
{
    if (at_ >= tokens_.size())
    {
        const SourcePos& last = tokens_.empty() ? entryPos_ : tokens_.back().pos();
        fail("premature end of entry '" + keyword_ + "' in dictionary \"" + dictName_ +
                 "\": expected " + expected,
             last);
    }
    return tokens_[at_];
}

const Token& TokenCursor::next(const char* expected)
{
    const Token& t = peek(expected);
    ++at_;
    return t;
}

void TokenCursor::expect(char c)
{
    const std::string what = std::string("'") + c + "'";
    const Token& t = next(what.c_str());
    if (!t.isPunctuation(c))
    {
        wrongType(what.c_str(), t);
    }
}

void TokenCursor::wrongType(const char* expected, const Token& found) const
{
    fail("wrong token type in entry '" + keyword_ + "' of dictionary \"" + dictName_ +
             "\": expected " + expected + ", found " + found.describe(),
         found.pos());
}

void TokenCursor::checkEnd() const
{
    if (at_ < tokens_.size())
    {
        fail("excess tokens in entry '" + keyword_ + "' of dictionary \"" + dictName_ +
                 "\": unexpected " + tokens_[at_].describe() + " after the value",
             tokens_[at_].pos());
    }
}

// ---- Value conversions -------------------------------------------------------------------------

void DictionaryValue<bool>::read(TokenCursor& in, bool& value)
{
    const Token& t = in.next(typeName());
    if (t.isLabel() && (t.labelValue() == 0 || t.labelValue() == 1))
    {
        value = t.labelValue() == 1;
        return;
    }
    if (t.isWord())
    {
        static const char* const trueNames[] = {"yes", "on", "true", "y", "t"};
        static const char* const falseNames[] = {"no", "off", "false", "n", "f", "none"};
        for (const char* n : trueNames)
        {
            if (t.text() == n)
            {
                value = true;
                return;
            }
        }
        for (const char* n : falseNames)
        {
            if (t.text() == n)
            {
                value = false;
                return;
            }
        }
    }
    in.wrongType(typeName(), t);
}

void DictionaryValue<bool>::write(std::vector<Token>& out, bool value)
{
    out.push_back(Token::makeWord(value ? "true" : "false"));
}

long long IntegerValue::read(TokenCursor& in, long long lo, long long hi, const char* typeName)
{
    const Token& t = in.next(typeName);
    if (!t.isLabel())
    {
        in.wrongType(typeName, t);
    }
    if (t.labelValue() < lo || t.labelValue() > hi)
    {
        in.fail("label " + std::to_string(t.labelValue()) + " of entry '" + in.keyword() +
                    "' is out of the range of the integer type [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]",
                t.pos());
    }
    return t.labelValue();
}

void DictionaryValue<double>::read(TokenCursor& in, double& value)
{
    const Token& t = in.next(typeName());
    if (!t.isNumber())
    {
        in.wrongType(typeName(), t);
    }
    value = t.number();
}

void DictionaryValue<double>::write(std::vector<Token>& out, double value)
{
    out.push_back(Token::makeScalar(value));
}

void DictionaryValue<float>::read(TokenCursor& in, float& value)
{
    double v = 0;
    DictionaryValue<double>::read(in, v);
    value = static_cast<float>(v);
}

void DictionaryValue<float>::write(std::vector<Token>& out, float value)
{
    out.push_back(Token::makeScalar(static_cast<double>(value)));
}

void DictionaryValue<std::string>::read(TokenCursor& in, std::string& value)
{
    const Token& t = in.next(typeName());
    if (!t.isWordOrString())
    {
        in.wrongType(typeName(), t);
    }
    value = t.text();
}

void DictionaryValue<std::string>::write(std::vector<Token>& out, const std::string& value)
{
    out.push_back(isValidWord(value) ? Token::makeWord(value) : Token::makeString(value));
}

void DictionaryValue<Token>::read(TokenCursor& in, Token& value)
{
    value = in.next(typeName());
}

void DictionaryValue<Token>::write(std::vector<Token>& out, const Token& value)
{
    out.push_back(value);
}

long long ListValue::open(TokenCursor& in, bool& uniform)
{
    uniform = false;
    const Token& t = in.next("list");
    if (t.isPunctuation('('))
    {
        return -1;
    }
    if (t.isLabel())
    {
        if (t.labelValue() < 0)
        {
            in.fail("negative list size " + std::to_string(t.labelValue()) + " in entry '" +
                        in.keyword() + "'",
                    t.pos());
        }
        const Token& b = in.next("'(' or '{' after the list size");
        if (b.isPunctuation('('))
        {
            return t.labelValue();
        }
        if (b.isPunctuation('{'))
        {
            if (t.labelValue() > (1LL << 31))
            {
                in.fail("uniform list size " + std::to_string(t.labelValue()) + " is too large",
                        t.pos());
            }
            uniform = true;
            return t.labelValue();
        }
        in.wrongType("'(' or '{' after the list size", b);
    }
    in.wrongType("list", t);
}

bool ListValue::close(TokenCursor& in)
{
    if (in.peek("')'").isPunctuation(')'))
    {
        in.next("')'");
        return true;
    }
    return false;
}

void ListValue::expectClose(TokenCursor& in, char c)
{
    in.expect(c);
}

void ListValue::sizeMismatch(TokenCursor& in, long long announced, std::size_t read)
{
    in.fail("list size " + std::to_string(announced) + " of entry '" + in.keyword() +
                "' does not match the " + std::to_string(read) + " elements read",
            SourcePos{});
}

void ListValue::writeOpen(std::vector<Token>& out)
{
    out.push_back(Token::makePunctuation('('));
}

void ListValue::writeClose(std::vector<Token>& out)
{
    out.push_back(Token::makePunctuation(')'));
}

void DictionaryValue<Eigen::Vector3d>::read(TokenCursor& in, Eigen::Vector3d& value)
{
    std::array<double, 3> a{};
    DictionaryValue<std::array<double, 3>>::read(in, a);
    value = Eigen::Vector3d(a[0], a[1], a[2]);
}

void DictionaryValue<Eigen::Vector3d>::write(std::vector<Token>& out, const Eigen::Vector3d& value)
{
    DictionaryValue<std::array<double, 3>>::write(out, {value.x(), value.y(), value.z()});
}

// ---- Dictionary ------------------------------------------------------------------------------

Dictionary::Dictionary(std::string name) : name_(std::move(name)) {}

Dictionary::Dictionary(const Dictionary& other)
    : name_(other.name_), pos_(other.pos_), endLine_(other.endLine_), parent_(nullptr),
      header_(other.header_ ? std::make_unique<Dictionary>(*other.header_) : nullptr)
{
    entries_.reserve(other.entries_.size());
    for (const auto& e : other.entries_)
    {
        entries_.push_back(std::make_unique<Entry>(*e));
    }
    rebuildIndex();
    reparentChildren();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
    : name_(std::move(other.name_)), pos_(std::move(other.pos_)), endLine_(other.endLine_),
      parent_(other.parent_), header_(std::move(other.header_)),
      entries_(std::move(other.entries_)), index_(std::move(other.index_)),
      patterns_(std::move(other.patterns_))
{
    reparentChildren();
}

Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other)
    {
        Dictionary copy(other);
        *this = std::move(copy);
    }
    return *this;
}

Dictionary& Dictionary::operator=(Dictionary&& other) noexcept
{
    if (this != &other)
    {
        name_ = std::move(other.name_);
        pos_ = std::move(other.pos_);
        endLine_ = other.endLine_;
        parent_ = other.parent_;
        header_ = std::move(other.header_);
        entries_ = std::move(other.entries_);
        index_ = std::move(other.index_);
        patterns_ = std::move(other.patterns_);
        reparentChildren();
    }
    return *this;
}

Dictionary::~Dictionary() = default;

void Dictionary::reparentChildren()
{
    for (auto& e : entries_)
    {
        if (e->dict_)
        {
            e->dict_->parent_ = this;
        }
    }
}

void Dictionary::rebuildIndex()
{
    index_.clear();
    patterns_.clear();
    for (auto& e : entries_)
    {
        index_[e->keyword_] = e.get();
        if (e->pattern_)
        {
            patterns_.push_back(e.get());
        }
    }
}

void Dictionary::setName(std::string name)
{
    name_ = std::move(name);
    for (auto& e : entries_)
    {
        if (e->dict_)
        {
            e->dict_->setName(name_ + "." + e->keyword_);
        }
    }
}

const Dictionary& Dictionary::topDict() const
{
    const Dictionary* d = this;
    while (d->parent_)
    {
        d = d->parent_;
    }
    return *d;
}

void Dictionary::setHeader(const Dictionary& header)
{
    header_ = std::make_unique<Dictionary>(header);
    header_->parent_ = nullptr;
}

std::vector<std::string> Dictionary::keys(bool includePatterns) const
{
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& e : entries_)
    {
        if (includePatterns || !e->pattern_)
        {
            out.push_back(e->keyword_);
        }
    }
    return out;
}

Entry* Dictionary::findLiteral(const std::string& key) const
{
    const auto it = index_.find(key);
    return it == index_.end() ? nullptr : it->second;
}

const Entry* Dictionary::findEntry(const std::string& key, bool patternMatch) const
{
    if (Entry* e = findLiteral(key))
    {
        return e;
    }
    if (patternMatch)
    {
        for (auto it = patterns_.rbegin(); it != patterns_.rend(); ++it)
        {
            if ((*it)->matches(key))
            {
                return *it;
            }
        }
    }
    return nullptr;
}

Entry* Dictionary::findEntry(const std::string& key, bool patternMatch)
{
    return const_cast<Entry*>(static_cast<const Dictionary*>(this)->findEntry(key, patternMatch));
}

void Dictionary::failMissing(const std::string& key) const
{
    throw FatalIOError("keyword " + key + " is undefined in dictionary \"" + name_ + "\"", file(),
                       startLine(), key);
}

const Entry& Dictionary::lookupEntry(const std::string& key, bool patternMatch) const
{
    const Entry* e = findEntry(key, patternMatch);
    if (!e)
    {
        failMissing(key);
    }
    return *e;
}

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->isDict();
}

const Dictionary* Dictionary::findDict(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->isDict() ? e->dict_.get() : nullptr;
}

Dictionary* Dictionary::findDict(const std::string& key)
{
    Entry* e = findEntry(key);
    return e && e->isDict() ? e->dict_.get() : nullptr;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    if (!e.isDict())
    {
        throw FatalIOError("entry '" + key + "' in dictionary \"" + name_ +
                               "\" is not a sub-dictionary (found " +
                               (e.tokens().empty() ? std::string("an empty value")
                                                   : e.tokens().front().describe()) +
                               ")",
                           e.file(), e.line(), key);
    }
    return *e.dict_;
}

Dictionary& Dictionary::subDict(const std::string& key)
{
    return const_cast<Dictionary&>(static_cast<const Dictionary*>(this)->subDict(key));
}

const std::vector<Token>& Dictionary::tokens(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    if (e.isDict())
    {
        throw FatalIOError("entry '" + key + "' in dictionary \"" + name_ +
                               "\" is a dictionary, expected a primitive entry",
                           e.file(), e.line(), key);
    }
    return e.tokens();
}

namespace
{
std::size_t levenshtein(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}
} // namespace

void Dictionary::checkKeywords(const std::vector<std::string>& allowed) const
{
    for (const auto& e : entries_)
    {
        if (e->pattern_ || std::find(allowed.begin(), allowed.end(), e->keyword_) != allowed.end())
        {
            continue;
        }
        std::string message =
            "unknown keyword '" + e->keyword_ + "' in dictionary \"" + name_ + "\"";
        const std::string* best = nullptr;
        std::size_t bestDistance = 0;
        for (const auto& a : allowed)
        {
            const std::size_t d = levenshtein(e->keyword_, a);
            if (!best || d < bestDistance)
            {
                best = &a;
                bestDistance = d;
            }
        }
        if (best)
        {
            message += "; did you mean '" + *best + "'?";
        }
        throw FatalIOError(message, e->file(), e->line(), e->keyword_);
    }
}

void Dictionary::add(std::unique_ptr<Entry> entry, InputMode mode)
{
    if (entry->dict_)
    {
        entry->dict_->parent_ = this;
        entry->dict_->setName(name_ + "." + entry->keyword_);
    }
    Entry* existing = findLiteral(entry->keyword_);
    if (!existing)
    {
        Entry* raw = entry.get();
        entries_.push_back(std::move(entry));
        index_[raw->keyword_] = raw;
        if (raw->pattern_)
        {
            patterns_.push_back(raw);
        }
        return;
    }
    switch (mode)
    {
    case InputMode::Protect:
        return;
    case InputMode::Warn:
        std::cerr << "--> FOAM Warning : #inputMode warn: keeping the first entry '"
                  << entry->keyword_ << "' (line " << existing->line() << " of " << existing->file()
                  << "), ignoring the one at line " << entry->line() << " of " << entry->file()
                  << std::endl;
        return;
    case InputMode::Error:
        throw FatalIOError("duplicate entry '" + entry->keyword_ + "' in dictionary \"" + name_ +
                               "\" (first defined at line " + std::to_string(existing->line()) +
                               " of " + existing->file() + ")",
                           entry->file(), entry->line(), entry->keyword_);
    case InputMode::Merge:
        if (existing->dict_ && entry->dict_)
        {
            existing->dict_->merge(*entry->dict_);
            return;
        }
        break;
    case InputMode::Overwrite:
        break;
    }
    // Replace in place, keeping the position of the first definition (as OpenFOAM does).
    for (auto& e : entries_)
    {
        if (e.get() == existing)
        {
            e = std::move(entry);
            break;
        }
    }
    rebuildIndex();
}

void Dictionary::merge(const Dictionary& other)
{
    for (const auto& e : other.entries_)
    {
        add(std::make_unique<Entry>(*e), InputMode::Merge);
    }
}

Entry& Dictionary::set(const std::string& key, std::vector<Token> tokens)
{
    add(std::make_unique<Entry>(key, false, std::move(tokens), SourcePos{}), InputMode::Overwrite);
    Entry* e = findLiteral(key);
    if (!e)
    {
        throw FatalError("internal error: entry '" + key + "' lost after set");
    }
    return *e;
}

Dictionary& Dictionary::setDict(const std::string& key, const Dictionary& dict)
{
    add(std::make_unique<Entry>(key, false, std::make_unique<Dictionary>(dict), SourcePos{}),
        InputMode::Overwrite);
    Entry* e = findLiteral(key);
    if (!e || !e->dict_)
    {
        throw FatalError("internal error: dictionary '" + key + "' lost after setDict");
    }
    return *e->dict_;
}

Dictionary& Dictionary::subDictOrAdd(const std::string& key)
{
    Entry* e = findLiteral(key);
    if (e && e->dict_)
    {
        return *e->dict_;
    }
    Dictionary empty(name_ + "." + key);
    return setDict(key, empty);
}

std::size_t Dictionary::remove(const std::string& key, bool patternMatch)
{
    std::shared_ptr<const std::regex> re;
    if (patternMatch)
    {
        re = compilePattern(key, pos_, key);
    }
    const std::size_t before = entries_.size();
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [&](const std::unique_ptr<Entry>& e) {
                                      return e->keyword_ == key ||
                                             (re && std::regex_match(e->keyword_, *re));
                                  }),
                   entries_.end());
    rebuildIndex();
    return before - entries_.size();
}

} // namespace scour

namespace scour
{

// ---- Scoped look-ups ($macros)
// -------------------------------------------------------------------

const Entry* Dictionary::findUp(const std::string& key, bool recursive) const
{
    for (const Dictionary* d = this; d; d = recursive ? d->parent_ : nullptr)
    {
        if (const Entry* e = d->findEntry(key, true))
        {
            return e;
        }
    }
    return nullptr;
}

const Entry* Dictionary::findDotScoped(const std::string& key, bool recursive) const
{
    if (key.empty())
    {
        return nullptr;
    }
    if (key[0] == '.')
    {
        // ".x" is this dictionary, "..x" the parent, "...x" the grandparent, ...
        std::size_t dots = 1;
        const Dictionary* d = this;
        while (dots < key.size() && key[dots] == '.')
        {
            d = d->parent_;
            if (!d)
            {
                return nullptr;
            }
            ++dots;
        }
        return d->findDotScoped(key.substr(dots), false);
    }
    std::size_t pos = key.find('.');
    if (pos == std::string::npos)
    {
        return findUp(key, recursive);
    }
    // "a.b.c": the first word must be a dictionary; keys that contain dots themselves
    // ("alpha.water") are tried by extending the first word one component at a time.
    const Entry* e = findUp(key.substr(0, pos), recursive);
    while (!(e && e->isDict()))
    {
        pos = key.find('.', pos + 1);
        e = findUp(key.substr(0, pos), recursive);
        if (pos == std::string::npos)
        {
            return e;
        }
    }
    return e->dict().findDotScoped(key.substr(pos), false);
}

const Entry* Dictionary::findSlashScoped(const std::string& key) const
{
    const Dictionary* d = this;
    std::size_t at = 0;
    bool first = true;
    if (!key.empty() && key[0] == '/')
    {
        d = &topDict();
        at = 1;
        first = false;
    }
    for (;;)
    {
        const std::size_t slash = key.find('/', at);
        const std::string part = key.substr(at, slash == std::string::npos ? slash : slash - at);
        const bool last = slash == std::string::npos;
        if (part.empty() || part == ".")
        {
            if (last)
            {
                return nullptr;
            }
        }
        else if (part == "..")
        {
            d = d->parent_;
            if (!d || last)
            {
                return nullptr;
            }
            first = false;
        }
        else
        {
            const Entry* e = d->findUp(part, first);
            if (last || !e)
            {
                return e;
            }
            if (!e->isDict())
            {
                return nullptr;
            }
            d = &e->dict();
            first = false;
        }
        at = slash + 1;
    }
}

const Entry* Dictionary::findScoped(const std::string& scopedKey) const
{
    if (scopedKey.empty())
    {
        return nullptr;
    }
    if (scopedKey[0] == ':' || scopedKey[0] == '^')
    {
        return topDict().findDotScoped(scopedKey.substr(1), false);
    }
    if (scopedKey.find('/') != std::string::npos)
    {
        return findSlashScoped(scopedKey);
    }
    return findDotScoped(scopedKey, true);
}

} // namespace scour
