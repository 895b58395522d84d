#include "microimpact/io/messages.hpp"

#include "microimpact/io/number_text.hpp"

namespace microimpact {

std::string message(const ParameterError& e, std::string_view source) {
    return std::string(source) + ": " + e.key + ": " + describe(e, {&fortran_g0, &fortran_es10_3});
}

InputError input_error(const ParameterError& e, std::string_view source) { return InputError(message(e, source)); }

}  // namespace microimpact
