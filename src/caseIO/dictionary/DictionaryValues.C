// Conversions between entry tokens and C++ values (see DictionaryValues.H).
#include "dictionary/Dictionary.H"

#include "errors/FatalError.H"

namespace scour
{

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

} // namespace scour
