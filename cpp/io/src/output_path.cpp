// What an output path names (microimpact/io/output_path.hpp): links followed, /dev/fd/N and
// /proc/WHO/fd/N recognised before the kernel would follow them to the file behind a descriptor.
#include "microimpact/io/output_path.hpp"

#include <charconv>
#include <string>
#include <string_view>
#include <system_error>

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "microimpact/io/atomic_file.hpp"

namespace microimpact {
namespace {

namespace fs = std::filesystem;

// The number of a text that is all digits.
std::optional<int> digits(std::string_view s) {
    int n = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return n;
}

// A descriptor link: /dev/fd/N or /proc/WHO/fd/N (normalised, absolute). `own` says whether
// WHO is this process (self, thread-self, its pid).
struct DescriptorLink {
    int fd;
    bool own;
};
std::optional<DescriptorLink> descriptor_link(const fs::path& p) {
    const std::string s = p.string();
    const std::size_t slash = s.rfind('/');
    const std::optional<int> fd = digits(std::string_view(s).substr(slash + 1));
    if (!fd) return std::nullopt;
    const std::string dir = s.substr(0, slash);
    if (dir == "/dev/fd") return DescriptorLink{*fd, true};
    if (!dir.starts_with("/proc/") || !dir.ends_with("/fd")) return std::nullopt;
    const std::string who = dir.substr(6, dir.size() - 9);
    const bool own = who == "self" || who == "thread-self" || who == std::to_string(::getpid());
    return DescriptorLink{*fd, own};
}

struct Resolved {
    fs::path path;                          // the end of the chain of links, absolute
    std::optional<DescriptorLink> descriptor;
    bool ok = true;                         // false: a loop or an unreadable link
};

// Follows a chain of symbolic links (whether the end exists or not), stopping at a
// descriptor link: its target is a file behind a descriptor, not a name to rename over.
Resolved resolve(const fs::path& given) {
    std::error_code ec;
    fs::path path = fs::absolute(given, ec).lexically_normal();
    for (int depth = 0; depth < 40; ++depth) {
        if (const auto d = descriptor_link(path)) return {path, d};
        if (!fs::is_symlink(fs::symlink_status(path, ec))) return {path, std::nullopt};
        const fs::path next = fs::read_symlink(path, ec);
        if (ec) return {path, std::nullopt, false};
        path = (next.is_absolute() ? next : path.parent_path() / next).lexically_normal();
    }
    return {path, std::nullopt, false};
}

}  // namespace

OutputTarget output_target(const fs::path& path) {
    const Resolved r = resolve(path);
    if (r.descriptor)
        return r.descriptor->own ? OutputTarget{OutputTarget::Kind::descriptor, path, r.descriptor->fd}
                                 : OutputTarget{OutputTarget::Kind::in_place, path};
    std::error_code ec;
    const fs::file_status st = fs::status(r.path, ec);
    if (fs::exists(st)) {
        if (fs::is_directory(st)) throw OutputError(fmt::format("{}: cannot write: is a directory", path.string()));
        if (!fs::is_regular_file(st)) return {OutputTarget::Kind::in_place, path};
    }
    if (!r.ok) return {OutputTarget::Kind::in_place, path};  // the open reports the loop
    const fs::path file = fs::weakly_canonical(r.path, ec);
    return {OutputTarget::Kind::replaced, ec ? r.path : file};
}

bool written_in_place(const fs::path& path) {
    try {
        return output_target(path).kind != OutputTarget::Kind::replaced;
    } catch (const OutputError&) {
        return true;
    }
}

bool same_file(const fs::path& a, const fs::path& b) {
    struct stat sa {}, sb {};
    const bool a_exists = ::stat(a.c_str(), &sa) == 0, b_exists = ::stat(b.c_str(), &sb) == 0;
    if (a_exists || b_exists) return a_exists && b_exists && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    std::error_code ec;
    return fs::weakly_canonical(resolve(a).path, ec) == fs::weakly_canonical(resolve(b).path, ec);
}

}  // namespace microimpact
