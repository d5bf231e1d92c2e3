// Dictionary entries: a keyword (literal or regex) with tokens or a sub-dictionary.
#include "dictionary/Dictionary.H"
#include "dictionary/KeyPattern.H"

#include "errors/FatalError.H"

namespace scour
{

Entry::Entry(std::string keyword, bool isPattern, std::vector<Token> tokens, SourcePos pos)
    : keyword_(std::move(keyword)), pattern_(isPattern), tokens_(std::move(tokens)),
      pos_(std::move(pos))
{
    if (pattern_)
    {
        regex_ = compileKeyPattern(keyword_, pos_, keyword_);
    }
}

Entry::Entry(std::string keyword, bool isPattern, std::unique_ptr<Dictionary> dict, SourcePos pos)
    : keyword_(std::move(keyword)), pattern_(isPattern), dict_(std::move(dict)),
      pos_(std::move(pos))
{
    if (pattern_)
    {
        regex_ = compileKeyPattern(keyword_, pos_, keyword_);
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
    return pattern_ && regex_ && regex_->matches(key);
}

} // namespace scour
