// Numbers as text: the tables' full-precision form, and numbers in messages written as the
// Fortran reference writes them, so that both programs give the same text for the same bad
// input (tests/cli compares them).
#pragma once

#include <string>

namespace microimpact {

// Real in the tables' form: 18 significant digits ({:.17e}).
std::string format_real(double x);

// A value in a message: the Fortran's `write(buf, '(es24.16e3)') x`, left-adjusted
// (5.0000000000000000E-001); Inf, -Inf, NaN.
std::string fortran_es24_16e3(double x);

// An estimate in a message: the Fortran's `write(buf, '(es10.3)') x`, left-adjusted
// (3.000E-07); Inf, -Inf, NaN.
std::string fortran_es10_3(double x);

}  // namespace microimpact
