// Whole-or-nothing output files (docs/robustness.md): written to a temporary file beside the
// target, checked, then renamed over it.
#include "microimpact/io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

namespace microimpact {
namespace {

std::string reason(int err) { return err != 0 ? std::strerror(err) : "write failed"; }

// Let `fill` write, then flush: the reason of a failure, or nothing. A stream does not keep
// the error of a failed write, so errno is read right after the writes (it is the only
// trace of e.g. ENOSPC).
std::optional<std::string> fill_and_flush(std::ostream& out, const std::function<void(std::ostream&)>& fill) {
    errno = 0;
    fill(out);
    if (!out.good()) return reason(errno);
    errno = 0;
    out.flush();
    if (!out.good()) return reason(errno);
    return std::nullopt;
}

// Devices, FIFOs and the like (/dev/stdout, /dev/full, a pipe): written in place, since
// renaming over them would replace the device node; failures are still reported.
void write_in_place(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill) {
    errno = 0;
    std::ofstream out(path, std::ios::out | std::ios::binary);
    if (!out) throw OutputError(fmt::format("{}: cannot write: {}", path.string(), reason(errno)));
    auto failure = fill_and_flush(out, fill);
    errno = 0;
    out.close();
    if (!failure && out.fail()) failure = reason(errno);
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
    const fs::path target = *regular;
    std::error_code ec;

    // A name no other writer uses at the same time: this process's id and a counter.
    static std::atomic<unsigned long> counter{0};
    const fs::path dir = target.parent_path();
    const fs::path temp = dir / fmt::format(".{}.tmp.{}.{}", target.filename().string(),
                                            static_cast<long>(::getpid()), counter++);
    const auto fail = [&](const std::string& why) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw OutputError(fmt::format("{}: cannot write: {}", path.string(), why));
    };

    errno = 0;
    std::ofstream out(temp, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!out) {
        const int err = errno;
        // The usual cause: no such directory (it is never created here).
        if (!dir.empty() && !fs::exists(dir, ec))
            fail(fmt::format("directory {} does not exist", dir.string()));
        if (!dir.empty() && !fs::is_directory(dir, ec))
            fail(fmt::format("{} is not a directory", dir.string()));
        fail(reason(err));
    }
    std::optional<std::string> failure;
    try {
        failure = fill_and_flush(out, fill);
    } catch (...) {
        out.close();
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw;
    }
    if (failure) {
        out.close();
        fail(*failure);
    }
    errno = 0;
    out.close();
    if (out.fail()) fail(reason(errno));
    fs::rename(temp, target, ec);
    if (ec) fail(ec.message());
}

}  // namespace microimpact
