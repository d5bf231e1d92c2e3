#pragma once
// Splits the text of an OpenFOAM dictionary into tokens, as OpenFOAM's ISstream does (written
// by hand: no library reads this grammar).  Skips // and /* */ comments; keeps line numbers.
// Lexical errors (unterminated comment, string or verbatim block, bad number, stray character)
// are FatalIOErrors at the line where the offending construct starts.

#include "dictionary/Token.H"

#include <string>
#include <string_view>

namespace scour
{

class DictionaryLexer
{
public:
    // "text" must outlive the lexer.
    DictionaryLexer(std::string_view text, std::shared_ptr<const std::string> file);

    // The next token; false at the end of the input.
    bool next(Token& token);

    // Reads raw text up to the '}' that closes a '{' which must be the next non-blank
    // character (used by #eval{...}); false (nothing consumed but blanks) when the next character
    // is not '{'.
    bool readBracedText(std::string& text, int& startLine);

    // Skips blanks and comments; true when the input is exhausted.
    bool atEnd();

    int line() const { return line_; }
    const std::shared_ptr<const std::string>& file() const { return file_; }
    SourcePos pos() const { return SourcePos{file_, line_}; }

private:
    [[noreturn]] void fail(const std::string& message, int line) const;
    // Skips blanks and comments; returns true if anything was skipped.
    bool skipBlanks();
    bool get(char& c);
    char peek(std::size_t ahead = 0) const;

    void readString(Token& token);
    void readVariable(Token& token);
    void readHash(Token& token);
    void readNumber(Token& token);
    void readWord(Token& token);

    std::string_view text_;
    std::size_t at_ = 0;
    int line_ = 1;
    std::shared_ptr<const std::string> file_;
};

} // namespace scour
