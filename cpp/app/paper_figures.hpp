// The figures of the paper (Jasevičius, Tomas & Kačianauskas 2010; docs/figures/README.md):
// which case of cases/ goes into which figure, with which legend and line style. The one
// table is paper_figures(); the cases themselves are listed by cases/ alone.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "microimpact/core/case.hpp"
#include "paper_results.hpp"

namespace microimpact {

enum class FigureKind {
    force_overlap,   // fig1: F = F_c + F_d against h from trajectories, points O-Y-U-A
    motion,          // fig2: h(t) and v(t) of trajectories, one column of panels each
    cor,             // COR against v0 from COR curves, v_Y and v_c marked
};

enum class LineStyle { solid, dashed };

struct FigureCurve {
    std::string case_name;   // cases/<case_name>.toml
    std::string legend;      // gnuplot enhanced text: p_f, alpha_d as p_f and α_d
    LineStyle style = LineStyle::solid;
    std::string case_file = {};  // the case file, when not cases/<case_name>.toml
};

enum class ImageFormat { png, svg };
std::string_view extension(ImageFormat f);   // "png", "svg"

struct FigureSpec {
    std::string name;                 // OUT/figures/<name>.{png,svg,csv,gp}
    FigureKind kind;
    std::string title;                // gnuplot enhanced text
    std::vector<FigureCurve> curves;
    bool poppe_window = false;        // shade 1-10 m/s, the experiments of Poppe et al. (2000)
    // The defaults are the paper's; a figure of any case (sweep --plot) sets its own.
    std::string generator = "microimpact reproduce";   // named in the files' comments
    std::vector<ImageFormat> formats = {ImageFormat::png, ImageFormat::svg};  // one or both
    double v_min = 0.01, v_max = 50.0;   // the velocity axis of a COR figure [m/s]
    bool log_v = true;                   // logarithmic velocity axis
};

// The figures of the paper, in the order of docs/figures/README.md.
std::vector<FigureSpec> paper_figures();

// The legend a curve of case `c` carries: "p_f = 500 MPa, α_d = 0.15" ("elastic" without
// p_f; ", plastic-core" for that adhesion law). reproduce checks the table against it, so
// that a legend cannot drift from its case file.
std::string parameter_legend(const Case& c);

// The velocity window of the experiments of Poppe et al. (2000) shaded in fig5 [m/s], and
// the caption it carries. No measured value of that experiment is available to the project.
inline constexpr double poppe_v_min = 1.0;
inline constexpr double poppe_v_max = 10.0;
inline constexpr const char* poppe_caption =
    "velocity range of the experiments of Poppe et al. (2000); no measured values are shown";

// Writes OUT/figures/<fig>.csv (+ .marks.csv) and <fig>.gp for every figure whose cases were
// computed (a figure with a missing case is skipped with a warning); returns their names.
// Throws when a legend of the table does not state its case.
std::vector<std::string> write_paper_figures(const std::map<std::string, Curve>& curves,
                                             const std::map<std::string, Trajectory>& trajectories,
                                             const std::filesystem::path& cases_dir,
                                             const std::filesystem::path& figures_dir);

}  // namespace microimpact
