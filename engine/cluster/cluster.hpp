// The processes a run is spread over (docs/scale-out.md): under mpirun or srun every process
// is one rank of an MPI job; otherwise, or when the program was built without MPI, the only
// process is rank 0 of 1. The engine talks to the cluster through these few calls only, so
// nothing else depends on whether MPI is compiled in (cluster_mpi.cpp or cluster_single.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ewhflex::cluster {

// Joins the job if the process was launched by an MPI launcher (and leaves it when destroyed);
// a process started on its own stays a single process and never initialises MPI.
class Session {
  public:
    Session(int& argc, char**& argv);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;
};

// "Open MPI 4.1.4" when MPI is compiled in, empty otherwise.
std::string mpi_library();
int rank();
int size();
inline bool is_root() {
    return rank() == 0;
}

// Element-wise sum of every rank's `values` into rank 0's; the other ranks' buffers are left
// as they were. Integer sums are exact, so the order in which ranks are added does not matter.
// Every rank must call it with the same length.
void sum_to_root(std::span<std::int64_t> values);

// Every rank's `bytes`, in rank order (rank 0's own first), on rank 0; the other ranks get an
// empty list. A collective: every rank calls it, with any length (the run's dispatch results,
// docs/scale-out.md).
std::vector<std::vector<std::byte>> gather_to_root(std::span<const std::byte> bytes);

// The largest of every rank's `value`, on every rank (a collective: every rank calls it).
int max_over_ranks(int value);

// One integer to one rank, and the next integer from any rank (sweep scheduling).
void send(int to, std::int64_t value);
struct Message {
    int from;
    std::int64_t value;
};
Message receive_from_any();
// The next integer from any rank if one has arrived, without waiting.
std::optional<Message> poll_from_any();
std::int64_t receive_from(int from);

// Ends every rank of the job, e.g. after an error on one of them that the others would wait
// on forever. Does nothing in a single process (the caller then returns its exit code).
void abort_job(int exit_code);

}  // namespace ewhflex::cluster
