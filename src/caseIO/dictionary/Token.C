#include "dictionary/Token.H"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace scour
{

const std::string& SourcePos::fileName() const
{
    static const std::string empty;
    return file ? *file : empty;
}

Token Token::makeWord(std::string word, SourcePos pos)
{
    Token t;
    t.type_ = Type::Word;
    t.text_ = std::move(word);
    t.pos_ = std::move(pos);
    return t;
}

Token Token::makeString(std::string text, SourcePos pos)
{
    Token t;
    t.type_ = Type::String;
    t.text_ = std::move(text);
    t.pos_ = std::move(pos);
    return t;
}

Token Token::makeLabel(long long value, SourcePos pos)
{
    Token t;
    t.type_ = Type::Label;
    t.label_ = value;
    t.pos_ = std::move(pos);
    return t;
}

Token Token::makeScalar(double value, SourcePos pos)
{
    Token t;
    t.type_ = Type::Scalar;
    t.scalar_ = value;
    t.pos_ = std::move(pos);
    return t;
}

Token Token::makePunctuation(char c, SourcePos pos)
{
    Token t;
    t.type_ = Type::Punctuation;
    t.punct_ = c;
    t.pos_ = std::move(pos);
    return t;
}

Token Token::makeVariable(std::string text, SourcePos pos)
{
    Token t;
    t.type_ = Type::Variable;
    t.text_ = std::move(text);
    t.pos_ = std::move(pos);
    return t;
}

Token Token::makeDirective(std::string text, SourcePos pos)
{
    Token t;
    t.type_ = Type::Directive;
    t.text_ = std::move(text);
    t.pos_ = std::move(pos);
    return t;
}

Token Token::makeVerbatim(std::string text, SourcePos pos)
{
    Token t;
    t.type_ = Type::Verbatim;
    t.text_ = std::move(text);
    t.pos_ = std::move(pos);
    return t;
}

std::string formatScalar(double value, int precision)
{
    if (std::isnan(value))
    {
        return "nan";
    }
    if (std::isinf(value))
    {
        return value > 0 ? "inf" : "-inf";
    }
    char buffer[64];
    if (precision > 0)
    {
        std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
        return buffer;
    }
    // Shortest round trip: at most 17 significant digits are ever needed for a double.
    for (int p = 6; p <= 17; ++p)
    {
        std::snprintf(buffer, sizeof(buffer), "%.*g", p, value);
        if (std::strtod(buffer, nullptr) == value)
        {
            break;
        }
    }
    return buffer;
}

static bool wordChar(char c)
{
    return !(c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' ||
             c == '"' || c == '\'' || c == '/' || c == ';' || c == '{' || c == '}' || c == '\0');
}

bool isValidWord(const std::string& text)
{
    if (text.empty())
    {
        return false;
    }
    const char c0 = text[0];
    // Characters that start another kind of token.
    if ((c0 >= '0' && c0 <= '9') || c0 == '-' || c0 == '.' || c0 == '$' || c0 == '#' || c0 == '(' ||
        c0 == ')' || c0 == '[' || c0 == ']' || c0 == ':' || c0 == ',' || c0 == '=' || c0 == '+' ||
        c0 == '*')
    {
        return false;
    }
    int depth = 0;
    for (const char c : text)
    {
        if (!wordChar(c))
        {
            return false;
        }
        if (c == '(')
        {
            ++depth;
        }
        else if (c == ')' && --depth < 0)
        {
            return false;
        }
    }
    return depth == 0;
}

static std::string quoted(const std::string& text)
{
    std::string out = "\"";
    for (const char c : text)
    {
        if (c == '"')
        {
            out += '\\';
        }
        out += c;
    }
    out += '"';
    return out;
}

std::string Token::toString(int precision) const
{
    switch (type_)
    {
    case Type::Word:
    case Type::Variable:
    case Type::Directive:
        return text_;
    case Type::String:
        return quoted(text_);
    case Type::Label:
        return std::to_string(label_);
    case Type::Scalar:
        return formatScalar(scalar_, precision);
    case Type::Punctuation:
        return std::string(1, punct_);
    case Type::Verbatim:
        return "#{" + text_ + "#}";
    case Type::Undefined:
        break;
    }
    return "";
}

std::string Token::describe() const
{
    switch (type_)
    {
    case Type::Word:
        return "word '" + text_ + "'";
    case Type::String:
        return "string " + quoted(text_);
    case Type::Label:
        return "label " + std::to_string(label_);
    case Type::Scalar:
        return "scalar " + formatScalar(scalar_);
    case Type::Punctuation:
        return "punctuation '" + std::string(1, punct_) + "'";
    case Type::Variable:
        return "variable " + text_;
    case Type::Directive:
        return "directive " + text_;
    case Type::Verbatim:
        return "verbatim string";
    case Type::Undefined:
        break;
    }
    return "undefined token";
}

bool Token::operator==(const Token& other) const
{
    if (isNumber() && other.isNumber())
    {
        if (isLabel() && other.isLabel())
        {
            return label_ == other.label_;
        }
        return number() == other.number();
    }
    if (type_ != other.type_)
    {
        return false;
    }
    if (type_ == Type::Punctuation)
    {
        return punct_ == other.punct_;
    }
    return text_ == other.text_;
}

} // namespace scour
