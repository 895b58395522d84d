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
#include "microimpact/io/messages.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/study/run.hpp"

namespace microimpact::python {
namespace {

template <typename T, typename Get>
py::array_t<T> column_of(const std::vector<TraceRow>& rows, Get get) {
    py::array_t<T> a(static_cast<py::ssize_t>(rows.size()));
    T* out = a.mutable_data();
    for (std::size_t i = 0; i < rows.size(); ++i) out[i] = static_cast<T>(get(rows[i]));
    return a;
}

double impact_velocity(const PyCase& pc, const py::object& v0) {
    const std::optional<double> given = v0.is_none() ? std::nullopt : std::optional(real_argument("v0", v0));
    return study::impact_velocity(pc.c, given, pc.source, argument_names);
}

// (report JSON, trace arrays or None, notices): the arguments are checked first, as the
// command line checks its flags before the case.
py::tuple run(const PyCase& pc, const py::object& v0_argument, const std::string& integrator_name, bool trace) {
    const Integrator integrator = integrator_argument(integrator_name);
    study::trace_argument(trace, integrator, argument_names);
    const double v0 = impact_velocity(pc, v0_argument);
    try {
        refuse_oblique(pc.c.oblique);  // the module simulates head-on impacts only (docs/python.md)
    } catch (const ParameterError& e) {
        pc.refuse(e);
    }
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
    return py::make_tuple(report_json(result.report, &provenance),
                          trace ? py::object(trace_arrays(rows.rows)) : py::object(py::none()), notice_list(notices));
}

// What `microimpact check` checks: a sweep over the grid and, with a v0 key, an impact at it.
py::list check(const PyCase& pc) { return notice_list(check_case(pc)); }

}  // namespace

py::dict trace_arrays(const std::vector<TraceRow>& rows) {
    py::dict d;
    d["step"] = column_of<std::int64_t>(rows, [](const TraceRow& r) { return r.step; });
    d["t"] = column_of<double>(rows, [](const TraceRow& r) { return r.t; });
    d["h"] = column_of<double>(rows, [](const TraceRow& r) { return r.h; });
    d["v"] = column_of<double>(rows, [](const TraceRow& r) { return r.v; });
    d["F"] = column_of<double>(rows, [](const TraceRow& r) { return r.F; });
    d["F_d"] = column_of<double>(rows, [](const TraceRow& r) { return r.F_d; });
    d["branch"] = column_of<std::int8_t>(rows, [](const TraceRow& r) { return static_cast<std::int8_t>(r.branch); });
    return d;
}

void bind_run(py::module_& m) {
    m.def("run", &run, py::arg("case"), py::arg("v0"), py::arg("integrator"), py::arg("trace"));
    m.def("check", &check, py::arg("case"));
    py::list branches;
    for (const Branch b : {Branch::free, Branch::A, Branch::B, Branch::C}) {
        if (static_cast<std::size_t>(b) != py::len(branches)) throw std::logic_error("Branch codes are not 0, 1, 2, 3");
        branches.append(std::string(to_string(b)));
    }
    m.attr("BRANCHES") = py::tuple(branches);
}

}  // namespace microimpact::python
