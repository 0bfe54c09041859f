#include "plotter.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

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

bool draw_figures(const std::filesystem::path& script_path, const std::filesystem::path& dir,
                  bool quiet, const std::vector<std::string>& options) {
    const std::string python = EWHFLEX_PYTHON;
    const std::string script = script_path.string();
    std::vector<std::string> args{python, script, dir.string()};
    args.insert(args.end(), options.begin(), options.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    if (quiet) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int spawn_error =
        posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);

    std::string problem;
    if (spawn_error != 0) {
        problem = "cannot start " + python + ": " + std::strerror(spawn_error);
    } else {
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
        problem = outcome(status, python, script);
    }
    if (!quiet)
        std::fprintf(stderr, "ewhflex: warning: figures not drawn: %s; the CSVs are complete.\n",
                     problem.c_str());
    return false;
}

}  // namespace ewhflex
