// Oblique impacts (docs/model.md section 13): the case keys of the incidence, the initial
// spin and the friction laws, and one impact of a sphere on a plane or a second sphere with
// the tangential, rolling and twisting kernels beside the unchanged normal law. C++ only: the
// Fortran reference is the paper's normal impact and refuses these keys.
#pragma once

#include <optional>
#include <string_view>

#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/kernels/friction_keys.hpp"

namespace microimpact {

struct Case;

// The keys; all absent: a head-on impact, exactly as without them. The friction keys are the
// kernels' (friction_keys.hpp), shared with pair_style microimpact.
struct ObliqueParameters : FrictionKeys {
    std::optional<double> impact_angle;         // [deg] from the normal, in [0, 90)
    std::optional<double> tangential_velocity;  // [m/s] of the centres, along t; not with impact_angle
    std::optional<double> spin;                 // [rad/s] of the particle about t x n (> 0: rolling forward)
    std::optional<double> normal_spin;          // [rad/s] of the particle about n
};

// Whether any of the keys is given: run simulates an oblique impact, other commands refuse it.
bool is_oblique(const ObliqueParameters& p);

// The first given key's name, or "" (for the messages of commands that simulate head-on only).
std::string_view first_oblique_key(const ObliqueParameters& p);

// For the commands that simulate head-on impacts only (sweep, thresholds, scatter, fit,
// reproduce, and those of the Python module): throws ParameterError naming the first oblique
// key given.
inline constexpr const char* head_on_only_text =
    "an oblique impact key: only `microimpact run` simulates oblique impacts (docs/model.md section 13)";
void refuse_oblique(const ObliqueParameters& p);

// The rules of docs/model.md section 13.3, in the order of the keys; throws ParameterError.
void validate_oblique(const ObliqueParameters& p);

// The normal and tangential speeds of an impact at v0: with impact_angle theta, v0 is the
// speed, v_n = v0 cos(theta), v_t = v0 sin(theta); otherwise v0 is v_n and v_t is
// tangential_velocity (0 if absent). theta = 0 gives v_n = v0 exactly.
struct IncidentVelocity {
    double v_n, v_t;
};
IncidentVelocity incident_velocity(const ObliqueParameters& p, double v0);

// The constants of the friction laws for the case's pair of materials.
FrictionLaw friction_law(const Case& c);

// What an oblique impact adds to the normal report (docs/model.md section 13.4): velocities
// of body 1 relative to body 2, t the incidence's tangential direction, spins of body 1 about
// t x n (rolling sense) and about n, of body 2 where it is a free sphere.
struct ObliqueReport {
    ImpactReport normal;           // the normal motion: outcome, COR, history, its energy budget
    double v_t_in = 0.0, v_t_out = 0.0;          // tangential velocity of the centres [m/s]
    double spin_in = 0.0, spin_out = 0.0;        // body 1 about t x n [rad/s]
    double normal_spin_in = 0.0, normal_spin_out = 0.0;  // body 1 about n [rad/s]
    std::optional<double> spin2_out;             // body 2 about t x n (a free sphere)
    std::optional<double> cor_t;                 // v_t_out / v_t_in (null without v_t_in)
    std::optional<double> rebound_angle;         // atan(v_t_out / v_n_out) [deg] (rebound only)
    double E_in_t = 0.0, E_out_t = 0.0;          // tangential and rotational kinetic energy [J]
    FrictionWork W;                              // per mechanism over the impact [J]
    double W_stored = 0.0;                       // left in the springs at the stop [J]
    double W_residual = 0.0;                     // E_in_t - E_out_t - sum(W) - W_stored: the scheme's error
};

// The impact at normal speed v0 with the case's oblique keys, by the reference scheme's step
// (docs/model.md section 13.2): the normal motion operation for operation as simulate_impact.
ObliqueReport simulate_oblique_impact(const Case& c, const Material& mat, double v0);

}  // namespace microimpact
