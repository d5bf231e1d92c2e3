#pragma once
// Conversions between the tokens of a primitive entry and C++ values, used by Dictionary::get,
// getOrDefault, getCheck and set.  Supported types:
//   bool          yes/no, on/off, true/false, y/n, t/f, none (false), or a label 0/1
//   int, long, long long, unsigned   a label token (range-checked)
//   double, float                   a label or a scalar token
//   std::string                     a word or a quoted string
//   Token                           any single token (raw access)
//   std::array<T,N>, Eigen::Vector3d (x y z)
//   std::vector<T>                  "N(...)", "N{v}" (uniform), "(...)" or "0()"; N is checked
// Add a type by specialising DictionaryValue<T> with read(), write() and typeName().

#include "dictionary/Token.H"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace scour
{

class TokenCursor;

template <class T, class Enable = void> struct DictionaryValue;

template <> struct DictionaryValue<bool>
{
    static const char* typeName() { return "bool (yes/no/on/off/true/false)"; }
    static void read(TokenCursor& in, bool& value);
    static void write(std::vector<Token>& out, bool value);
};

// Integers: a label token, checked against the range of T.
struct IntegerValue
{
    static long long read(TokenCursor& in, long long lo, long long hi, const char* typeName);
};

template <class T>
struct DictionaryValue<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool> &&
                                           !std::is_same_v<T, char>>>
{
    static const char* typeName() { return "label (integer)"; }
    static void read(TokenCursor& in, T& value)
    {
        const long long lo = static_cast<long long>(std::numeric_limits<T>::min());
        const long long hi =
            std::numeric_limits<T>::max() >
                    static_cast<unsigned long long>(std::numeric_limits<long long>::max())
                ? std::numeric_limits<long long>::max()
                : static_cast<long long>(std::numeric_limits<T>::max());
        value = static_cast<T>(IntegerValue::read(in, lo, hi, typeName()));
    }
    static void write(std::vector<Token>& out, T value)
    {
        out.push_back(Token::makeLabel(static_cast<long long>(value)));
    }
};

template <> struct DictionaryValue<double>
{
    static const char* typeName() { return "scalar"; }
    static void read(TokenCursor& in, double& value);
    static void write(std::vector<Token>& out, double value);
};

template <> struct DictionaryValue<float>
{
    static const char* typeName() { return "scalar"; }
    static void read(TokenCursor& in, float& value);
    static void write(std::vector<Token>& out, float value);
};

template <> struct DictionaryValue<std::string>
{
    static const char* typeName() { return "word or string"; }
    static void read(TokenCursor& in, std::string& value);
    // A valid word is written as a word, anything else as a quoted string.
    static void write(std::vector<Token>& out, const std::string& value);
};

template <> struct DictionaryValue<Token>
{
    static const char* typeName() { return "token"; }
    static void read(TokenCursor& in, Token& value);
    static void write(std::vector<Token>& out, const Token& value);
};

// Shared by the list and vector readers.
struct ListValue
{
    // Reads "N(", "(" or "N{" and returns the announced size (-1 when none); uniform is set for
    // the N{v} form.
    static long long open(TokenCursor& in, bool& uniform);
    // True (and the ')' consumed) when the next token closes the list.
    static bool close(TokenCursor& in);
    static void expectClose(TokenCursor& in, char c);
    [[noreturn]] static void sizeMismatch(TokenCursor& in, long long announced, std::size_t read);
    static void writeOpen(std::vector<Token>& out);
    static void writeClose(std::vector<Token>& out);
};

template <class T> struct DictionaryValue<std::vector<T>>
{
    static const char* typeName() { return "list"; }
    static void read(TokenCursor& in, std::vector<T>& value);
    static void write(std::vector<Token>& out, const std::vector<T>& value)
    {
        ListValue::writeOpen(out);
        for (const T& v : value)
        {
            DictionaryValue<T>::write(out, v);
        }
        ListValue::writeClose(out);
    }
};

template <class T, std::size_t N> struct DictionaryValue<std::array<T, N>>
{
    static const char* typeName() { return N == 3 ? "vector (x y z)" : "fixed-size list"; }
    static void read(TokenCursor& in, std::array<T, N>& value);
    static void write(std::vector<Token>& out, const std::array<T, N>& value)
    {
        ListValue::writeOpen(out);
        for (const T& v : value)
        {
            DictionaryValue<T>::write(out, v);
        }
        ListValue::writeClose(out);
    }
};

template <> struct DictionaryValue<Eigen::Vector3d>
{
    static const char* typeName() { return "vector (x y z)"; }
    static void read(TokenCursor& in, Eigen::Vector3d& value);
    static void write(std::vector<Token>& out, const Eigen::Vector3d& value);
};

} // namespace scour

#include "dictionary/Dictionary.H"

namespace scour
{

template <class T>
void DictionaryValue<std::vector<T>>::read(TokenCursor& in, std::vector<T>& value)
{
    value.clear();
    bool uniform = false;
    const long long n = ListValue::open(in, uniform);
    if (uniform)
    {
        T v{};
        DictionaryValue<T>::read(in, v);
        ListValue::expectClose(in, '}');
        value.assign(static_cast<std::size_t>(n), v);
        return;
    }
    while (!ListValue::close(in))
    {
        T v{};
        DictionaryValue<T>::read(in, v);
        value.push_back(std::move(v));
    }
    if (n >= 0 && static_cast<std::size_t>(n) != value.size())
    {
        ListValue::sizeMismatch(in, n, value.size());
    }
}

template <class T, std::size_t N>
void DictionaryValue<std::array<T, N>>::read(TokenCursor& in, std::array<T, N>& value)
{
    in.expect('(');
    for (std::size_t i = 0; i < N; ++i)
    {
        DictionaryValue<T>::read(in, value[i]);
    }
    ListValue::expectClose(in, ')');
}

} // namespace scour
