#pragma once
// Time directory names exactly as OpenFOAM forms them: the time value printed by an
// std::ostream with controlDict's timeFormat (general, fixed or scientific) as its floatfield and
// timePrecision as its precision (OpenFOAM's Time::timeName).  "0.01", "0.0100", "1.00e-02".

#include <optional>
#include <string>
#include <string_view>

namespace scour
{

enum class TimeFormat
{
    general,
    fixed,
    scientific
};

// The largest time precision OpenFOAM uses: 3 - log10(SMALL) with SMALL = 1e-15, i.e. 18.  The
// "value" entry of uniform/time is written at this precision.
inline constexpr int maxTimePrecision = 18;

std::string formatTime(double t, TimeFormat format, int precision);

// The value of a time directory name, as OpenFOAM's readScalar reads it: the whole name must
// be a finite number ("0.5", "1e-3", "100"); anything else ("constant", ".0.5.writing") is not a
// time.
std::optional<double> readTimeName(std::string_view name);

// "general" / "fixed" / "scientific"; std::nullopt for anything else.
std::optional<TimeFormat> timeFormatFromName(std::string_view name);
const char* timeFormatName(TimeFormat format);

} // namespace scour
