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
#include <utility>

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

int create_file(const std::filesystem::path& p) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) io_failure(p, "create");
    return fd;
}

void write_all(int fd, const std::filesystem::path& p, std::string_view content) {
    while (!content.empty()) {
        const ssize_t n = ::write(fd, content.data(), content.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) io_failure(p, "write");
        content.remove_prefix(std::size_t(n));
    }
}

// Flushes the file to the disk and closes it (fd becomes -1); every step is checked (a full
// disk shows at write, fsync or close).
void flush_and_close(int& fd, const std::filesystem::path& p) {
    if (::fsync(fd) != 0) io_failure(p, "flush");
    if (::close(std::exchange(fd, -1)) != 0) io_failure(p, "close");
}

// An open file being written, closed when it goes out of scope (an error unwinding).
class WrittenFile {
  public:
    explicit WrittenFile(std::filesystem::path p) : path_(std::move(p)), fd_(create_file(path_)) {}
    WrittenFile(WrittenFile&& other) noexcept
        : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}
    WrittenFile(const WrittenFile&) = delete;
    WrittenFile& operator=(const WrittenFile&) = delete;
    WrittenFile& operator=(WrittenFile&&) = delete;
    ~WrittenFile() {
        if (fd_ >= 0) ::close(fd_);
    }
    void write(std::string_view content) { write_all(fd_, path_, content); }
    void flush_and_close() { ewhflex::flush_and_close(fd_, path_); }

  private:
    std::filesystem::path path_;
    int fd_;
};

void write_durably(const std::filesystem::path& p, const std::string& content) {
    WrittenFile file(p);
    file.write(content);
    file.flush_and_close();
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

// A folder's manifest: the fingerprint it was made from and every file with its SHA-256.
std::string manifest_text(const std::string& fingerprint,
                          const std::vector<std::pair<std::string, std::string>>& files) {
    nlohmann::ordered_json manifest;
    manifest["fingerprint"] = fingerprint;
    manifest["files"] = nlohmann::ordered_json::array();
    for (const auto& [name, sha] : files)
        manifest["files"].push_back({{"name", name}, {"sha256", sha}});
    return manifest.dump(2) + "\n";
}

// The (name, SHA-256) entries of dir's manifest, or why there is no usable one made from
// `fingerprint` (empty: any).
struct ManifestEntries {
    std::vector<std::pair<std::string, std::string>> files;
    std::optional<std::string> problem;
};

ManifestEntries manifest_entries(const std::filesystem::path& dir, const std::string& fingerprint) {
    const std::filesystem::path file = dir / MANIFEST_FILE;
    if (auto problem = regular_file_problem(file))
        return {{}, std::string(MANIFEST_FILE) + " " + *problem};
    std::string text;
    try {
        text = read_file(file);
    } catch (const InputError& e) {
        return {{}, e.message()};
    }
    const auto manifest = nlohmann::json::parse(text, nullptr, false);
    if (manifest.is_discarded() || !manifest.contains("files") || !manifest["files"].is_array())
        return {{}, std::string(MANIFEST_FILE) + " is not a manifest"};
    if (!fingerprint.empty() && manifest.value("fingerprint", "") != fingerprint)
        return {{}, "made from another definition (fingerprint differs)"};
    ManifestEntries entries;
    for (const auto& f : manifest["files"])
        entries.files.emplace_back(f.value("name", ""), f.value("sha256", ""));
    return entries;
}

// The content of a file a manifest lists, or why it does not match the manifest.
std::optional<std::string> listed_file_problem(const std::filesystem::path& dir,
                                               const std::string& name, const std::string& sha,
                                               std::string* content) {
    if (auto problem = regular_file_problem(dir / name)) return name + " " + *problem;
    try {
        std::string text = read_file(dir / name);
        if (sha256_hex(text) != sha) return name + " does not match the manifest";
        if (content) *content = std::move(text);
    } catch (const InputError& e) {
        return name + ": " + e.message();
    }
    return std::nullopt;
}

// Keeps a staging folder of write_folder_atomically() only until the commit moved it.
struct StagingGuard {
    std::filesystem::path path;
    ~StagingGuard() {
        std::error_code ec;
        if (!path.empty()) std::filesystem::remove_all(path, ec);
    }
};

// The files and their manifest, written but not yet flushed to the disk.
std::vector<WrittenFile> write_unflushed(const std::filesystem::path& staged,
                                         const std::vector<FolderFile>& files,
                                         const std::string& fingerprint) {
    std::vector<WrittenFile> written;
    std::vector<std::pair<std::string, std::string>> listed;
    const auto write = [&](const std::string& name, const std::string& text) {
        written.emplace_back(staged / name);
        written.back().write(text);
    };
    for (const FolderFile& f : files) {
        write(f.name, f.text);
        listed.emplace_back(f.name, sha256_hex(f.text));
    }
    write(MANIFEST_FILE, manifest_text(fingerprint, listed));
    return written;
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
    remove_leftovers(dir_);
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

void remove_leftovers(const std::filesystem::path& dir) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const pid_t pid = leftover_pid(entry.path().filename().string());
        if (pid > 0 && pid != ::getpid() && !process_alive(pid))
            std::filesystem::remove_all(entry.path(), ec);
    }
}

StagedFile::StagedFile(std::filesystem::path path, std::string name)
    : path_(std::move(path)), name_(std::move(name)), fd_(create_file(path_)) {}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : path_(std::move(other.path_)),
      name_(std::move(other.name_)),
      fd_(std::exchange(other.fd_, -1)),
      buffer_(std::move(other.buffer_)),
      sha_(other.sha_) {}

