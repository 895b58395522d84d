#include "microimpact/core/run_error.hpp"

#include <utility>

namespace microimpact {
namespace {

// The one place the core's rules are put into words (docs/model.md section 1.4); the
// Fortran's messages module writes the same words.
std::string describe(const RunParameterError& e) {
    const std::string v = shortest(e.value);
    const std::string n = std::to_string(e.count), n_limit = std::to_string(e.count_limit);
    switch (e.run_rule) {
        case RunRule::integer_at_least: return "must be an integer >= " + n_limit + got(n);
        case RunRule::steps_per_contact:
            return "must be an integer >= " + n_limit + got(n) +
                   ": fewer steps per Hertz contact time cannot resolve the contact";
        case RunRule::count_bound: return e.detail + got(n);
        case RunRule::greater_than_v_min: return "must be greater than v_min" + got(v + " <= " + shortest(e.limit));
        case RunRule::ascending:
            return "must be greater than the velocity before it" + got(v + " <= " + shortest(e.limit));
        case RunRule::time_step:
            return "the time step of an impact at " + v + " m/s underflows (dt = " + shortest(e.estimate) +
                   " s): the case's scales are outside double precision";
        case RunRule::damping_stability:
            return "at v0 = " + v + " m/s the damping makes the scheme unstable: alpha_d sqrt(k_H/m) h^0.25 dt = " +
                   shortest(e.estimate) + " > " + shortest(e.limit) +
                   " (lower damping or raise n_hertz; docs/model.md section 5.2)";
        case RunRule::step_budget:
            return "must be >= " + n_limit + got(n) + ": an impact at " + v +
                   " m/s takes at least that many steps to end its contact";
    }
    return "invalid value" + got(v);
}

}  // namespace

RunParameterError::RunParameterError(std::string key_, RunRule rule_, double value_, double limit_, double estimate_)
    : ParameterError(std::move(key_)), run_rule(rule_) {
    value = value_;
    limit = limit_;
    estimate = estimate_;
    word(describe(*this));
}

RunParameterError::RunParameterError(std::string key_, RunRule rule_, std::int64_t count_, std::int64_t count_limit_)
    : ParameterError(std::move(key_)), run_rule(rule_), count_limit(count_limit_) {
    count = count_;
    word(describe(*this));
}

RunParameterError::RunParameterError(std::string key_, RunRule rule_, double value_, std::int64_t count_,
                                     std::int64_t count_limit_)
    : ParameterError(std::move(key_)), run_rule(rule_), count_limit(count_limit_) {
    value = value_;
    count = count_;
    word(describe(*this));
}

RunParameterError::RunParameterError(std::string key_, RunRule rule_, std::string detail_, std::int64_t count_)
    : ParameterError(std::move(key_)), run_rule(rule_) {
    count = count_;
    detail = std::move(detail_);
    word(describe(*this));
}

}  // namespace microimpact
