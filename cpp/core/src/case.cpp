#include "microimpact/core/case.hpp"

#include <limits>

#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {

// Same rules, same order as validate_case in legacy_fortran/core/parameters.f90.
void validate_case(const Case& c) {
    validate_material(c.material);
    validate_reference_options(c.reference);
    validate_grid(c.grid);
    if (c.v0 && !(*c.v0 > 0.0 && *c.v0 <= std::numeric_limits<double>::max()))
        throw ParameterError("v0", Rule::positive, *c.v0);
}

}  // namespace microimpact
