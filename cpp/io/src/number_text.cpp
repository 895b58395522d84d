#include "microimpact/io/number_text.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace microimpact {

std::string format_real(double x) { return fmt::format("{:.17e}", x); }

namespace {

// Inf, -Inf and NaN as both programs spell them in messages (the Fortran's special_text).
bool special_text(double x, std::string& text) {
    if (std::isnan(x))
        text = "NaN";
    else if (std::isinf(x))
        text = x > 0 ? "Inf" : "-Inf";
    else
        return false;
    return true;
}

// A finite x as Fortran's ESw.dEe writes it, left-adjusted: d.ddd...E+eee with `digits`
// digits after the point and an exponent of `exponent_digits` digits; with exponent_digits
// 0 (no Ee), two digits, or three without the letter E beyond 99 (1.000-100).
std::string fortran_es(double x, int digits, int exponent_digits) {
    const std::string sci = fmt::format("{:.{}e}", x, digits);  // -d.ddde+XX, correctly rounded
    const std::size_t e_pos = sci.find('e');
    const int e = std::stoi(sci.substr(e_pos + 1));
    const std::string mantissa = sci.substr(0, e_pos);
    if (exponent_digits > 0) return mantissa + fmt::format("E{:+0{}d}", e, exponent_digits + 1);
    return mantissa + (std::abs(e) <= 99 ? fmt::format("E{:+03d}", e) : fmt::format("{:+04d}", e));
}

}  // namespace

// The Fortran's `write(buf, '(es24.16e3)') x`: 17 significant digits, three exponent digits
// (5.0000000000000000E-001, -1.0000000000000000E+000); Inf, -Inf, NaN.
std::string fortran_es24_16e3(double x) {
    std::string text;
    return special_text(x, text) ? text : fortran_es(x, 16, 3);
}

// The Fortran's `write(buf, '(es10.3)') x`, left-adjusted: d.dddE+dd, or d.ddd+ddd when the
// exponent needs three digits; Inf, -Inf, NaN.
std::string fortran_es10_3(double x) {
    std::string text;
    return special_text(x, text) ? text : fortran_es(x, 3, 0);
}

}  // namespace microimpact
