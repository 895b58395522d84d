// Case.sweep and Case.thresholds: the impacts of `microimpact sweep` and `microimpact
// thresholds` (cpp/app/cmd_sweep.cpp, cmd_thresholds.cpp), each the core's simulate_impact at a
// velocity, on the core's thread pool, without the GIL and stoppable by Ctrl-C between impacts.
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>

#include "interruptible.hpp"
#include "py_bindings.hpp"
#include "py_checks.hpp"
#include "py_tables.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/io/impact_columns.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/study/sweep.hpp"

namespace microimpact::python {
namespace {

std::optional<std::vector<double>> velocities_argument(const py::object& v0) {
    if (v0.is_none()) return std::nullopt;
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v0);
    if (!a || a.ndim() != 1) value_error("v0: must be a sequence of velocities (a 1-D array of numbers)");
    return std::vector<double>(a.data(), a.data() + a.size());
}

// Study's progress as the count run_interruptible reports.
study::ProgressCallback counted(WorkState& state) {
    return [&state](std::size_t done, std::size_t) { state.done = done; };
}

// (table arrays, notices).
py::tuple sweep(const PyCase& pc, const py::object& v0, const py::int_& jobs_argument, const py::object& progress) {
    const unsigned jobs = parse_jobs(jobs_argument);
    Notices notices;
    const std::optional<std::vector<double>> given = velocities_argument(v0);
    const std::vector<double> v0s = prepare_sweep(pc, given, notices);
    const VelocityGrid grid = given ? list_grid(v0s) : pc.c.grid;
    const NumpyTable<ImpactReport> table(impact_columns(), v0s.size());
    study::SweepResult r;
    run_interruptible(
        [&](WorkState& state) {
            r = study::sweep(pc.c, pc.mat, grid, [&](std::size_t i, const ImpactReport& rep) { table.set(i, rep); },
                             {jobs, counted(state), &state.stop});
        },
        v0s.size(), progress);
    add_notices(pc, r.diagnostics, notices);
    return py::make_tuple(table.arrays(), notice_list(notices));
}

// (thresholds JSON or None, notices, search_error).
py::tuple thresholds(const PyCase& pc, const py::int_& jobs_argument, const py::object& progress) {
    const unsigned jobs = parse_jobs(jobs_argument);
    Notices notices;
    const std::vector<double> v0s = prepare_sweep(pc, std::nullopt, notices);
    study::ThresholdsResult r;
    run_interruptible(
        [&](WorkState& state) { r = study::thresholds(pc.c, pc.mat, pc.c.grid, {}, {jobs, counted(state), &state.stop}); },
        v0s.size(), progress);
    add_notices(pc, r.sweep.diagnostics, notices);
    const py::object error = search_error(pc, r.sweep.tally.first_failed, r.search_stopped_by);
    if (!error.is_none()) return py::make_tuple(py::none(), notice_list(notices), error);
    const Provenance provenance{"thresholds", pc.source, pc.c};
    return py::make_tuple(thresholds_json(*r.thresholds, each_impact_warnings(pc.mat, v0s, pc.c.reference), &provenance),
                          notice_list(notices), py::none());
}

}  // namespace

void bind_sweep(py::module_& m) {
    m.def("sweep", &sweep, py::arg("case"), py::arg("v0"), py::arg("jobs"), py::arg("progress"));
    m.def("thresholds", &thresholds, py::arg("case"), py::arg("jobs"), py::arg("progress"));
    py::list columns, outcomes;
    for (const auto& c : impact_columns()) columns.append(py::make_tuple(std::string(c.name), std::string(c.unit)));
    m.attr("COLUMNS") = py::tuple(columns);
    for (const Outcome o : {Outcome::rebound, Outcome::stick, Outcome::unfinished, Outcome::failed}) {
        if (static_cast<std::size_t>(o) != py::len(outcomes)) throw std::logic_error("Outcome codes are not 0, 1, 2, 3");
        outcomes.append(std::string(to_string(o)));
    }
    m.attr("OUTCOMES") = py::tuple(outcomes);
}

}  // namespace microimpact::python
