#include "cli_support.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "microimpact/core/sweep.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"

namespace microimpact {
namespace {

// The jobs flag: a bound keeps a typo from starting a million threads.
constexpr long long max_jobs = 1024;

}  // namespace

LoadedCase load_case(const std::string& path) {
    LoadedCase lc{path, read_case_file(path), {}};
    try {
        lc.mat = derive_material(lc.c.material);
    } catch (const ParameterError& e) {
        throw input_error(e, path);
    }
    return lc;
}

void check_velocity_of(const LoadedCase& lc, double v0, std::string_view key) {
    try {
        check_velocity(lc.mat, v0, key);
    } catch (const ParameterError& e) {
        throw input_error(e, lc.path);
    }
}

LoadedCase load_case_for_sweep(const std::string& path) {
    LoadedCase lc = load_case(path);
    check_velocity_of(lc, lc.c.grid.v_max, "v_max");
    return lc;
}

void sweep_with_progress(const LoadedCase& lc, unsigned jobs, ProgressDisplay& progress, const std::string& label,
                         const ReportSink& sink) {
    std::size_t unfinished = 0;
    stream_sweep(
        lc.mat, lc.c.grid, lc.c.reference, jobs,
        [&](std::size_t i, const ImpactReport& r) {
            if (r.outcome == Outcome::unfinished) ++unfinished;
            sink(i, r);
        },
        [&](std::size_t done, std::size_t total) { progress.bar(label, done, total); });
    progress.finish();
    // Unfinished impacts have no COR and are skipped by the threshold search: say so.
    if (unfinished > 0)
        std::cerr << fmt::format("microimpact: warning: {} of {} impacts unfinished within max_steps = {}\n",
                                 unfinished, lc.c.grid.n_points, lc.c.reference.max_steps);
}

double parse_v0(const std::string& text) {
    std::string_view s = text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || end != s.data() + s.size() || (ec != std::errc() && ec != std::errc::result_out_of_range))
        throw InputError(fmt::format("--v0: not a number: \"{}\"", text));
    if (ec == std::errc::result_out_of_range || !(v > 0.0 && std::isfinite(v)))
        throw InputError(fmt::format("--v0: must be a finite number > 0 (got \"{}\")", text));
    return v;
}

unsigned parse_jobs(long long jobs) {
    if (jobs < 0 || jobs > max_jobs)
        throw InputError(fmt::format("--jobs: must be an integer from 0 (all cores) to {} (got {})", max_jobs, jobs));
    return static_cast<unsigned>(jobs);
}

void write_stdout(const std::string& text) {
    errno = 0;
    std::cout << text << std::flush;
    if (!std::cout)
        throw OutputError(
            fmt::format("standard output: cannot write: {}", errno != 0 ? std::strerror(errno) : "write failed"));
}

std::string one_line(std::string text) {
    for (char& ch : text)
        if (ch == '\n' || ch == '\r') ch = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

std::string case_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

std::string help_footer(std::string_view details) {
    std::string s(details);
    if (!s.empty()) s += "\n\n";
    return s +
           "Units: SI throughout (m, kg, s, N, Pa, J; velocities in m/s).\n"
           "Exit status: 0 success; 2 bad input or unwritable output (one line on stderr);\n"
           "1 any other failure.\n"
           "Documentation: docs/ in the source tree; docs/model.md lists every case key with its\n"
           "unit, default and valid range, docs/formats.md the output tables.";
}

}  // namespace microimpact
