#include "file_access.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "input_error.hpp"

namespace ewhflex {
namespace {

std::string stat_problem(const std::filesystem::path& path, int error) {
    struct stat link {};
    switch (error) {
        case ENOENT:
            if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
                return "is a symbolic link whose target does not exist";
            return "not found";
        case ELOOP:
            return "is a symbolic-link loop (too many levels of symbolic links)";
        case EACCES:
            return "cannot be reached: permission denied on a folder of the path";
        case ENAMETOOLONG:
            return "path is too long for the operating system";
        case ENOTDIR:
            return "a part of the path is not a folder";
        default:
            return std::string("cannot be examined: ") + std::strerror(error);
    }
}

std::optional<std::string> type_problem(mode_t mode) {
    if (S_ISREG(mode)) return std::nullopt;
    if (S_ISDIR(mode)) return "is a folder, expected a regular file";
    if (S_ISFIFO(mode)) return "is a FIFO (named pipe), expected a regular file";
    if (S_ISSOCK(mode)) return "is a socket, expected a regular file";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, expected a regular file";
    return "is not a regular file";
}

std::optional<std::string> size_problem(const struct stat& st) {
    if (std::uintmax_t(st.st_size) <= MAX_INPUT_BYTES) return std::nullopt;
    return "is " + std::to_string(st.st_size) + " bytes, more than the " +
           std::to_string(MAX_INPUT_BYTES >> 20) + " MiB an input file may have";
}

}  // namespace

std::optional<std::string> regular_file_problem(const std::filesystem::path& path) {
    if (path.empty()) return "empty path";
    // Every path ends up in run.json (JSON is UTF-8) and in messages.
    if (utf8_valid_prefix(path.native()) != path.native().size())
        return "path is not UTF-8; expected a UTF-8 file name";
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return stat_problem(path, errno);
    if (auto problem = type_problem(st.st_mode)) return problem;
    if (auto problem = size_problem(st)) return problem;
    if (::access(path.c_str(), R_OK) != 0) return "is not readable: permission denied";
    return std::nullopt;
}

std::string read_file(const std::filesystem::path& path) {
    const auto fail = [&](const std::string& problem) -> std::string {
        throw InputError(path.string(), 0, 0, problem);
    };
    if (auto problem = regular_file_problem(path)) fail(*problem);
    // O_NONBLOCK: should the path have become a FIFO since the check, open must not hang.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        fail(errno == EACCES ? "is not readable: permission denied"
                             : std::string("cannot be opened: ") + std::strerror(errno));
    struct stat st {};
    std::optional<std::string> problem;
    if (::fstat(fd, &st) != 0)
        problem = std::string("cannot be examined: ") + std::strerror(errno);
    else if (!(problem = type_problem(st.st_mode)))
        problem = size_problem(st);
    std::string text;
    if (!problem) {
        text.reserve(std::size_t(st.st_size));
        char buffer[1 << 16];
        while (true) {
            const ssize_t n = ::read(fd, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                problem = std::string("read error: ") + std::strerror(errno);
                break;
            }
            if (n == 0) break;
            text.append(buffer, std::size_t(n));
            if (text.size() > MAX_INPUT_BYTES) {
                problem = "grew beyond the input size limit while being read";
                break;
            }
        }
    }
    ::close(fd);  // read-only: a failed close loses nothing
    if (problem) fail(*problem);
    return text;
}

}  // namespace ewhflex
