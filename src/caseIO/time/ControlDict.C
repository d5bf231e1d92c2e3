#include "time/ControlDict.H"

#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <cmath>

namespace scour
{

namespace
{

[[noreturn]] void failAt(const Dictionary& dict, const std::string& keyword,
                         const std::string& message)
{
    const Entry* e = dict.findEntry(keyword);
    throw FatalIOError(message, dict.name(), e ? e->line() : dict.startLine(), keyword);
}

// A word entry that must be one of "choices" (parsed by "fromName").
template <class Enum, class FromName>
Enum readChoice(const Dictionary& dict, const std::string& keyword, Enum deflt, FromName fromName,
                const std::string& choices)
{
    if (!dict.found(keyword))
    {
        return deflt;
    }
    const std::string name = dict.get<std::string>(keyword);
    const auto value = fromName(name);
    if (!value)
    {
        failAt(dict, keyword,
               "expected " + choices + " for keyword " + keyword + " found '" + name +
                   "' in dictionary \"" + dict.name() + "\"");
    }
    return *value;
}

double positiveScalar(const Dictionary& dict, const std::string& keyword)
{
    const double v = dict.get<double>(keyword);
    if (!(v > 0) || !std::isfinite(v))
    {
        failAt(dict, keyword,
               "keyword " + keyword + " must be a positive number in dictionary \"" + dict.name() +
                   "\"");
    }
    return v;
}

} // namespace

TimeSettings readTimeSettings(const Dictionary& dict)
{
    // controlDict is shared with OpenFOAM's tools, so entries they read are left alone; an
    // entry within two edits of one read here is a misspelling (endTme, writeIntreval) that
    // would otherwise be ignored silently and the default taken.
    dict.checkMisspelt(
        {"application", "startFrom", "startTime", "stopAt", "endTime", "deltaT", "writeControl",
         "writeInterval", "writeFrequency", "purgeWrite", "timeFormat", "timePrecision",
         "writeFormat", "writePrecision", "writeCompression", "runTimeModifiable", "adjustTimeStep",
         "maxDeltaT", "functions"},
        {"maxCo", "maxAlphaCo", "maxDi", "maxAcousticCo", "libs", "DebugSwitches", "InfoSwitches",
         "OptimisationSwitches", "DimensionedConstants", "graphFormat", "cacheTemporaryObjects",
         "writeOptionalEntries", "fileHandler", "allowSystemOperations", "printExecutionFormat"},
        2);
    TimeSettings s;
    s.startFrom = readChoice(dict, "startFrom", StartFrom::latestTime, startFromFromName,
                             "startTime, firstTime or latestTime");
    if (s.startFrom == StartFrom::startTime)
    {
        s.startTime = dict.get<double>("startTime");
    }
    else
    {
        s.startTime = dict.getOrDefault<double>("startTime", 0.0);
    }

    if (dict.found("stopAt"))
    {
        s.stopAt = readChoice(dict, "stopAt", StopAt::endTime, stopAtFromName,
                              "endTime, writeNow, noWriteNow or nextWrite");
        s.endTime = s.stopAt == StopAt::endTime ? dict.get<double>("endTime")
                                                : dict.getOrDefault<double>("endTime", 0.0);
    }
    else
    {
        s.endTime = dict.getOrDefault<double>("endTime", 0.0);
    }

    s.deltaT = positiveScalar(dict, "deltaT");
    s.writeControl = readChoice(dict, "writeControl", WriteControl::timeStep, writeControlFromName,
                                "timeStep, runTime, adjustableRunTime, clockTime or cpuTime");
    // "writeFrequency" is OpenFOAM's old name of writeInterval.
    const std::string intervalKey = !dict.found("writeInterval") && dict.found("writeFrequency")
                                        ? "writeFrequency"
                                        : "writeInterval";
    s.writeInterval = positiveScalar(dict, intervalKey);
    if (s.writeControl == WriteControl::timeStep && std::trunc(s.writeInterval) < 1)
    {
        failAt(dict, intervalKey, "writeInterval < 1 for writeControl timeStep");
    }
    s.purgeWrite = dict.getOrDefault<int>("purgeWrite", 0);

    s.timeFormat = readChoice(dict, "timeFormat", TimeFormat::general, timeFormatFromName,
                              "general, fixed or scientific");
    s.timePrecision = dict.getOrDefault<int>("timePrecision", 6);
    if (s.timePrecision < 0 || s.timePrecision > 30)
    {
        failAt(dict, "timePrecision", "timePrecision must lie in [0, 30]");
    }

    s.write.format = readChoice(
        dict, "writeFormat", StreamFormat::ascii,
        [](const std::string& n) -> std::optional<StreamFormat>
        {
            if (n == "ascii")
            {
                return StreamFormat::ascii;
            }
            if (n == "binary")
            {
                return StreamFormat::binary;
            }
            return std::nullopt;
        },
        "ascii or binary");
    s.write.precision = dict.getOrDefault<int>("writePrecision", 6);
    if (s.write.precision < 1 || s.write.precision > 30)
    {
        failAt(dict, "writePrecision", "writePrecision must lie in [1, 30]");
    }
    if (dict.found("writeCompression"))
    {
        // OpenFOAM accepts a switch (on/off/yes/no/true/false) or compressed/uncompressed.
        const std::vector<Token>& t = dict.tokens("writeCompression");
        if (t.size() == 1 && t[0].isWord() &&
            (t[0].text() == "compressed" || t[0].text() == "uncompressed"))
        {
            s.write.compress = t[0].text() == "compressed";
        }
        else
        {
            s.write.compress = dict.get<bool>("writeCompression");
        }
    }
    s.runTimeModifiable = dict.getOrDefault<bool>("runTimeModifiable", false);
    s.adjustTimeStep = dict.getOrDefault<bool>("adjustTimeStep", false);
    return s;
}

TimeSettings readTimeSettings(const std::filesystem::path& caseDir)
{
    return readTimeSettings(Dictionary::read(caseDir / "system" / "controlDict"));
}

} // namespace scour
