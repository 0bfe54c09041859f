#include "plotter.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "input_error.hpp"

extern char** environ;

namespace ewhflex {
namespace {

std::string outcome(int status, const std::string& python, const std::string& script) {
    if (WIFEXITED(status)) {
        const int code = WEXITSTATUS(status);
        if (code == PLOT_EXIT_NO_MATPLOTLIB)
            return python +
                   " cannot import matplotlib: install python3-matplotlib or pass "
                   "--no-plots";
        return script + " failed with exit status " + std::to_string(code) +
               " (its message is above)";
    }
    if (WIFSIGNALED(status))
        return script + " was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
               strsignal(WTERMSIG(status)) + ")";
    return script + " ended abnormally";
}

}  // namespace

FigureDrawer::FigureDrawer(const std::filesystem::path& script, const std::string& missing,
                           const std::filesystem::path& dir, bool quiet,
                           std::vector<std::string> options)
    : script_(script.string()) {
    if (script.empty())
        throw InputError("figures", 0, 0,
                         "plotter " + missing +
                             "; expected plot.py installed beside the program, EWHFLEX_PLOTTER, "
                             "or --no-plots");
    const std::string python = EWHFLEX_PYTHON;
    std::vector<std::string> args{python, script_, dir.string(), "--wait"};
    args.insert(args.end(), options.begin(), options.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    // A socket rather than a pipe: send() with MSG_NOSIGNAL reports a plotter that has already
    // exited (no matplotlib) as EPIPE instead of killing this process with SIGPIPE.
    int ends[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
        throw std::runtime_error(std::string("cannot create the plotter's control socket: ") +
                                 std::strerror(errno));
    if (quiet) {
        // An unlinked file, not a pipe: nobody has to read it while the plotter runs.
        if (std::FILE* f = std::tmpfile()) {
            kept_err_ = ::fcntl(::fileno(f), F_DUPFD_CLOEXEC, 0);
            std::fclose(f);
        }
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, ends[1], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    if (quiet) {
        if (kept_err_ >= 0)
            posix_spawn_file_actions_adddup2(&actions, kept_err_, STDERR_FILENO);
        else
            posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    }
    const int spawn_error =
        posix_spawn(&pid_, python.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(ends[1]);
    if (spawn_error != 0) {
        ::close(ends[0]);
        pid_ = -1;
        throw InputError(python, 0, 0,
                         std::string("cannot start the figures' interpreter: ") +
                             std::strerror(spawn_error) + "; expected python3, or --no-plots");
    }
    control_ = ends[0];
}

FigureDrawer::~FigureDrawer() {
    if (kept_err_ >= 0) ::close(kept_err_);
    if (pid_ < 0) return;
    ::close(control_);  // end of input without "draw": the plotter exits without drawing
    wait_for_exit();
}

int FigureDrawer::wait_for_exit() {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
}

// The end of what the plotter wrote to stderr under quiet (its last lines say what failed).
std::string FigureDrawer::kept_messages() const {
    if (kept_err_ < 0) return {};
    constexpr off_t TAIL = 2000;
    const off_t size = ::lseek(kept_err_, 0, SEEK_END);
    if (size <= 0) return {};
    std::string text(std::size_t(std::min(size, TAIL)), '\0');
    const ssize_t n = ::pread(kept_err_, text.data(), text.size(), size - off_t(text.size()));
    text.resize(n > 0 ? std::size_t(n) : 0);
    return text;
}

std::optional<FigureFailure> FigureDrawer::draw(int workers) {
    // Answer and reap even when the plotter exited early: its exit status says why.
    const std::string command = "draw " + std::to_string(workers) + "\n";
    [[maybe_unused]] const ssize_t sent =
        ::send(control_, command.data(), command.size(), MSG_NOSIGNAL);
    ::close(control_);
    const int status = wait_for_exit();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return std::nullopt;
    const std::string kept = kept_messages();
    if (!kept.empty()) std::fputs(kept.c_str(), stderr);
    const bool environment = WIFEXITED(status) && WEXITSTATUS(status) == PLOT_EXIT_NO_MATPLOTLIB;
    return FigureFailure{outcome(status, EWHFLEX_PYTHON, script_), environment};
}

void refuse_unwritable_figures_folder(const std::filesystem::path& dir) {
    const std::filesystem::path figures = dir / "figures";
    std::error_code ec;
    const auto status = std::filesystem::symlink_status(figures, ec);
    if (!std::filesystem::exists(status)) return;  // the plotter creates it
    if (!std::filesystem::is_directory(std::filesystem::status(figures, ec)))
        throw InputError(figures.string(), 0, 0,
                         "exists and is not a folder; expected the figures folder of --out "
                         "(remove or rename it, or pass --no-plots)");
    if (::access(figures.c_str(), W_OK | X_OK) != 0)
        throw InputError(figures.string(), 0, 0,
                         std::string("cannot be written: ") + std::strerror(errno) +
                             "; expected a writable figures folder (or --no-plots)");
}

}  // namespace ewhflex
