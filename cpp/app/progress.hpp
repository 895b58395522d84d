// Progress on stderr, the one widget of the command line: a live line on a terminal (a bar
// for a sweep, a status for `reproduce`), redrawn in place, and finished lines ("[k/N] case:
// what") that are printed whether stderr is a terminal or not. Safe to call from the workers
// of parallel_for. Disabled, it prints nothing.
#pragma once

#include <cstddef>
#include <mutex>
#include <string>

namespace microimpact {

class ProgressDisplay {
public:
    // Live lines only when stderr is a terminal and `live` is true.
    explicit ProgressDisplay(bool enabled = true, bool live = true);
    ProgressDisplay(const ProgressDisplay&) = delete;
    ProgressDisplay& operator=(const ProgressDisplay&) = delete;
    ~ProgressDisplay();

    // "LABEL: [#####.....] done/total", redrawn once per percent.
    void bar(const std::string& label, std::size_t done, std::size_t total);
    // Any live text, e.g. "[3/14] cor_pf500_d035: 60/120 impacts".
    void status(const std::string& text);
    // A finished line: replaces the live line and stays.
    void line(const std::string& text);
    // Counted items of `total` ("[k/N] TEXT"): the live status of the next one, and the
    // finished line of one, numbered in the order they finish.
    void item_status(std::size_t total, const std::string& text);
    void item_done(std::size_t total, const std::string& text);
    // Ends the live line, if one is drawn.
    void finish();

private:
    void draw(const std::string& text);        // with mutex_ held
    void print_line(const std::string& text);  // with mutex_ held
    bool enabled_, live_;
    bool drawn_ = false;
    std::size_t last_width_ = 0;
    std::size_t last_percent_ = 0;
    std::size_t items_done_ = 0;
    std::mutex mutex_;
};

}  // namespace microimpact
