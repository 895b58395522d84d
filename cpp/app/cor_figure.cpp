// The COR figures (fig3a, fig3b, fig4, fig5, fig4-law): the table of the curves, the table of
// the marked thresholds and the gnuplot script.
#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "figure_scripts.hpp"
#include "gnuplot_text.hpp"
#include "microimpact/io/number_text.hpp"

namespace microimpact {
namespace {

using namespace gnuplot_text;

// The COR table: one row per velocity of the union of the curves' grids (all the paper's
// curves share the default grid), one column per curve, empty where a curve has no value.
std::string cor_table(const FigureSpec& fig, const std::vector<CorCurveData>& curves) {
    std::vector<double> v0s;
    std::vector<std::map<double, const CorPoint*>> by_v0(curves.size());
    for (std::size_t i = 0; i < curves.size(); ++i)
        for (const CorPoint& p : curves[i].points) {
            v0s.push_back(p.v0);
            by_v0[i].emplace(p.v0, &p);
        }
    std::sort(v0s.begin(), v0s.end());
    v0s.erase(std::unique(v0s.begin(), v0s.end()), v0s.end());

    std::string out = table_comment(fig);
    out += "# COR of each curve over its velocity grid: 0 = stick, empty = unfinished (or not on that curve's grid).\n";
    for (const CorCurveData& c : curves) out += curve_comment(c.curve);
    out += "v0[m/s]";
    for (const CorCurveData& c : curves) out += fmt::format(",{}[-]", c.curve.case_name);
    out += '\n';
    for (const double v0 : v0s) {
        out += format_real(v0);
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const auto it = by_v0[i].find(v0);
            out += ',';
            if (it != by_v0[i].end()) out += optional_real(it->second->cor);
        }
        out += '\n';
    }
    return out;
}

// The thresholds drawn on a COR figure, as in the thresholds table with the case in front.
std::string cor_marks_table(const FigureSpec& fig, const std::vector<CorCurveData>& curves) {
    std::string out = table_comment(fig);
    out += "# The velocities marked on the curves: the yield velocity v_Y (empty: never yields on the grid,\n"
           "# 0: yields at any velocity, not drawn) and every critical sticking velocity v_c (threshold search).\n";
    out += "case,kind,v0[m/s],coincides_with_yield,from,to\n";
    for (const CorCurveData& c : curves) {
        const Thresholds& th = c.thresholds;
        out += fmt::format("{},yield,{},0,elastic,yielded\n", c.curve.case_name, optional_real(th.yield_velocity));
        for (const StickingVelocity& s : th.sticking)
            out += fmt::format("{},sticking,{},{},{},{}\n", c.curve.case_name, format_real(s.v0),
                               s.coincides_with_yield ? 1 : 0, to_string(s.below), to_string(s.above));
    }
    return out;
}

// Title, axes and, for fig5, the shaded window of the experiments.
std::string cor_figure_axes(const FigureSpec& fig) {
    std::string s = fmt::format("data = datadir.{}\n", quote("/" + fig.name + ".csv"));
    // fig5's caption says what the shading is, and that no measurement is shown.
    s += fmt::format("set title {}\n",
                     quote(fig.poppe_window ? fig.title + "\n{/=10 shaded: " + poppe_caption + "}" : fig.title));
    s += cor_axes(fig.v_min, fig.v_max, fig.log_v);
    if (fig.poppe_window) {
        s += fmt::format("set object 1 rect from {}, graph 0 to {}, graph 1 behind fc rgb \"#e6e6e6\" "
                         "fs solid 1.0 noborder\n",
                         num(poppe_v_min), num(poppe_v_max));
        // Low in the window: the paper's curves run above COR 0.3 there.
        s += fmt::format("set label 1 \"Poppe et al. (2000)\\nno data shown\" at {}, graph 0.22 center font \",10\" "
                         "tc rgb \"#555555\"\n",
                         num(std::sqrt(poppe_v_min * poppe_v_max)));
    }
    return s;
}

// Markers: the yield velocity as a dotted vertical line in the curve's colour (not for
// v_Y = 0, "yields at any velocity"), every critical sticking velocity as a triangle on the
// COR = 0 line (an inline data block per curve).
std::string cor_markers(const std::vector<CorCurveData>& curves) {
    std::string s;
    int arrow = 1;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const Thresholds& th = curves[i].thresholds;
        if (th.yield_velocity && *th.yield_velocity > 0.0)
            s += fmt::format("set arrow {} from {}, graph 0 to {}, graph 1 nohead dt 3 lw 2 lc rgb \"{}\"\n",
                             arrow++, num(*th.yield_velocity), num(*th.yield_velocity), colour(i));
        if (!th.sticking.empty()) {
            s += fmt::format("$v_c{} << EOD\nv_c[m/s],cor[-]\n", i + 1);  // header: columnheaders is set
            for (const StickingVelocity& v : th.sticking) s += fmt::format("{},0\n", num(v.v0));
            s += "EOD\n";
        }
    }
    return s;
}

