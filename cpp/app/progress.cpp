#include "progress.hpp"

#include <iostream>

#include <unistd.h>

namespace microimpact {

ProgressDisplay::ProgressDisplay(bool enabled, bool live)
    : enabled_(enabled), live_(enabled && live && ::isatty(STDERR_FILENO) == 1) {}

ProgressDisplay::~ProgressDisplay() { finish(); }

void ProgressDisplay::bar(const std::string& label, std::size_t done, std::size_t total) {
    if (!live_ || total == 0) return;
    {
        const std::lock_guard lock(mutex_);
        // Redraw once per percent, not once per impact.
        const std::size_t percent = done * 100 / total;
        if (drawn_ && percent == last_percent_ && done != total) return;
        last_percent_ = percent;
    }
    constexpr std::size_t width = 40;
    const std::size_t filled = done * width / total;
    status(label + ": [" + std::string(filled, '#') + std::string(width - filled, '.') + "] " +
           std::to_string(done) + '/' + std::to_string(total));
}

void ProgressDisplay::status(const std::string& text) {
    if (!live_) return;
    const std::lock_guard lock(mutex_);
    draw(text);
}

void ProgressDisplay::line(const std::string& text) {
    if (!enabled_) return;
    const std::lock_guard lock(mutex_);
    print_line(text);
}

void ProgressDisplay::item_status(std::size_t total, const std::string& text) {
    if (!live_) return;
    const std::lock_guard lock(mutex_);
    draw("[" + std::to_string(items_done_ + 1) + "/" + std::to_string(total) + "] " + text);
}

void ProgressDisplay::item_done(std::size_t total, const std::string& text) {
    if (!enabled_) return;
    const std::lock_guard lock(mutex_);
    print_line("[" + std::to_string(++items_done_) + "/" + std::to_string(total) + "] " + text);
}

void ProgressDisplay::print_line(const std::string& text) {
    if (live_) {
        draw(text);
        std::cerr << '\n';
        drawn_ = false;
        last_width_ = 0;
    } else {
        std::cerr << text << '\n';
    }
    std::cerr << std::flush;
}

void ProgressDisplay::finish() {
    const std::lock_guard lock(mutex_);
    if (drawn_) std::cerr << '\n' << std::flush;
    drawn_ = false;
    last_width_ = 0;
}

// Overwrites whatever the previous live text left on the line.
void ProgressDisplay::draw(const std::string& text) {
    std::string padded = text;
    if (padded.size() < last_width_) padded.append(last_width_ - padded.size(), ' ');
    last_width_ = text.size();
    std::cerr << '\r' << padded << std::flush;
    drawn_ = true;
}

}  // namespace microimpact
