// An output directory that is one result (docs/robustness.md, "Sets of files"): `fit --out
// DIR`, `scatter --out DIR`, `reproduce --out DIR`. The new set is made complete in a hidden
// staging directory beside DIR, `.NAME.tmp-XXXXXX`, which then takes DIR's place in one
// step (renameat2 RENAME_EXCHANGE; elsewhere two renames), and the old set is removed. A
// signal before that step leaves the old DIR as it was (the staging directory is removed by
// the signal handler, SIGKILL leaves it hidden beside DIR); after it, the new DIR.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "microimpact/io/signal_cleanup.hpp"

namespace microimpact {

// A hidden directory `PARENT/.STEM.tmp-XXXXXX`, removed with everything in it when it goes
// out of scope and on SIGINT, SIGTERM and SIGHUP, unless kept (its contents renamed away).
class TemporaryDirectory {
public:
    TemporaryDirectory(const std::filesystem::path& parent, const std::string& stem);  // OutputError
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    ~TemporaryDirectory();
    const std::filesystem::path& path() const { return path_; }
    void keep();
    // Runs `work`, its OutputErrors naming `shown` where they name this directory (the user
    // knows the files by the names they will have).
    void within(const std::filesystem::path& shown, const std::function<void()>& work) const;

private:
    std::filesystem::path path_;
    SignalCleanup cleanup_;
    bool kept_ = false;
};

class StagedDirectory {
public:
    // `members`: the names the command writes into DIR (files, or directories it owns whole).
    // Another entry of an existing DIR that is a file or link is kept (carried into the new
    // DIR); a directory that is not a member is refused, as are DIR = the working directory
    // (or one above it) and a DIR that is a mount point. Creates DIR's parents if needed.
    // OutputError on any of these.
    StagedDirectory(const std::filesystem::path& target, std::vector<std::string> members);
    StagedDirectory(const StagedDirectory&) = delete;
    StagedDirectory& operator=(const StagedDirectory&) = delete;
    ~StagedDirectory();  // not published: removed with everything in it

    // Where the set is written.
    const std::filesystem::path& path() const { return stage_->path(); }
    // Runs `work`, its OutputErrors naming DIR where they name the staging directory.
    void within(const std::function<void()>& work) const;
    // The set takes DIR's place; OutputError on failure (DIR then as it was).
    void publish();

private:
    void carry_over_others() const;
    std::filesystem::path shown_;   // DIR as given
    std::filesystem::path target_;  // DIR, absolute, links resolved
    std::vector<std::string> members_;
    std::optional<TemporaryDirectory> stage_;
};

}  // namespace microimpact
