#include "microimpact/core/case_keys.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace microimpact {
namespace {

// Per key: its meaning, its valid range as validate_case and derive_material enforce it (the
// clauses after ";" depend on other keys; unit.key_ranges tests each bound), and its slot: a
// captureless lambda that returns the member the key names.
const std::array<CaseKey, 42> keys{{
    {"radius", "m", "particle radius",
     "[1e-9, 1e-3]",
     +[](Case& c) -> double& { return c.material.radius; }},
    {"mass", "kg", "particle mass (absent: from density, else the default particle's)",
     "> 0; with radius R1, an implied density m1 / ((4/3) pi R1^3) in [1, 1e5] kg/m^3",
     +[](Case& c) -> std::optional<double>& { return c.material.mass; }},
    {"density", "kg/m^3", "particle density: m1 = rho1 (4/3) pi R1^3",
     "[1, 1e5]; not with mass",
     +[](Case& c) -> std::optional<double>& { return c.material.density; }},
    {"radius2", "m", "radius of the second body (absent: a plane)",
     "[1e-9, 1]",
     +[](Case& c) -> std::optional<double>& { return c.material.radius2; }},
    {"mass2", "kg", "mass of the second body (absent: a fixed body)",
     "> 0; with radius2 R2, an implied density m2 / ((4/3) pi R2^3) in [1, 1e5] kg/m^3",
     +[](Case& c) -> std::optional<double>& { return c.material.mass2; }},
    {"density2", "kg/m^3", "density of the second body: m2 = rho2 (4/3) pi R2^3",
     "[1, 1e5]; needs radius2; not with mass2",
     +[](Case& c) -> std::optional<double>& { return c.material.density2; }},
    {"young", "Pa", "particle Young's modulus",
     "[1e3, 1e13]",
     +[](Case& c) -> double& { return c.material.young; }},
    {"poisson", "-", "particle Poisson ratio",
     "(-1, 0.5)",
     +[](Case& c) -> double& { return c.material.poisson; }},
    {"substrate_young", "Pa", "Young's modulus of the second body (absent: the particle's)",
     "[1e3, 1e13]",
     +[](Case& c) -> double& { return c.material.substrate_young; }},
    {"substrate_poisson", "-", "Poisson ratio of the second body (absent: the particle's)",
     "(-1, 0.5)",
     +[](Case& c) -> double& { return c.material.substrate_poisson; }},
    {"a0", "m", "separation at zero force",
     "[1e-11, 1e-8]",
     +[](Case& c) -> double& { return c.material.a0; }},
    {"adhesion_force", "N", "adhesion force of the unflattened contact (0: no adhesion)",
     ">= 0; adhesion alone must not press the contact in beyond R/2",
     +[](Case& c) -> double& { return c.material.adhesion_force; }},
    {"hamaker", "J", "Hamaker constant",
     "[0, 1e-17]",
     +[](Case& c) -> double& { return c.material.hamaker; }},
    {"yield_strength", "Pa", "micro-yield strength (absent: purely elastic, never yields)",
     "(0, 1e12]; kappa_p below the limit of the law (section 1.4)",
     +[](Case& c) -> std::optional<double>& { return c.material.yield_strength; }},
    {"damping", "-", "Tsuji damping factor alpha_d",
     "[0, 2]",
     +[](Case& c) -> double& { return c.material.damping; }},
    {"adhesion_law", "", "pull-off after yield",
     "one of \"tomas\", \"plastic-core\"",
     +[](Case& c) -> AdhesionLaw& { return c.material.adhesion_law; }},
    {"tail_eps", "-", "detachment-tail cut-off: the fraction of the pull-off force left (1: no tail)",
     "[1e-4, 1]",
     +[](Case& c) -> double& { return c.material.tail_eps; }},
    {"effective_modulus", "Pa", "Johnson's effective modulus E*: sets E_star = 2 E*",
     "[1e3, 1e13]; not with young, poisson, substrate_young, substrate_poisson",
     +[](Case& c) -> std::optional<double>& { return c.material.effective_modulus; }},
    {"surface_energy", "J/m^2", "surface energy gamma: with pull_off sets adhesion_force (and hamaker where absent)",
     "[0, 10]; needs pull_off; not with adhesion_force or work_of_adhesion",
     +[](Case& c) -> std::optional<double>& { return c.material.surface_energy; }},
    {"work_of_adhesion", "J/m^2", "work of adhesion w (2 gamma for like surfaces): as surface_energy",
     "[0, 20]; needs pull_off; not with adhesion_force or surface_energy",
     +[](Case& c) -> std::optional<double>& { return c.material.work_of_adhesion; }},
    {"pull_off", "", "which pull-off force the surface energy gives",
     "one of \"dmt\", \"jkr\", \"tomas\"; needs surface_energy or work_of_adhesion",
     +[](Case& c) -> PullOff& { return c.material.pull_off; }},
    {"restitution", "-", "COR of the adhesion-free, non-yielding contact: sets damping to its alpha_d",
     "[0.001867442731708021, 1]; the lower bound is the COR of damping = 2; not with damping",
     +[](Case& c) -> std::optional<double>& { return c.material.restitution; }},
    {"n_hertz", "-", "steps per Hertz contact time, at least",
     "integer in [50, 1e8]",
     +[](Case& c) -> std::int64_t& { return c.reference.n_hertz; }},
    {"n_gap", "-", "steps per a0 of travel at v_ref, at least",
     "integer in [1, 1e8]",
     +[](Case& c) -> std::int64_t& { return c.reference.n_gap; }},
    {"max_steps", "-", "step budget of one impact",
     "integer in [1, 1e12]; at least half a contact time of steps (section 5.2)",
     +[](Case& c) -> std::int64_t& { return c.reference.max_steps; }},
    {"v_min", "m/s", "first velocity of a sweep",
     "finite, >= 1e-100; < v_max",
     +[](Case& c) -> double& { return c.grid.v_min; }},
    {"v_max", "m/s", "last velocity of a sweep",
     "finite, > 1e-100; > v_min; overlap guard (section 1.4)",
     +[](Case& c) -> double& { return c.grid.v_max; }},
    {"n_points", "-", "velocities of a sweep, both ends included",
     "integer in [2, 1e6]",
     +[](Case& c) -> std::int64_t& { return c.grid.n_points; }},
    {"grid", "", "how the n_points velocities are spaced",
     "one of \"log\", \"linear\"",
     +[](Case& c) -> GridSpacing& { return c.grid.spacing; }},
    {"velocities", "m/s", "an explicit grid: the velocities of a sweep, as given",
     "2 to 1e6 velocities, each finite, >= 1e-100, strictly ascending; overlap guard at the last (section 1.4); "
     "not with v_min, v_max, n_points or grid",
     +[](Case& c) -> std::vector<double>& { return c.grid.velocities; }},
    {"v0", "m/s", "impact velocity of a trajectory case (ignored by sweeps)",
     "finite, >= 1e-100; overlap guard (section 1.4)",
     +[](Case& c) -> std::optional<double>& { return c.v0; }},
    // Oblique impacts (docs/model.md section 13), C++ only.
    {"impact_angle", "deg", "angle of incidence from the normal; v0 is then the speed",
     "[0, 90); not with tangential_velocity",
     +[](Case& c) -> std::optional<double>& { return c.oblique.impact_angle; }},
    {"tangential_velocity", "m/s", "tangential velocity of the centres; v0 is the normal speed",
     "finite, >= 0",
     +[](Case& c) -> std::optional<double>& { return c.oblique.tangential_velocity; }},
    {"spin", "rad/s", "the particle's spin about t x n (positive: rolling forward)",
     "finite",
     +[](Case& c) -> std::optional<double>& { return c.oblique.spin; }},
    {"normal_spin", "rad/s", "the particle's spin about n",
     "finite",
     +[](Case& c) -> std::optional<double>& { return c.oblique.normal_spin; }},
    {"friction", "-", "Coulomb friction coefficient (absent: no tangential force)",
     "[0, 10]; not with effective_modulus",
     +[](Case& c) -> std::optional<double>& { return c.oblique.friction; }},
    {"tangential_damping", "-", "tangential damping factor alpha_t",
     "[0, 2]; needs friction",
     +[](Case& c) -> std::optional<double>& { return c.oblique.tangential_damping; }},
    {"friction_adhesion", "-", "1: the friction limit counts the pull-off; 0: it does not",
     "0 or 1; needs friction",
     +[](Case& c) -> std::optional<double>& { return c.oblique.friction_adhesion; }},
    {"rolling_friction", "-", "rolling friction coefficient (absent: no rolling resistance)",
     "[0, 10]; needs rolling_stiffness",
     +[](Case& c) -> std::optional<double>& { return c.oblique.rolling_friction; }},
    {"rolling_stiffness", "N/m", "rolling spring stiffness",
     "finite, >= 1e-300; needs rolling_friction",
     +[](Case& c) -> std::optional<double>& { return c.oblique.rolling_stiffness; }},
    {"rolling_damping", "N s/m", "rolling dashpot coefficient",
     "finite, >= 0; needs rolling_friction",
     +[](Case& c) -> std::optional<double>& { return c.oblique.rolling_damping; }},
    {"twisting_marshall", "-", "1: twisting resistance from the tangential constants",
     "0 or 1; needs friction",
     +[](Case& c) -> std::optional<double>& { return c.oblique.twisting_marshall; }},
}};

}  // namespace

