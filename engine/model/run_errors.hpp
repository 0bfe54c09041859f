// How an error ends the program, in one place for every door (the command line, mpirun):
// bad input and exhausted resources are exit 2 with "error:", anything else exit 1 with
// "internal error:" (docs/robustness.md, the contract).
#pragma once

#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

namespace ewhflex {

inline constexpr int EXIT_BAD_INPUT = 2;
inline constexpr int EXIT_INTERNAL = 1;

struct ErrorReport {
    int exit_code;
    std::string message;  // one line without the "ewhflex: " prefix: "error: ..."
};

// InputError and std::invalid_argument (an unusable --arch): exit 2 with their message;
// std::bad_alloc: exit 2, memory ran out, with what to reduce (memory_estimate.hpp); anything
// else: exit 1.
ErrorReport report_of(const std::exception_ptr& error);

// Thrown on every rank of a job when `run_checked_on_every_rank` saw a failure on some rank:
// `message` is empty on the ranks that keep quiet, so that the job prints it once.
class RankFailure : public std::runtime_error {
  public:
    RankFailure(int exit_code, std::string message)
        : std::runtime_error(message), exit_code_(exit_code), message_(std::move(message)) {}
    int exit_code() const { return exit_code_; }
    const std::string& message() const { return message_; }

  private:
    int exit_code_;
    std::string message_;
};

// Runs `checks` (loading and checking inputs, preparing --out) on every rank, then lets the
// ranks agree: if it threw anywhere, every rank throws RankFailure with the highest exit code,
// the message kept by rank 0 if it failed (else by the ranks that failed). No rank is left
// waiting and no MPI_Abort is needed. In a single process the error passes unchanged.
void run_checked_on_every_rank(const std::function<void()>& checks);

}  // namespace ewhflex
