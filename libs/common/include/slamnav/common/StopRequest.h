// Ctrl-C / SIGTERM handling for long jobs: the first signal asks the job to
// stop at the next record and still write everything computed so far; a
// second signal terminates immediately.
#pragma once

namespace slamnav::common {

/// Install the SIGINT/SIGTERM handlers (idempotent).
void installStopHandler();
/// True once a stop was requested (by a signal or requestStop()).
bool stopRequested();
void requestStop();

}  // namespace slamnav::common
