#pragma once
// ExecutionTime (CPU seconds of the process) and ClockTime (wall seconds) as OpenFOAM logs them,
// and the peak resident memory for the end-of-run summary.

#include <chrono>

namespace scour
{

class RunClocks
{
public:
    RunClocks();
    // CPU time of the process (all threads) since it started, in seconds.
    double executionTime() const;
    // Wall time since this object was created, in seconds.
    double clockTime() const;
    // Peak resident set size of the process, in bytes.
    static long peakResidentBytes();

private:
    std::chrono::steady_clock::time_point start_;
};

} // namespace scour
