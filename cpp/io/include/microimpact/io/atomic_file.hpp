// Output files that appear whole or not at all (docs/robustness.md).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>

namespace microimpact {

// A failure to write an output (unwritable directory, disk full, path is a directory, ...).
// The command line maps it to exit status 2.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Write `path` atomically: `fill` writes into a temporary file in the same directory,
// which is flushed, checked and renamed over `path`; on any failure the temporary file is
// removed and OutputError thrown, so no partial output is ever left behind.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& fill);

}  // namespace microimpact
