#include "output_dir.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "file_access.hpp"
#include "input_error.hpp"
#include "sha256.hpp"

namespace ewhflex {
namespace {

const std::string STAGING_PREFIX = ".ewhflex-staging-";

[[noreturn]] void io_failure(const std::filesystem::path& p, const char* what) {
    throw std::runtime_error("cannot " + std::string(what) + " " + p.string() + ": " +
                             std::strerror(errno));
}

// Writes, flushes to the disk and closes `p`; every step is checked (a full disk shows at
// write, fsync or close).
void write_durably(const std::filesystem::path& p, const std::string& content) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) io_failure(p, "create");
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int error = errno;
            ::close(fd);
            errno = error;
            io_failure(p, "write");
        }
        done += std::size_t(n);
    }
    if (::fsync(fd) != 0) {
        const int error = errno;
        ::close(fd);
        errno = error;
        io_failure(p, "flush");
    }
    if (::close(fd) != 0) io_failure(p, "close");
}

void sync_folder(const std::filesystem::path& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) io_failure(dir, "open");
    const int rc = ::fsync(fd);
    ::close(fd);
    if (rc != 0 && errno != EINVAL) io_failure(dir, "flush");
}

// The PID in a leftover's name (".ewhflex-staging-PID", ".NAME.tmp-PID"), or 0.
pid_t leftover_pid(const std::string& name) {
    std::string digits;
    if (name.starts_with(STAGING_PREFIX))
        digits = name.substr(STAGING_PREFIX.size());
    else if (name.starts_with(".") && name.find(".tmp-") != std::string::npos)
        digits = name.substr(name.rfind(".tmp-") + 5);
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
        return 0;
    return pid_t(std::stol(digits));
}

bool process_alive(pid_t pid) {
    return ::kill(pid, 0) == 0 || errno == EPERM;
}

}  // namespace

OutputDir::OutputDir(std::filesystem::path dir) : dir_(std::move(dir)) {
    const std::string name = dir_.string();
    if (dir_.empty()) throw InputError("--out", 0, 0, "empty path; expected an output folder");
    if (utf8_valid_prefix(name) != name.size())
        throw InputError("--out", 0, 0,
                         quote_value(name) + " is not UTF-8; expected a UTF-8 folder name");
    std::error_code ec;
    const auto status = std::filesystem::status(dir_, ec);
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(dir_, ec)) &&
        !std::filesystem::exists(status))
        throw InputError(name, 0, 0,
                         "is a dangling symbolic link (to " +
                             quote_value(std::filesystem::read_symlink(dir_, ec).string()) +
                             ", which does not exist); expected an output folder (--out): "
                             "create the link's target or name another folder");
    if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
        throw InputError(name, 0, 0,
                         "exists and is not a directory; expected an output folder (--out)");
    for (std::filesystem::path p = dir_; !p.empty() && !std::filesystem::exists(p, ec);
         p = p.parent_path()) {
        created_root_ = p;
        if (p == p.parent_path()) break;
    }
    std::filesystem::create_directories(dir_, ec);
    if (ec || !std::filesystem::is_directory(dir_))
        throw InputError(name, 0, 0,
                         "cannot create the output folder: " +
                             (ec ? ec.message() : std::string("unknown reason")) +
                             "; expected a writable folder (--out)");
    lock();
    clean_leftovers();
    staging_ = dir_ / (STAGING_PREFIX + std::to_string(::getpid()));
    std::filesystem::remove_all(staging_, ec);
    if (::mkdir(staging_.c_str(), 0755) != 0)
        throw InputError(name, 0, 0,
                         std::string("cannot write into the output folder: ") +
                             std::strerror(errno) + "; expected a writable folder (--out)");
}

OutputDir::~OutputDir() {
    std::error_code ec;
    if (!staging_.empty()) std::filesystem::remove_all(staging_, ec);
    if (lock_fd_ >= 0) {
        ::unlink((dir_ / LOCK_FILE).c_str());  // before unlocking: see lock()
        ::close(lock_fd_);
    }
    if (committed_.empty() && !created_root_.empty())
        for (std::filesystem::path p = dir_;; p = p.parent_path()) {
            if (!std::filesystem::remove(p, ec) || p == created_root_) break;  // only if empty
        }
}

