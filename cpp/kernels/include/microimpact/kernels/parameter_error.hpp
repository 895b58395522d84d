// Invalid parameters as structured errors: which key, which rule, which value. Each layer
// throws its own rules and words them itself: the kernels' rules are here (the material and
// friction keys, the velocity guard: what a DEM engine linking only the kernels can break),
// the core's (the scheme's options, the velocity grid, the pre-run checks) are RunRule in
// microimpact/core/run_error.hpp. A catcher needs only this class: `what()` is "KEY: reason",
// the one-line message of docs/model.md section 1.4 without the file, which the I/O layer adds,
// with numbers in the shortest form that reads back (got -1e-06).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace microimpact {

// The rules the kernels throw (tests/structure/check_rules.py: each thrown in cpp/kernels/src).
enum class Rule {
    positive,            // finite and > 0
    non_negative,        // finite and >= 0
    poisson_ratio,       // in (-1, 0.5)
    micro_radius,        // <= 1e-3 m: the model is for micro-particles
    tail_eps_range,      // in (0, 1]
    kappa_tomas,         // kappa_p = p_vdW/p_f < 2/3 (value = kappa_p); what would make it hold:
                         // yield_strength > limit (0: none in its range), the key `detail` (hamaker
                         // or the surface energy that set it) < estimate, "plastic-core" if count = 1
    kappa_plastic_core,  // kappa_p < 1; the same remedies (never count = 1)
    overlap_too_large,   // an impact at v0 = value would overlap by `estimate` > R/2 = limit
    bound,               // a documented bound of the key's valid range; `detail` says which and why
    implied_density,     // mass (value) implies the density `estimate` for the radius `limit`
    both_given,          // two keys that exclude each other (`detail` names the other)
    needs_key,           // the key needs another (`detail` names it)
    adhesion_overlap,    // adhesion alone presses in by `estimate` > R/2 = limit (value = F_H0)
    at_least,            // below a computed bound `limit` (written shortest); `detail` says what it is
};

// Thrown by reference, caught by reference: a subclass of a layer above (RunParameterError)
// copied into a ParameterError keeps its key and words but loses its rule, so a copy that must
// keep everything is a std::exception_ptr (core's sample_problem).
class ParameterError : public std::invalid_argument {
public:
    // A real-valued rule; `limit` and `estimate` as the rule says.
    ParameterError(std::string key, Rule rule, double value, double limit = 0.0, double estimate = 0.0);
    // A rule worded by `detail` (bound, both_given, needs_key).
    ParameterError(std::string key, Rule rule, std::string detail, double value);
    // Every field (the kappa rules).
    ParameterError(std::string key, Rule rule, double value, double limit, double estimate, std::string detail,
                   std::int64_t count);

    // "KEY: " and the reason.
    const char* what() const noexcept override { return what_.c_str(); }
    // The rule broken and the value, e.g. "must be a finite number > 0 (got -1e-06)": the text
    // after "KEY: ", in the words of the layer that threw it.
    const std::string& reason() const noexcept { return reason_; }

    std::string key;             // the key (or command-line flag) that holds the bad value
    std::optional<Rule> rule;    // the kernels' rule; none for a rule of a layer above
    double value = 0.0, limit = 0.0, estimate = 0.0;
    std::int64_t count = 0;
    std::string detail;

protected:
    // For a layer above: its constructor sets the fields of its rule, then words it.
    explicit ParameterError(std::string key);
    void word(std::string reason);

private:
    std::string reason_, what_;
};

// The shortest text that reads back as the same double (std::to_chars; inf, -inf, nan as a
// case file writes them): every number in a message of the C++ program (got -1, 20 m/s).
std::string shortest(double x);

// " (got SHOWN)": how every layer's words end with the value they refused.
std::string got(const std::string& shown);

}  // namespace microimpact
