// Output files that appear whole or not at all (docs/robustness.md).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <stdexcept>

namespace microimpact {

// A failure to write an output (unwritable directory, disk full, path is a directory, ...).
// The command line maps it to exit status 2.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Write `path` atomically: `fill` writes into a temporary file in the same directory (on
// Linux an unnamed O_TMPFILE file, which nothing can leave behind; else a hidden name removed
// on SIGINT, SIGTERM and SIGHUP), which is flushed, checked, synced and then given the name
// `path`, replacing the file there; on any failure the temporary file is removed and
// OutputError thrown, so no partial output is ever left behind. A device or FIFO is written
// in place, one of this process's descriptors (/dev/stdout) through itself (output_path.hpp);
// a symbolic link is followed and kept. The first failed write (ENOSPC, EFBIG)
// throws out of `fill` (std::ios_base::failure), so that the work filling it stops.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& fill);

class PendingFile;

// An output filled now and given its name later, with the other members of its set
// (docs/robustness.md): a regular file waits, complete and unnamed, until publish(); a
// stream is written at once. Not published: nothing is left.
class PreparedOutput {
public:
    PreparedOutput(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill);
    PreparedOutput(PreparedOutput&&) noexcept;
    PreparedOutput& operator=(PreparedOutput&&) = delete;
    ~PreparedOutput();
    void publish();  // OutputError on failure

private:
    std::filesystem::path path_;
    std::unique_ptr<PendingFile> pending_;
};

// The same checks for standard output (written as it comes, not all or nothing): a failed
// write is an OutputError "standard output: cannot write: ...".
void write_standard_output(const std::function<void(std::ostream&)>& fill);

}  // namespace microimpact