void OutputDir::lock() {
    const std::filesystem::path file = dir_ / LOCK_FILE;
    // The holder removes the lock file before it unlocks, so a process that opened the old
    // file may lock an unlinked inode: it checks that the path still names what it locked.
    for (int attempt = 0; attempt < 100; ++attempt) {
        const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0)
            throw InputError(dir_.string(), 0, 0,
                             std::string("cannot create the lock file ") + LOCK_FILE + ": " +
                                 std::strerror(errno) + "; expected a writable folder (--out)");
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            char pid[32] = {};
            const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
            ::close(fd);
            throw InputError(
                dir_.string(), 0, 0,
                "is in use by another ewhflex process" +
                    (n > 0 ? " (PID " + std::string(pid, std::size_t(n)) + ")" : std::string()) +
                    "; expected an output folder that no other run is writing: "
                    "wait for it or use another --out");
        }
        struct stat held {
        }, named{};
        if (::fstat(fd, &held) == 0 && ::stat(file.c_str(), &named) == 0 &&
            held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
            const std::string pid = std::to_string(::getpid());
            if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0)
                io_failure(file, "write");
            lock_fd_ = fd;
            return;
        }
        ::close(fd);
    }
    throw std::runtime_error("cannot lock " + file.string() + ": it keeps being replaced");
}

void OutputDir::clean_leftovers() const {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
        const pid_t pid = leftover_pid(entry.path().filename().string());
        if (pid > 0 && pid != ::getpid() && !process_alive(pid))
            std::filesystem::remove_all(entry.path(), ec);
    }
}

void OutputDir::stage(const std::string& name, const std::string& content) {
    write_durably(staging_ / name, content);
    staged_.emplace_back(name, sha256_hex(content));
}

std::string OutputDir::written_so_far() const {
    if (committed_.empty()) return "nothing was written";
    std::vector<std::string> names;
    for (const auto& [name, sha] : committed_) names.push_back(name);
    return fmt::format("only {} {} written", fmt::join(names, ", "),
                       names.size() == 1 ? "was" : "were");
}

void OutputDir::commit(const std::string& fingerprint) {
    // Check every destination first, so that a destination that cannot be replaced (a folder
    // of that name) fails the run before any earlier result has been overwritten.
    for (const auto& [name, sha] : staged_) {
        std::error_code ec;
        const auto status = std::filesystem::symlink_status(dir_ / name, ec);
        if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
            throw InputError((dir_ / name).string(), 0, 0,
                             "is a folder or another non-regular file; the engine will not "
                             "replace it (" +
                                 written_so_far() + ")");
    }
    if (::unlink((dir_ / MANIFEST_FILE).c_str()) != 0 && errno != ENOENT)
        io_failure(dir_ / MANIFEST_FILE, "remove");
    sync_folder(dir_);
    for (const auto& file : staged_) {
        const auto& name = file.first;  // not a structured binding: clang 14 cannot capture one
        if (::rename((staging_ / name).c_str(), (dir_ / name).c_str()) != 0)
            io_failure(dir_ / name, "move");
        std::erase_if(committed_, [&name](const auto& c) { return c.first == name; });
        committed_.push_back(file);
    }
    staged_.clear();
    sync_folder(dir_);
    nlohmann::ordered_json manifest;
    manifest["fingerprint"] = fingerprint;
    manifest["files"] = nlohmann::ordered_json::array();
    for (const auto& [name, sha] : committed_)
        manifest["files"].push_back({{"name", name}, {"sha256", sha}});
    write_durably(staging_ / MANIFEST_FILE, manifest.dump(2) + "\n");
    if (::rename((staging_ / MANIFEST_FILE).c_str(), (dir_ / MANIFEST_FILE).c_str()) != 0)
        io_failure(dir_ / MANIFEST_FILE, "move");
    sync_folder(dir_);
}

std::optional<std::string> OutputDir::incomplete(const std::filesystem::path& dir,
                                                 const std::string& fingerprint) {
    const std::filesystem::path file = dir / MANIFEST_FILE;
    if (auto problem = regular_file_problem(file))
        return std::string(MANIFEST_FILE) + " " + *problem;
    std::string text;
    try {
        text = read_file(file);
    } catch (const InputError& e) {
        return e.message();
    }
    const auto manifest = nlohmann::json::parse(text, nullptr, false);
    if (manifest.is_discarded() || !manifest.contains("files") || !manifest["files"].is_array())
        return std::string(MANIFEST_FILE) + " is not a manifest";
    if (!fingerprint.empty() && manifest.value("fingerprint", "") != fingerprint)
        return "made from another definition (fingerprint differs)";
    for (const auto& f : manifest["files"]) {
        const std::string name = f.value("name", "");
        if (auto problem = regular_file_problem(dir / name)) return name + " " + *problem;
        try {
            if (sha256_hex(read_file(dir / name)) != f.value("sha256", ""))
                return name + " does not match the manifest";
        } catch (const InputError& e) {
            return name + ": " + e.message();
        }
    }
    return std::nullopt;
}

}  // namespace ewhflex
