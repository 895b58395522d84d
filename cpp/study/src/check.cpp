#include "microimpact/study/check.hpp"

#include <fmt/format.h>

#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/sweep.hpp"

namespace microimpact::study {

std::vector<ImpactWarning> check_impact(const Case& c, const Material& mat, double v0, std::string_view key) {
    validate_speed(std::string(key).c_str(), v0);
    const double v_n = incident_velocity(c.oblique, v0).v_n;  // what the contact sees
    check_velocity(mat, v_n, key);
    microimpact::check_impact(mat, v_n, c.reference);
    return impact_warnings(mat, v_n, c.reference);
}

std::string last_velocity_key(const VelocityGrid& grid, std::size_t n) {
    return grid.spacing == GridSpacing::list ? fmt::format("velocities[{}]", n) : std::string("v_max");
}

namespace {

std::vector<ImpactWarning> sweep_limits(const Case& c, const Material& mat, const std::vector<double>& v0s) {
    microimpact::check_sweep(mat, v0s, c.reference);
    return sweep_warnings(mat, v0s, c.reference);
}

}  // namespace

std::vector<ImpactWarning> check_sweep(const Case& c, const Material& mat, const std::vector<double>& v0s,
                                       std::string_view key) {
    refuse_oblique(c.oblique);  // a COR curve is of head-on impacts
    check_velocity(mat, v0s.back(), key);
    return sweep_limits(c, mat, v0s);
}

std::vector<ImpactWarning> check_sweep_at(const Case& c, const Material& mat, const std::vector<double>& v0s) {
    refuse_oblique(c.oblique);
    for (const double v0 : v0s) {
        validate_speed("v0", v0);
        check_velocity(mat, v0, "v0");
    }
    return sweep_limits(c, mat, v0s);
}

std::vector<ImpactWarning> check_sweep(const Case& c, const Material& mat, std::vector<double>* v0s) {
    const std::vector<double> grid = velocity_grid(c.grid);
    std::vector<ImpactWarning> found = check_sweep(c, mat, grid, last_velocity_key(c.grid, grid.size()));
    if (v0s) *v0s = grid;
    return found;
}

void check_case(const Case& c, const Material& mat, Diagnostics& found) {
    if (!is_oblique(c.oblique)) add_warnings(found, check_sweep(c, mat));
    if (c.v0) add_warnings(found, check_impact(c, mat, *c.v0, "v0"));
}

}  // namespace microimpact::study
