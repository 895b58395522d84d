// gnuplot, the program that draws the figures: finding it and running a figure's script.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace microimpact {

// Where gnuplot is, from PATH; empty when it is not installed.
std::filesystem::path find_gnuplot();

// The same, or a std::runtime_error that says how to install it or do without it (`way_out`).
std::filesystem::path require_gnuplot(std::string_view way_out = "pass --no-figures");

// One figure to draw: the script <figures_dir>/<figure_name>.gp writes
// <figure_name>.<extension> for each of `extensions`.
struct GnuplotFigure {
    std::filesystem::path figures_dir;
    std::string figure_name;
    std::vector<std::string> extensions = {"png", "svg"};
    std::string way_out = "pass --no-figures to skip the figures";  // ends the messages of a failure
};

// Runs `gnuplot -e "outdir=...; datadir=..." <script>` with the outputs written into a
// temporary directory inside `figures_dir` and renamed into place only when gnuplot
// succeeded, so no half-drawn picture is left behind. Throws std::runtime_error with a
// one-line message naming gnuplot (and its error line) on failure. Returns gnuplot's
// warnings (lines of its stderr), which do not stop it from drawing.
std::vector<std::string> run_gnuplot(const std::filesystem::path& gnuplot, const GnuplotFigure& figure);

// Draws the figures `names` (OUT/figures/<name>.gp) side by side on `jobs` threads; says so
// on stderr when `progress`, and passes gnuplot's warnings on.
void draw_figures(const std::filesystem::path& gnuplot, const std::filesystem::path& figures_dir,
                  const std::vector<std::string>& names, unsigned jobs, bool progress);

}  // namespace microimpact
