// microimpact.reproduce: the numbers of `microimpact reproduce` (study reproduce, as
// cpp/app/reproduce.cpp), every curve with its thresholds and every trajectory with its steps,
// without the GIL and stoppable by Ctrl-C between impacts. No tables or figures are written.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "interruptible.hpp"
#include "py_bindings.hpp"
#include "py_checks.hpp"
#include "py_tables.hpp"
#include "microimpact/core/impact_checks.hpp"
#include "microimpact/io/impact_columns.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/study/reproduce.hpp"

namespace microimpact::python {
namespace {

// Each file read and validated as Case.from_file reads it.
std::vector<PyCase> load_cases(const std::vector<study::CaseFile>& files, std::vector<study::PaperCase>& paper) {
    std::vector<PyCase> loaded;
    for (const study::CaseFile& f : files) {
        loaded.push_back(case_from_file(f.path.string()));
        paper.push_back({f.name, loaded.back().source, loaded.back().c, loaded.back().mat});
    }
    return loaded;
}

// (name, case, impact table arrays, thresholds JSON) of a curve; its warnings to `notices`.
py::tuple curve_tuple(const PyCase& pc, const std::string& name, const study::PaperCurve& curve, Notices& notices) {
    add_warnings(pc, curve.warnings, notices);
    add_notices(pc, curve.diagnostics, notices);
    std::vector<double> v0s;
    for (const ImpactReport& r : curve.grid) v0s.push_back(r.v0);
    const Provenance provenance{"reproduce", pc.source, pc.c};
    return py::make_tuple(name, pc, numpy_table(impact_columns(), curve.grid),
                          thresholds_json(curve.thresholds, each_impact_warnings(pc.mat, v0s, pc.c.reference),
                                          &provenance));
}

// (name, case, report JSON, trace arrays) of a trajectory; its diagnostics to `notices`.
py::tuple trajectory_tuple(const PyCase& pc, const std::string& name, const study::PaperTrajectory& traj,
                           Notices& notices) {
    add_notices(pc, traj.diagnostics, notices);
    const Provenance provenance{"reproduce", pc.source, pc.c};
    return py::make_tuple(name, pc, report_json(traj.report, &provenance), trace_arrays(traj.rows));
}

// (curves, trajectories, notices, search_error of the first stopped curve, or the first failed
// or unfinished trajectory (study trajectory_stop), or None).
py::tuple reproduce(const std::string& cases_dir, const py::int_& jobs_argument, const py::object& progress) {
    const unsigned jobs = parse_jobs(jobs_argument);
    const study::PaperCaseFiles files = study::paper_case_files(cases_dir);
    study::ReproduceRequest req;
    const std::vector<PyCase> cor = load_cases(files.curves, req.curves);
    const std::vector<PyCase> traj = load_cases(files.trajectories, req.trajectories);
    study::ReproduceResult r;
    run_interruptible(
        [&](WorkState& state) {
            // The count of cases done, for the progress callback.
            req.progress = [&state](const study::CaseProgress& p) {
                if (p.stage == study::CaseProgress::Stage::done) ++state.done;
            };
            r = study::reproduce(req, {jobs, {}, &state.stop});
        },
        cor.size() + traj.size(), progress);
    Notices notices;
    py::list curves, trajectories;
    py::object error = py::none();
    for (std::size_t i = 0; i < r.curves.size(); ++i) {
        curves.append(curve_tuple(cor[i], files.curves[i].name, r.curves[i], notices));
        if (error.is_none()) error = search_error(cor[i], r.curves[i].failed_impact, r.curves[i].search_stopped_by);
    }
    for (std::size_t i = 0; i < r.trajectories.size(); ++i) {
        trajectories.append(trajectory_tuple(traj[i], files.trajectories[i].name, r.trajectories[i], notices));
        const std::optional<study::TrajectoryStop> stop = study::trajectory_stop(r.trajectories[i], traj[i].c);
        if (error.is_none() && stop)
            error = py::make_tuple(stop->failed ? "failure" : "unfinished", traj[i].located(stop->text));
    }
    return py::make_tuple(curves, trajectories, notice_list(notices), error);
}

}  // namespace

void bind_reproduce(py::module_& m) {
    m.def("reproduce", &reproduce, py::arg("cases_dir"), py::arg("jobs"), py::arg("progress"));
}

}  // namespace microimpact::python
