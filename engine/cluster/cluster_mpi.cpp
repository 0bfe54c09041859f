// The cluster of a build with MPI. MPI is initialised only when a launcher started the
// process, so a standalone run behaves, and costs, exactly as in a build without MPI.
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "cluster.hpp"

namespace ewhflex::cluster {
namespace {

bool joined = false;

// Open MPI's mpirun, PMIx launchers (srun --mpi=pmix) and PMI-1/2 launchers set these.
bool launched_by_mpi() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(name)) return true;
    return false;
}

void check(int code, const char* what) {
    if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// The tag of gather_to_root's messages, apart from the sweep's scheduling integers (tag 0).
constexpr int GATHER_TAG = 1;
// MPI counts are ints: byte buffers go in pieces of at most this.
constexpr std::size_t BYTE_PIECE = std::size_t(1) << 30;

}  // namespace

Session::Session(int& argc, char**& argv) {
    if (!launched_by_mpi()) return;
    // Only the main thread calls MPI; TBB's workers never do.
    int provided = 0;
    check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    joined = true;
}

Session::~Session() {
    if (joined) MPI_Finalize();
    joined = false;
}

std::string mpi_library() {
    char version[MPI_MAX_LIBRARY_VERSION_STRING];
    int length = 0;
    MPI_Get_library_version(version, &length);
    const std::string text(version, std::size_t(length));
    return text.substr(0, text.find(','));  // "Open MPI v4.1.4, package: ..." -> name and version
}

int rank() {
    int r = 0;
    if (joined) MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

int size() {
    int n = 1;
    if (joined) MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
}

void sum_to_root(std::span<std::int64_t> values) {
    if (size() == 1) return;
    // MPI counts are ints: large buffers go in pieces.
    constexpr std::size_t PIECE = std::size_t(1) << 26;  // 512 MiB of int64
    for (std::size_t first = 0; first < values.size(); first += PIECE) {
        const int count = int(std::min(PIECE, values.size() - first));
        std::int64_t* data = values.data() + first;
        if (is_root())
            check(MPI_Reduce(MPI_IN_PLACE, data, count, MPI_INT64_T, MPI_SUM, 0, MPI_COMM_WORLD),
                  "MPI_Reduce");
        else
            check(MPI_Reduce(data, nullptr, count, MPI_INT64_T, MPI_SUM, 0, MPI_COMM_WORLD),
                  "MPI_Reduce");
    }
}

std::vector<std::vector<std::byte>> gather_to_root(std::span<const std::byte> bytes) {
    const int ranks = size();
    if (ranks == 1) return {std::vector<std::byte>(bytes.begin(), bytes.end())};
    const std::uint64_t mine = bytes.size();
    std::vector<std::uint64_t> lengths(is_root() ? std::size_t(ranks) : 0);
    check(MPI_Gather(&mine, 1, MPI_UINT64_T, lengths.data(), 1, MPI_UINT64_T, 0, MPI_COMM_WORLD),
          "MPI_Gather");
    if (!is_root()) {
        for (std::size_t first = 0; first < bytes.size(); first += BYTE_PIECE)
            check(MPI_Send(bytes.data() + first, int(std::min(BYTE_PIECE, bytes.size() - first)),
                           MPI_BYTE, 0, GATHER_TAG, MPI_COMM_WORLD),
                  "MPI_Send");
        return {};
    }
    std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(ranks));
    out[0].assign(bytes.begin(), bytes.end());
    for (int from = 1; from < ranks; ++from) {
        std::vector<std::byte>& buffer = out[std::size_t(from)];
        buffer.resize(std::size_t(lengths[std::size_t(from)]));
        for (std::size_t first = 0; first < buffer.size(); first += BYTE_PIECE)
            check(MPI_Recv(buffer.data() + first, int(std::min(BYTE_PIECE, buffer.size() - first)),
                           MPI_BYTE, from, GATHER_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
                  "MPI_Recv");
    }
    return out;
}

int max_over_ranks(int value) {
    if (size() == 1) return value;
    int largest = value;
    check(MPI_Allreduce(&value, &largest, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
    return largest;
}

void send(int to, std::int64_t value) {
    check(MPI_Send(&value, 1, MPI_INT64_T, to, 0, MPI_COMM_WORLD), "MPI_Send");
}

Message receive_from_any() {
    Message m{0, 0};
    MPI_Status status;
    check(MPI_Recv(&m.value, 1, MPI_INT64_T, MPI_ANY_SOURCE, 0, MPI_COMM_WORLD, &status),
          "MPI_Recv");
    m.from = status.MPI_SOURCE;
    return m;
}

std::optional<Message> poll_from_any() {
    int arrived = 0;
    MPI_Status status;
    check(MPI_Iprobe(MPI_ANY_SOURCE, 0, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
    if (!arrived) return std::nullopt;
    return Message{status.MPI_SOURCE, receive_from(status.MPI_SOURCE)};
}

std::int64_t receive_from(int from) {
    std::int64_t value = 0;
    check(MPI_Recv(&value, 1, MPI_INT64_T, from, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
    return value;
}

void abort_job(int exit_code) {
    if (size() > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
}

}  // namespace ewhflex::cluster
