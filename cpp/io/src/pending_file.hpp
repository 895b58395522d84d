// The file an output is written to before it takes its name (docs/robustness.md), in the
// directory of the target:
// - on Linux, an unnamed file (open(dir, O_TMPFILE)): it has no name until it is complete,
//   so that nothing is left behind whatever ends the program, even SIGKILL; linked into
//   place with linkat(/proc/self/fd/N, AT_SYMLINK_FOLLOW);
// - elsewhere, where the filesystem refuses O_TMPFILE (EOPNOTSUPP, EISDIR, EINVAL), without
//   /proc, or with the environment variable MICROIMPACT_NO_O_TMPFILE set (the tests use it):
//   a hidden name `.NAME.tmp.PID.K`, registered for removal on SIGINT, SIGTERM and SIGHUP
//   (signal_cleanup.hpp) and renamed over the target when complete.
#pragma once

#include <filesystem>

#include "microimpact/io/signal_cleanup.hpp"

namespace microimpact {

class PendingFile {
public:
    // Opened for writing, or the errno of the failure (then fd() < 0).
    explicit PendingFile(const std::filesystem::path& target);
    PendingFile(const PendingFile&) = delete;
    PendingFile& operator=(const PendingFile&) = delete;
    // Not published: the data go with it (the unnamed file is closed, the named one removed).
    ~PendingFile();

    int fd() const { return fd_; }
    int open_error() const { return open_error_; }
    bool unnamed() const { return unnamed_; }

    // fsync, then give it the target's name, replacing what is there: 0, or the errno of
    // the failure. A failure leaves the target as it was, except a failing close after the
    // link (Linux does not fail there after a successful fsync): the target is then removed.
    int publish();

private:
    int link_unnamed();
    int rename_named();
    std::filesystem::path target_;
    std::filesystem::path named_;   // the hidden name of the fallback, else empty
    SignalCleanup cleanup_;         // of named_
    int fd_ = -1;
    int open_error_ = 0;
    bool unnamed_ = false;
};

}  // namespace microimpact
