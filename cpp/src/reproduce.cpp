#include "microimpact/reproduce.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "microimpact/case.hpp"
#include "microimpact/figures.hpp"
#include "microimpact/material.hpp"
#include "microimpact/output.hpp"
#include "microimpact/paper.hpp"
#include "microimpact/parallel.hpp"
#include "microimpact/reference_integrator.hpp"
#include "microimpact/sweep.hpp"
#include "microimpact/thresholds.hpp"

#ifndef MICROIMPACT_DEFAULT_CASES_DIR
#define MICROIMPACT_DEFAULT_CASES_DIR "cases"
#endif

namespace microimpact {
namespace {

namespace fs = std::filesystem;

// The thresholds table gives the COR of single impacts at exactly these velocities [m/s].
constexpr std::array<double, 3> table_velocities = {1.0, 10.0, 50.0};

struct CaseFile {
    std::string name;   // file name without .toml
    fs::path path;
};

struct Curve {
    CaseFile file;
    Case c;
    Material mat;
    std::vector<ImpactReport> grid;
    Thresholds thresholds;
    // Null where the velocity is outside the physical range of the case (check_velocity).
    std::array<std::optional<ImpactReport>, table_velocities.size()> at_table_velocities;
};

struct Trajectory {
    CaseFile file;
    Case c;
    Material mat;
    ImpactReport report;
    std::vector<TraceRow> rows;
};

// cases/<prefix>*.toml, sorted by name.
std::vector<CaseFile> list_cases(const fs::path& dir, std::string_view prefix) {
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) throw InputError(fmt::format("{}: cannot read the cases directory: {}", dir.string(), ec.message()));
    std::vector<CaseFile> files;
    for (const fs::directory_entry& e : it) {
        const std::string file = e.path().filename().string();
        if (file.starts_with(prefix) && e.path().extension() == ".toml")
            files.push_back({e.path().stem().string(), e.path()});
    }
    std::sort(files.begin(), files.end(), [](const CaseFile& a, const CaseFile& b) { return a.name < b.name; });
    return files;
}

void make_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw OutputError(fmt::format("{}: cannot create the directory: {}", dir.string(),
                                      ec ? ec.message() : "a file of that name exists"));
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Progress on stderr: one finished line per case, "[k/N] case: what", in the order cases
// finish; on a terminal a live status line too, while only one case runs at a time.
// Nothing when disabled. Safe to call from the workers of parallel_for.
class ProgressLine {
public:
    ProgressLine(bool enabled, std::size_t total, bool one_at_a_time)
        : enabled_(enabled), tty_(enabled && ::isatty(STDERR_FILENO) == 1), live_(tty_ && one_at_a_time),
          total_(total) {}

