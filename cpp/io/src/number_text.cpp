#include "microimpact/io/number_text.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace microimpact {

std::string format_real(double x) { return fmt::format("{:.17e}", x); }

// The text gfortran's `write(buf, '(g0)') x` produces for a real(8), so that the value in
// a message reads exactly as the Fortran's: 17 significant digits, fixed form for
// 0.1 <= |x| < 1e17 (e.g. 0.50000000000000000, 50.000000000000000), otherwise 0.dddE+n
// (e.g. 0.10000000000000000E-1); NaN, Inf, -Inf.
std::string fortran_g0(double x) {
    if (std::isnan(x)) return "NaN";
    if (std::isinf(x)) return x > 0 ? "Inf" : "-Inf";
    const std::string sign = std::signbit(x) ? "-" : "";
    if (x == 0.0) return sign + "0.0000000000000000";
    const std::string sci = fmt::format("{:.16e}", std::fabs(x));  // d.dddddddddddddddde+XX
    const std::size_t e_pos = sci.find('e');
    const std::string digits = sci.substr(0, 1) + sci.substr(2, e_pos - 2);  // 17 digits
    const int k = std::stoi(sci.substr(e_pos + 1)) + 1;                      // |x| = 0.digits * 10^k
    if (k >= 0 && k <= 17)
        return sign + (k == 0 ? std::string("0") : digits.substr(0, static_cast<std::size_t>(k))) + "." +
               digits.substr(static_cast<std::size_t>(k));
    return sign + "0." + digits + "E" + (k < 0 ? "-" : "+") + std::to_string(std::abs(k));
}

// gfortran's `write(buf, '(es10.3)') x`, left-adjusted: d.dddE+dd, or d.ddd+ddd when the
// exponent needs three digits; Infinity, NaN.
std::string fortran_es10_3(double x) {
    if (std::isnan(x)) return "NaN";
    if (std::isinf(x)) return x > 0 ? "Infinity" : "-Infinity";
    const std::string sci = fmt::format("{:.3e}", x);  // -d.ddde+XX
    const std::size_t e_pos = sci.find('e');
    const int e = std::stoi(sci.substr(e_pos + 1));
    return sci.substr(0, e_pos) +
           (std::abs(e) <= 99 ? fmt::format("E{:+03d}", e) : fmt::format("{:+04d}", e));
}

}  // namespace microimpact
