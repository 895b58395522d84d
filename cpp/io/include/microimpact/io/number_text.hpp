// Numbers as text: the tables' full-precision form, and numbers in messages written as the
// Fortran reference writes them, so that both programs give the same text for the same bad
// input (tests/cli compares them).
#pragma once

#include <string>

namespace microimpact {

// Real in the tables' form: 18 significant digits ({:.17e}).
std::string format_real(double x);

// gfortran's `write(buf, '(g0)') x` for a real(8).
std::string fortran_g0(double x);

// gfortran's `write(buf, '(es10.3)') x`, left-adjusted.
std::string fortran_es10_3(double x);

}  // namespace microimpact
