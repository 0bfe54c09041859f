// SIGINT, SIGTERM and SIGHUP stop a run or a sweep cleanly: the handler only records the
// signal and sets the flag that the simulation polls between heater blocks (cancel.hpp), so
// the run ends by throwing Cancelled and the normal unwinding removes what it made in --out
// (the lock file, the staging folder, a folder it created). The process then ends by the same
// signal (exit status 128 + signal for the shell). A second signal ends it at once.
#pragma once

#include <atomic>
#include <string>

namespace ewhflex {

// Installs the handlers; returns the flag they set (for Progress::cancel).
const std::atomic<bool>* stop_on_signals();

// The signal that asked the process to stop, or 0.
int stop_signal();

// "SIGTERM" and the like, for messages.
std::string signal_name(int signo);

// Ends the process by `stop_signal()` with its default action (the handlers are removed
// first); under mpirun, where dying by a signal makes the launcher print a banner, it returns
// 128 + the signal instead. Call after every object that cleans up has been destroyed.
int end_by_stop_signal(bool under_mpi);

}  // namespace ewhflex
