#pragma once
// One token of an OpenFOAM dictionary, with the file and line it was read from.
//
// The token kinds follow OpenFOAM's ISstream: words (which may contain balanced parentheses, e.g.
// div(phi,U)), quoted strings, integer labels, floating-point scalars, single-character
// punctuation, $variables, #directives and #{ verbatim #} blocks.  Every token keeps a pointer to
// the (shared) file name and its line so that an error found long after reading can point at it.

#include <memory>
#include <string>

namespace scour
{

// Where something was read.  The file name is shared by all tokens of one file.
struct SourcePos
{
    std::shared_ptr<const std::string> file;
    int line = 0;

    // The file name, or "" when the position is unknown.
    const std::string& fileName() const;
};

class Token
{
public:
    enum class Type
    {
        Undefined,
        Word,
        String,
        Label,
        Scalar,
        Punctuation,
        Variable,  // text() includes the leading '$' (e.g. "$p_rgh", "${/endTime}")
        Directive, // text() includes the leading '#' (e.g. "#include")
        Verbatim   // text() is the contents between #{ and #}
    };

    Token() = default;

    static Token makeWord(std::string word, SourcePos pos = {});
    static Token makeString(std::string text, SourcePos pos = {});
    static Token makeLabel(long long value, SourcePos pos = {});
    static Token makeScalar(double value, SourcePos pos = {});
    static Token makePunctuation(char c, SourcePos pos = {});
    static Token makeVariable(std::string text, SourcePos pos = {});
    static Token makeDirective(std::string text, SourcePos pos = {});
    static Token makeVerbatim(std::string text, SourcePos pos = {});

    Type type() const { return type_; }
    bool isWord() const { return type_ == Type::Word; }
    bool isString() const { return type_ == Type::String; }
    bool isWordOrString() const { return type_ == Type::Word || type_ == Type::String; }
    bool isLabel() const { return type_ == Type::Label; }
    bool isScalar() const { return type_ == Type::Scalar; }
    bool isNumber() const { return type_ == Type::Label || type_ == Type::Scalar; }
    bool isPunctuation() const { return type_ == Type::Punctuation; }
    bool isPunctuation(char c) const { return type_ == Type::Punctuation && punct_ == c; }
    bool isVariable() const { return type_ == Type::Variable; }
    bool isDirective() const { return type_ == Type::Directive; }
    bool isVerbatim() const { return type_ == Type::Verbatim; }

    // Word, string, variable, directive or verbatim text; "" for numbers and punctuation.
    const std::string& text() const { return text_; }
    long long labelValue() const { return label_; }
    // The value of a label or scalar as a double.
    double number() const { return type_ == Type::Label ? static_cast<double>(label_) : scalar_; }
    char punctuation() const { return punct_; }

    const SourcePos& pos() const { return pos_; }
    int line() const { return pos_.line; }
    const std::string& file() const { return pos_.fileName(); }
    void setPos(SourcePos pos) { pos_ = std::move(pos); }

    // True when the token was preceded by white space or a comment in its source (so that
    // "3(1 2 3)" can be told from "arc 0 3 (1 2 3)").  Tokens made in code count as spaced.
    bool spaced() const { return spaced_; }
    void setSpaced(bool s) { spaced_ = s; }

    // The token as OpenFOAM writes it: strings quoted, scalars with "precision" significant
    // digits (0: the shortest text that reads back to the same double).
    std::string toString(int precision = 0) const;

    // A description for error messages, e.g. "word 'abc'", "label 3", "punctuation ')'".
    std::string describe() const;

    // Token equality: same type and value (numbers by value, not by spelling).
    bool operator==(const Token& other) const;
    bool operator!=(const Token& other) const { return !(*this == other); }

private:
    Type type_ = Type::Undefined;
    char punct_ = 0;
    bool spaced_ = true;
    long long label_ = 0;
    double scalar_ = 0.0;
    std::string text_;
    SourcePos pos_;
};

// A scalar as text with "precision" significant digits; precision 0 gives the shortest text
// that reads back (strtod) to exactly the same double.  inf/nan are written as OpenFOAM does.
std::string formatScalar(double value, int precision = 0);

// True when "text" can be written as an OpenFOAM word without quotes (and reads back as the
// same single word token).
bool isValidWord(const std::string& text);

} // namespace scour