std::span<const CaseKey> case_keys() { return keys; }

const CaseKey* find_case_key(std::string_view name) {
    for (const CaseKey& k : keys)
        if (k.name == name) return &k;
    return nullptr;
}

std::optional<double> numeric_value(const Case& c, const CaseKey& key) {
    Case& slots = const_cast<Case&>(c);  // the slots only read here
    return std::visit(
        [&](auto get) -> std::optional<double> {
            using T = std::remove_cvref_t<decltype(get(slots))>;
            if constexpr (std::is_same_v<T, double>) return get(slots);
            else if constexpr (std::is_same_v<T, std::optional<double>>) return get(slots);
            else if constexpr (std::is_same_v<T, std::int64_t>) return static_cast<double>(get(slots));
            else return std::nullopt;
        },
        key.slot);
}

bool is_oblique_key(const CaseKey& key) {
    // The oblique keys close the table.
    for (std::size_t i = 31; i < keys.size(); ++i)
        if (keys[i].name == key.name) return true;
    return false;
}

bool listed_in_outputs(const Case& c, const CaseKey& key) { return !is_oblique_key(key) || is_oblique(c.oblique); }

bool is_real_key(const CaseKey& key) {
    return std::holds_alternative<RealSlot>(key.slot) || std::holds_alternative<OptionalRealSlot>(key.slot);
}

void set_real_value(Case& c, const CaseKey& key, double x) {
    if (const auto* real = std::get_if<RealSlot>(&key.slot))
        (*real)(c) = x;
    else if (const auto* optional = std::get_if<OptionalRealSlot>(&key.slot))
        (*optional)(c) = x;
    else
        throw std::invalid_argument(std::string(key.name) + ": not a real-valued key");
}

}  // namespace microimpact
