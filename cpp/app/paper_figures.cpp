#include "paper_figures.hpp"

#include <iostream>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "figure_scripts.hpp"
#include "microimpact/io/atomic_file.hpp"

namespace microimpact {

std::string_view extension(ImageFormat f) { return f == ImageFormat::png ? "png" : "svg"; }

std::string parameter_legend(const Case& c) {
    const MaterialParameters& p = c.material;
    std::string s = p.yield_strength ? fmt::format("p_f = {:g} MPa", *p.yield_strength / 1e6) : "elastic";
    s += fmt::format(", α_d = {:g}", p.damping);
    if (p.adhesion_law == AdhesionLaw::plastic_core) s += ", plastic-core";
    return s;
}

// The one table of the paper's figures. A curve names its case file; its legend
// must be parameter_legend() of that case (reproduce checks it).
std::vector<FigureSpec> paper_figures() {
    using enum FigureKind;
    const auto dashed = LineStyle::dashed;
    return {
        {"fig1", force_overlap,
         "Fig. 1: force against overlap for one impact at v_0 = 1 m/s: "
         "O-Y-U-A without damping, O-Y'-U'-A' with it",
         {{"traj_pf500_d000_v1", "p_f = 500 MPa, α_d = 0"},
          {"traj_pf500_d035_v1", "p_f = 500 MPa, α_d = 0.35"}}},
        {"fig2", motion,
         "Fig. 2: the motion of one impact in time",
         {{"traj_pf500_d000_v1", "p_f = 500 MPa, α_d = 0"},
          {"traj_elastic_d015_v003", "elastic, α_d = 0.15"}}},
        {"fig3a", cor,
         "Fig. 3a: COR against v_0, purely elastic, three damping factors",
         {{"cor_elastic_d000", "elastic, α_d = 0"},
          {"cor_elastic_d015", "elastic, α_d = 0.15"},
          {"cor_elastic_d035", "elastic, α_d = 0.35"}}},
        {"fig3b", cor,
         "Fig. 3b: COR against v_0, elastic-plastic (p_f = 500 MPa), three damping factors",
         {{"cor_pf500_d000", "p_f = 500 MPa, α_d = 0"},
          {"cor_pf500_d015", "p_f = 500 MPa, α_d = 0.15"},
          {"cor_pf500_d035", "p_f = 500 MPa, α_d = 0.35"}}},
        {"fig4", cor,
         "Fig. 4: COR against v_0 for three micro-yield strengths, no damping",
         {{"cor_pf500_d000", "p_f = 500 MPa, α_d = 0"},
          {"cor_pf300_d000", "p_f = 300 MPa, α_d = 0"},
          {"cor_pf150_d000", "p_f = 150 MPa, α_d = 0"}}},
        {"fig5", cor,
         "Fig. 5: COR against v_0 beside the velocity window of the experiments of "
         "Poppe et al. (2000)",
         {{"cor_pf500_d000", "p_f = 500 MPa, α_d = 0"},
          {"cor_pf300_d000", "p_f = 300 MPa, α_d = 0"},
          {"cor_elastic_d000", "elastic, α_d = 0", dashed}},
         true},
        {"fig4-law", cor,
         "Fig. 4 with the plastic-core adhesion law: COR against v_0, no damping",
         {{"cor_pf500_d000_plastic_core", "p_f = 500 MPa, α_d = 0, plastic-core"},
          {"cor_pf300_d000_plastic_core", "p_f = 300 MPa, α_d = 0, plastic-core"},
          {"cor_pf150_d000_plastic_core", "p_f = 150 MPa, α_d = 0, plastic-core"}}},
    };
}

namespace {

namespace fs = std::filesystem;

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
    const std::string expected = parameter_legend(it->second.lc.c);
    if (curve.legend != expected)
        throw std::runtime_error(fmt::format("{}: the legend \"{}\" of {} does not state its case (expected \"{}\"); "
                                             "fix the table in cpp/app/paper_figures.cpp",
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

// The tables and the script of one figure; nothing when one of its cases is missing.
std::optional<std::vector<FigureFile>> figure_files(const FigureSpec& fig, const std::map<std::string, Curve>& curves,
                                                    const std::map<std::string, Trajectory>& trajectories,
                                                    const fs::path& cases_dir) {
    if (fig.kind == FigureKind::cor) {
        const auto data = figure_data<CorCurveData>(curves, fig, cases_dir, [](const FigureCurve& fc, const Curve& k) {
            return CorCurveData{fc, cor_points(k.grid), k.thresholds};
        });
        if (!data) return std::nullopt;
        return cor_figure_files(fig, *data);
    }
    const auto data = figure_data<TrajectoryData>(trajectories, fig, cases_dir, [](const FigureCurve& fc, const Trajectory& t) {
        return TrajectoryData{fc, t.lc.mat, t.report, t.rows};
    });
    if (!data) return std::nullopt;
    return trajectory_figure_files(fig, *data);
}

}  // namespace

std::vector<std::string> write_paper_figures(const std::map<std::string, Curve>& curves,
                                             const std::map<std::string, Trajectory>& trajectories,
                                             const fs::path& cases_dir, const fs::path& figures_dir) {
    std::vector<std::string> written;
    for (const FigureSpec& fig : paper_figures()) {
        const auto files = figure_files(fig, curves, trajectories, cases_dir);
        if (!files) continue;
        for (const FigureFile& f : *files)
            write_file_atomically(figures_dir / f.name, [&](std::ostream& out) { out << f.text; });
        written.push_back(fig.name);
    }
    return written;
}

}  // namespace microimpact
