# Compile flags as target properties, not global options, so that each target gets what it
# needs whatever a user passes in CMAKE_<LANG>_FLAGS (these come after those, so they win):
#   microimpact_numerics  the floating-point flags that bit-closeness needs, on every target of
#                         the model (kernels, core, io, app, the Fortran reference)
#   microimpact_warnings  the warning flags of our own C++ and Fortran sources
#   microimpact_safe      compare/ and tools that test for NaN and infinity: never fast-math
# The compilers are chosen as usual (CMAKE_CXX_COMPILER, CMAKE_Fortran_COMPILER; the presets
# of CMakePresets.json name the four pairs of docs/toolchains.md).

# Bit-close means identical floating-point code in both languages: no contraction into FMA,
# no fast-math, no -march=native (docs/model.md section 10, docs/toolchains.md).
set(MICROIMPACT_FP_FLAGS "-O2 -ffp-contract=off -fno-fast-math" CACHE STRING
    "Optimisation and floating-point flags of the model's C++ code, and of its Fortran code unless MICROIMPACT_Fortran_FP_FLAGS is set (a space-separated list)")
# A Fortran compiler may not take the C++ compiler's flags (flang-new 19 refuses -mfpmath=387
# and -ffinite-math-only); empty means the same as MICROIMPACT_FP_FLAGS.
set(MICROIMPACT_Fortran_FP_FLAGS "" CACHE STRING
    "Optimisation and floating-point flags of the Fortran reference; empty: MICROIMPACT_FP_FLAGS")
option(MICROIMPACT_ALLOW_UNSAFE_MATH
       "Build even with flags that assume away infinities and NaNs (-ffast-math, -Ofast, ...): only to measure what they do (scripts/toolchain-matrix.sh)" OFF)

separate_arguments(_microimpact_fp_flags UNIX_COMMAND "${MICROIMPACT_FP_FLAGS}")
if(MICROIMPACT_Fortran_FP_FLAGS STREQUAL "")
  set(_microimpact_fortran_fp_flags ${_microimpact_fp_flags})
else()
  separate_arguments(_microimpact_fortran_fp_flags UNIX_COMMAND "${MICROIMPACT_Fortran_FP_FLAGS}")
endif()

add_library(microimpact_numerics INTERFACE)
target_compile_options(microimpact_numerics INTERFACE
  "$<$<COMPILE_LANGUAGE:CXX>:${_microimpact_fp_flags}>"
  "$<$<COMPILE_LANGUAGE:Fortran>:${_microimpact_fortran_fp_flags}>")

# flang-new 19 accepts only -std=f2018 ("Only -std=f2018 is allowed currently") and ignores
# -Wall with a warning on every file; the sources are Fortran 2008, which F2018 contains.
if(CMAKE_Fortran_COMPILER_ID MATCHES "^(LLVMFlang|Flang)$")
  set(_microimpact_fortran_warnings -std=f2018 -fimplicit-none)
else()
  set(_microimpact_fortran_warnings -std=f2008 -Wall -fimplicit-none)
endif()
add_library(microimpact_warnings INTERFACE)
target_compile_options(microimpact_warnings INTERFACE
  "$<$<COMPILE_LANGUAGE:CXX>:-Wall;-Wextra;-Wpedantic>"
  "$<$<COMPILE_LANGUAGE:Fortran>:${_microimpact_fortran_warnings}>")

add_library(microimpact_safe INTERFACE)
target_compile_options(microimpact_safe INTERFACE
  "$<$<COMPILE_LANGUAGE:CXX>:-O2;-fno-fast-math;-fno-finite-math-only;-ffp-contract=off;-Wall;-Wextra;-Wpedantic>")

# Refuse what would make the programs lie, and say which tier the cross-validation can hold.
include(${CMAKE_CURRENT_LIST_DIR}/fp_check.cmake)
microimpact_check_fp_flags()
