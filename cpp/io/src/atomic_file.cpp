// Whole-or-nothing output files (docs/robustness.md): written to a temporary file beside the
// target (pending_file.hpp: unnamed where Linux allows, else a hidden name), checked, synced,
// then given the target's name.
#include "microimpact/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <optional>
#include <ostream>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include "fd_streambuf.hpp"
#include "microimpact/io/output_path.hpp"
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

// Devices, FIFOs and the like (/dev/full, a pipe, a terminal): written in place, since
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

// One of this process's descriptors (/dev/stdout): written through it, where it stands and
// with its flags (O_APPEND of a shell's `>>`), after what std::cout and std::cerr hold.
void write_descriptor(const std::filesystem::path& path, int fd, const std::function<void(std::ostream&)>& fill) {
    std::cout.flush();
    std::cerr.flush();
    if (const std::optional<std::string> failure = fill_fd(fd, fill))
        throw OutputError(fmt::format("{}: cannot write: {}", path.string(), *failure));
}

}  // namespace

PreparedOutput::PreparedOutput(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill)
    : path_(path) {
    namespace fs = std::filesystem;
    if (path.empty()) throw OutputError("(empty path): cannot write: no file name");
    const OutputTarget target = output_target(path);
    // A stream is written at once; publish() has nothing left to do.
    if (target.kind == OutputTarget::Kind::descriptor) {
        write_descriptor(path, target.fd, fill);
        return;
    }
    if (target.kind == OutputTarget::Kind::in_place) {
        write_in_place(path, fill);
        return;
    }
    // The directory as the user named it, unless a link led elsewhere.
    std::error_code link_ec;
    const fs::path dir =
        fs::is_symlink(fs::symlink_status(path, link_ec)) ? target.file.parent_path() : path.parent_path();
    const auto fail = [&](const std::string& why) {
        throw OutputError(fmt::format("{}: cannot write: {}", path.string(), why));
    };
    pending_ = std::make_unique<PendingFile>(target.file);  // removed by its destructor unless published
    if (pending_->fd() < 0) {
        std::error_code ec;
        // The usual cause: no such directory (it is never created here).
        if (!dir.empty() && !fs::exists(dir, ec)) fail(fmt::format("directory {} does not exist", dir.string()));
        if (!dir.empty() && !fs::is_directory(dir, ec)) fail(fmt::format("{} is not a directory", dir.string()));
        fail(reason(pending_->open_error()));
    }
    if (const std::optional<std::string> failure = fill_fd(pending_->fd(), fill)) fail(*failure);
}

PreparedOutput::~PreparedOutput() = default;
PreparedOutput::PreparedOutput(PreparedOutput&&) noexcept = default;

void PreparedOutput::publish() {
    if (!pending_) return;
    if (const int err = pending_->publish(); err != 0)
        throw OutputError(fmt::format("{}: cannot write: {}", path_.string(), reason(err)));
    pending_.reset();
}

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill) {
    PreparedOutput(path, fill).publish();
}

void write_standard_output(const std::function<void(std::ostream&)>& fill) {
    if (const std::optional<std::string> failure = fill_fd(STDOUT_FILENO, fill))
        throw OutputError(fmt::format("standard output: cannot write: {}", *failure));
}

}  // namespace microimpact
