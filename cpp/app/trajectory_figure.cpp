// The trajectory figures: fig1 (force against overlap, points O-Y-U-A) and fig2 (h(t) and
// v(t) panels), their table of trajectory steps and the marked points.
#include <algorithm>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "figure_scripts.hpp"
#include "gnuplot_text.hpp"
#include "microimpact/io/number_text.hpp"

namespace microimpact {
namespace {

using namespace gnuplot_text;

// At most this many rows of each trajectory go into a figure's table: every k-th step plus
// the marked points and the last step (the full trace is in OUT/trajectories/).
constexpr std::size_t max_rows_per_trajectory = 1000;

std::string_view point_name(const TrajectoryPoints& p, std::size_t i) {
    if (p.O == i) return "O";
    if (p.Y == i) return "Y";
    if (p.U == i) return "U";
    if (p.A == i) return "A";
    if (p.end == i) return "end";
    return "";
}

std::string trajectory_table(const FigureSpec& fig, const std::vector<TrajectoryData>& trajectories) {
    std::string out = table_comment(fig);
    for (const TrajectoryData& t : trajectories) out += curve_comment(t.curve);
    out += "# Steps of each trajectory (every k-th step of trajectories/<case>.trace.csv, plus the marked points\n"
           "# and the last step). point: O start, Y first step with h > h_Y, U maximum overlap,\n"
           "# A first step after U with h <= h_A, end the last step (rebound or stick).\n"
           "# F = F_c + F_d is the total force (positive = repulsive), F_d its damping part.\n";
    out += "case,step,t[ns],h[nm],v[m/s],F[nN],F_d[nN],branch,point\n";
    for (const TrajectoryData& t : trajectories) {
        const TrajectoryPoints p = trajectory_points(t);
        const std::size_t n = t.rows.size();
        const std::size_t stride = std::max<std::size_t>(1, (n + max_rows_per_trajectory - 1) / max_rows_per_trajectory);
        for (std::size_t i = 0; i < n; ++i) {
            const std::string_view point = point_name(p, i);
            if (i % stride != 0 && point.empty()) continue;
            const TraceRow& r = t.rows[i];
            out += fmt::format("{},{},{},{},{},{},{},{},{}\n", t.curve.case_name, r.step, format_real(r.t * 1e9),
                               format_real(r.h * 1e9), format_real(r.v), format_real(r.F * 1e9),
                               format_real(r.F_d * 1e9), to_string(r.branch), point);
        }
    }
    return out;
}

// Only the rows of one case: the filter every trajectory plot uses.
std::string case_filter(const std::string& case_name, int column) {
    return fmt::format("(strcol(1) eq {} ? ${} : NaN)", quote(case_name), column);
}

std::string primes(std::size_t i) { return std::string(i, '\''); }

// Axes of fig1, and the tail's label where the trajectories go below h = 0.
std::string force_overlap_axes(const FigureSpec& fig, const std::vector<TrajectoryData>& trajectories) {
    std::string s = fmt::format("data = datadir.{}\n", quote("/" + fig.name + ".csv"));
    s += fmt::format("set title {}\n", quote(fig.title));
    s += "set xlabel \"overlap h [nm]\"\n"
         "set ylabel \"total force F = F_c + F_d [nN]\"\n"
         "set grid lc rgb \"#e4e4e4\" lw 1\n"
         "set xzeroaxis lt -1 lw 0.5\n"
         "set yzeroaxis lt -1 lw 0.5\n"
         "set key top left reverse Left spacing 1.3 box opaque\n"
         "set autoscale xfix\n"
         "set offsets graph 0.02, graph 0.06, graph 0.05, graph 0.05\n";
    // Below h_A the particle is in the detachment tail until the gap reaches s_c.
    double h_min = 0.0;
    for (const TrajectoryData& t : trajectories)
        for (const TraceRow& r : t.rows) h_min = std::min(h_min, r.h * 1e9);
    if (h_min < 0.0)
        s += fmt::format("set label 100 \"detachment tail (h < h_A), free once h_A - h ≥ s_c\" "
                         "at {}, first 0 center offset 0,1.2\n",
                         num(0.5 * h_min));
    return s;
}

// The labels O, Y, U, A of every trajectory (primed on the second), in opaque boxes, and the
// path each trajectory takes through them ("O-Y-U-A"), for its legend. The first curve's go to
// the lower right; on the next ones Y' goes to the upper left, A' to the lower left (inside
// the first loop, where the paths of both curves run, there is no room).
struct PointLabels {
    std::string script;
    std::vector<std::string> paths;
};

PointLabels point_labels(const std::vector<TrajectoryData>& trajectories) {
    PointLabels out;
    out.script = "set style textbox opaque noborder margins 1,1\n";
    int label = 1;
    std::optional<std::pair<double, double>> first_O;
    for (std::size_t i = 0; i < trajectories.size(); ++i) {
        const TrajectoryData& t = trajectories[i];
        const TrajectoryPoints p = trajectory_points(t);
        std::string path;
        auto put = [&](const std::optional<std::size_t>& step, std::string_view name) {
            if (!step) return;
            const TraceRow& r = t.rows[*step];
            const double h = r.h * 1e9, F = r.F * 1e9;
            std::string text = std::string(name) + primes(i);
            if (name == "O") {
                if (first_O && first_O->first == h && first_O->second == F) {  // the shared start
                    path = "O";
                    return;
                }
                if (!first_O) first_O = std::pair{h, F};
                text = i == 0 ? "O" : text;
            }
            path += (path.empty() ? "" : "-") + text;
            std::string_view offset = "0.9,-0.8";
            if (name == "O") offset = "-2.2,0.7";
            else if (i > 0 && name == "Y") offset = "-2.8,0.7";
            else if (i > 0 && name == "A") offset = "-2.8,-0.9";
            else if (name == "A") offset = "1.2,-1.6";  // below the second curve's unloading
            out.script += fmt::format("set label {} {} at {},{} point pt 7 ps 1.3 lc rgb \"{}\" offset {} font \",14\" "
                                      "boxed front\n",
                                      label++, quote(text), num(h), num(F), colour(i), offset);
        };
        put(p.O, "O");
        put(p.Y, "Y");
        put(p.U, "U");
        put(p.A, "A");
        out.paths.push_back(path);
    }
    return out;
}

std::string force_overlap_script(const FigureSpec& fig, const std::vector<TrajectoryData>& trajectories) {
    std::string s = script_head(fig, fig.name + ".csv beside it");
    s += force_overlap_axes(fig, trajectories);
    const PointLabels labels = point_labels(trajectories);
    s += labels.script;
    s += terminal_loop_open(fig, 12);
    s += "  plot ";
    for (std::size_t i = 0; i < trajectories.size(); ++i) {
        const TrajectoryData& t = trajectories[i];
        s += fmt::format("{}data using {}:{} with lines lw 2 dt {} lc rgb \"{}\" title {}", i ? ", \\\n       " : "",
                         case_filter(t.curve.case_name, 4), 6, t.curve.style == LineStyle::dashed ? 2 : 1,
                         colour(i),
                         quote(fmt::format("{}, v_0 = {} m/s ({})", t.curve.legend, num(t.report.v0), labels.paths[i])));
    }
    s += "\n";
    s += terminal_loop_close;
    return s;
}

std::string outcome_phrase(Outcome o) {
    switch (o) {
        case Outcome::rebound: return "rebounds";
        case Outcome::stick: return "sticks";
        case Outcome::failed: return "a numerical failure";
        case Outcome::unfinished: break;
    }
    return "unfinished within max_steps";
}

// The markers both panels of a trajectory share: the contact's end (dashed), the last step
// (open circle) and the maximum overlap U.
std::string motion_markers(const TrajectoryData& t, std::size_t i, bool top) {
    std::string s;
    const TrajectoryPoints p = trajectory_points(t);
    const TraceRow& last = t.rows.back();
    // Leaving the contact (first outward step with h <= h_A): a dashed line in both panels.
    if (t.report.contact_time) {
        const double t_A = *t.report.contact_time * 1e9;
        s += fmt::format("  set arrow 1 from {}, graph 0 to {}, graph 1 nohead dt 2 lc rgb \"#666666\"\n",
                         num(t_A), num(t_A));
        if (!top)
            s += fmt::format("  set label 1 \"h ≤ h_A: leaves the contact\" at {}, graph 0.93 left "
                             "offset 0.5,0 tc rgb \"#444444\"\n",
                             num(t_A));
    }
    const double y_end = top ? last.h * 1e9 : last.v;
    s += fmt::format("  set label 2 \"\" at {}, {} point pt 6 ps 1.3 lc rgb \"{}\" front\n", num(last.t * 1e9),
                     num(y_end), colour(i));
    if (p.U) {
        const TraceRow& u = t.rows[*p.U];
        s += fmt::format("  set label 3 {} at {}, {} center offset 0,1 point pt 7 ps 1.1 lc rgb \"{}\" front\n",
                         quote(top ? "U: max. overlap" : ""), num(u.t * 1e9), num(top ? u.h * 1e9 : u.v), colour(i));
    }
    return s;
}

// The upper panel h(t), with h = h_A, or the lower one v(t), with how the impact ends.
std::string motion_panel(const TrajectoryData& t, std::size_t i, bool top) {
    std::string s = "  unset label\n  unset arrow\n" + motion_markers(t, i, top);
    const TraceRow& last = t.rows.back();
    if (top) {
        s += fmt::format("  set title {}\n", quote(fmt::format("{}, v_0 = {} m/s: {}", t.curve.legend,
                                                                num(t.report.v0), outcome_phrase(t.report.outcome))));
        s += "  set xlabel \"\"\n  set ylabel \"overlap h [nm]\"\n";
        // The unloading curve reaches -F_HA at h_A; below it the detachment tail acts.
        const double h_A = t.report.hist.h_A * 1e9;
        s += fmt::format("  set arrow 2 from graph 0, first {} to graph 1, first {} nohead dt 3 lc rgb \"#666666\"\n",
                         num(h_A), num(h_A));
        s += fmt::format("  set label 4 \"h = h_A\" at graph 0.99, first {} right offset 0,0.6 tc rgb \"#444444\"\n",
                         num(h_A));
        s += "  set offsets 0, graph 0.03, graph 0.14, graph 0.05\n";
    } else {
        const std::string end_text = t.report.outcome == Outcome::rebound ? "free (gap ≥ s_c): rebound"
                                     : t.report.outcome == Outcome::stick ? "v > 0 again: stick"
                                                                          : "unfinished";
        s += "  set title \"\"\n  set xlabel \"time t [ns]\"\n  set ylabel \"velocity v [m/s]\"\n";
        s += fmt::format("  set label 5 {} at {}, {} right offset -0.8,0.9 tc rgb \"#444444\"\n", quote(end_text),
                         num(last.t * 1e9), num(last.v));
        s += "  set offsets 0, graph 0.03, graph 0.12, graph 0.05\n";
    }
    s += fmt::format("  plot data using {}:{} with lines lw 2 lc rgb \"{}\"\n", case_filter(t.curve.case_name, 3),
                     top ? 4 : 5, colour(i));
    return s;
}

std::string motion_script(const FigureSpec& fig, const std::vector<TrajectoryData>& trajectories) {
    std::string s = script_head(fig, fig.name + ".csv beside it");
    s += fmt::format("data = datadir.{}\n", quote("/" + fig.name + ".csv"));
    s += "set grid lc rgb \"#e4e4e4\" lw 1\n"
         "set key noautotitle\n"
         "set xzeroaxis lt -1 lw 0.5\n"
         "set autoscale xfix\n";
    s += terminal_loop_open(fig, 11);
    s += fmt::format("  set multiplot layout 2,{} columnsfirst title {} font \",13\"\n", trajectories.size(),
                     quote(fig.title));
    for (std::size_t i = 0; i < trajectories.size(); ++i)
        for (const bool top : {true, false}) s += motion_panel(trajectories[i], i, top);
    s += "  unset multiplot\n";
    s += terminal_loop_close;
    return s;
}

}  // namespace

TrajectoryPoints trajectory_points(const TrajectoryData& traj) {
    TrajectoryPoints p;
    const std::vector<TraceRow>& rows = traj.rows;
    if (rows.empty()) return p;
    p.O = 0;
    p.end = rows.size() - 1;
    std::size_t u = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!p.Y && !traj.mat.elastic && rows[i].h > traj.mat.h_Y) p.Y = i;
        if (rows[i].h > rows[u].h) u = i;
    }
    p.U = u;
    for (std::size_t i = u + 1; i < rows.size(); ++i)
        if (rows[i].h <= traj.report.hist.h_A) {
            p.A = i;
            break;
        }
    return p;
}

std::vector<FigureFile> trajectory_figure_files(const FigureSpec& fig,
                                                const std::vector<TrajectoryData>& trajectories) {
    const std::string script = fig.kind == FigureKind::force_overlap ? force_overlap_script(fig, trajectories)
                                                                     : motion_script(fig, trajectories);
    return {{fig.name + ".csv", trajectory_table(fig, trajectories)}, {fig.name + ".gp", script}};
}

}  // namespace microimpact
