// Case.scatter: `microimpact scatter` (cpp/app/cmd_scatter.cpp) over the core's draw_samples
// and run_scatter (core scatter.hpp): the request checked in the command line's order with
// its words, the report of `scatter --json`, the rows of samples.csv as numpy arrays; without
// the GIL and stoppable by Ctrl-C between samples.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "interruptible.hpp"
#include "py_bindings.hpp"
#include "py_checks.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact/io/scatter_tables.hpp"

namespace microimpact::python {
namespace {

// A ScatterError of the core as a ValueError naming the argument (the command line's flag).
template <typename F>
void as_argument_error(const std::string& name, F&& check) {
    try {
        check();
    } catch (const ScatterError& e) {
        value_error(fmt::format("{}: {}", name, e.what()));
    }
}

// Each "KEY=DIST" as the command line's --vary reads it.
std::vector<Variation> vary_argument(const std::vector<std::string>& texts) {
    std::vector<Variation> vary;
    for (const std::string& text : texts) {
        as_argument_error("vary " + text, [&] { vary.push_back(parse_variation(text)); });
        for (std::size_t j = 0; j + 1 < vary.size(); ++j)
            if (vary[j].key == vary.back().key) value_error(fmt::format("vary {}: {} is varied twice", text, vary[j].key));
    }
    return vary;
}

std::int64_t count_of(Outcome o, const SampleResult& s) {
    std::int64_t n = 0;
    for (const SampleImpact& imp : s.impacts) n += imp.outcome == o;
    return n;
}

// samples.csv as numpy arrays: the drawn values (one column per varied key, in order), each
// threshold (NaN unless located, or v_Y = 0 below the grid) and its class (codes into
// THRESHOLD_CLASSES), the transitions (-1 where undetermined), unknown outcomes.
py::dict sample_table(const std::vector<Variation>& vary, const Draws& draws, const ScatterResult& r) {
    const auto n = static_cast<py::ssize_t>(r.samples.size());
    py::dict table;
    const auto column = [&](const std::string& name, auto value) {
        py::array_t<decltype(value(r.samples[0], std::size_t{0}))> a(n);
        for (py::ssize_t k = 0; k < n; ++k) a.mutable_data()[k] = value(r.samples[k], static_cast<std::size_t>(k));
        table[py::str(name)] = a;
    };
    const auto shown = [](ThresholdClass c, const std::optional<double>& v) {
        return (c == ThresholdClass::located || c == ThresholdClass::below_grid) && v ? *v : std::nan("");
    };
    column("sample", [](const SampleResult&, std::size_t k) { return static_cast<std::int64_t>(k); });
    for (std::size_t i = 0; i < vary.size(); ++i)
        column(vary[i].key, [&](const SampleResult&, std::size_t k) { return draws.values[k][i]; });
    column("v_c", [&](const SampleResult& s, std::size_t) {
        return shown(classify_rebound_onset(s.thresholds), s.thresholds.rebound_onset);
    });
    column("v_c_status", [](const SampleResult& s, std::size_t) {
        return static_cast<std::int8_t>(classify_rebound_onset(s.thresholds));
    });
    column("transitions", [](const SampleResult& s, std::size_t) {
        return s.thresholds.determined ? static_cast<std::int64_t>(s.thresholds.transitions) : std::int64_t{-1};
    });
    column("v_Y", [&](const SampleResult& s, std::size_t) {
        return shown(classify_yield_velocity(s.thresholds), s.thresholds.yield_velocity);
    });
    column("v_Y_status", [](const SampleResult& s, std::size_t) {
        return static_cast<std::int8_t>(classify_yield_velocity(s.thresholds));
    });
    column("unfinished", [](const SampleResult& s, std::size_t) { return count_of(Outcome::unfinished, s); });
    column("failed", [](const SampleResult& s, std::size_t) { return count_of(Outcome::failed, s); });
    return table;
}

// What the command line says after a scatter (warn_unknown_outcomes in cmd_scatter.cpp), and
// the failure it then exits 3 with.
void scatter_notices(const PyCase& pc, const ScatterResult& r, Notices& notices) {
    std::int64_t unfinished = 0, failed = 0, nominal_unfinished = 0, nominal_failed = 0;
    for (const CorBand& b : r.bands) {
        unfinished += b.unfinished;
        failed += b.failed;
    }
    nominal_unfinished = count_of(Outcome::unfinished, r.nominal);
    nominal_failed = count_of(Outcome::failed, r.nominal);
    const std::size_t impacts = r.samples.size() * r.velocities.size();
    const std::string left_out = "left out of the bands at their velocities (counted there)";
    const auto warn = [&](const std::string& text) { notices.push_back({Notice::Kind::warning, pc.located(text)}); };
    if (unfinished > 0)
        warn(fmt::format("{} of {} impacts of the samples unfinished within max_steps = {}: {}", unfinished, impacts,
                         pc.c.reference.max_steps, left_out));
    if (failed > 0)
        warn(fmt::format("{} of {} impacts of the samples failed (numerical failures, docs/model.md section 4.3): {}",
                         failed, impacts, left_out));
    if (nominal_unfinished + nominal_failed > 0)
        warn(fmt::format("the nominal case: {} unfinished and {} failed impacts of {}, no nominal COR there",
                         nominal_unfinished, nominal_failed, r.velocities.size()));
    if (r.rebound_onset.undetermined > 0)
        warn(fmt::format("{} of {} samples without thresholds (an impact of the curve or of the search unfinished or "
                         "failed): counted as undetermined",
                         r.rebound_onset.undetermined, r.samples.size()));
    if (failed + nominal_failed > 0)
        notices.push_back({Notice::Kind::failure,
                           pc.located(fmt::format("{} impacts failed (numerical failures, docs/model.md section 4.3; "
                                                  "the outputs count them)",
                                                  failed + nominal_failed))});
}

// (scatter JSON, sample table, notices). The arguments in the command line's order: jobs,
// integrator, vary, samples, seed; then the case's pre-run checks, the samples with the grid,
// the draws.
py::tuple scatter(const PyCase& pc, const std::vector<std::string>& vary_texts, long long samples,
                  std::uint64_t seed, const std::string& integrator_name, long long jobs_argument,
                  const py::object& progress) {
    const unsigned jobs = parse_jobs(jobs_argument);
    ScatterRequest req;
    req.integrator = integrator_argument(integrator_name);
    req.vary = vary_argument(vary_texts);
    as_argument_error("samples", [&] { validate_samples(samples, 1); });
    req.samples = samples;
    as_argument_error("seed", [&] { validate_seed(seed); });
    req.seed = seed;
    Notices notices;
    prepare_sweep(pc, std::nullopt, notices);
    as_argument_error("samples", [&] { validate_samples(req.samples, pc.c.grid.n_points); });
    Draws draws;
    try {
        draws = draw_samples(pc.c, req.vary, req.samples, req.seed);
    } catch (const ScatterError& e) {
        value_error(pc.located(fmt::format("vary: {}", e.what())));
    }
    ScatterResult r;
    run_interruptible(
        [&](WorkState& state) {
            r = run_scatter(pc.c, req.vary, draws, {req.integrator, jobs, &state.stop},
                            [&](std::size_t done, std::size_t) { state.done = done; });
        },
        draws.values.size(), progress);
    scatter_notices(pc, r, notices);
    const Provenance provenance{"scatter", pc.source, pc.c, to_string(req.integrator), scatter_provenance(req, draws)};
    return py::make_tuple(scatter_json(r, provenance), sample_table(req.vary, draws, r), notice_list(notices));
}

}  // namespace

void bind_scatter(py::module_& m) {
    m.def("scatter", &scatter, py::arg("case"), py::arg("vary"), py::arg("samples"), py::arg("seed"),
          py::arg("integrator"), py::arg("jobs"), py::arg("progress"));
    py::list classes;
    for (const ThresholdClass c : {ThresholdClass::located, ThresholdClass::below_grid, ThresholdClass::none_on_grid,
                                   ThresholdClass::undetermined}) {
        if (static_cast<std::size_t>(c) != py::len(classes)) throw std::logic_error("ThresholdClass codes are not 0 to 3");
        classes.append(std::string(to_string(c)));
    }
    m.attr("THRESHOLD_CLASSES") = py::tuple(classes);
}

}  // namespace microimpact::python
