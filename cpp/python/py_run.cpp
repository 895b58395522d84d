// Case.run and Case.check: one impact as `microimpact run --json` makes it (study run, as
// cpp/app/cmd_run.cpp), the pre-run checks of `microimpact check` (cmd_check.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>

#include "py_bindings.hpp"
#include "py_checks.hpp"
#include "py_tables.hpp"
#include "microimpact/core/integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/io/impact_columns.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/study/run.hpp"

namespace microimpact::python {
namespace {

double impact_velocity(const PyCase& pc, const py::object& v0) {
    const std::optional<double> given = v0.is_none() ? std::nullopt : std::optional(real_argument("v0", v0));
    return study::impact_velocity(pc.c, given, pc.source, argument_names);
}

// (report JSON, trace arrays or None, notices, oblique or not): the arguments are checked
// first, as the command line checks its flags before the case; an oblique case's report is
// `run --json`'s with the tangential members.
py::tuple run(const PyCase& pc, const py::object& v0_argument, const std::string& integrator_name, bool trace) {
    const Integrator integrator = integrator_argument(integrator_name);
    study::trace_argument(trace, integrator, argument_names);
    const double v0 = impact_velocity(pc, v0_argument);
    study::TraceRows rows;  // every step, kept for numpy (56 bytes a step)
    study::RunResult result;
    try {
        const py::gil_scoped_release nogil;
        result = study::run(pc.c, pc.mat, {v0, "v0", integrator, trace ? &rows : nullptr, argument_names});
    } catch (const ParameterError& e) {
        pc.refuse(e);
    }
    Notices notices;
    add_notices(pc, result.diagnostics, notices);
    const Provenance provenance{"run", pc.source, pc.c, to_string(integrator)};
    const std::string text =
        result.oblique ? oblique_json(*result.oblique, provenance) : report_json(result.report, &provenance);
    return py::make_tuple(text, trace ? py::object(trace_arrays(rows.rows)) : py::object(py::none()),
                          notice_list(notices), result.oblique.has_value());
}

// What `microimpact check` checks: a sweep over the grid and, with a v0 key, an impact at it.
py::list check(const PyCase& pc) { return notice_list(check_case(pc)); }

}  // namespace

py::dict trace_arrays(const std::vector<TraceRow>& rows) { return numpy_table(trace_columns(), rows); }

void bind_run(py::module_& m) {
    m.def("run", &run, py::arg("case"), py::arg("v0"), py::arg("integrator"), py::arg("trace"));
    m.def("check", &check, py::arg("case"));
    m.attr("TRACE_COLUMNS") = column_units(trace_columns());
    py::list branches;
    for (const Branch b : {Branch::free, Branch::A, Branch::B, Branch::C}) {
        if (static_cast<std::size_t>(b) != py::len(branches)) throw std::logic_error("Branch codes are not 0, 1, 2, 3");
        branches.append(std::string(to_string(b)));
    }
    m.attr("BRANCHES") = py::tuple(branches);
}

}  // namespace microimpact::python
