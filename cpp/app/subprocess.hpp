// Running another program (gnuplot, the Fortran reference, microimpact-compare) and waiting
// for it; on SIGINT, SIGTERM or SIGHUP the child is killed (signal_cleanup.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace microimpact {

// Runs argv[0] (a path, not searched in PATH) with argv, stdin from /dev/null, stdout and
// stderr into the files given (/dev/null by default), in this process's environment with the
// `NAME=VALUE` entries of `set_env` in place of their names'; returns its wait status. Throws
// std::runtime_error "<who>: cannot run <program>: <reason>" when it cannot be started.
int run_program(const std::vector<std::string>& argv, const std::string& who,
                const std::filesystem::path& out = "/dev/null", const std::filesystem::path& err = "/dev/null",
                const std::vector<std::string>& set_env = {});

// "exit status N" or "signal N" of a wait status; empty for exit status 0.
std::string failure_text(int status);

// The directory of the running program (/proc/self/exe), where its companions are built.
std::filesystem::path own_directory();

}  // namespace microimpact
