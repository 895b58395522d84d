#include "microimpact/paper.hpp"

#include <fmt/format.h>

namespace microimpact {

std::string parameter_legend(const Case& c) {
    std::string s = c.yield_strength ? fmt::format("p_f = {:g} MPa", *c.yield_strength / 1e6) : "elastic";
    s += fmt::format(", α_d = {:g}", c.damping);
    if (c.adhesion_law == AdhesionLaw::plastic_core) s += ", plastic-core";
    return s;
}

// The one table of the paper's figures (CURVES.md). A curve names its case file; its legend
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

}  // namespace microimpact
