// Configure-time probe of the C++ compiler with the model's flags (cmake/fp_check.cmake):
// exits 0 when infinities and NaNs behave as IEEE says and a*b + c is rounded after the
// product, otherwise with a bit mask of what the flags assumed away or changed. The inputs
// are volatile so that no compiler can fold the tests.
#include <cmath>
#include <limits>

int main()
{
    volatile double v_inf = std::numeric_limits<double>::infinity();
    volatile double v_nan = std::numeric_limits<double>::quiet_NaN();
    volatile double v_max = std::numeric_limits<double>::max();
    // a*a + c = 2^-60 exactly; rounding a*a to a double first gives 0.
    volatile double v_a = 1.0 + std::ldexp(1.0, -30);
    volatile double v_c = -(1.0 + std::ldexp(1.0, -29));
    const double inf = v_inf, nan = v_nan, a = v_a, c = v_c;
    int bad = 0;
    if (!(inf > v_max)) bad += 1;   // finite-math: an infinity compares as finite
    if (nan == nan) bad += 2;       // no-NaNs: x == x folded to true
    if (!std::isnan(nan)) bad += 4; // no-NaNs: isnan folded to false
    if (a * a + c != 0.0) bad += 8; // FMA contraction or x87 excess precision
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
    bad += 16;
#endif
    return bad;
}
