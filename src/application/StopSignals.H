#pragma once
// SIGINT and SIGTERM ask a running solver to write the current time and stop cleanly, as
// `stopAt writeNow` would: the handler only records the request; the time loop polls it between
// steps, so no write is ever interrupted half-way by the signal itself.

namespace scour
{

// Installs the handlers (idempotent).
void installStopSignalHandlers();
// The signal number received (SIGINT or SIGTERM), or 0 when none has arrived.
int stopSignalReceived();
// Forgets a received signal (for tests).
void clearStopSignal();

} // namespace scour
