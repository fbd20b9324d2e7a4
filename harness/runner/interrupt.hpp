#pragma once
// SIGINT and SIGTERM end a run between results rather than killing it: the runner's loop sees
// the flag, stops dispatching and still writes the reports of what finished.
#include <signal.h>

namespace glassay::runner {

// Installed for the run only, without SA_RESTART, so that poll() returns at once. Ignores SIGPIPE
// meanwhile: a worker that died while being sent a command is charged by its pipe's EOF.
class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

  private:
    struct sigaction oldInt_ = {}, oldTerm_ = {}, oldPipe_ = {};
};

// Whether SIGINT or SIGTERM arrived since the last InterruptGuard was installed.
bool interrupted();

}  // namespace glassay::runner