// The plot: every curve, then the sticking markers, then the legend entries of the markers.
std::vector<std::string> cor_plot_items(const std::vector<CorCurveData>& curves) {
    std::vector<std::string> items;
    bool any_yield = false, any_sticking = false;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const CorCurveData& c = curves[i];
        std::string legend = c.curve.legend;
        if (c.thresholds.yield_velocity && *c.thresholds.yield_velocity == 0.0) legend += " (yields at any v_0)";
        any_yield = any_yield || (c.thresholds.yield_velocity && *c.thresholds.yield_velocity > 0.0);
        any_sticking = any_sticking || !c.thresholds.sticking.empty();
        items.push_back(fmt::format("data using 1:{} with linespoints lw 1.6 dt {} pt 7 ps 0.45 lc rgb \"{}\" title {}",
                                    i + 2, c.curve.style == LineStyle::dashed ? 2 : 1, colour(i), quote(legend)));
    }
    // Later curves get smaller triangles drawn on top, so that equal v_c of two curves (an
    // elastic-plastic curve below its yield velocity is the elastic one) both stay visible.
    for (std::size_t i = 0; i < curves.size(); ++i)
        if (!curves[i].thresholds.sticking.empty())
            items.push_back(fmt::format("$v_c{} using 1:2 with points pt 9 ps {} lc rgb \"{}\" notitle", i + 1,
                                        num(std::max(0.8, 2.2 - 0.5 * static_cast<double>(i))), colour(i)));
    if (any_yield)
        items.emplace_back("NaN with lines dt 3 lw 2 lc rgb \"#333333\" title \"v_Y: yield velocity (dotted line)\"");
    if (any_sticking)
        items.emplace_back("NaN with points pt 9 ps 1.7 lc rgb \"#333333\" title \"v_c: critical sticking velocity\"");
    return items;
}

bool any_searched(const std::vector<CorCurveData>& curves) {
    return std::any_of(curves.begin(), curves.end(), [](const CorCurveData& c) { return c.searched; });
}

std::string cor_script(const FigureSpec& fig, const std::vector<CorCurveData>& curves) {
    std::string s = script_head(fig, any_searched(curves) ? fig.name + ".csv beside it; the velocities it marks (" +
                                                                fig.name + ".marks.csv) are written into it"
                                                          : fig.name + ".csv beside it");
    s += cor_figure_axes(fig);
    s += cor_markers(curves);
    s += terminal_loop_open(fig, 12);
    s += plot_command(cor_plot_items(curves));
    s += terminal_loop_close;
    return s;
}

}  // namespace

std::vector<CorPoint> cor_points(const std::vector<ImpactReport>& reports) {
    std::vector<CorPoint> points;
    points.reserve(reports.size());
    for (const ImpactReport& r : reports) points.push_back({r.v0, r.cor});
    return points;
}

std::vector<FigureFile> cor_figure_files(const FigureSpec& fig, const std::vector<CorCurveData>& curves) {
    if (!any_searched(curves)) return {{fig.name + ".csv", cor_table(fig, curves)}, {fig.name + ".gp", cor_script(fig, curves)}};
    return {{fig.name + ".csv", cor_table(fig, curves)},
            {fig.name + ".marks.csv", cor_marks_table(fig, curves)},
            {fig.name + ".gp", cor_script(fig, curves)}};
}

}  // namespace microimpact
