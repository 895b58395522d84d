// fit.json and fit.csv (docs/formats.md): every number of FitResult, null where the fit has
// none (an undetermined key's stderr and interval, no degrees of freedom).
#include "microimpact/io/fit_tables.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "microimpact/io/case_deck.hpp"
#include "microimpact/io/case_syntax.hpp"
#include "microimpact/io/number_text.hpp"

namespace microimpact {
namespace {

// A 95 % interval [lo, hi], or null without one.
std::string ci_json(const std::optional<std::array<double, 2>>& ci) {
    return ci ? fmt::format("[{}, {}]", json_number((*ci)[0]), json_number((*ci)[1])) : "null";
}

std::string key_json(const FittedKey& k) {
    const std::string ci = ci_json(k.ci95);
    const std::string why = k.determined ? "null" : json_string(k.undetermined_reason);
    return fmt::format("{{\"value\": {}, \"stderr\": {}, \"ci95\": {}, \"determined\": {}, \"undetermined_reason\": {}, "
                       "\"at_bound\": {}, \"bounds\": [{}, {}], \"scale\": {}, \"start\": {}}}",
                       json_number(k.value), json_number(k.stderr_value), ci, json_bool(k.determined), why,
                       json_bool(k.at_bound), json_number(k.free.lo), json_number(k.free.hi),
                       json_string(to_string(k.free.scale)), json_number(k.start));
}

std::string parameters_json(const FitResult& fit) {
    std::string s;
    for (const FittedKey& k : fit.keys)
        s += fmt::format("{}\n    {}: {}", s.empty() ? "" : ",", json_string(k.free.key), key_json(k));
    return "{" + s + "\n  }";
}

std::string matrix_json(const FitResult& fit) {
    std::string rows;
    for (const auto& row : fit.correlation) {
        std::string r;
        for (const auto& x : row) r += (r.empty() ? "" : ", ") + json_number(x);
        rows += fmt::format("{}\n    [{}]", rows.empty() ? "" : ",", r);
    }
    return "[" + rows + (rows.empty() ? "]" : "\n  ]");
}

std::string covariance_json(const FitResult& fit) {
    std::string rows;
    for (const auto& row : fit.covariance) {
        std::string r;
        for (const double x : row) r += (r.empty() ? "" : ", ") + json_number(x);
        rows += fmt::format("{}\n    [{}]", rows.empty() ? "" : ",", r);
    }
    return "[" + rows + (rows.empty() ? "]" : "\n  ]");
}

std::string strings_json(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + json_string(x);
    return "[" + s + "]";
}

std::string combinations_json(const FitResult& fit) {
    std::string s;
    for (const DeterminedCombination& c : fit.combinations) {
        std::string exponents, scales;
        for (std::size_t a = 0; a < c.keys.size(); ++a) {
            exponents += (a ? ", " : "") + json_number(c.exponents[a]);
            scales += (a ? ", " : "") + json_string(to_string(c.scales[a]));
        }
        s += fmt::format("{}\n    {{\"keys\": {}, \"scales\": [{}], \"exponents\": [{}], \"stderr\": {}}}",
                         s.empty() ? "" : ",", strings_json(c.keys), scales, exponents, json_number(c.stderr_s));
    }
    return "[" + s + (s.empty() ? "]" : "\n  ]");
}

std::string sigma_bins_json(const FitResult& fit) {
    std::string s;
    for (const SigmaBin& b : fit.sigma_bins)
        s += fmt::format("{}\n    {{\"v0_range\": [{}, {}], \"points\": {}, \"residuals\": {}, \"sigma\": {}, "
                         "\"floored\": {}}}",
                         s.empty() ? "" : ",", json_number(b.v_lo), json_number(b.v_hi), b.points, b.residuals,
                         json_number(b.sigma), json_bool(b.floored));
    return "[" + s + (s.empty() ? "]" : "\n  ]");
}

std::string keys_json(const FitResult& fit) {
    std::vector<std::string> names;
    for (const FittedKey& k : fit.keys) names.push_back(k.free.key);
    return strings_json(names);
}

std::string points_json(const FitResult& fit) {
    std::string s;
    for (const PointFit& p : fit.points) s += (s.empty() ? "\n    " : ",\n    ") + json_object(fit_point_columns(), p);
    return "[" + s + "\n  ]";
}

using Real = std::optional<double>;

Columns<PointFit> make_point_columns() {
    using P = const PointFit&;
    return {
        {"v0", "m/s", "the data point's velocity", CellKind::real, [](P p) -> Cell { return Real(p.v0); }},
        {"cor", "-", "the data point's COR", CellKind::real, [](P p) -> Cell { return Real(p.cor); }},
        {"sigma", "-", "the point's sigma: as given, binned, or 1", CellKind::real, [](P p) -> Cell { return Real(p.sigma); }},
        {"model", "-", "the fitted model's COR (0: stick)", CellKind::real, [](P p) -> Cell { return Real(p.model); }},
        {"residual", "-", "(model - cor) / sigma", CellKind::real, [](P p) -> Cell { return Real(p.residual); }},
        {"outcome", "", "the model's outcome: rebound, stick, unfinished or failed", CellKind::label,
         [](P p) -> Cell { return Label{to_string(p.outcome), static_cast<int>(p.outcome)}; }},
        {"yielded", "", "the model's impact yielded", CellKind::flag, [](P p) -> Cell { return p.yielded; }},
        {"stuck_both", "", "data and model stick: no residual", CellKind::flag, [](P p) -> Cell { return p.stuck_both; }},
        {"near_yield_jump", "", "the yield jump lies within the interval here", CellKind::flag,
         [](P p) -> Cell { return p.near_yield_jump; }},
        {"at_sticking_threshold", "", "the model's stick/rebound changes within a difference step", CellKind::flag,
         [](P p) -> Cell { return p.at_sticking_threshold; }},
    };
}

Columns<CurvePoint> make_curve_columns() {
    using C = const CurvePoint&;
    return {
        {"v0", "m/s", "velocity of the fine grid", CellKind::real, [](C c) -> Cell { return Real(c.v0); }},
        {"cor", "-", "the fitted curve's COR", CellKind::real, [](C c) -> Cell { return Real(c.cor); }},
        {"band_lo", "-", "2.5 percentile of the COR over the drawn parameter vectors", CellKind::real,
         [](C c) -> Cell { return Real(c.band_lo); }},
        {"band_hi", "-", "97.5 percentile of the COR over the drawn parameter vectors", CellKind::real,
         [](C c) -> Cell { return Real(c.band_hi); }},
    };
}

// A column of fit_point_columns, read from a drawn point's point.
Column<DrawnPoint> of_point(std::string_view name) {
    const Columns<PointFit>& all = fit_point_columns();
    const auto c = std::find_if(all.begin(), all.end(), [&](const Column<PointFit>& c) { return c.name == name; });
    return {c->name, c->unit, c->meaning, c->kind, [get = c->value](const DrawnPoint& d) { return get(d.point); }};
}

Columns<DrawnPoint> make_drawn_columns() {
    return {of_point("v0"), of_point("cor"),
            {"error", "-", "the error bar drawn: sigma, or sqrt(chi2_reduced) without sigma (0: none)",
             CellKind::real, [](const DrawnPoint& d) -> Cell { return Real(d.error); }},
            of_point("model")};
}

// One threshold with its delta-method interval; the gradient by free key.
std::string interval_json(const FitResult& fit, const ThresholdInterval& t) {
    std::string gradient;
    for (std::size_t j = 0; j < t.gradient.size(); ++j)
        gradient +=
            fmt::format("{}{}: {}", j ? ", " : "", json_string(fit.keys[j].free.key), json_number(t.gradient[j]));
    const std::string ci = ci_json(t.ci95);
    return fmt::format("{{\"threshold\": {}, \"value\": {}, \"ci95\": {}, \"stderr_ln\": {}, \"extrapolated\": {}, "
                       "\"method\": \"delta\", \"gradient_ln\": {{{}}}, \"reason\": {}}}",
                       json_string(to_string(t.kind)), json_number(t.value), ci, json_number(t.stderr_ln),
                       json_bool(t.extrapolated), gradient, t.reason.empty() ? "null" : json_string(t.reason));
}

std::string thresholds_member(const FitResult& fit, const FittedThresholds& th) {
    if (!th.thresholds) return fmt::format("null,\n  \"thresholds_reason\": {}", json_string(th.reason));
    std::string v, intervals;
    for (const StickingVelocity& s : th.thresholds->sticking) v += (v.empty() ? "" : ", ") + json_number(s.v0);
    for (const ThresholdInterval& t : th.intervals)
        intervals += fmt::format("{}\n    {}", intervals.empty() ? "" : ",", interval_json(fit, t));
    return fmt::format("{{\"sticking_velocities\": [{}], \"yield_velocity\": {}, \"intervals\": [{}{}]}}", v,
                       json_number(th.thresholds->yield_velocity), intervals, intervals.empty() ? "" : "\n  ");
}

std::string request_json(const FitRequest& rq) {
    return fmt::format("{{\"data\": {}, \"sigma\": {}, \"integrator\": {}, \"method\": {}, \"starts\": {}, "
                       "\"seed\": {}, \"max_iterations\": {}}}",
                       json_string(rq.data_path), rq.options.binned_sigma ? "\"binned\"" : "null",
                       json_string(to_string(rq.options.integrator)),
                       json_string(to_string(rq.options.method)), rq.options.starts, rq.options.seed,
                       rq.options.max_iterations);
}

// A fitted value as a real of the case language that reads back as the same double.
std::string case_real(double x) {
    std::string t = json_number(x);
    if (t.find_first_of(".e") == std::string::npos) t += ".0";  // digits alone would be an integer
    return t;
}

// A value as a case file writes it: the deck's text (case_deck.hpp), an array in brackets.
std::string setting_text(const CaseValue& v) {
    return v.type == ValueType::array ? "[" + deck_value(v) + "]" : deck_value(v);
}

// The comment above a fitted key: its interval, or why it has none.
std::string fitted_comment(const FittedKey& k) {
    if (!k.determined) return fmt::format("# {}: fitted, NOT DETERMINED by the data ({})\n", k.free.key,
                                          printable(k.undetermined_reason));
    if (!k.ci95) return fmt::format("# {}: fitted, no interval (no scatter estimate)\n", k.free.key);
    return fmt::format("# {}: fitted, standard error {}, 95 % interval [{}, {}]\n", k.free.key,
                       json_number(k.stderr_value), json_number((*k.ci95)[0]), json_number((*k.ci95)[1]));
}

bool is_free(const FitResult& fit, std::string_view key) {
    return std::any_of(fit.keys.begin(), fit.keys.end(), [&](const FittedKey& k) { return k.free.key == key; });
}

// A case file without substrate_young (substrate_poisson) takes young (poisson): where the fit
// moved the particle's value, the substrate kept the start's, and the file must say so.
std::string substrate_lines(std::span<const CaseSetting> settings, const FitResult& fit) {
    std::string s;
    for (const auto& [substrate, particle] : {std::pair<std::string_view, std::string_view>{"substrate_young", "young"},
                                              {"substrate_poisson", "poisson"}}) {
        const bool given = std::any_of(settings.begin(), settings.end(),
                                       [&](const CaseSetting& c) { return c.key->name == substrate; });
        if (given || !is_free(fit, particle)) continue;
        s += fmt::format("# {}: the start case's, as in the fit (without it the file would take the fitted {})\n",
                         substrate, particle);
        s += fmt::format("{} = {}\n", substrate, case_real(*numeric_value(fit.fitted, *find_case_key(substrate))));
    }
    return s;
}

}  // namespace

const Columns<PointFit>& fit_point_columns() {
    static const Columns<PointFit> columns = make_point_columns();
    return columns;
}

std::optional<double> drawn_error(const FitResult& fit, const PointFit& point) {
    if (fit.sigma_given) return point.sigma;
    if (fit.chi2_reduced) return std::sqrt(*fit.chi2_reduced);
    return std::nullopt;
}

const Columns<DrawnPoint>& fit_drawn_columns() {
    static const Columns<DrawnPoint> columns = make_drawn_columns();
    return columns;
}

std::string fit_points_csv(const FitResult& fit) {
    std::string s = csv_header(fit_drawn_columns());
    for (const PointFit& p : fit.points) s += csv_row(fit_drawn_columns(), {p, drawn_error(fit, p).value_or(0.0)});
    return s;
}

const Columns<CurvePoint>& fit_curve_columns() {
    static const Columns<CurvePoint> columns = make_curve_columns();
    return columns;
}

std::vector<CurvePoint> curve_points(const FitBand& band) {
    std::vector<CurvePoint> points;
    for (std::size_t i = 0; i < band.v0.size(); ++i) points.push_back({band.v0[i], band.cor[i], band.lo[i], band.hi[i]});
    return points;
}

std::string fit_curve_csv(const FitBand& band) {
    std::string s = csv_header(fit_curve_columns());
    for (const CurvePoint& c : curve_points(band)) s += csv_row(fit_curve_columns(), c);
    return s;
}

std::string fitted_case_text(std::span<const CaseSetting> settings, const FitResult& fit, const std::string& source) {
    std::string s = fmt::format("# the fitted case: microimpact fit of {}\n", printable(source));
    s += fmt::format("# chi2 = {} over {} points, converged = {} ({}); the other keys as in the case\n",
                     json_number(fit.chi2), fit.n, json_bool(fit.converged), fit.stop_reason);
    std::vector<char> written(fit.keys.size(), 0);
    const auto fitted_line = [&](std::size_t j) {
        written[j] = 1;
        return fitted_comment(fit.keys[j]) + fmt::format("{} = {}\n", fit.keys[j].free.key, case_real(fit.keys[j].value));
    };
    for (const CaseSetting& setting : settings) {
        const auto k = std::find_if(fit.keys.begin(), fit.keys.end(),
                                    [&](const FittedKey& f) { return f.free.key == setting.key->name; });
        if (k != fit.keys.end()) s += fitted_line(static_cast<std::size_t>(k - fit.keys.begin()));
        else s += fmt::format("{} = {}\n", setting.key->name, setting_text(setting.entry.value));
    }
    for (std::size_t j = 0; j < fit.keys.size(); ++j)
        if (!written[j]) s += fitted_line(j);
    return s + substrate_lines(settings, fit);
}

std::string fit_json(const FitResult& fit, const FittedThresholds& th, const FitRequest& rq, const Provenance& prov) {
    std::string s = "{\n";
    s += "  \"parameters\": " + parameters_json(fit) + ",\n";
    s += fmt::format("  \"chi2\": {},\n  \"chi2_reduced\": {},\n  \"sigma_given\": {},\n", json_number(fit.chi2),
                     json_number(fit.chi2_reduced), json_bool(fit.sigma_given));
    s += fmt::format("  \"sigma_source\": {},\n  \"sigma_bins\": {},\n", json_string(to_string(fit.sigma_source)),
                     sigma_bins_json(fit));
    s += fmt::format("  \"n\": {},\n  \"p\": {},\n  \"n_stuck_both\": {},\n  \"dof\": {},\n  \"quantile\": {},\n",
                     fit.n, fit.p, fit.n_stuck_both, fit.dof, json_number(fit.quantile));
    s += "  \"keys\": " + keys_json(fit) + ",\n";
    s += "  \"correlation\": " + matrix_json(fit) + ",\n";
    s += "  \"covariance_scaled\": " + covariance_json(fit) + ",\n";
    s += fmt::format("  \"degenerate\": {},\n  \"undetermined\": {},\n", json_bool(fit.degenerate),
                     strings_json(fit.undetermined));
    s += "  \"determined_combinations\": " + combinations_json(fit) + ",\n";
    s += "  \"thresholds\": " + thresholds_member(fit, th) + ",\n";
    s += fmt::format("  \"predicted_decrease\": {},\n", json_number(fit.predicted_decrease));
    s += fmt::format("  \"converged\": {},\n  \"stop_reason\": {},\n  \"iterations\": {},\n"
                     "  \"total_iterations\": {},\n  \"starts\": {},\n  \"probes\": {},\n  \"screened\": {},\n"
                     "  \"invalid_points\": {},\n  \"yield_cells\": {},\n  \"impacts\": {},\n",
                     json_bool(fit.converged), json_string(fit.stop_reason), fit.iterations, fit.total_iterations,
                     fit.starts, fit.probes, fit.screened, fit.invalid_points, fit.yield_cells, fit.impacts);
    s += "  \"points\": " + points_json(fit) + ",\n";
    s += "  \"request\": " + request_json(rq) + ",\n";
    s += "  \"provenance\": " + provenance_json(prov) + "\n}";
    return s;
}

std::vector<std::string> fit_warnings(const FitResult& fit) {
    std::vector<std::string> w;
    if (!fit.converged)
        w.push_back(fmt::format("the fit did not converge ({}): the values are the best point found, not an optimum",
                                fit.stop_reason));
    if (fit.degenerate) {
        std::string keys;
        for (const std::string& k : fit.undetermined) keys += (keys.empty() ? "" : ", ") + k;
        w.push_back(fmt::format("the data do not determine {}: no standard error and no interval (the report says why)",
                                keys));
    }
    return w;
}

void write_fit_comments(std::ostream& out, const FitResult& fit, const FitRequest& rq) {
    out << "# data: " << rq.data_path << '\n';
    for (const FittedKey& k : fit.keys)
        out << fmt::format("# free: {} = {} in [{}, {}] ({} scale)\n", k.free.key, format_real(k.value),
                           format_real(k.free.lo), format_real(k.free.hi), to_string(k.free.scale));
    out << "# sigma: " << to_string(fit.sigma_source);
    for (const SigmaBin& b : fit.sigma_bins)
        out << fmt::format("; {} to {} m/s: {}{}", format_real(b.v_lo), format_real(b.v_hi), format_real(b.sigma),
                           b.floored ? " (floor)" : "");
    out << '\n';
    out << fmt::format("# fit: chi2 = {}, chi2_reduced = {}, n = {}, p = {}, converged = {}, stop = {}\n",
                       format_real(fit.chi2), fit.chi2_reduced ? format_real(*fit.chi2_reduced) : "null", fit.n,
                       fit.p, fit.converged ? 1 : 0, fit.stop_reason);
}

void write_fit_csv(std::ostream& out, const FitResult& fit) {
    out << csv_header(fit_point_columns());
    for (const PointFit& p : fit.points) out << csv_row(fit_point_columns(), p);
}

}  // namespace microimpact
