// Nothing left behind on SIGINT, SIGTERM or SIGHUP (docs/robustness.md): the temporary files
// and folders of outputs being written, and the child processes writing into them, are
// registered here while they exist. The signal handler kills and reaps the registered
// children, removes the files, then the (then empty) folders, and ends the process by the
// same signal (a shell reports exit status 128 + signal). The handler touches nothing but a
// fixed table of atomics and character arrays and calls only kill, waitpid, unlink, rmdir,
// open, getdents64, unlinkat, close and raise: it is async-signal-safe.
#pragma once

#include <filesystem>

namespace microimpact {

// Registrations that can be held at the same time; beyond them a registration does nothing
// (the path is then not cleaned on a signal; the normal error paths still remove it).
inline constexpr int signal_cleanup_slots = 256;

// One registered path or child process, forgotten when this goes out of scope (or release()).
// The handlers are installed with the first registration; a signal that was ignored when the
// program started (a background job of a script ignores SIGINT) stays ignored.
class SignalCleanup {
public:
    // tree: a staging directory, removed with everything in it (after the files and folders).
    enum class Kind { file, directory, tree };
    SignalCleanup() = default;
    SignalCleanup(const std::filesystem::path& path, Kind kind);
    // A child process: killed (SIGKILL) and reaped before the files are removed.
    static SignalCleanup child(long pid);
    SignalCleanup(SignalCleanup&& other) noexcept;
    SignalCleanup& operator=(SignalCleanup&& other) noexcept;
    SignalCleanup(const SignalCleanup&) = delete;
    SignalCleanup& operator=(const SignalCleanup&) = delete;
    ~SignalCleanup() { release(); }

    void release();
    bool registered() const { return slot_ >= 0; }

private:
    int slot_ = -1;
};

}  // namespace microimpact
