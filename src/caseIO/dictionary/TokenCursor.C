// Reading the tokens of a primitive entry, with errors that name the entry.
#include "dictionary/Dictionary.H"

#include "errors/FatalError.H"

namespace scour
{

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

} // namespace scour
