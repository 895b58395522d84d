// Directories of outputs as one set, and the hidden temporary directories they are made in
// (microimpact/io/staged_directory.hpp).
#include "microimpact/io/staged_directory.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "microimpact/io/atomic_file.hpp"

namespace microimpact {
namespace {

namespace fs = std::filesystem;

// Left by an earlier run that was killed (SIGKILL): pending files and gnuplot's folders.
bool debris(const std::string& name) { return name.starts_with('.') && name.find(".tmp") != std::string::npos; }

bool is_member(const std::vector<std::string>& members, const std::string& name) {
    return std::find(members.begin(), members.end(), name) != members.end();
}

// DIR is `dir`, or `dir` lies below it.
bool contains(const fs::path& dir, const fs::path& other) {
    const auto [d, o] = std::mismatch(dir.begin(), dir.end(), other.begin(), other.end());
    return d == dir.end();
}

dev_t device_of(const fs::path& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 ? st.st_dev : 0;
}

// The other entry `from` as `to`: a hard link (the same file, nothing copied), else a copy.
void carry(const fs::path& from, const fs::path& to) {
    if (::linkat(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), 0) == 0) return;
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(from, ec))) fs::copy_symlink(from, to, ec);
    else fs::copy_file(from, to, ec);
    if (ec) throw OutputError(fmt::format("{}: cannot keep it in the new directory: {}", from.string(), ec.message()));
}

// Why an existing `dir` cannot take a new set of `members`, or nothing (also for no `dir`).
std::optional<std::string> not_replaceable(const fs::path& dir, const std::vector<std::string>& members) {
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (!fs::exists(st)) return std::nullopt;
    if (!fs::is_directory(st)) return "a file of that name exists";
    if (contains(dir, fs::current_path(ec)))
        return "it holds the working directory, which is not replaced: give a directory of its own";
    if (device_of(dir) != device_of(dir.parent_path())) return "it is a mount point, which cannot be replaced";
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (!is_member(members, name) && !debris(name) && e.is_directory(ec) && !e.is_symlink(ec))
            return fmt::format("{} is not an output of this command and a directory: the output directory is "
                               "replaced as a whole; give a new directory",
                               name);
    }
    return std::nullopt;
}

}  // namespace

TemporaryDirectory::TemporaryDirectory(const fs::path& parent, const std::string& stem) {
    std::string templ = (parent / ("." + stem + ".tmp-XXXXXX")).string();
    if (::mkdtemp(templ.data()) == nullptr)
        throw OutputError(
            fmt::format("{}: cannot create a temporary directory: {}", parent.string(), std::strerror(errno)));
    path_ = templ;
    cleanup_ = SignalCleanup(path_, SignalCleanup::Kind::tree);
}

TemporaryDirectory::~TemporaryDirectory() {
    std::error_code ec;
    if (!kept_) fs::remove_all(path_, ec);
}

void TemporaryDirectory::keep() {
    kept_ = true;
    cleanup_.release();
}

StagedDirectory::StagedDirectory(const fs::path& target, std::vector<std::string> members)
    : shown_(target), members_(std::move(members)) {
    std::error_code ec;
    fs::path abs = fs::absolute(target, ec).lexically_normal();
    if (abs.filename().empty()) abs = abs.parent_path();
    target_ = fs::weakly_canonical(abs, ec);
    const auto fail = [&](const std::string& why) {
        throw OutputError(fmt::format("{}: cannot create the directory: {}", shown_.string(), why));
    };
    if (ec) fail(ec.message());
    const fs::path parent = target_.parent_path();
    fs::create_directories(parent, ec);
    if (ec || !fs::is_directory(parent)) fail(ec ? ec.message() : parent.string() + " is not a directory");
    if (const std::optional<std::string> why = not_replaceable(target_, members_)) fail(*why);
    // mkdtemp makes it 0700; the set gets the mode DIR has, or a new directory's.
    struct stat old {};
    const mode_t mask = ::umask(0);
    ::umask(mask);
    const mode_t mode = ::stat(target_.c_str(), &old) == 0 ? old.st_mode & 07777 : 0777 & ~mask;
    try {
        stage_.emplace(parent, target_.filename().string());
    } catch (const OutputError& e) {
        const std::string what = e.what();
        fail(what.substr(what.rfind(": ") + 2));  // the reason
    }
    ::chmod(path().c_str(), mode);
}

StagedDirectory::~StagedDirectory() = default;

void TemporaryDirectory::within(const fs::path& shown, const std::function<void()>& work) const {
    try {
        work();
    } catch (const OutputError& e) {
        std::string what = e.what();
        const std::string here = path_.string();
        for (std::size_t at; (at = what.find(here)) != std::string::npos;)
            what.replace(at, here.size(), shown.string());
        throw OutputError(what);
    }
}

void StagedDirectory::within(const std::function<void()>& work) const { stage_->within(shown_, work); }

void StagedDirectory::carry_over_others() const {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(target_, ec)) {
        const std::string name = e.path().filename().string();
        if (is_member(members_, name) || debris(name) || (e.is_directory(ec) && !e.is_symlink(ec))) continue;
        carry(e.path(), path() / name);
    }
}

void StagedDirectory::publish() {
    const auto fail = [&](int err) {
        throw OutputError(fmt::format("{}: cannot replace the directory: {}", shown_.string(), std::strerror(err)));
    };
    const fs::path stage = path();
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(target_, ec))) {
        if (::rename(stage.c_str(), target_.c_str()) != 0) fail(errno);
        stage_->keep();
        return;
    }
    within([&] { carry_over_others(); });
    if (::renameat2(AT_FDCWD, stage.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
        if (errno != EINVAL && errno != ENOSYS) fail(errno);
        // No exchange on this filesystem: the old set moves aside, then the new one in.
        const fs::path old = stage.string() + ".old";
        if (::rename(target_.c_str(), old.c_str()) != 0) fail(errno);
        if (::rename(stage.c_str(), target_.c_str()) != 0) {
            const int err = errno;
            ::rename(old.c_str(), target_.c_str());
            fail(err);
        }
        fs::rename(old, stage, ec);
    }
    stage_.reset();  // the old set, now at the staging name: removed (also on a signal meanwhile)
}

}  // namespace microimpact
