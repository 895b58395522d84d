// The outputs of `microimpact fit` (docs/formats.md, "fit.json" and "fit.csv"): the result as
// JSON, the data with the model at each point as CSV.
#pragma once

#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "microimpact/fit/fit.hpp"
#include "microimpact/io/columns.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {

// What the fit was asked, for the provenance of its outputs.
struct FitRequest {
    std::string data_path;
    const FitOptions& options;
};

// The JSON object {parameters, chi2, chi2_reduced, ..., thresholds, points, provenance}.
std::string fit_json(const FitResult& fit, const FittedThresholds& thresholds, const FitRequest& request,
                     const Provenance& provenance);

// `# data: PATH`, `# free: KEY = VALUE in [LO, HI] (scale)` and `# fit: ...` comment lines.
void write_fit_comments(std::ostream& out, const FitResult& fit, const FitRequest& request);

// The columns of fit.csv, of fit.json's "points" and of FitResult.points: v0[m/s],cor[-],
// sigma[-],model[-],residual[-],outcome,yielded,stuck_both,near_yield_jump,at_sticking_threshold.
const Columns<PointFit>& fit_point_columns();

// fit.csv: the table of fit_point_columns, one row per data point in the data's order.
void write_fit_csv(std::ostream& out, const FitResult& fit);

// The error bar of a point as drawn: its sigma, or without sigma the scatter estimated from
// the residuals, sqrt(chi2_reduced) (nothing without degrees of freedom).
std::optional<double> drawn_error(const FitResult& fit, const PointFit& point);

// A data point as fit.png draws it: the point and its error bar (0 where it has none).
struct DrawnPoint {
    PointFit point;
    double error;
};
// The columns of fit_points.csv: v0[m/s],cor[-],error[-],model[-] (v0, cor and model those of
// fit_point_columns).
const Columns<DrawnPoint>& fit_drawn_columns();

// fit_points.csv's table: the header and one row per data point in the data's order.
std::string fit_points_csv(const FitResult& fit);

// One velocity of the fitted curve on its fine grid (core fit_band).
struct CurvePoint {
    double v0, cor, band_lo, band_hi;
};
std::vector<CurvePoint> curve_points(const FitBand& band);

// The columns of fit_curve.csv and FitResult.curve: v0[m/s],cor[-],band_lo[-],band_hi[-].
const Columns<CurvePoint>& fit_curve_columns();

// fit_curve.csv's table: the header and one row per velocity.
std::string fit_curve_csv(const FitBand& band);

// What a user must not miss, as the command line's warnings and Python's MicroimpactWarning:
// a solver that did not converge, keys the data do not determine.
std::vector<std::string> fit_warnings(const FitResult& fit);

struct CaseSetting;  // case_syntax.hpp

// fitted.toml (docs/formats.md): a case file of `settings` (the start case's values, its
// --set values in their place) with each free key's value replaced by the fitted one (the
// same key: a fitted surface_energy stays surface_energy) and a comment line above it with
// its interval; a free key the settings lack comes last. `source` names what was fitted (the
// case and the data) in the first comment line.
std::string fitted_case_text(std::span<const CaseSetting> settings, const FitResult& fit, const std::string& source);

}  // namespace microimpact
