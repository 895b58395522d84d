// The material keys of a case and the constants derived from them (docs/model.md section 1),
// computed once and immutable. Kernel layer: the C++ standard library only.
#pragma once

#include <optional>
#include <string_view>

namespace microimpact {

enum class AdhesionLaw { tomas, plastic_core };  // docs/model.md section 3.1

std::string_view to_string(AdhesionLaw law);

// The material keys of a case file, SI units, with their defaults (docs/model.md section 1.1).
struct MaterialParameters {
    double radius = 0.6e-6;             // R [m]
    double mass = 1.8e-15;              // m [kg]
    double young = 75e9;                // E1 [Pa]
    double poisson = 0.17;              // nu1
    double substrate_young = 75e9;      // E2 [Pa]; a case file without it takes `young`
    double substrate_poisson = 0.17;    // nu2; a case file without it takes `poisson`
    double a0 = 0.336e-9;               // separation at zero force [m]
    double adhesion_force = 5.0e-9;     // F_H0 [N]
    double hamaker = 3.216e-20;         // C_H [J]
    std::optional<double> yield_strength;  // p_f [Pa]; absent = purely elastic
    double damping = 0.0;               // alpha_d
    AdhesionLaw adhesion_law = AdhesionLaw::tomas;
    double tail_eps = 0.01;             // fraction of the pull-off force left at the tail cut-off
};

// The rules of docs/model.md section 1.4 for the material keys, in their order. Throws
// ParameterError for the first one broken.
void validate_material(const MaterialParameters& p);

struct Material {
    double R, m, a0, F_H0, p_f, alpha_d, tail_eps;
    bool elastic;                 // no yield strength: never yields
    AdhesionLaw adhesion_law;
    double E_star;                // Tomas's effective modulus (twice Johnson's)
    double E_j;                   // Johnson's modulus E_star / 2 (Hertz contact time)
    double k_H;                   // Hertz coefficient, F = k_H h^1.5
    double h_Y, F_Y;              // yield point; +inf for an elastic case
    double k_P;                   // plastic stiffness pi R p_f (0 for an elastic case)
    double p_vdW, kappa_p, gamma;
    double s_c;                   // detachment-tail cut-off gap
    double damp_coef;             // alpha_d sqrt(m k_H)
};

// The derived constants of docs/model.md section 1.2 for validated parameters. Throws
// ParameterError (key yield_strength) when the adhesion law is undefined for kappa_p.
Material derive_material(const MaterialParameters& p);

// Largest overlap of an impact at v0, estimated without adhesion and damping: Hertz, and for
// a yielding case also the plastic branch (m v0^2 / 2 = k_P h^2 / 2).
double overlap_estimate(const Material& mat, double v0);

// The physical-range guard on velocities (docs/model.md section 1.4): throws ParameterError
// naming `key` (the key or flag that set v0) when the estimated largest overlap of an impact
// at v0 exceeds R/2.
void check_velocity(const Material& mat, double v0, std::string_view key);

}  // namespace microimpact
