// Whole-or-nothing output files (docs/robustness.md): written to a temporary file beside the
// target (pending_file.hpp: unnamed where Linux allows, else a hidden name), checked, synced,
// then given the target's name.
#include "microimpact/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <optional>
#include <ostream>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include "fd_streambuf.hpp"
#include "pending_file.hpp"

namespace microimpact {
namespace {

std::string reason(int err) { return err != 0 ? std::strerror(err) : "write failed"; }

// Let `fill` write into `fd`, then flush: the reason of a failure, or nothing. The stream
// throws at the first failed write, so that a full disk stops the work that fills it; the
// errno of that write (e.g. ENOSPC) is the reason. Other exceptions of `fill` pass.
std::optional<std::string> fill_fd(int fd, const std::function<void(std::ostream&)>& fill) {
    FdStreambuf buf(fd);
    std::ostream out(&buf);
    out.exceptions(std::ios::badbit);
    try {
        fill(out);
        out.flush();
    } catch (const std::ios_base::failure&) {
        if (buf.error() == 0) throw;
    }
    if (buf.error() != 0) return reason(buf.error());
    if (!out.good()) return reason(0);
    return std::nullopt;
}

// Devices, FIFOs and the like (/dev/stdout, /dev/full, a pipe): written in place, since
// renaming over them would replace the device node; failures are still reported.
void write_in_place(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw OutputError(fmt::format("{}: cannot write: {}", path.string(), reason(errno)));
    std::optional<std::string> failure;
    try {
        failure = fill_fd(fd, fill);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0 && !failure) failure = reason(errno);
    if (failure) throw OutputError(fmt::format("{}: cannot write: {}", path.string(), *failure));
}

// The file a chain of symbolic links names, whether it exists or not (weakly_canonical
// alone does not follow a dangling link); nothing for a loop or an unreadable link.
std::optional<std::filesystem::path> resolve_link(std::filesystem::path path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (int depth = 0; depth < 40; ++depth) {
        if (!fs::is_symlink(fs::symlink_status(path, ec))) {
            fs::path resolved = fs::weakly_canonical(path, ec);
            return ec ? std::nullopt : std::optional<fs::path>(resolved);
        }
        const fs::path next = fs::read_symlink(path, ec);
        if (ec) return std::nullopt;
        path = next.is_absolute() ? next : path.parent_path() / next;
    }
    return std::nullopt;
}

// The regular file that `path` names (itself, or what a symbolic link points to, created if
// absent), or nothing when it must be written in place (a device, a FIFO, a broken link).
std::optional<std::filesystem::path> regular_target(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const bool is_link = fs::is_symlink(fs::symlink_status(path, ec));
    const fs::file_status st = fs::status(path, ec);  // follows symbolic links
    if (fs::exists(st)) {
        if (fs::is_directory(st)) throw OutputError(fmt::format("{}: cannot write: is a directory", path.string()));
        if (!fs::is_regular_file(st)) return std::nullopt;
    }
    // A link: replace the file it names (created if absent) and keep the link.
    return is_link ? resolve_link(path) : std::optional<fs::path>(path);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& fill) {
    namespace fs = std::filesystem;
    if (path.empty()) throw OutputError("(empty path): cannot write: no file name");
    const std::optional<fs::path> regular = regular_target(path);
    if (!regular) return write_in_place(path, fill);
    const fs::path dir = regular->parent_path();
    const auto fail = [&](const std::string& why) {
        throw OutputError(fmt::format("{}: cannot write: {}", path.string(), why));
    };

    PendingFile pending(*regular);  // removed by its destructor unless published
    if (pending.fd() < 0) {
        std::error_code ec;
        // The usual cause: no such directory (it is never created here).
        if (!dir.empty() && !fs::exists(dir, ec)) fail(fmt::format("directory {} does not exist", dir.string()));
        if (!dir.empty() && !fs::is_directory(dir, ec)) fail(fmt::format("{} is not a directory", dir.string()));
        fail(reason(pending.open_error()));
    }
    if (const std::optional<std::string> failure = fill_fd(pending.fd(), fill)) fail(*failure);
    if (const int err = pending.publish(); err != 0) fail(reason(err));
}

void write_standard_output(const std::function<void(std::ostream&)>& fill) {
    if (const std::optional<std::string> failure = fill_fd(STDOUT_FILENO, fill))
        throw OutputError(fmt::format("standard output: cannot write: {}", *failure));
}

}  // namespace microimpact
