// The cluster of a build without MPI: one process, rank 0 of 1, nothing to send.
#include <stdexcept>

#include "cluster.hpp"

namespace ewhflex::cluster {

Session::Session(int&, char**&) {}
Session::~Session() = default;

std::string mpi_library() {
    return {};
}
int rank() {
    return 0;
}
int size() {
    return 1;
}
void sum_to_root(std::span<std::int64_t>) {}
std::vector<std::vector<std::byte>> gather_to_root(std::span<const std::byte> bytes) {
    return {std::vector<std::byte>(bytes.begin(), bytes.end())};
}
int max_over_ranks(int value) {
    return value;
}

// With one rank there is nobody to talk to: a call is a logic error of the caller.
void send(int, std::int64_t) {
    throw std::logic_error("cluster::send: a single process has no other rank");
}
Message receive_from_any() {
    throw std::logic_error("cluster::receive_from_any: a single process has no other rank");
}
std::optional<Message> poll_from_any() {
    throw std::logic_error("cluster::poll_from_any: a single process has no other rank");
}
std::int64_t receive_from(int) {
    throw std::logic_error("cluster::receive_from: a single process has no other rank");
}
void abort_job(int) {}

}  // namespace ewhflex::cluster