StagedFile::~StagedFile() {
    if (fd_ >= 0) ::close(fd_);
}

void StagedFile::append(std::string_view text) {
    sha_.update(text);
    buffer_ += text;
    if (buffer_.size() >= (std::size_t(1) << 20)) write_buffer();  // bounded, large writes
}

void StagedFile::write_buffer() {
    write_all(fd_, path_, buffer_);
    buffer_.clear();
}

std::string StagedFile::finish() {
    write_buffer();
    flush_and_close(fd_, path_);
    return sha_.hex();
}

StagedFile OutputDir::open_staged(const std::string& name) const {
    return StagedFile(staging_ / name, name);
}

void OutputDir::stage(StagedFile& file) {
    const std::string sha = file.finish();
    staged_.emplace_back(file.name(), sha);
}

void OutputDir::stage(const std::string& name, const std::string& content) {
    StagedFile file = open_staged(name);
    file.append(content);
    stage(file);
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
    write_durably(staging_ / MANIFEST_FILE, manifest_text(fingerprint, committed_));
    if (::rename((staging_ / MANIFEST_FILE).c_str(), (dir_ / MANIFEST_FILE).c_str()) != 0)
        io_failure(dir_ / MANIFEST_FILE, "move");
    sync_folder(dir_);
}

std::optional<std::string> OutputDir::incomplete(const std::filesystem::path& dir,
                                                 const std::string& fingerprint) {
    const ManifestEntries manifest = manifest_entries(dir, fingerprint);
    if (manifest.problem) return manifest.problem;
    for (const auto& [name, sha] : manifest.files)
        if (auto problem = listed_file_problem(dir, name, sha, nullptr)) return problem;
    return std::nullopt;
}

std::vector<FolderFile> read_committed_folder(const std::filesystem::path& dir,
                                              const std::string& fingerprint) {
    const auto fail = [&dir](const std::string& problem) {
        return std::runtime_error("folder " + dir.string() + " is not complete: " + problem);
    };
    const ManifestEntries manifest = manifest_entries(dir, fingerprint);
    if (manifest.problem) throw fail(*manifest.problem);
    std::vector<FolderFile> files;
    for (const auto& [name, sha] : manifest.files) {
        files.push_back({name, {}});
        if (auto problem = listed_file_problem(dir, name, sha, &files.back().text))
            throw fail(*problem);
    }
    return files;
}

std::string read_committed_file(const std::filesystem::path& dir, const std::string& name) {
    const auto incomplete = [&dir](const std::string& problem) {
        return InputError(dir.string(), 0, 0,
                          "is not a complete ewhflex output folder: " + problem +
                              "; expected the folder of a finished run (its manifest.json, "
                              "written last, and every file it lists unchanged)");
    };
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw InputError(
            dir.string(), 0, 0,
            std::string(std::filesystem::exists(dir, ec) ? "is not a folder" : "not found") +
                "; expected the output folder of a finished run");
    const ManifestEntries manifest = manifest_entries(dir, {});
    if (manifest.problem) throw incomplete(*manifest.problem);
    std::optional<std::string> text;
    for (const auto& [listed, sha] : manifest.files) {
        std::string content;
        if (auto problem =
                listed_file_problem(dir, listed, sha, listed == name ? &content : nullptr))
            throw incomplete(*problem);
        if (listed == name) text = std::move(content);
    }
    if (!text)
        throw InputError((dir / name).string(), 0, 0,
                         "is not among the files of the run that manifest.json lists; expected a "
                         "run folder written by an ewhflex that writes " +
                             name);
    return *text;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
    // Built by appending: GCC 12 warns (-Wrestrict, a false positive) on "." + std::string.
    std::string name = ".";
    name += path.filename().string();
    name += ".tmp-" + std::to_string(::getpid());
    const std::filesystem::path temporary = path.parent_path() / name;
    try {
        write_durably(temporary, content);
        if (::rename(temporary.c_str(), path.c_str()) != 0) io_failure(path, "replace");
    } catch (...) {
        ::unlink(temporary.c_str());
        throw;
    }
    sync_folder(path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

void write_folder_atomically(const std::filesystem::path& folder,
                             const std::vector<FolderFile>& files, const std::string& fingerprint) {
    const std::filesystem::path parent = folder.parent_path();
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    // One staging folder per process, named as the leftovers remove_leftovers() knows.
    const std::filesystem::path root = parent / (STAGING_PREFIX + std::to_string(::getpid()));
    if (::mkdir(root.c_str(), 0755) != 0 && errno != EEXIST) io_failure(root, "create");
    StagingGuard staged{root / folder.filename()};
    std::filesystem::remove_all(staged.path, ec);
    if (::mkdir(staged.path.c_str(), 0755) != 0) io_failure(staged.path, "create");
    std::vector<WrittenFile> written = write_unflushed(staged.path, files, fingerprint);
    // The batched pass: every file was written before the first fsync, so the disk takes
    // them in one flush rather than one per file.
    for (WrittenFile& f : written) f.flush_and_close();
    sync_folder(staged.path);
    StagingGuard previous{root / (folder.filename().string() + ".previous")};
    std::filesystem::remove_all(previous.path, ec);
    if (::rename(folder.c_str(), previous.path.c_str()) != 0 && errno != ENOENT)
        io_failure(folder, "replace");
    if (::rename(staged.path.c_str(), folder.c_str()) != 0) io_failure(folder, "move");
    staged.path.clear();
    sync_folder(parent);
    std::filesystem::remove_all(previous.path, ec);
    previous.path.clear();
    ::rmdir(root.c_str());  // fails, harmlessly, while another thread stages a folder in it
}

}  // namespace ewhflex
