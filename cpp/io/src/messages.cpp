#include "microimpact/io/messages.hpp"

namespace microimpact {

std::string with_source(std::string_view source, std::string_view text) {
    return source.empty() ? std::string(text) : std::string(source) + ": " + std::string(text);
}

std::string message(const ParameterError& e, std::string_view source) {
    return with_source(source, e.what());
}

InputError input_error(const ParameterError& e, std::string_view source) { return InputError(message(e, source)); }

// The same words as failure_text in legacy_fortran/io/messages.f90.
std::string failure_text(const ImpactReport& rep) {
    std::string d = "numerical failure of the impact at v0 = " + shortest(rep.v0) + " m/s: ";
    switch (rep.failure) {
        case Failure::non_finite:
            return d + "a value became NaN or infinite at step " + std::to_string(rep.failure_step) +
                   "; likely cause: inputs at the edge of double precision";
        case Failure::energy_gain:
            return d + "E_out = " + shortest(rep.failure_value) + " J exceeds E_in = " +
                   shortest(rep.E_in) +
                   " J by more than 1e-4 E_in (the scheme created energy); likely cause: a time step too "
                   "coarse for the contact (raise n_hertz or n_gap)";
        case Failure::negative_damping_work:
            return d + "W_damping = " + shortest(rep.failure_value) +
                   " J < 0 (the damping added energy); likely cause: a damping factor too large for the time "
                   "step (raise n_hertz)";
        case Failure::none: break;
    }
    return d + "unknown";
}

std::string unfinished_text(const ImpactReport& rep, std::int64_t max_steps) {
    return "the impact at v0 = " + shortest(rep.v0) + " m/s is unfinished after max_steps = " +
           std::to_string(max_steps) + " steps: no COR (raise max_steps)";
}

namespace {

// A summary of a sweep's warnings of one kind: how many impacts, the worst of them.
std::string summary_text(const ImpactWarning& w) {
    const std::string n = std::to_string(w.count) + (w.count == 1 ? " impact " : " impacts ");
    if (w.kind == WarningKind::large_overlap)
        return n + (w.count == 1 ? "overlaps" : "overlap") + " more than 0.05 R = " + shortest(w.limit) +
               " m (the largest about " + shortest(w.value) + " m, at " + shortest(w.v0) +
               " m/s): Hertz theory holds only for h << R";
    return n + (w.count == 1 ? "takes" : "take") + " more than 1e7 steps (the most about " + shortest(w.value) +
           ", at " + shortest(w.v0) + " m/s): the sweep will be slow";
}

}  // namespace

std::string warning_text(const ImpactWarning& w) {
    if (w.count > 0) return summary_text(w);
    if (w.kind == WarningKind::large_overlap)
        return "the largest overlap of an impact at " + shortest(w.v0) + " m/s is about " + shortest(w.value) +
               " m > 0.05 R = " + shortest(w.limit) + " m: Hertz theory holds only for h << R";
    return "an impact at " + shortest(w.v0) + " m/s takes about " + shortest(w.value) +
           " steps (more than 1e7): it will be slow";
}

std::string stick_warning_text(const YieldedSticks& count, const MaterialParameters& p) {
    // The keys that decide it: the yield, the adhesion as given, the damping if any.
    const std::string adhesion = p.surface_energy     ? "surface_energy"
                                 : p.work_of_adhesion ? "work_of_adhesion"
                                                      : "adhesion_force";
    const std::string damping = p.restitution ? "restitution" : p.damping > 0.0 ? "damping" : "";
    const std::string keys =
        damping.empty() ? "yield_strength and " + adhesion : "yield_strength, " + adhesion + " and " + damping;
    return "sticks at " + std::to_string(count.stuck) + " of the " + std::to_string(count.yielded) +
           " grid velocities at which it yields (" + shortest(count.v_first) + " to " +
           shortest(count.v_last) + " m/s): are " + keys +
           " what you meant? (docs/model.md section 6.3)";
}

std::optional<std::string> default_mass_note(const MaterialParameters& p) {
    if (p.mass || p.density || p.radius == MaterialParameters{}.radius) return std::nullopt;
    return "mass: not given, so the default " + shortest(default_mass) + " kg is used: a density of " +
           shortest(default_mass / sphere_volume(p.radius)) + " kg/m^3 for radius = " + shortest(p.radius) +
           " m (give mass or density)";
}

}  // namespace microimpact
