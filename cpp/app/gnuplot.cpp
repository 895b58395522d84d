// Running gnuplot on the figure scripts: found in PATH, spawned with its outputs in a
// temporary folder (staged_directory.hpp) whose images are renamed into place only when it
// succeeded; on SIGINT, SIGTERM or SIGHUP gnuplot is killed and the folder removed.
#include "gnuplot.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gnuplot_text.hpp"
#include "microimpact/core/parallel.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/staged_directory.hpp"
#include "subprocess.hpp"

namespace microimpact {

namespace fs = std::filesystem;

fs::path find_gnuplot() {
    const char* path = std::getenv("PATH");
    std::string_view dirs = path ? path : "/usr/bin:/bin";
    while (true) {
        const std::size_t colon = dirs.find(':');
        const fs::path dir(std::string(dirs.substr(0, colon)));
        const fs::path candidate = (dir.empty() ? fs::path(".") : dir) / "gnuplot";
        if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
        if (colon == std::string_view::npos) break;
        dirs.remove_prefix(colon + 1);
    }
    return {};
}

namespace {

// gnuplot's warnings (it draws anyway), for the user to see.
std::vector<std::string> gnuplot_warnings(const fs::path& log) {
    std::ifstream in(log);
    std::vector<std::string> warnings;
    for (std::string line; std::getline(in, line);)
        if (line.find("warning:") != std::string::npos) warnings.push_back(line);
    return warnings;
}

// The line of gnuplot's stderr that says what went wrong: its `"file" line N: ...` message,
// else the last non-empty line.
std::string gnuplot_error_line(const fs::path& log) {
    std::ifstream in(log);
    std::string line, located, last;
    while (std::getline(in, line)) {
        if (line.find_first_not_of(" \t^") == std::string::npos) continue;
        last = line;
        if (located.empty() && line.starts_with('"') && line.find(" line ") != std::string::npos) located = line;
    }
    return located.empty() ? last : located;
}

}  // namespace

std::vector<std::string> run_gnuplot(const fs::path& gnuplot, const GnuplotFigure& figure) {
    const std::string& figure_name = figure.figure_name;
    const fs::path& figures_dir = figure.figures_dir;
    std::vector<std::string> images;
    for (const std::string& ext : figure.extensions) images.push_back(figure_name + "." + ext);
    const TemporaryDirectory tmp(figures_dir, figure_name);
    const fs::path script = figures_dir / (figure_name + ".gp");
    const fs::path log = tmp.path() / "gnuplot.log";
    const std::string assignments = fmt::format("outdir = {}; datadir = {}", gnuplot_text::single_quote(tmp.path().string()),
                                                gnuplot_text::single_quote(figures_dir.string()));
    int status = 0;
    try {
        // The scripts are UTF-8 (set encoding utf8): in the C locale of a bare machine gnuplot
        // warns for every figure that iconv cannot convert the degree sign; C.UTF-8 is glibc's own.
        status = run_program({gnuplot.string(), "-e", assignments, script.string()}, figure_name, "/dev/null", log,
                             {"LC_ALL=C.UTF-8"});
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(fmt::format("{}: install gnuplot (Debian: gnuplot-nox) or {}", e.what(), figure.way_out));
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string what = failure_text(status);
        throw std::runtime_error(fmt::format("{}: gnuplot failed on {} ({}): {}; {}", figure_name, script.string(),
                                             what, gnuplot_error_line(log), figure.way_out));
    }
    for (const std::string& name : images) {
        std::error_code ec;
        if (fs::file_size(tmp.path() / name, ec) == 0 || ec) {
            // gnuplot does not say why; a full disk is the usual cause, and an output error.
            struct statvfs fs_stat {};
            if (::statvfs(tmp.path().c_str(), &fs_stat) == 0 && fs_stat.f_bavail == 0)
                throw OutputError(
                    fmt::format("{}: cannot write: {}", (figures_dir / name).string(), std::strerror(ENOSPC)));
            throw std::runtime_error(fmt::format("{}: gnuplot wrote no {} ({}); {}", figure_name, name,
                                                 gnuplot_error_line(log), figure.way_out));
        }
    }
    for (const std::string& name : images) {
        std::error_code ec;
        fs::rename(tmp.path() / name, figures_dir / name, ec);
        if (ec)
            throw OutputError(fmt::format("{}: cannot write: {}", (figures_dir / name).string(), ec.message()));
    }
    return gnuplot_warnings(log);
}


fs::path require_gnuplot(std::string_view way_out) {
    fs::path gnuplot = find_gnuplot();
    if (gnuplot.empty())
        throw std::runtime_error(
            fmt::format("gnuplot not found in PATH: install gnuplot (Debian: gnuplot-nox) or {}", way_out));
    return gnuplot;
}

void draw_figures(const fs::path& gnuplot, const fs::path& figures_dir, const std::vector<std::string>& names,
                  unsigned jobs, bool progress) {
    // One gnuplot process per figure, side by side; each draws into a folder of its own.
    std::vector<std::vector<std::string>> warnings(names.size());
    parallel_for(names.size(), jobs, [&](std::size_t i) { warnings[i] = run_gnuplot(gnuplot, {figures_dir, names[i]}); });
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (progress) std::cerr << fmt::format("figure {}: drawn by gnuplot\n", names[i]);
        for (const std::string& w : warnings[i]) std::cerr << fmt::format("microimpact: {}: gnuplot {}\n", names[i], w);
    }
    std::cerr << std::flush;
}

}  // namespace microimpact
