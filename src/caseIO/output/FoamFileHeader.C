#include "output/FoamFileHeader.H"

namespace scour
{

std::string foamBanner()
{
    // The 79-column box that opens OpenFOAM files; ScourSPH writes the file-format version it
    // targets (Debian's OpenFOAM v1912).
    return "/*--------------------------------*- C++ -*----------------------------------*\\\n"
           "| =========                 |                                                 |\n"
           "| \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox           |\n"
           "|  \\\\    /   O peration     | Version:  v1912                                 |\n"
           "|   \\\\  /    A nd           | Website:  www.openfoam.com                      |\n"
           "|    \\\\/     M anipulation  |                                                 |\n"
           "\\*---------------------------------------------------------------------------*/\n";
}

std::string foamEntry(std::string_view keyword, std::string_view value, int indent)
{
    std::string line(static_cast<std::size_t>(indent), ' ');
    line += keyword;
    // OpenFOAM pads keywords to 16 columns (at least one blank after a longer keyword).
    line.append(keyword.size() < 16 ? 16 - keyword.size() : 1, ' ');
    line += value;
    line += ";\n";
    return line;
}

std::string foamFileHeader(std::string_view className, std::string_view location,
                           std::string_view object, StreamFormat format)
{
    std::string text = foamBanner();
    text += "FoamFile\n{\n";
    // The header's own entries are aligned at 12 columns after a 4-blank indent.
    auto headerEntry = [&text](std::string_view keyword, std::string_view value)
    {
        text += "    ";
        text += keyword;
        text.append(12 - keyword.size(), ' ');
        text += value;
        text += ";\n";
    };
    headerEntry("version", "2.0");
    headerEntry("format", format == StreamFormat::binary ? "binary" : "ascii");
    headerEntry("class", className);
    if (format == StreamFormat::binary)
    {
        headerEntry("arch", "\"" + std::string(foamBinaryArch) + "\"");
    }
    if (!location.empty())
    {
        headerEntry("location", "\"" + std::string(location) + "\"");
    }
    headerEntry("object", object);
    text += "}\n";
    text += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return text;
}

std::string foamFileFooter()
{
    return "\n\n// ************************************************************************* //\n";
}

bool isValidFoamWord(std::string_view name)
{
    if (name.empty())
    {
        return false;
    }
    for (const char c : name)
    {
        const auto u = static_cast<unsigned char>(c);
        if (u <= 32 || u == 127 || c == '"' || c == '\'' || c == ';' || c == '{' || c == '}' ||
            c == '(' || c == ')' || c == '[' || c == ']' || c == '/' || c == '\\')
        {
            return false;
        }
    }
    return true;
}

} // namespace scour