    void status(const std::string& name, const std::string& what) {
        if (!live_) return;
        const std::lock_guard lock(mutex_);
        std::cerr << '\r' << pad(fmt::format("[{}/{}] {}: {}", done_ + 1, total_, name, what)) << std::flush;
    }
    void done(const std::string& name, const std::string& what) {
        if (!enabled_) return;
        const std::lock_guard lock(mutex_);
        const std::string line = fmt::format("[{}/{}] {}: {}", ++done_, total_, name, what);
        if (tty_) std::cerr << '\r' << pad(line) << '\n';
        else std::cerr << line << '\n';
        std::cerr << std::flush;
    }

private:
    // Overwrites whatever the previous status left on the line.
    std::string pad(std::string s) {
        const std::size_t width = s.size();
        if (s.size() < last_width_) s.append(last_width_ - s.size(), ' ');
        last_width_ = width;
        return s;
    }
    bool enabled_, tty_, live_;
    std::size_t total_, done_ = 0;
    std::size_t last_width_ = 0;
    std::mutex mutex_;
};

// `# microimpact reproduce`, the case file and the derived constants, as `microimpact sweep`
// and `run` write them.
void write_head(std::ostream& out, const CaseFile& file, const Material& mat) {
    out << "# microimpact reproduce\n# case: " << file.path.string() << '\n';
    write_material_comments(out, mat);
}

Curve compute_curve(const CaseFile& file, const fs::path& curves_dir, unsigned jobs, ProgressLine& progress) {
    const auto start = std::chrono::steady_clock::now();
    progress.status(file.name, "started");
    Curve curve{file, read_case_file(file.path.string()), {}, {}, {}, {}};
    curve.mat = derive_material(curve.c, file.path.string());
    check_velocity(curve.mat, curve.c.v_max, file.path.string(), "v_max");
    const std::vector<double> v0s = velocity_grid(curve.c.v_min, curve.c.v_max, curve.c.n_points);
    curve.grid = run_sweep(curve.mat, v0s, jobs, [&](std::size_t done, std::size_t total) {
        progress.status(file.name, fmt::format("{}/{} impacts", done, total));
    });
    write_file_atomically(curves_dir / (file.name + ".csv"), [&](std::ostream& out) {
        write_head(out, file, curve.mat);
        write_impact_csv(out, curve.grid);
    });
    progress.status(file.name, "threshold search");
    curve.thresholds = find_thresholds(curve.mat, curve.grid);
    write_file_atomically(curves_dir / (file.name + ".thresholds.csv"), [&](std::ostream& out) {
        write_head(out, file, curve.mat);
        write_thresholds_csv(out, curve.thresholds);
    });
    for (std::size_t i = 0; i < table_velocities.size(); ++i) {
        try {
            check_velocity(curve.mat, table_velocities[i], file.path.string(), "v0");
        } catch (const InputError&) {
            continue;  // a case of larger particles, say: no COR there rather than a wrong one
        }
        curve.at_table_velocities[i] = simulate_impact(curve.mat, table_velocities[i]);
    }
    progress.done(file.name, fmt::format("{} impacts, {:.1f} s", curve.grid.size(), seconds_since(start)));
    return curve;
}

// Passes every step on to the CSV writer and keeps it for the figures.
class RecordingTrace : public TraceSink {
public:
    RecordingTrace(TraceSink& next, std::vector<TraceRow>& rows) : next_(next), rows_(rows) {}
    void record(const TraceRow& row) override {
        rows_.push_back(row);
        next_.record(row);
    }
private:
    TraceSink& next_;
    std::vector<TraceRow>& rows_;
};

Trajectory compute_trajectory(const CaseFile& file, const fs::path& dir, ProgressLine& progress) {
    const auto start = std::chrono::steady_clock::now();
    progress.status(file.name, "started");
    Trajectory traj{file, read_case_file(file.path.string()), {}, {}, {}};
    if (!traj.c.v0)
        throw InputError(fmt::format("{}: v0: not set (a trajectory case needs its impact velocity)",
                                     file.path.string()));
    traj.mat = derive_material(traj.c, file.path.string());
    check_velocity(traj.mat, *traj.c.v0, file.path.string(), "v0");
    write_file_atomically(dir / (file.name + ".trace.csv"), [&](std::ostream& out) {
        traj.rows.clear();  // a retried fill starts over
        write_head(out, file, traj.mat);
        CsvTraceWriter writer(out);
        RecordingTrace recorder(writer, traj.rows);
        traj.report = simulate_impact(traj.mat, *traj.c.v0, &recorder);
    });
    write_file_atomically(dir / (file.name + ".csv"), [&](std::ostream& out) {
        write_head(out, file, traj.mat);
        write_impact_csv(out, {traj.report});
    });
    progress.done(file.name, fmt::format("1 impact ({}), {} steps, {:.1f} s", to_string(traj.report.outcome),
                              traj.report.steps, seconds_since(start)));
    return traj;
}

// ---- The thresholds table over all curves ------------------------------------------------

std::string real_or_empty(const std::optional<double>& x) { return x ? format_real(*x) : std::string(); }

// What v_Y means for a curve: a located velocity, 0 = at any velocity, or none.
std::string_view yield_kind(const Curve& k) {
    if (k.mat.elastic) return "elastic";
    if (!k.thresholds.yield_velocity) return "never-on-grid";
    return *k.thresholds.yield_velocity == 0.0 ? "any-velocity" : "located";
}

std::string velocity_label(double v) { return fmt::format("{:g}", v); }

void write_thresholds_table_csv(std::ostream& out, const std::vector<Curve>& curves) {
    std::size_t n_sticking = 1;
    for (const Curve& k : curves) n_sticking = std::max(n_sticking, k.thresholds.sticking.size());
    out << "# microimpact reproduce: thresholds of every COR curve (cases/cor_*.toml)\n"
           "# yield: located (v_Y found by bisection), any-velocity (v_Y = 0), never-on-grid or elastic (v_Y empty)\n"
           "# v_cN: the N-th critical sticking velocity, ascending (outcome below -> above); _at_v_Y = 1 when it\n"
           "# coincides with the yield velocity and is reported at v_Y. cor(V m/s): one impact at exactly V\n"
           "# (outcome out-of-range and no COR where V exceeds the physical range of the case).\n";
    out << "case,p_f[Pa],alpha_d[-],adhesion_law,yield,v_Y[m/s],n_sticking";
    for (std::size_t i = 1; i <= n_sticking; ++i)
        out << fmt::format(",v_c{0}[m/s],v_c{0}_from,v_c{0}_to,v_c{0}_at_v_Y", i);
    for (const double v : table_velocities)
        out << fmt::format(",cor({0}m/s)[-],outcome({0}m/s)", velocity_label(v));
    out << '\n';
    for (const Curve& k : curves) {
        out << fmt::format("{},{},{},{},{},{},{}", k.file.name, real_or_empty(k.c.yield_strength),
                           format_real(k.c.damping), to_string(k.c.adhesion_law), yield_kind(k),
                           real_or_empty(k.thresholds.yield_velocity), k.thresholds.sticking.size());
        for (std::size_t i = 0; i < n_sticking; ++i) {
            if (i < k.thresholds.sticking.size()) {
                const StickingVelocity& s = k.thresholds.sticking[i];
                out << fmt::format(",{},{},{},{}", format_real(s.v0), to_string(s.below), to_string(s.above),
                                   s.coincides_with_yield ? 1 : 0);
            } else {
                out << ",,,,";
            }
        }
        for (const std::optional<ImpactReport>& r : k.at_table_velocities)
            out << (r ? fmt::format(",{},{}", real_or_empty(r->cor), to_string(r->outcome)) : ",,out-of-range");
        out << '\n';
    }
}

std::string short_number(double x) { return fmt::format("{:.6g}", x); }

void write_thresholds_table_md(std::ostream& out, const std::vector<Curve>& curves) {
    out << "# Thresholds of the COR curves\n\n"
           "Written by `microimpact reproduce` from `cases/cor_*.toml` (full precision in `thresholds.csv`).\n\n"
           "- **v_c**: every critical sticking velocity, where the outcome changes between stick and rebound\n"
           "  (outcome below → above), located by bisection to 1e-6 relative. **= v_Y** marks one that\n"
           "  coincides with the yield velocity (the jump of the `tomas` pull-off law); it is reported at v_Y.\n"
           "- **v_Y**: the yield velocity, the smallest v0 that yields. 0 = yields at any velocity (adhesion\n"
           "  alone pushes the particle past h_Y); n/a = elastic (no p_f) or never yields on the grid.\n"
           "- **COR at 1, 10, 50 m/s**: one impact at exactly that velocity (0 = stick), not interpolated;\n"
           "  rounded to 4 decimals here.\n\n"
           "| case | p_f [MPa] | α_d | adhesion law | v_c [m/s] | v_Y [m/s] | COR at 1 m/s | COR at 10 m/s | COR at 50 m/s |\n"
           "|---|---|---|---|---|---|---|---|---|\n";
    for (const Curve& k : curves) {
        std::string v_c;
        for (const StickingVelocity& s : k.thresholds.sticking)
            v_c += fmt::format("{}{} ({} → {}{})", v_c.empty() ? "" : "; ", short_number(s.v0), to_string(s.below),
                               to_string(s.above), s.coincides_with_yield ? ", **= v_Y**" : "");
        if (v_c.empty()) v_c = "none";
        std::string v_Y = "n/a (never on the grid)";
        if (k.mat.elastic) v_Y = "n/a (elastic)";
        else if (k.thresholds.yield_velocity)
            v_Y = *k.thresholds.yield_velocity == 0.0 ? "0 (yields at any velocity)"
                                                      : short_number(*k.thresholds.yield_velocity);
        out << fmt::format("| {} | {} | {:g} | {} | {} | {} |", k.file.name,
                           k.c.yield_strength ? fmt::format("{:g}", *k.c.yield_strength / 1e6) : "elastic",
                           k.c.damping, to_string(k.c.adhesion_law), v_c, v_Y);
        for (const std::optional<ImpactReport>& r : k.at_table_velocities)
            out << ' '
                << (!r                                  ? "n/a (beyond the physical range)"
                    : r->outcome == Outcome::unfinished ? "unfinished"
                    : r->outcome == Outcome::stick      ? "0 (stick)"
                                                        : fmt::format("{:.4f}", *r->cor))
                << " |";
        out << '\n';
    }
}

// ---- Figures -------------------------------------------------------------------------

// The curve of a figure, checked against its case file: present, and carrying its legend.
template <typename Data>
const Data* find_case(const std::map<std::string, Data>& computed, const FigureSpec& fig, const FigureCurve& curve,
                      const fs::path& cases_dir) {
    const auto it = computed.find(curve.case_name);
    if (it == computed.end()) {
        std::cerr << fmt::format("microimpact: warning: {} not drawn: {} has no {}.toml\n", fig.name,
                                 cases_dir.string(), curve.case_name);
        return nullptr;
    }
    const std::string expected = parameter_legend(it->second.c);
    if (curve.legend != expected)
        throw std::runtime_error(fmt::format("{}: the legend \"{}\" of {} does not state its case (expected \"{}\"); "
                                             "fix the table in cpp/src/paper.cpp",
                                             fig.name, curve.legend, curve.case_name, expected));
    return &it->second;
}

// The data of every curve of a figure, or nothing when one of its cases is missing (skipped
// with a warning by find_case).
template <class Data, class Computed, class Make>
std::optional<std::vector<Data>> figure_data(const std::map<std::string, Computed>& computed, const FigureSpec& fig,
                                             const fs::path& cases_dir, const Make& make) {
    std::vector<Data> data;
    for (const FigureCurve& fc : fig.curves) {
        const Computed* c = find_case(computed, fig, fc, cases_dir);
        if (!c) return std::nullopt;
        data.push_back(make(fc, *c));
    }
    return data;
}

}  // namespace

