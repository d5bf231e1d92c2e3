#include "output/FoamListWriter.H"

#include "errors/FatalError.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "binary OpenFOAM files are written as LSB: a big-endian host would need byte swapping"
#endif

namespace scour
{

void appendScalar(std::string& out, double value, int precision)
{
    // snprintf's %g is the conversion std::ostream uses for floating-point output with the
    // default floatfield (C++17 [facet.num.put.virtuals]), so this prints exactly what OpenFOAM's
    // OSstream prints at writePrecision "precision".
    char buffer[64];
    // Precision is bounded by checkWriteOptions; the clamp only guards the buffer.
    const int n = std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
    out.append(buffer, n < 0 ? 0 : std::min(static_cast<std::size_t>(n), sizeof(buffer) - 1));
}

void appendComponents(std::string& out, const double* components, int nComponents, int precision)
{
    out += '(';
    for (int c = 0; c < nComponents; ++c)
    {
        if (c)
        {
            out += ' ';
        }
        appendScalar(out, components[c], precision);
    }
    out += ')';
}

void appendRaw(std::string& out, const void* data, std::size_t n)
{
    out.append(static_cast<const char*>(data), n);
}

void checkFinite(const double* data, std::size_t n, int nComponents, std::string_view what)
{
    const std::size_t nValues = n * static_cast<std::size_t>(nComponents);
    for (std::size_t i = 0; i < nValues; ++i)
    {
        if (!std::isfinite(data[i]))
        {
            throw FatalError(std::string(what) + ": element " +
                             std::to_string(i / static_cast<std::size_t>(nComponents)) +
                             " is not finite (" + std::to_string(data[i]) +
                             "); OpenFOAM cannot read nan or inf back");
        }
    }
}

void checkWriteOptions(const WriteOptions& options, std::string_view what)
{
    if (options.precision < 1 || options.precision > maxWritePrecision)
    {
        throw FatalError(std::string(what) + ": writePrecision " +
                         std::to_string(options.precision) + " is outside [1, " +
                         std::to_string(maxWritePrecision) + "]");
    }
}

void appendScalarList(std::string& out, const double* data, std::size_t count, int nComponents,
                      const WriteOptions& options, std::string_view what, bool parenthesise)
{
    checkWriteOptions(options, what);
    checkFinite(data, count, nComponents, what);
    out += std::to_string(count);
    out += "\n(";
    const std::size_t nValues = count * static_cast<std::size_t>(nComponents);
    if (options.format == StreamFormat::binary)
    {
        appendRaw(out, data, nValues * sizeof(double));
        out += ')';
        return;
    }
    out += '\n';
    // About 8 characters per value at the default precision; reserving avoids regrowth.
    out.reserve(out.size() + nValues * static_cast<std::size_t>(options.precision + 8));
    for (std::size_t i = 0; i < count; ++i)
    {
        const double* element = data + i * static_cast<std::size_t>(nComponents);
        if (nComponents == 1 && !parenthesise)
        {
            appendScalar(out, element[0], options.precision);
        }
        else
        {
            appendComponents(out, element, nComponents, options.precision);
        }
        out += '\n';
    }
    out += ')';
}

void appendLabelList(std::string& out, const std::int32_t* data, std::size_t count,
                     StreamFormat format)
{
    out += std::to_string(count);
    out += "\n(";
    if (format == StreamFormat::binary)
    {
        appendRaw(out, data, count * sizeof(std::int32_t));
        out += ')';
        return;
    }
    out += '\n';
    for (std::size_t i = 0; i < count; ++i)
    {
        out += std::to_string(data[i]);
        out += '\n';
    }
    out += ')';
}

} // namespace scour
