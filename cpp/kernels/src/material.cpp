#include "microimpact/kernels/material.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "microimpact/kernels/parameter_error.hpp"
#include "microimpact/kernels/restitution.hpp"

namespace microimpact {
namespace {

// The valid ranges of docs/model.md section 1.4 beyond "finite and > 0". The words are the
// Fortran's too (legacy_fortran/kernels/material.f90).
struct Bound {
    double value;
    const char* text;
};
constexpr Bound radius_min{1e-9, "must be >= 1e-9 m: below a nanometre the continuum contact model does not hold"};
constexpr double radius_max = 1.0e-3;  // Rule::micro_radius
constexpr Bound radius2_max{1.0, "must be <= 1 m: for a larger body give no radius2 (a plane)"};
constexpr Bound density_min{1.0, "must be >= 1 kg/m^3: lighter than any solid"};
constexpr Bound density_max{1e5, "must be <= 1e5 kg/m^3: denser than any solid"};
constexpr Bound young_min{1e3, "must be >= 1e3 Pa: softer than any solid"};
constexpr Bound young_max{1e13, "must be <= 1e13 Pa: stiffer than any solid (diamond: 1.2e12 Pa)"};
constexpr Bound a0_min{1e-11, "must be >= 1e-11 m: a0 is an atomic distance (about 0.2 to 0.4 nm)"};
constexpr Bound a0_max{1e-8, "must be <= 1e-8 m: a0 is an atomic distance (about 0.2 to 0.4 nm)"};
constexpr Bound hamaker_max{1e-17, "must be <= 1e-17 J: Hamaker constants of solids are 1e-21 to 1e-18 J"};
constexpr Bound yield_max{1e12, "must be <= 1e12 Pa: stronger than any solid"};
constexpr Bound damping_max{2.0, "must be <= 2: with stronger Tsuji damping the contact does not end "
                                 "(docs/model.md section 3.4)"};
constexpr Bound surface_energy_max{10.0, "must be <= 10 J/m^2: surface energies of solids are 0.01 to 5 J/m^2"};
constexpr Bound work_of_adhesion_max{20.0, "must be <= 20 J/m^2: twice the surface energy of a solid (0.01 to 5 J/m^2)"};
constexpr const char* restitution_min_text =
    "the COR of damping = 2: a smaller one needs a damping beyond its valid range (docs/model.md section 3.4)";
constexpr const char* implied_hamaker_text =
    "implies hamaker = 24 pi a0^2 gamma > 1e-17 J, beyond the Hamaker constants of solids (give hamaker)";
constexpr Bound tail_eps_min{1e-4, "must be >= 1e-4: a tail reaching beyond 99 a0 has no physical basis "
                                   "and costs n_gap steps per a0"};

bool finite_positive(double x) { return x > 0.0 && x <= std::numeric_limits<double>::max(); }
bool finite_non_negative(double x) { return x >= 0.0 && x <= std::numeric_limits<double>::max(); }

// NaN fails every comparison, so every rule below refuses it.
void require_positive(std::string_view key, double x) {
    if (!finite_positive(x)) throw ParameterError(std::string(key), Rule::positive, x);
}
void require_non_negative(std::string_view key, double x) {
    if (!finite_non_negative(x)) throw ParameterError(std::string(key), Rule::non_negative, x);
}
void require_poisson_ratio(std::string_view key, double x) {
    if (!(x > -1.0 && x < 0.5)) throw ParameterError(std::string(key), Rule::poisson_ratio, x);
}
void require_at_least(std::string_view key, double x, const Bound& b) {
    if (!(x >= b.value)) throw ParameterError(std::string(key), Rule::bound, b.text, x);
}
void require_at_most(std::string_view key, double x, const Bound& b) {
    if (!(x <= b.value)) throw ParameterError(std::string(key), Rule::bound, b.text, x);
}

// A mass must be that of a solid sphere of the given radius.
void require_solid_density(std::string_view key, double mass, double radius) {
    const double density = mass / sphere_volume(radius);
    if (!(density >= density_min.value && density <= density_max.value))
        throw ParameterError(std::string(key), Rule::implied_density, mass, radius, density);
}

// mass or density (not both) of a sphere of radius R (absent for a plane).
void validate_body_mass(std::string_view mass_key, const std::optional<double>& mass, std::string_view density_key,
                        const std::optional<double>& density, const std::optional<double>& radius) {
    if (mass) require_positive(mass_key, *mass);
    if (!density) {
        if (mass && radius) require_solid_density(mass_key, *mass, *radius);
        return;
    }
    require_positive(density_key, *density);
    if (mass) throw ParameterError(std::string(density_key), Rule::both_given, std::string(mass_key), *density);
    if (!radius) throw ParameterError(std::string(density_key), Rule::needs_key, "radius2", *density);
    require_at_least(density_key, *density, density_min);
    require_at_most(density_key, *density, density_max);
}

void validate_bodies(const MaterialParameters& p) {
    require_positive("radius", p.radius);
    require_at_least("radius", p.radius, radius_min);
    if (!(p.radius <= radius_max)) throw ParameterError("radius", Rule::micro_radius, p.radius);
    validate_body_mass("mass", p.mass, "density", p.density, p.radius);
    if (!p.mass && !p.density) require_solid_density("mass", default_mass, p.radius);
    if (p.radius2) {
        require_positive("radius2", *p.radius2);
        require_at_least("radius2", *p.radius2, radius_min);
        require_at_most("radius2", *p.radius2, radius2_max);
    }
    validate_body_mass("mass2", p.mass2, "density2", p.density2, p.radius2);
}

void validate_modulus(std::string_view key, double E) {
    require_positive(key, E);
    require_at_least(key, E, young_min);
    require_at_most(key, E, young_max);
}

// The literature's alternatives (docs/model.md section 1.5), after the keys they set.
void validate_literature_keys(const MaterialParameters& p) {
    if (p.effective_modulus) validate_modulus("effective_modulus", *p.effective_modulus);
    if (p.surface_energy) {
        require_non_negative("surface_energy", *p.surface_energy);
        require_at_most("surface_energy", *p.surface_energy, surface_energy_max);
    }
    if (p.work_of_adhesion) {
        if (p.surface_energy)
            throw ParameterError("work_of_adhesion", Rule::both_given, "surface_energy: w = 2 gamma", *p.work_of_adhesion);
        require_non_negative("work_of_adhesion", *p.work_of_adhesion);
        require_at_most("work_of_adhesion", *p.work_of_adhesion, work_of_adhesion_max);
    }
    const char* energy_key = p.surface_energy ? "surface_energy" : "work_of_adhesion";
    const bool energy = p.surface_energy || p.work_of_adhesion;
    if (p.pull_off != PullOff::none && !energy)
        throw ParameterError("pull_off", Rule::needs_key, "surface_energy or work_of_adhesion", 0.0);
    if (!energy) return;
    const double value = p.surface_energy ? *p.surface_energy : *p.work_of_adhesion;
    if (p.pull_off == PullOff::none)
        throw ParameterError(energy_key, Rule::needs_key, "pull_off (\"dmt\", \"jkr\" or \"tomas\")", value);
    if (!p.hamaker_given && !(hamaker_of_surface_energy(surface_energy_of(p), p.a0) <= hamaker_max.value))
        throw ParameterError(energy_key, Rule::bound, implied_hamaker_text, value);
}

// e in (0, 1], and not below the COR of the largest damping.
void validate_restitution(double e) {
    // The words of tail_eps's range: (0, 1].
    if (!(e > 0.0 && e <= 1.0)) throw ParameterError("restitution", Rule::tail_eps_range, e);
    const double e_min = hertz_tsuji_cor(damping_max.value);
    if (!(e >= e_min)) throw ParameterError("restitution", Rule::at_least, e, e_min, 0.0, restitution_min_text, 0);
}

// Tomas's law is undefined at this kappa_p: the error says what would define it, each change
// alone (docs/model.md section 1.4): yield_strength above p_vdW / kappa_max (if in its range),
// C_H below kappa_max p_f 6 pi a0^3, given as hamaker or as the surface energy that set it
// (C_H = 24 pi a0^2 gamma, w = 2 gamma), or the "plastic-core" law where kappa_p < 1.
[[noreturn]] void refuse_kappa(const MaterialParameters& p, const PairConstants& mat) {
    using std::numbers::pi;
    const bool tomas = mat.adhesion_law == AdhesionLaw::tomas;
    const double kappa_max = tomas ? 2.0 / 3.0 : 1.0;
    const double p_f_min = mat.p_vdW / kappa_max;
    double below = kappa_max * mat.p_f * (6.0 * pi * mat.a0 * mat.a0 * mat.a0);
    std::string key = "hamaker";
    if ((p.surface_energy || p.work_of_adhesion) && !p.hamaker_given) {
        below = below / (24.0 * pi * mat.a0 * mat.a0);
        key = p.surface_energy ? "surface_energy" : "work_of_adhesion";
        if (p.work_of_adhesion) below = 2.0 * below;
    }
    throw ParameterError("yield_strength", tomas ? Rule::kappa_tomas : Rule::kappa_plastic_core, mat.kappa_p,
                         p_f_min <= yield_max.value ? p_f_min : 0.0, below, key, tomas && mat.kappa_p < 1.0 ? 1 : 0);
}

}  // namespace

std::string_view to_string(PullOff rule) {
    switch (rule) {
        case PullOff::none: return "";
        case PullOff::dmt: return "dmt";
        case PullOff::jkr: return "jkr";
        case PullOff::tomas: break;
    }
    return "tomas";
}

std::string_view replacing_key(const MaterialParameters& p, std::string_view key) {
    if (p.effective_modulus &&
        (key == "young" || key == "poisson" || key == "substrate_young" || key == "substrate_poisson"))
        return "effective_modulus";
    if (key == "adhesion_force" && p.surface_energy) return "surface_energy";
    if (key == "adhesion_force" && p.work_of_adhesion) return "work_of_adhesion";
    if (key == "damping" && p.restitution) return "restitution";
    return "";
}

bool set_by_literature_key(const MaterialParameters& p, std::string_view key) {
    if (key == "hamaker") return !p.hamaker_given && (p.surface_energy || p.work_of_adhesion);
    return !replacing_key(p, key).empty();
}

void refuse_if_replaced(const MaterialParameters& p, std::string_view key) {
    const std::string_view by = replacing_key(p, key);
    if (by.empty()) return;
    const std::string why =
        by == "effective_modulus" ? ": E_star = 2 effective_modulus replaces young, poisson, substrate_young and substrate_poisson"
        : by == "restitution"     ? ": it sets damping to the alpha_d of that COR"
                                  : ": the pull_off rule sets adhesion_force from it";
    throw ParameterError(std::string(by), Rule::both_given, std::string(key) + why, 0.0);
}

// Operation order as in legacy_fortran/kernels/material.f90 (tomas_modulus and below).
double tomas_modulus(const MaterialParameters& p) {
    if (p.effective_modulus) return 2.0 * *p.effective_modulus;
    return 2.0 / ((1.0 - p.poisson * p.poisson) / p.young +
                  (1.0 - p.substrate_poisson * p.substrate_poisson) / p.substrate_young);
}

double surface_energy_of(const MaterialParameters& p) {
    return p.surface_energy ? *p.surface_energy : *p.work_of_adhesion / 2.0;
}

double hamaker_of_surface_energy(double gamma, double a0) { return 24.0 * std::numbers::pi * a0 * a0 * gamma; }

PullOffRule pull_off_rule(const MaterialParameters& p) {
    PullOffRule r;
    r.rule = p.pull_off;
    r.F_H0 = p.adhesion_force;
    if (p.pull_off == PullOff::none) return r;
    const double gamma = surface_energy_of(p);
    r.w = p.work_of_adhesion ? *p.work_of_adhesion : 2.0 * gamma;
    r.C_H = hamaker_of_surface_energy(gamma, p.a0);
    r.six_a0_sq = 6.0 * p.a0 * p.a0;
    return r;
}

// Operation order as pull_off_force in legacy_fortran/kernels/material.f90.
double pull_off_force(const PullOffRule& r, double R) {
    using std::numbers::pi;
    switch (r.rule) {
        case PullOff::dmt: return 2.0 * pi * R * r.w;
        case PullOff::jkr: return 1.5 * pi * R * r.w;
        case PullOff::tomas: return r.C_H * R / r.six_a0_sq;
        case PullOff::none: break;
    }
    return r.F_H0;
}

double pull_off_force(const MaterialParameters& p, double R) { return pull_off_force(pull_off_rule(p), R); }

std::string_view to_string(AdhesionLaw law) {
    switch (law) {
        case AdhesionLaw::tomas: return "tomas";
        case AdhesionLaw::plastic_core: break;
    }
    return "plastic-core";
}

double sphere_volume(double R) { return (4.0 / 3.0) * std::numbers::pi * (R * R * R); }

double particle_mass(const MaterialParameters& p) {
    if (p.mass) return *p.mass;
    if (p.density) return *p.density * sphere_volume(p.radius);
    return default_mass;
}

std::optional<double> second_body_mass(const MaterialParameters& p) {
    if (p.mass2) return *p.mass2;
    if (p.density2 && p.radius2) return *p.density2 * sphere_volume(*p.radius2);
    return std::nullopt;
}

// Same rules, same order as validate_material in legacy_fortran/kernels/material.f90.
void validate_material(const MaterialParameters& p) {
    validate_bodies(p);
    validate_modulus("young", p.young);
    require_poisson_ratio("poisson", p.poisson);
    validate_modulus("substrate_young", p.substrate_young);
    require_poisson_ratio("substrate_poisson", p.substrate_poisson);
    require_positive("a0", p.a0);
    require_at_least("a0", p.a0, a0_min);
    require_at_most("a0", p.a0, a0_max);
    require_non_negative("adhesion_force", p.adhesion_force);
    require_non_negative("hamaker", p.hamaker);
    require_at_most("hamaker", p.hamaker, hamaker_max);
    if (p.yield_strength) {
        require_positive("yield_strength", *p.yield_strength);
        require_at_most("yield_strength", *p.yield_strength, yield_max);
    }
    require_non_negative("damping", p.damping);
    require_at_most("damping", p.damping, damping_max);
    if (!(p.tail_eps > 0.0 && p.tail_eps <= 1.0)) throw ParameterError("tail_eps", Rule::tail_eps_range, p.tail_eps);
    require_at_least("tail_eps", p.tail_eps, tail_eps_min);
    validate_literature_keys(p);
    if (p.restitution) validate_restitution(*p.restitution);
}

namespace {

// The pair constants without the rule on kappa_p, which derive_material checks last.
PairConstants pair_constants(const MaterialParameters& p) {
    using std::numbers::pi;
    PairConstants c{};
    c.a0 = p.a0;
    c.pull_off = pull_off_rule(p);
    c.alpha_d = p.restitution ? damping_for_restitution(*p.restitution) : p.damping;
    c.tail_eps = p.tail_eps;
    c.elastic = !p.yield_strength.has_value();
    c.adhesion_law = p.adhesion_law;
    c.E_star = tomas_modulus(p);
    c.E_j = c.E_star / 2.0;
    c.k_H_per_sqrt_R = (2.0 / 3.0) * c.E_star;
    const bool energy = p.surface_energy || p.work_of_adhesion;
    const double hamaker = energy && !p.hamaker_given ? hamaker_of_surface_energy(surface_energy_of(p), p.a0) : p.hamaker;
    c.p_vdW = hamaker / (6.0 * pi * c.a0 * c.a0 * c.a0);
    c.gamma = hamaker / (24.0 * pi * c.a0 * c.a0);
    c.s_c = c.a0 * (1.0 / std::sqrt(c.tail_eps) - 1.0);
    if (c.elastic) return c;  // p_f, kappa_p, yield_x2 stay 0: never used
    c.p_f = *p.yield_strength;
    const double x = pi * c.p_f / c.E_star;
    c.yield_x2 = x * x;
    c.kappa_p = c.p_vdW / c.p_f;
    return c;
}

// The pull-off laws divide by kappa_A - kappa_p (kappa_A >= 2/3) or by 1 - kappa_p.
void check_kappa(const MaterialParameters& p, const PairConstants& c) {
    if (c.elastic) return;
    if (c.adhesion_law == AdhesionLaw::tomas && !(c.kappa_p < 2.0 / 3.0)) refuse_kappa(p, c);
    if (c.adhesion_law == AdhesionLaw::plastic_core && !(c.kappa_p < 1.0)) refuse_kappa(p, c);
}

}  // namespace

PairConstants derive_pair_constants(const MaterialParameters& p) {
    const PairConstants c = pair_constants(p);
    check_kappa(p, c);
    return c;
}

double effective_radius(double R1, double R2) { return (R1 * R2) / (R1 + R2); }
double effective_mass(double m1, double m2) { return (m1 * m2) / (m1 + m2); }

// Operation order as derive_material in legacy_fortran/kernels/material.f90.
Material contact_law_material(const PairConstants& c, double R, double m) {
    using std::numbers::pi;
    Material mat{};
    mat.R = R;
    mat.m = m;
    mat.a0 = c.a0;
    mat.F_H0 = pull_off_force(c.pull_off, R);
    mat.alpha_d = c.alpha_d;
    mat.tail_eps = c.tail_eps;
    mat.elastic = c.elastic;
    mat.adhesion_law = c.adhesion_law;
    mat.E_star = c.E_star;
    mat.E_j = c.E_j;
    mat.k_H = c.k_H_per_sqrt_R * std::sqrt(R);
    mat.p_vdW = c.p_vdW;
    mat.gamma = c.gamma;
    mat.s_c = c.s_c;
    mat.damp_coef = mat.alpha_d * std::sqrt(m * mat.k_H);
    if (mat.elastic) return mat;  // h_Y, F_Y, k_P, p_f, kappa_p stay 0: never used
    mat.p_f = c.p_f;
    mat.h_Y = R * c.yield_x2;
    mat.F_Y = mat.k_H * (mat.h_Y * std::sqrt(mat.h_Y));
    mat.k_P = pi * R * mat.p_f;  // not (pi p_f) R: the reference's order
    mat.kappa_p = c.kappa_p;
    return mat;
}

Material material_of_contact(const PairConstants& c, double R, double m) {
    Material mat = contact_law_material(c, R, m);
    mat.h_eq = std::pow(mat.F_H0 / mat.k_H, 2.0 / 3.0);
    mat.v_adh = mat.F_H0 > 0.0 ? std::sqrt(1.2 * mat.F_H0 * mat.h_eq / m) : 0.0;
    if (!(mat.h_eq <= 0.5 * R))
        throw ParameterError("adhesion_force", Rule::adhesion_overlap, mat.F_H0, 0.5 * R, mat.h_eq);
    return mat;
}

// A plane and a fixed body are branches, not the formulas with infinities, so that the
// paper's numbers keep their bits. The rule on kappa_p comes after the one on adhesion, as in
// the reference.
Material derive_material(const MaterialParameters& p) {
    const PairConstants c = pair_constants(p);
    const double m1 = particle_mass(p);
    const std::optional<double> m2 = second_body_mass(p);
    const double R = p.radius2 ? effective_radius(p.radius, *p.radius2) : p.radius;
    const Material mat = material_of_contact(c, R, m2 ? effective_mass(m1, *m2) : m1);
    check_kappa(p, c);
    return mat;
}

// Operation order as overlap_estimate in legacy_fortran/kernels/material.f90.
double overlap_estimate(const Material& mat, double v0) {
    double h = std::pow(5.0 * mat.m * v0 * v0 / (4.0 * mat.k_H), 0.4);
    if (!mat.elastic) h = std::max(h, v0 * std::sqrt(mat.m / mat.k_P));
    return h;
}

void check_velocity(const Material& mat, double v0, std::string_view key) {
    const double h = overlap_estimate(mat, v0);
    if (!(h <= 0.5 * mat.R)) throw ParameterError(std::string(key), Rule::overlap_too_large, v0, 0.5 * mat.R, h);
}

}  // namespace microimpact
