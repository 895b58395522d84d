#include "subprocess.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "microimpact/io/signal_cleanup.hpp"

extern char** environ;

namespace microimpact {

namespace fs = std::filesystem;

namespace {

// Waits for the child to end and reaps it. The child stays registered for the signal
// handler (which kills it) until it has ended; it is forgotten before it is reaped, so that
// its process id cannot be taken by another process while it is registered.
int wait_for(pid_t pid, const std::string& who, const std::string& program) {
    SignalCleanup registered = SignalCleanup::child(pid);
    siginfo_t info{};
    while (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) < 0)
        if (errno != EINTR)
            throw std::runtime_error(fmt::format("{}: waiting for {}: {}", who, program, std::strerror(errno)));
    registered.release();
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            throw std::runtime_error(fmt::format("{}: waiting for {}: {}", who, program, std::strerror(errno)));
    return status;
}

// This process's environment, each entry of `set_env` (NAME=VALUE) in place of its name's.
std::vector<std::string> environment_with(const std::vector<std::string>& set_env) {
    const auto name_of = [](const std::string& entry) { return entry.substr(0, entry.find('=') + 1); };
    std::vector<std::string> env = set_env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry(*e);
        bool replaced = false;
        for (const std::string& s : set_env) replaced = replaced || name_of(s) == name_of(entry);
        if (!replaced) env.push_back(entry);
    }
    return env;
}

std::vector<char*> pointers_to(std::vector<std::string>& strings) {
    std::vector<char*> pointers;
    for (std::string& s : strings) pointers.push_back(s.data());
    pointers.push_back(nullptr);
    return pointers;
}

}  // namespace

int run_program(const std::vector<std::string>& argv, const std::string& who, const fs::path& out, const fs::path& err,
                const std::vector<std::string>& set_env) {
    std::vector<std::string> args = argv;
    std::vector<std::string> env = environment_with(set_env);
    std::vector<char*> pointers = pointers_to(args), env_pointers = pointers_to(env);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int rc = ::posix_spawn(&pid, args[0].c_str(), &actions, nullptr, pointers.data(), env_pointers.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error(fmt::format("{}: cannot run {}: {}", who, args[0], std::strerror(rc)));
    return wait_for(pid, who, args[0]);
}

std::string failure_text(int status) {
    if (WIFEXITED(status)) return WEXITSTATUS(status) == 0 ? "" : fmt::format("exit status {}", WEXITSTATUS(status));
    return fmt::format("signal {}", WTERMSIG(status));
}

fs::path own_directory() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : self.parent_path();
}

}  // namespace microimpact
