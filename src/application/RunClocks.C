#include "RunClocks.H"

#include <sys/resource.h>

namespace scour
{

RunClocks::RunClocks() : start_(std::chrono::steady_clock::now()) {}

double RunClocks::executionTime() const
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t)
    { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double RunClocks::clockTime() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

long RunClocks::peakResidentBytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss * 1024L; // Linux reports kilobytes
}

} // namespace scour
