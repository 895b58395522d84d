// The one-line messages of docs/model.md section 1.4 for a ParameterError, with numbers
// written as the Fortran reference writes them, so both programs print the same text.
#pragma once

#include <string>
#include <string_view>

#include "microimpact/io/case_file.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {

// "SOURCE: KEY: description", e.g. "cases/x.toml: mass: must be a finite number > 0 (got 0.0000000000000000)".
std::string message(const ParameterError& e, std::string_view source);

// The same as an InputError (exit status 2 on the command line).
InputError input_error(const ParameterError& e, std::string_view source);

}  // namespace microimpact
