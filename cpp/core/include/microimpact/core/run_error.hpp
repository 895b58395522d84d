// The core's rules: how a case is run (the reference scheme's options, the velocity grid, the
// pre-run checks of an impact), which the kernels, and a DEM engine linking only them, never
// throw. A RunParameterError is a ParameterError worded here: a catcher of ParameterError gets
// its key and words (what(), reason()); `run_rule` is for the callers that ask which rule.
#pragma once

#include <cstdint>
#include <string>

#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {

enum class RunRule {
    integer_at_least,    // an integer >= count_limit
    steps_per_contact,   // n_hertz >= count_limit: the contact must be resolved
    count_bound,         // a documented bound of an integer key; `detail` says which and why
    greater_than_v_min,  // v_max > v_min (limit = v_min)
    ascending,           // a velocity of a list (value) not above the one before it (limit)
    time_step,           // the time step `estimate` at v0 = value underflows
    damping_stability,   // alpha_d sqrt(k_H/m) h^0.25 dt = estimate > limit at v0 = value
    step_budget,         // max_steps (count) below count_limit, the steps the contact takes at v0 = value
};

class RunParameterError : public ParameterError {
public:
    // A real-valued rule; `limit` and `estimate` as the rule says.
    RunParameterError(std::string key, RunRule rule, double value, double limit = 0.0, double estimate = 0.0);
    // An integer rule.
    RunParameterError(std::string key, RunRule rule, std::int64_t count, std::int64_t count_limit);
    // An integer rule about an impact at the velocity `value` (step_budget).
    RunParameterError(std::string key, RunRule rule, double value, std::int64_t count, std::int64_t count_limit);
    // A rule worded by `detail` (count_bound).
    RunParameterError(std::string key, RunRule rule, std::string detail, std::int64_t count);

    RunRule run_rule;
    std::int64_t count_limit = 0;
};

}  // namespace microimpact
