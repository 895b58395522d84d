// What an output path names, as the file system sees it (docs/robustness.md, "Output paths"):
// a regular file that is replaced by rename, or a stream that is written in place.
#pragma once

#include <filesystem>
#include <optional>

namespace microimpact {

// How write_file_atomically writes `path`:
// - replaced: a regular file (or a link to one, kept), at `file`, links followed;
// - descriptor: one of this process's descriptors (/dev/stdout, /dev/fd/N, /proc/self/fd/N):
//   written through `fd` itself, so that a shell's `>>` keeps appending and `>` is not
//   truncated again (a magic /proc link is never followed to the file behind it);
// - in_place: a device, a FIFO, another process's descriptor: opened and written in place.
struct OutputTarget {
    enum class Kind { replaced, descriptor, in_place };
    Kind kind;
    std::filesystem::path file;
    int fd = -1;
};

// Throws OutputError for a directory.
OutputTarget output_target(const std::filesystem::path& path);

// True where an output never replaces a file: a descriptor, a device, a FIFO (or a directory,
// which the write then refuses).
bool written_in_place(const std::filesystem::path& path);

// Whether `a` and `b` name one file: the same device and inode where either exists, else the
// same place once `.`, `..` and symbolic links are resolved.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace microimpact
