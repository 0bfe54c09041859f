// How a sweep's cases are shared over the ranks of an MPI job (docs/scale-out.md, "Sweeps"):
// rank 0 hands the next unfinished case to whichever rank asks for work, so a slow case holds
// only the rank that runs it. Rank 0 runs cases too, on a thread of its own, while its main
// thread answers the other ranks (MPI is called from the main thread only). A single process
// runs the cases in order.
#pragma once

#include <atomic>
#include <functional>

namespace ewhflex {

struct CaseWork {
    int cases = 0;  // cases 0 .. cases - 1, handed out in this order
    // On rank 0 only, one call at a time: whether case `index` has still to run (false: it is
    // finished, and reported as such by to_run itself). Asked when the case's turn comes, so
    // that nothing is kept per case.
    std::function<bool(int index)> to_run;
    std::function<void(int index)> run;  // runs and writes one case, on any rank
    // On rank 0 only, one call at a time: case `index` was finished by rank `rank`.
    std::function<void(int index, int rank)> on_done;
    // When set, it stops the schedule: no case is handed out any more and rank 0 throws
    // Cancelled (cancel.hpp) once its own case has stopped.
    const std::atomic<bool>* stop = nullptr;
};

// Every rank of the job calls it.
void run_cases(const CaseWork& work);

}  // namespace ewhflex