void reproduce(const ReproduceOptions& options) {
    const fs::path cases_dir = options.cases_dir.empty() ? fs::path(MICROIMPACT_DEFAULT_CASES_DIR) : options.cases_dir;
    const fs::path out_dir = options.out_dir.empty() ? fs::path("results") : options.out_dir;
    const std::vector<CaseFile> cor_files = list_cases(cases_dir, "cor_");
    const std::vector<CaseFile> traj_files = list_cases(cases_dir, "traj_");
    if (cor_files.empty() && traj_files.empty())
        throw InputError(fmt::format("{}: no cor_*.toml or traj_*.toml case files", cases_dir.string()));

    // Before an expensive run, not after it.
    fs::path gnuplot;
    if (options.figures) {
        gnuplot = find_gnuplot();
        if (gnuplot.empty())
            throw std::runtime_error(
                "gnuplot not found in PATH: install gnuplot (Debian: gnuplot-nox) or pass --no-figures");
    }

    const fs::path curves_dir = out_dir / "curves", traj_dir = out_dir / "trajectories",
                   figures_dir = out_dir / "figures";
    for (const fs::path& d : {curves_dir, traj_dir, figures_dir}) make_directory(d);

    // The curves run side by side, one per core, each sweep and threshold search serial
    // inside: the threshold searches (bisections, one impact after the other) are then
    // parallel too. Results are identical to a serial run (tests/figures compare them).
    const bool one_at_a_time = resolve_jobs(options.jobs, cor_files.size()) == 1;
    ProgressLine progress(options.progress, cor_files.size() + traj_files.size(), one_at_a_time);
    std::vector<std::optional<Curve>> computed(cor_files.size());
    parallel_for(cor_files.size(), options.jobs, [&](std::size_t i) {
        computed[i] = compute_curve(cor_files[i], curves_dir, 1, progress);
    });
    std::map<std::string, Curve> curves;
    for (std::size_t i = 0; i < cor_files.size(); ++i) curves.emplace(cor_files[i].name, std::move(*computed[i]));
    std::map<std::string, Trajectory> trajectories;
    for (const CaseFile& f : traj_files) trajectories.emplace(f.name, compute_trajectory(f, traj_dir, progress));

    std::vector<Curve> ordered;
    for (const auto& entry : curves) ordered.push_back(entry.second);
    write_file_atomically(out_dir / "thresholds.csv",
                          [&](std::ostream& out) { write_thresholds_table_csv(out, ordered); });
    write_file_atomically(out_dir / "thresholds.md",
                          [&](std::ostream& out) { write_thresholds_table_md(out, ordered); });

    std::vector<std::string> drawn;  // figures whose scripts and numbers are written
    for (const FigureSpec& fig : paper_figures()) {
        std::vector<FigureFile> files;
        bool complete = true;
        if (fig.kind == FigureKind::cor) {
            const auto data = figure_data<CorCurveData>(curves, fig, cases_dir, [](const FigureCurve& fc, const Curve& k) {
                return CorCurveData{fc, k.grid, k.thresholds};
            });
            complete = data.has_value();
            if (complete) files = cor_figure_files(fig, *data);
        } else {
            const auto data = figure_data<TrajectoryData>(
                trajectories, fig, cases_dir,
                [](const FigureCurve& fc, const Trajectory& t) { return TrajectoryData{fc, t.mat, t.report, t.rows}; });
            complete = data.has_value();
            if (complete) files = trajectory_figure_files(fig, *data);
        }
        if (!complete) continue;
        for (const FigureFile& f : files)
            write_file_atomically(figures_dir / f.name, [&](std::ostream& out) { out << f.text; });
        drawn.push_back(fig.name);
    }
    if (!options.figures) return;

    // One gnuplot process per figure, side by side; each draws into a folder of its own.
    std::vector<std::vector<std::string>> warnings(drawn.size());
    parallel_for(drawn.size(), options.jobs, [&](std::size_t i) {
        warnings[i] = run_gnuplot(gnuplot, figures_dir, drawn[i]);
    });
    for (std::size_t i = 0; i < drawn.size(); ++i) {
        if (options.progress) std::cerr << fmt::format("figure {}: drawn by gnuplot\n", drawn[i]);
        for (const std::string& w : warnings[i]) std::cerr << fmt::format("microimpact: {}: gnuplot {}\n", drawn[i], w);
    }
    std::cerr << std::flush;
}

}  // namespace microimpact
