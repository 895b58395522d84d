#include "py_checks.hpp"

#include <string>

#include "microimpact/core/integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/study/check.hpp"
#include "microimpact/study/sweep.hpp"

namespace microimpact::python {
namespace {

// A check of study on the case, its refusal as the ValueError of the command line's message.
template <typename F>
auto checked(const PyCase& pc, F&& check) {
    try {
        return check();
    } catch (const ParameterError& e) {
        pc.refuse(e);
    }
}

}  // namespace

void add_notices(const PyCase& pc, const study::Diagnostics& found, Notices& notices) {
    for (const study::Diagnostic& d : found)
        notices.push_back({d.kind == study::Diagnostic::Kind::failure ? Notice::Kind::failure : Notice::Kind::warning,
                           pc.located(d.text)});
}

void add_warnings(const PyCase& pc, const std::vector<ImpactWarning>& warnings, Notices& notices) {
    study::Diagnostics found;
    study::add_warnings(found, warnings);
    add_notices(pc, found, notices);
}

py::object search_error(const PyCase& pc, const std::optional<ImpactReport>& first_failed,
                        const std::optional<ImpactReport>& search_stopped_by) {
    if (first_failed) return py::make_tuple("failure", pc.located(failure_text(*first_failed)));
    if (!search_stopped_by) return py::none();
    return py::make_tuple(search_stopped_by->outcome == Outcome::failed ? "failure" : "unfinished",
                          pc.located(study::search_stopped_text(*search_stopped_by, pc.c)));
}

std::vector<double> prepare_sweep(const PyCase& pc, const std::optional<std::vector<double>>& v0s, Notices& notices) {
    std::vector<double> velocities = v0s.value_or(std::vector<double>{});
    add_warnings(pc, checked(pc, [&] {
                     return v0s ? study::check_sweep_at(pc.c, pc.mat, velocities)
                                : study::check_sweep(pc.c, pc.mat, &velocities);
                 }),
                 notices);
    return velocities;
}

Notices check_case(const PyCase& pc) {
    study::Diagnostics found;
    checked(pc, [&] { study::check_case(pc.c, pc.mat, found); });
    Notices notices;
    add_notices(pc, found, notices);
    return notices;
}

Integrator integrator_argument(const std::string& name) { return study::integrator_argument(name, argument_names); }

study::GivenInteger given_integer(const py::int_& n) {
    int overflow = 0;
    const long long value = PyLong_AsLongLongAndOverflow(n.ptr(), &overflow);
    if (overflow != 0) return {std::nullopt, py::str(static_cast<py::handle>(n)).cast<std::string>()};
    return value;
}

unsigned parse_jobs(const py::int_& jobs) { return study::jobs_argument(given_integer(jobs), argument_names); }

}  // namespace microimpact::python
