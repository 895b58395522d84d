// The figure of a fit: the data with their error bars, the fitted curve on a fine grid and
// its 95 % band from the parameter covariance, v_Y and v_c of the fitted curve marked; in the
// style of the paper's COR figures (cor_figure.cpp), its numbers in the CSV files beside it.
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "fit_output.hpp"
#include "gnuplot_text.hpp"
#include "microimpact/io/fit_tables.hpp"

namespace microimpact {
namespace {

using namespace gnuplot_text;
namespace fs = std::filesystem;

FigureSpec make_fit_spec() {
    FigureSpec spec{"fit", FigureKind::cor, "the data, the fitted curve and its 95 % band.", {}, false};
    spec.generator = "microimpact fit";
    return spec;
}
const FigureSpec fit_spec = make_fit_spec();

std::string title(const FitResult& fit, const std::string& case_path, const std::string& data_path) {
    std::string keys;
    for (const FittedKey& k : fit.keys)
        keys += fmt::format("{}{} = {:.4g}", keys.empty() ? "" : ", ", literal(k.free.key), k.value);
    return fmt::format("fit of {} to {}\n{{/=10 {}}}", literal(fs::path(case_path).filename().string()),
                       literal(fs::path(data_path).filename().string()), keys);
}

std::string points_table(const FitResult& fit) {
    std::string s = "# fit: the data points drawn in fit.png / fit.svg, written by `microimpact fit`.\n";
    s += fit.sigma_source == SigmaSource::binned ? "# error: the sigma of the point's velocity bin (--sigma binned).\n"
         : fit.sigma_given                       ? "# error: the sigma of the point as given.\n"
                         : "# error: no sigma given; the scatter estimated from the residuals, sqrt(chi2_reduced)\n"
                           "# (0: no degree of freedom, no estimate).\n";
    return s + fit_points_csv(fit);
}

std::string curve_table(const FitBand& band) {
    std::string s = "# fit: the fitted curve and its pointwise 95 % band drawn in fit.png / fit.svg.\n";
    s += fmt::format("# band: 2.5 and 97.5 percentiles of the COR over {} parameter vectors drawn from the\n"
                     "# multivariate normal of the covariance ({} drawn outside the bounds or invalid, dropped);\n"
                     "# without a covariance band_lo = band_hi = cor.\n",
                     band.samples, band.dropped);
    return s + fit_curve_csv(band);
}

// The velocities on the axis: the curve's, widened to every v_c the legend marks (a v_c
// below the data's range would otherwise be named but not drawn), with a margin so that
// its triangle is not cut by the frame.
struct Range {
    double lo, hi;
};
Range plotted_range(const FitBand& band, const FittedThresholds& th) {
    const auto [lo, hi] = std::minmax_element(band.v0.begin(), band.v0.end());
    Range r{*lo, *hi};
    constexpr double margin = 1.25;
    if (th.thresholds)
        for (const StickingVelocity& v : th.thresholds->sticking) {
            r.lo = std::min(r.lo, v.v0 / margin);
            r.hi = std::max(r.hi, v.v0 * margin);
        }
    return r;
}

std::string axes(const Range& range, const std::string& title) {
    return fmt::format("points = datadir.\"/fit_points.csv\"\n"
                       "curve = datadir.\"/fit_curve.csv\"\n"
                       "set title {}\n",
                       quote(title)) +
           cor_axes(range.lo, range.hi);
}

// v_Y as a dotted line, each v_c as a triangle on COR = 0 (as on the paper's figures); a v_Y
// outside the plotted velocities is named in the legend instead (an arrow is not clipped).
std::string markers(const FittedThresholds& th, const Range& range, std::vector<std::string>& items) {
    if (!th.thresholds) return "";
    std::string s;
    const Thresholds& t = *th.thresholds;
    if (t.yield_velocity && *t.yield_velocity >= range.lo && *t.yield_velocity <= range.hi) {
        s += fmt::format("set arrow 1 from {}, graph 0 to {}, graph 1 nohead dt 3 lw 2 lc rgb \"{}\"\n",
                         num(*t.yield_velocity), num(*t.yield_velocity), colour(0));
        items.emplace_back("NaN with lines dt 3 lw 2 lc rgb \"#333333\" title \"v_Y of the fitted curve\"");
    } else if (t.yield_velocity && *t.yield_velocity > 0.0) {
        items.push_back(fmt::format("NaN with lines dt 3 lw 2 lc rgb \"#333333\" title \"v_Y = {:.3g} m/s (not in the "
                                    "plotted range)\"",
                                    *t.yield_velocity));
    }
    if (!t.sticking.empty()) {
        s += "$v_c << EOD\nv_c[m/s],cor[-]\n";
        for (const StickingVelocity& v : t.sticking) s += fmt::format("{},0\n", num(v.v0));
        s += "EOD\n";
        items.emplace_back(fmt::format(
            "$v_c using 1:2 with points pt 9 ps 1.7 lc rgb \"{}\" title \"v_c of the fitted curve\"", colour(0)));
    }
    return s;
}

std::string script(const FitResult& fit, const FitBand& band, const FittedThresholds& th, const std::string& heading) {
    std::string s = script_head(fit_spec, "fit_points.csv and fit_curve.csv beside it");
    const Range range = plotted_range(band, th);
    s += axes(range, heading);
    std::vector<std::string> items = {
        "curve using 1:3:4 with filledcurves fc rgb \"#aec7e8\" fs solid 0.6 noborder title \"95 % band of the fit\"",
        fmt::format("curve using 1:2 with lines lw 2 lc rgb \"{}\" title \"fitted curve\"", colour(0))};
    const std::string error = fit.sigma_given ? "±σ" : "±√χ²_{red}";
    items.push_back(fmt::format("points using 1:2:3 with yerrorbars pt 7 ps 0.8 lc rgb \"{}\" title \"data ({})\"",
                                colour(1), error));
    s += markers(th, range, items);
    s += terminal_loop_open(fit_spec, 12);
    s += "  plot ";
    for (std::size_t k = 0; k < items.size(); ++k) s += (k ? ", \\\n       " : "") + items[k];
    s += "\n";
    s += terminal_loop_close;
    return s;
}

}  // namespace

std::vector<FigureFile> fit_figure_files(const FitResult& fit, const FitBand& band, const FittedThresholds& th,
                                         const std::string& case_path, const std::string& data_path) {
    return {{"fit_points.csv", points_table(fit)},
            {"fit_curve.csv", curve_table(band)},
            {"fit.gp", script(fit, band, th, title(fit, case_path, data_path))}};
}

}  // namespace microimpact
