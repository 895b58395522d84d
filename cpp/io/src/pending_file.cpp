#include "pending_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

namespace microimpact {
namespace {

namespace fs = std::filesystem;

// `.NAME.tmp.PID.K` beside the target: a name no other writer uses at the same time.
fs::path hidden_name(const fs::path& target) {
    static std::atomic<unsigned long> counter{0};
    return target.parent_path() / fmt::format(".{}.tmp.{}.{}", target.filename().string(),
                                              static_cast<long>(::getpid()), counter++);
}

bool unnamed_files_possible() {
#if defined(__linux__) && defined(O_TMPFILE)
    const char* off = std::getenv("MICROIMPACT_NO_O_TMPFILE");
    if (off != nullptr && *off != '\0') return false;
    return ::access("/proc/self/fd", X_OK) == 0;  // linkat needs /proc/self/fd/N
#else
    return false;
#endif
}

// An unnamed file in `dir`: the descriptor, or -1 and errno.
int open_unnamed(const fs::path& dir) {
#if defined(__linux__) && defined(O_TMPFILE)
    return ::open(dir.empty() ? "." : dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
#else
    (void)dir;
    errno = EOPNOTSUPP;
    return -1;
#endif
}

// The errors of a filesystem (or kernel) without O_TMPFILE, as open(2) lists them.
bool unnamed_refused(int err) { return err == EOPNOTSUPP || err == EISDIR || err == EINVAL; }

int link_at(const std::string& from, const fs::path& to) {
    return ::linkat(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), AT_SYMLINK_FOLLOW) == 0 ? 0 : errno;
}

}  // namespace

PendingFile::PendingFile(const fs::path& target) : target_(target) {
    if (unnamed_files_possible()) {
        fd_ = open_unnamed(target.parent_path());
        if (fd_ >= 0) {
            unnamed_ = true;
            return;
        }
        if (!unnamed_refused(errno)) {
            open_error_ = errno;
            return;
        }
    }
    for (int attempt = 0; attempt < 100; ++attempt) {
        named_ = hidden_name(target);
        // Registered before it exists: a signal right after the open still finds it.
        cleanup_ = SignalCleanup(named_, SignalCleanup::Kind::file);
        fd_ = ::open(named_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd_ >= 0 || errno != EEXIST) break;
    }
    if (fd_ < 0) {
        open_error_ = errno;
        cleanup_.release();
        named_.clear();
    }
}

PendingFile::~PendingFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!named_.empty()) ::unlink(named_.c_str());
}

int PendingFile::publish() {
    if (::fsync(fd_) != 0) return errno;
    return unnamed_ ? link_unnamed() : rename_named();
}

int PendingFile::link_unnamed() {
    const std::string self = fmt::format("/proc/self/fd/{}", fd_);
    int err = link_at(self, target_);
    // linkat never replaces a file: link to a fresh hidden name, then rename that over the
    // target. The name exists for the microseconds between the two calls, registered for
    // removal on signals (only SIGKILL in that window leaves it).
    for (int attempt = 0; err == EEXIST && attempt < 100; ++attempt) {
        const fs::path temp = hidden_name(target_);
        const SignalCleanup cleanup(temp, SignalCleanup::Kind::file);
        err = link_at(self, temp);
        if (err == 0 && ::rename(temp.c_str(), target_.c_str()) != 0) {
            err = errno;
            ::unlink(temp.c_str());
            return err;
        }
    }
    if (err != 0) return err;
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed == 0) return 0;
    err = errno;
    ::unlink(target_.c_str());
    return err;
}

int PendingFile::rename_named() {
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0) return errno;
    if (::rename(named_.c_str(), target_.c_str()) != 0) return errno;
    named_.clear();
    cleanup_.release();
    return 0;
}

}  // namespace microimpact
