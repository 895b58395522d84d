// Case.scatter: `microimpact scatter` (cpp/app/cmd_scatter.cpp) over the core's draw_samples
// and run_scatter (core scatter.hpp): the request checked in the command line's order with
// its words, the report of `scatter --json`, the rows of samples.csv and bands.csv as numpy arrays; without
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
#include "py_tables.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact/io/scatter_tables.hpp"
#include "microimpact/study/scatter.hpp"

namespace microimpact::python {
namespace {

// samples.csv as numpy arrays (io sample_columns): a threshold NaN unless located (or v_Y = 0
// below the grid), its class a code into THRESHOLD_CLASSES, the transitions -1 where undetermined.
py::dict sample_table(const std::vector<Variation>& vary, const Draws& draws, const ScatterResult& r) {
    const Columns<SampleRow> columns = sample_columns(vary);
    const NumpyTable<SampleRow> table(columns, r.samples.size());
    for (std::size_t k = 0; k < r.samples.size(); ++k) table.set(k, {k, draws.values[k], r.samples[k]});
    return table.arrays();
}

// (scatter JSON, sample table, band table (bands.csv), notices). The arguments in the command line's order: jobs,
// integrator, vary, samples, seed; then the case's pre-run checks, the samples with the grid,
// the draws.
py::tuple scatter(const PyCase& pc, const std::vector<std::string>& vary_texts, const py::int_& samples,
                  const py::int_& seed, const std::string& integrator_name, const py::int_& jobs_argument,
                  const py::object& progress) {
    const unsigned jobs = parse_jobs(jobs_argument);
    ScatterRequest req;
    req.integrator = integrator_argument(integrator_name);
    req.vary = study::vary_argument(vary_texts, argument_names);
    req.samples = study::samples_argument(given_integer(samples), argument_names);
    req.seed = study::seed_argument(given_integer(seed), argument_names);
    Notices notices;
    prepare_sweep(pc, std::nullopt, notices);
    const Draws draws = study::draw(pc.c, req, argument_names, pc.source);
    study::ScatterStudy s;
    run_interruptible(
        [&](WorkState& state) {
            const auto counted = [&state](std::size_t done, std::size_t) { state.done = done; };
            s = study::scatter(pc.c, req, draws, {jobs, counted, &state.stop});
        },
        draws.values.size(), progress);
    add_notices(pc, s.diagnostics, notices);
    const ScatterResult& r = s.result;
    const Provenance provenance{"scatter", pc.source, pc.c, to_string(req.integrator), scatter_provenance(req, draws)};
    return py::make_tuple(scatter_json(r, provenance), sample_table(req.vary, draws, r),
                          numpy_table(band_columns(), r.bands), notice_list(notices));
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
