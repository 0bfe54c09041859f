#include "stop_signals.hpp"

#include <signal.h>

#include <csignal>

namespace ewhflex {
namespace {

constexpr int STOP_SIGNALS[] = {SIGINT, SIGTERM, SIGHUP};

std::atomic<bool> stop_requested{false};
volatile std::sig_atomic_t stop_signo = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

// Async-signal-safe: a flag, and for a second signal the default action (the user insists).
extern "C" void on_stop_signal(int signo) {
    if (stop_signo != 0) {
        ::signal(signo, SIG_DFL);
        ::raise(signo);
        return;
    }
    stop_signo = signo;
    stop_requested.store(true, std::memory_order_relaxed);
}

}  // namespace

const std::atomic<bool>* stop_on_signals() {
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;  // system calls go on; the simulation polls the flag
    for (const int signo : STOP_SIGNALS) ::sigaction(signo, &action, nullptr);
    return &stop_requested;
}

int stop_signal() {
    return stop_signo;
}

std::string signal_name(int signo) {
    switch (signo) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        case SIGHUP:
            return "SIGHUP";
        default:
            return "signal " + std::to_string(signo);
    }
}

int end_by_stop_signal(bool under_mpi) {
    const int signo = stop_signo;
    if (!under_mpi) {
        ::signal(signo, SIG_DFL);
        ::raise(signo);
    }
    return 128 + signo;
}

}  // namespace ewhflex
