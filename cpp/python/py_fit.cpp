// Case.fit: `microimpact fit` (cpp/app/cmd_fit.cpp) over the core's fit_cor and
// fitted_thresholds (core fit.hpp): the arguments checked in the command line's order with its
// words (the argument's name where the command line names its flag), the JSON of `fit --json`;
// without the GIL, and stoppable by Ctrl-C after a solver iteration.
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "interruptible.hpp"
#include "py_bindings.hpp"
#include "py_checks.hpp"
#include "py_tables.hpp"
#include "microimpact/fit/fit.hpp"
#include "microimpact/core/impact_checks.hpp"
#include "microimpact/io/cor_data.hpp"
#include "microimpact/io/fit_tables.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/study/fit.hpp"
#include "microimpact/study/fit_report.hpp"

namespace microimpact::python {
namespace {

// The data: a file (read as the command line reads it, its notes the command line's warnings)
// or the columns given (validated by the core's rules; `data: COLUMN[i]: ...` names the point,
// 0-based).
CorDataFile fit_data(const std::string& path, const std::optional<std::vector<std::vector<double>>>& columns) {
    if (!columns) return read_cor_data(path);
    CorDataFile file{{(*columns)[0], (*columns)[1], (*columns)[2]}, {}};
    const CorData& d = file.data;
    if (d.cor.size() != d.v0.size())
        value_error(fmt::format("data: v0 and cor differ in length ({} and {})", d.v0.size(), d.cor.size()));
    try {
        validate_cor_data(d);
    } catch (const FitInputError& e) {
        value_error(e.key.empty() ? fmt::format("data: {}", e.what())
                                  : fmt::format("data: {}[{}]: {}", e.key, e.point, e.what()));
    }
    return file;
}

FitOptions fit_options(const std::string& integrator, const py::int_& starts, const py::int_& seed,
                       const py::int_& jobs, const py::int_& max_iterations, const std::string& sigma) {
    FitOptions f;
    f.binned_sigma = study::binned_sigma_argument(sigma, argument_names);
    f.max_iterations = study::max_iterations_argument(given_integer(max_iterations), argument_names);
    f.integrator = integrator_argument(integrator);
    f.starts = study::starts_argument(given_integer(starts), argument_names);
    f.seed = study::fit_seed_argument(given_integer(seed), argument_names);
    f.jobs = parse_jobs(jobs);
    return f;
}

// The checks before the search, in the command line's order, with its words (study's).
std::vector<FreeKey> checked_keys(const PyCase& pc, const CorData& data, const std::string& data_name,
                                  const std::vector<std::string>& free,
                                  const std::map<std::string, std::pair<double, double>>& bounds) {
    std::vector<study::KeyBounds> given;
    for (const auto& [key, b] : bounds) given.push_back({key, b.first, b.second});
    std::vector<FreeKey> keys = study::free_keys_argument(pc.c, free, given, argument_names);
    study::check_fit_data(pc.mat, data, keys.size(), data_name);
    return keys;
}

// What FitResult.curve needs, kept by the result until the curve is first asked for: the band
// costs 200 draws x 121 velocities of impacts, which `microimpact fit` pays only with --out.
struct FitCurveSource {
    FitResult fit;
    CorData data;
    FitOptions options;  // without progress
};

// The fitted curve and its band of `fit --out`'s fit_curve.csv (study::fit_curve) as numpy
// arrays, computed without the GIL.
py::dict fit_curve(const FitCurveSource& s) {
    FitBand band;
    run_interruptible([&](WorkState&) { band = study::fit_curve(s.fit, s.data, s.options); }, 0, py::none());
    return numpy_table(fit_curve_columns(), curve_points(band));
}

// The JSON of `microimpact fit --json`, its report (the case named by its file, else
// "Case(...)"; the data by theirs, else "data"), fit.csv's points as numpy arrays (the
// outcome a code into OUTCOMES), what fit_curve needs, and the command line's warnings. data_path: the file, or empty with `columns`. progress: None or a callable
// (solver iterations done, 0: no total).
using FitReturn = std::tuple<std::string, std::string, py::dict, FitCurveSource, std::vector<std::string>>;
FitReturn fit(
    const PyCase& pc, const std::string& data_path, const std::optional<std::vector<std::vector<double>>>& columns,
    const std::vector<std::string>& free, const std::map<std::string, std::pair<double, double>>& bounds,
    const std::string& integrator, const py::int_& starts, const py::int_& seed, const py::int_& jobs,
    const py::int_& max_iterations, const std::string& sigma, const py::object& progress) {
    const CorDataFile file = fit_data(data_path, columns);
    const CorData& data = file.data;
    FitOptions f = fit_options(integrator, starts, seed, jobs, max_iterations, sigma);
    const std::string data_name = columns ? "data" : data_path;
    const std::vector<FreeKey> keys = checked_keys(pc, data, data_name, free, bounds);
    FitResult r;
    std::optional<FittedThresholds> th;
    run_interruptible(
        [&](WorkState& state) {
            f.progress = [&state](const FitProgress&) {
                if (state.stop) throw Stopped();
                ++state.done;
            };
            r = study::fit_search(pc.c, data, keys, f, data_name);
            th = fitted_thresholds(r, f.integrator, f.jobs);
        },
        0, progress);
    f.progress = nullptr;
    const Provenance provenance{"fit", pc.source, pc.c, to_string(f.integrator)};
    std::vector<std::string> warnings = file.notes;
    for (std::string& w : fit_warnings(r)) warnings.push_back(std::move(w));
    const std::string report =
        study::fit_text_report(r, *th, pc.source.empty() ? "Case(...)" : pc.source, data_name, f.integrator);
    std::string json = fit_json(r, *th, {data_path, f}, provenance);
    py::dict points = numpy_table(fit_point_columns(), r.points);
    return {std::move(json), report, std::move(points), FitCurveSource{std::move(r), data, f}, warnings};
}

}  // namespace

void bind_fit(py::module_& m) {
    m.def("fit", &fit, py::arg("case"), py::arg("data_path"), py::arg("columns"), py::arg("free"), py::arg("bounds"),
          py::arg("integrator"), py::arg("starts"), py::arg("seed"), py::arg("jobs"), py::arg("max_iterations"),
          py::arg("sigma"), py::arg("progress"));
    py::class_<FitCurveSource>(m, "FitCurveSource", "what FitResult.curve is computed from (not made in Python)");
    m.def("fit_curve", &fit_curve, py::arg("source"));
}

}  // namespace microimpact::python
