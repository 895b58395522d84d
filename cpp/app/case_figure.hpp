// `sweep` and `thresholds --plot FILE.png|FILE.svg`: the COR curve of any case drawn as the
// paper's COR figures are (cor_figure.cpp), with the numbers it plots and its gnuplot script
// beside the image: STEM.csv, STEM.marks.csv (thresholds only) and STEM.gp.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "figure_scripts.hpp"
#include "microimpact/core/thresholds.hpp"

namespace microimpact {

struct CasePlot {
    std::filesystem::path image;   // FILE.png or FILE.svg
    ImageFormat format;
    std::filesystem::path gnuplot;
};

// --plot checked before anything is simulated: the format from the extension (.png or .svg),
// an existing directory, gnuplot in PATH (else a std::runtime_error, exit status 1). Throws
// InputError.
CasePlot prepare_plot(const std::string& plot_path);


// The outputs of `sweep` and `thresholds`: --out (if given) and the figure's files (with
// `marks` for thresholds); their inputs: the case file and the --v0-list file.
std::vector<NamedFile> command_outputs(const std::string& out_path, const std::optional<CasePlot>& plot, bool marks);
std::vector<NamedFile> command_inputs(const LoadedCase& lc);

// Writes the figure's table(s) and script beside the image and draws it; `command` is the
// subcommand ("sweep", "thresholds"); `thresholds` null: nothing marked (a sweep).
void draw_case_figure(const CasePlot& plot, const LoadedCase& lc, const std::string& command,
                      const std::vector<CorPoint>& points, const Thresholds* thresholds);

}  // namespace microimpact
