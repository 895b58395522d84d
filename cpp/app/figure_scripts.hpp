// The paper's figures as gnuplot scripts and the CSV tables they plot: pure text generation
// from computed curves and trajectories (cor_figure.cpp, trajectory_figure.cpp); gnuplot.hpp
// runs the scripts. Every script reads only the CSV beside it, so `cd OUT/figures && gnuplot
// fig3b.gp` redraws a figure by hand (it writes fig3b.png and fig3b.svg into the current
// directory).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/kernels/material.hpp"
#include "paper_figures.hpp"

namespace microimpact {

// A point of a COR curve: the impact velocity and its COR (0 = stick, none = unfinished or
// failed), all a figure keeps of a report.
struct CorPoint {
    double v0;
    std::optional<double> cor;
};
std::vector<CorPoint> cor_points(const std::vector<ImpactReport>& reports);

// One COR curve as drawn: the sweep over its grid and its thresholds.
struct CorCurveData {
    FigureCurve curve;
    std::vector<CorPoint> points;
    Thresholds thresholds;
    bool searched = true;   // the thresholds were located (false: a sweep, nothing to mark)
};

// One trajectory as drawn: every step of the trace, the report and the constants (h_Y).
struct TrajectoryData {
    FigureCurve curve;
    Material mat;
    ImpactReport report;
    std::vector<TraceRow> rows;
};

// A file of a figure: its name inside OUT/figures and its whole content.
struct FigureFile {
    std::string name;
    std::string text;
};

// The CSV tables and the gnuplot script of one figure (a COR figure's <name>.csv, and
// <name>.marks.csv unless no curve's thresholds were searched). The script is the last file; it
// writes <figure>.png (pngcairo) and/or <figure>.svg (the spec's formats) into its variable
// `outdir` (default ".") and reads its tables from `datadir` (default ".").
std::vector<FigureFile> cor_figure_files(const FigureSpec& fig, const std::vector<CorCurveData>& curves);
std::vector<FigureFile> trajectory_figure_files(const FigureSpec& fig,
                                                const std::vector<TrajectoryData>& trajectories);

// The figure of `microimpact scatter`: the bands of bands.csv (the file beside it) over v0,
// the nominal case's curve on top with its rebound onset and yield velocity marked.
struct ScatterFigure {
    std::string title;               // plain text, two lines: the case, what was varied
    double v_min, v_max;             // the grid
    SampleThresholds nominal;
};
inline constexpr const char* scatter_figure_name = "scatter";
inline constexpr const char* scatter_bands_file = "bands.csv";
std::string scatter_script(const ScatterFigure& fig);

// The marked points of a trajectory (fig1, fig2), as steps of its trace.
struct TrajectoryPoints {
    std::optional<std::size_t> O;   // the start, h = 0
    std::optional<std::size_t> Y;   // first step with h > h_Y (none if it never yields)
    std::optional<std::size_t> U;   // maximum overlap
    std::optional<std::size_t> A;   // first step after U with h <= h_A (the stop's h_A)
    std::optional<std::size_t> end; // the last step: rebound (free) or stick
};
TrajectoryPoints trajectory_points(const TrajectoryData& traj);

}  // namespace microimpact
