#include "StopSignals.H"

#include <atomic>
#include <csignal>

namespace scour
{

namespace
{
std::atomic<int> received{0};

extern "C" void recordStopSignal(int signal)
{
    received.store(signal);
}
} // namespace

void installStopSignalHandlers()
{
    struct sigaction action
    {
    };
    action.sa_handler = recordStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

int stopSignalReceived()
{
    return received.load();
}

void clearStopSignal()
{
    received.store(0);
}

} // namespace scour
