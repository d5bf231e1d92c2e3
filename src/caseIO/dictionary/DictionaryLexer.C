#include "dictionary/DictionaryLexer.H"

#include "errors/FatalError.H"

#include <charconv>
#include <cstdlib>

namespace scour
{

namespace
{
bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// OpenFOAM's word::valid(): anything but blanks, quotes, '/', ';', '{' and '}'.
bool isWordChar(char c)
{
    return !(isBlank(c) || c == '"' || c == '\'' || c == '/' || c == ';' || c == '{' || c == '}' ||
             c == '\0');
}

bool isNumberChar(char c)
{
    return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E';
}

bool isPunctuationChar(char c)
{
    switch (c)
    {
    case ';':
    case '(':
    case ')':
    case '[':
    case ']':
    case '{':
    case '}':
    case ':':
    case ',':
    case '=':
    case '+':
    case '*':
    case '/':
        return true;
    default:
        return false;
    }
}
} // namespace

DictionaryLexer::DictionaryLexer(std::string_view text, std::shared_ptr<const std::string> file)
    : text_(text), file_(std::move(file))
{
}

void DictionaryLexer::fail(const std::string& message, int line) const
{
    throw FatalIOError(message, file_ ? *file_ : std::string(), line);
}

bool DictionaryLexer::get(char& c)
{
    if (at_ >= text_.size())
    {
        return false;
    }
    c = text_[at_++];
    if (c == '\n')
    {
        ++line_;
    }
    return true;
}

char DictionaryLexer::peek(std::size_t ahead) const
{
    return at_ + ahead < text_.size() ? text_[at_ + ahead] : '\0';
}

bool DictionaryLexer::skipBlanks()
{
    bool skipped = false;
    while (at_ < text_.size())
    {
        const char c = text_[at_];
        if (isBlank(c))
        {
            if (c == '\n')
            {
                ++line_;
            }
            ++at_;
            skipped = true;
        }
        else if (c == '/' && peek(1) == '/')
        {
            while (at_ < text_.size() && text_[at_] != '\n')
            {
                ++at_;
            }
            skipped = true;
        }
        else if (c == '/' && peek(1) == '*')
        {
            const int startLine = line_;
            at_ += 2;
            bool closed = false;
            while (at_ < text_.size())
            {
                if (text_[at_] == '*' && peek(1) == '/')
                {
                    at_ += 2;
                    closed = true;
                    break;
                }
                if (text_[at_] == '\n')
                {
                    ++line_;
                }
                ++at_;
            }
            if (!closed)
            {
                fail("unterminated /* comment (premature end of file)", startLine);
            }
            skipped = true;
        }
        else
        {
            break;
        }
    }
    return skipped;
}

bool DictionaryLexer::atEnd()
{
    skipBlanks();
    return at_ >= text_.size();
}

bool DictionaryLexer::next(Token& token)
{
    const bool spaced = skipBlanks() || at_ == 0;
    if (at_ >= text_.size())
    {
        return false;
    }
    const char c = text_[at_];
    const SourcePos pos{file_, line_};
    if (c == '"')
    {
        readString(token);
    }
    else if (c == '$')
    {
        readVariable(token);
    }
    else if (c == '#')
    {
        readHash(token);
    }
    else if (c == '-' || c == '.' || (c >= '0' && c <= '9'))
    {
        readNumber(token);
    }
    else if (isPunctuationChar(c))
    {
        ++at_;
        token = Token::makePunctuation(c);
    }
    else if (isWordChar(c))
    {
        readWord(token);
    }
    else
    {
        fail(std::string("unexpected character '") + c + "'", line_);
    }
    token.setPos(pos);
    token.setSpaced(spaced);
    return true;
}

void DictionaryLexer::readString(Token& token)
{
    const int startLine = line_;
    ++at_; // opening quote
    std::string text;
    bool escaped = false;
    char c = 0;
    while (get(c))
    {
        if (c == '"')
        {
            if (escaped)
            {
                escaped = false;
                text.back() = '"'; // \" is a quote inside the string
                continue;
            }
            token = Token::makeString(std::move(text));
            return;
        }
        if (c == '\n')
        {
            if (escaped)
            {
                escaped = false;
                text.pop_back(); // backslash-newline continues the string
                continue;
            }
            fail("found end of line while reading a string (missing closing '\"')", startLine);
        }
        escaped = (c == '\\') ? !escaped : false;
        text += c;
    }
    fail("unterminated string (premature end of file)", startLine);
}

void DictionaryLexer::readVariable(Token& token)
{
    const int startLine = line_;
    std::string text = "$";
    ++at_;
    char c = 0;
    if (peek() == '{')
    {
        int depth = 0;
        while (get(c))
        {
            text += c;
            if (c == '{')
            {
                ++depth;
            }
            else if (c == '}' && --depth == 0)
            {
                token = Token::makeVariable(std::move(text));
                return;
            }
        }
        fail("unterminated ${...} variable (premature end of file)", startLine);
    }
    int depth = 0;
    while (at_ < text_.size())
    {
        c = text_[at_];
        // '/' is allowed only in relative scopes such as $../x or $../../x.
        // '/' is allowed first ($/endTime) and in relative scopes such as $../x or $../../x.
        const bool relativeSlash = c == '/' && text.find_first_not_of("./", 1) == std::string::npos;
        if (!isWordChar(c) && !relativeSlash)
        {
            break;
        }
        if (c == '(')
        {
            ++depth;
        }
        else if (c == ')')
        {
            if (depth == 0)
            {
                break;
            }
            --depth;
        }
        text += c;
        ++at_;
    }
    if (text.size() == 1)
    {
        fail("'$' not followed by a variable name", startLine);
    }
    token = Token::makeVariable(std::move(text));
}

void DictionaryLexer::readHash(Token& token)
{
    const int startLine = line_;
    if (peek(1) == '{')
    {
        at_ += 2;
        const std::size_t begin = at_;
        char c = 0;
        while (at_ < text_.size())
        {
            if (text_[at_] == '#' && peek(1) == '}')
            {
                token = Token::makeVerbatim(std::string(text_.substr(begin, at_ - begin)));
                at_ += 2;
                return;
            }
            get(c);
        }
        fail("unterminated #{ verbatim block (missing #})", startLine);
    }
    std::string text = "#";
    ++at_;
    while (at_ < text_.size() && isWordChar(text_[at_]) && text_[at_] != '(' && text_[at_] != ')')
    {
        text += text_[at_++];
    }
    if (text.size() == 1)
    {
        fail("'#' not followed by a directive name", startLine);
    }
    token = Token::makeDirective(std::move(text));
}

void DictionaryLexer::readNumber(Token& token)
{
    const std::size_t begin = at_;
    while (at_ < text_.size() && isNumberChar(text_[at_]))
    {
        ++at_;
    }
    const std::string_view s = text_.substr(begin, at_ - begin);
    if (s == "-")
    {
        token = Token::makePunctuation('-');
        return;
    }
    if (s[0] != '.')
    {
        long long value = 0;
        const auto result = std::from_chars(s.data(), s.data() + s.size(), value);
        if (result.ec == std::errc() && result.ptr == s.data() + s.size())
        {
            token = Token::makeLabel(value);
            return;
        }
    }
    const std::string copy(s);
    char* end = nullptr;
    const double value = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size() || copy.find_first_of("0123456789") == std::string::npos)
    {
        fail("bad number '" + copy + "'", line_);
    }
    token = Token::makeScalar(value);
}

void DictionaryLexer::readWord(Token& token)
{
    const std::size_t begin = at_;
    int depth = 0;
    while (at_ < text_.size() && isWordChar(text_[at_]))
    {
        const char c = text_[at_];
        if (c == '(')
        {
            ++depth;
        }
        else if (c == ')')
        {
            if (depth == 0)
            {
                break;
            }
            --depth;
        }
        ++at_;
    }
    token = Token::makeWord(std::string(text_.substr(begin, at_ - begin)));
}

bool DictionaryLexer::readBracedText(std::string& text, int& startLine)
{
    skipBlanks();
    if (peek() != '{')
    {
        return false;
    }
    startLine = line_;
    ++at_;
    int depth = 1;
    const std::size_t begin = at_;
    char c = 0;
    while (get(c))
    {
        if (c == '{')
        {
            ++depth;
        }
        else if (c == '}' && --depth == 0)
        {
            text = std::string(text_.substr(begin, at_ - 1 - begin));
            return true;
        }
    }
    fail("unterminated '{' (premature end of file)", startLine);
}

} // namespace scour
