// Writing dictionaries in the layout OpenFOAM's own writer uses: keywords padded to 16
// columns, sub-dictionaries in braces on their own lines, 4-space indentation, a blank line
// between top-level entries, a banner comment and a FoamFile header.
#include "dictionary/Dictionary.H"

#include "streams/FileContents.H"

namespace scour
{

namespace
{
void writeKeyword(std::string& out, const Entry& e, int indent)
{
    out.append(static_cast<std::size_t>(indent), ' ');
    const std::string key = (e.isPattern() || !isValidWord(e.keyword()))
                                ? Token::makeString(e.keyword()).toString()
                                : e.keyword();
    out += key;
}

void writeHeader(std::string& out, const Dictionary* stored, const std::string& className,
                 const std::string& object, const std::string& location)
{
    out += "/*--------------------------------*- C++ -*----------------------------------*\\\n"
           "| ScourSPH: SPH for free-surface flows over erodible beds                     |\n"
           "| This file is in OpenFOAM's dictionary format (read by OpenFOAM v1912)       |\n"
           "\\*---------------------------------------------------------------------------*/\n";
    Dictionary header("FoamFile");
    if (stored)
    {
        header = *stored;
    }
    else
    {
        header.set("version", std::vector<Token>{Token::makeScalar(2.0)});
        header.set("format", std::vector<Token>{Token::makeWord("ascii")});
        header.set("class", std::vector<Token>{Token::makeWord(className)});
        if (!location.empty())
        {
            header.set("location", std::vector<Token>{Token::makeString(location)});
        }
        if (!object.empty())
        {
            header.set("object",
                       std::vector<Token>{isValidWord(object) ? Token::makeWord(object)
                                                              : Token::makeString(object)});
        }
    }
    Dictionary wrapper;
    wrapper.setDict("FoamFile", header);
    out += wrapper.toString();
    out += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}
} // namespace

std::string tokensToString(const std::vector<Token>& tokens, int precision)
{
    std::string out;
    // Braces of uniform lists "N{v}" are written tight like OpenFOAM's; the flags say, for each
    // open brace, whether it is one.
    std::vector<bool> tightBraces;
    bool afterTightBrace = false;
    for (std::size_t i = 0; i < tokens.size(); ++i)
    {
        const Token& t = tokens[i];
        bool closesTight = false;
        if (t.isPunctuation('}') && !tightBraces.empty())
        {
            closesTight = tightBraces.back();
            tightBraces.pop_back();
        }
        const bool labelBefore = i > 0 && tokens[i - 1].isLabel();
        const bool tightOpen =
            labelBefore && (t.isPunctuation('(') || t.isPunctuation('{')) && !t.spaced();
        if (i > 0)
        {
            const Token& prev = tokens[i - 1];
            const bool noSpace = prev.isPunctuation('(') || prev.isPunctuation('[') ||
                                 t.isPunctuation(')') || t.isPunctuation(']') ||
                                 t.isPunctuation(';') || tightOpen || afterTightBrace ||
                                 closesTight;
            if (!noSpace)
            {
                out += ' ';
            }
        }
        if (t.isPunctuation('{'))
        {
            tightBraces.push_back(tightOpen);
        }
        afterTightBrace = t.isPunctuation('{') && tightOpen;
        out += t.toString(precision);
    }
    return out;
}

void Dictionary::writeEntries(std::string& out, int indent, int precision) const
{
    for (std::size_t i = 0; i < entries_.size(); ++i)
    {
        const Entry& e = *entries_[i];
        writeKeyword(out, e, indent);
        if (e.isDict())
        {
            out += '\n';
            out.append(static_cast<std::size_t>(indent), ' ');
            out += "{\n";
            e.dict().writeEntries(out, indent + 4, precision);
            out.append(static_cast<std::size_t>(indent), ' ');
            out += "}\n";
        }
        else
        {
            if (!e.tokens().empty())
            {
                const std::size_t width = e.keyword().size() + (e.isPattern() ? 2 : 0);
                out.append(width < 15 ? 16 - width : 1, ' ');
                out += tokensToString(e.tokens(), precision);
            }
            out += ";\n";
        }
        if (indent == 0 && i + 1 < entries_.size())
        {
            out += '\n';
        }
    }
}

std::string Dictionary::toString(int precision) const
{
    std::string out;
    writeEntries(out, 0, precision);
    return out;
}

std::string Dictionary::toFileString(const std::string& className, const std::string& object,
                                     const std::string& location, int precision) const
{
    std::string out;
    writeHeader(out, header_.get(), className, object, location);
    writeEntries(out, 0, precision);
    out += "\n// ************************************************************************* //\n";
    return out;
}

void Dictionary::write(const std::filesystem::path& file, const std::string& className,
                       const std::string& location, int precision, bool compress) const
{
    writeFileAtomically(
        file, toFileString(className, file.filename().string(), location, precision), compress);
}

} // namespace scour
