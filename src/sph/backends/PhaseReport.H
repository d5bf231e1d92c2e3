#pragma once
// The run summary's line of a backend's phase times (Backend::runReport): CpuProfile and
// CudaProfile have the same fields, timed by the host's clock or by CUDA events.

#include <cstdio>
#include <string>

namespace scour::sph
{

// "time per force evaluation (<clock>): neighbour search a ms (p%), interaction b ms (q%),
// update c ms (r%); n force evaluations, m sorts", or empty before the first evaluation.
template <class Profile> std::string phaseReport(const Profile& p, const char* clock)
{
    if (p.interactions == 0)
    {
        return {};
    }
    const double n = double(p.interactions);
    const double total = p.neighbourMs + p.interactionMs + p.updateMs;
    const auto percent = [total](double ms) { return total > 0 ? 100 * ms / total : 0.0; };
    char line[320];
    std::snprintf(line, sizeof line,
                  "time per force evaluation (%s): neighbour search %.3f ms (%.0f%%), "
                  "interaction %.3f ms (%.0f%%), update %.3f ms (%.0f%%); %llu force "
                  "evaluations, %llu sorts",
                  clock, p.neighbourMs / n, percent(p.neighbourMs), p.interactionMs / n,
                  percent(p.interactionMs), p.updateMs / n, percent(p.updateMs),
                  static_cast<unsigned long long>(p.interactions),
                  static_cast<unsigned long long>(p.sorts));
    return line;
}

} // namespace scour::sph
