#include "dictionary/Dictionary.H"
#include "dictionary/KeyPattern.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <iostream>

namespace scour
{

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

void Dictionary::failAt(const std::string& key, const std::string& message) const
{
    const Entry* e = findEntry(key);
    throw FatalIOError(message + " in dictionary \"" + name() + "\"", e ? e->file() : file(),
                       e ? e->line() : startLine(), key);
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

void Dictionary::checkMisspelt(const std::vector<std::string>& read,
                               const std::vector<std::string>& otherValid,
                               std::size_t maxDistance) const
{
    const auto listed = [](const std::vector<std::string>& v, const std::string& k)
    { return std::find(v.begin(), v.end(), k) != v.end(); };
    for (const auto& e : entries_)
    {
        if (e->pattern_ || listed(read, e->keyword_) || listed(otherValid, e->keyword_))
        {
            continue;
        }
        for (const auto& a : read)
        {
            // Short keywords are too close to everything to call a misspelling.
            if (a.size() > maxDistance + 2 && levenshtein(e->keyword_, a) <= maxDistance)
            {
                throw FatalIOError("unknown keyword '" + e->keyword_ + "' in dictionary \"" +
                                       name_ + "\"; did you mean '" + a + "'?",
                                   e->file(), e->line(), e->keyword_);
            }
        }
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
    std::shared_ptr<const KeyPattern> re;
    if (patternMatch)
    {
        re = compileKeyPattern(key, pos_, key);
    }
    const std::size_t before = entries_.size();
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [&](const std::unique_ptr<Entry>& e) {
                                      return e->keyword_ == key || (re && re->matches(e->keyword_));
                                  }),
                   entries_.end());
    rebuildIndex();
    return before - entries_.size();
}

} // namespace scour
