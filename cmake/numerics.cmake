# Compile flags as target properties, not global options, so that each target gets what it
# needs whatever a user passes in CMAKE_<LANG>_FLAGS (these come after those, so they win):
#   microimpact_numerics  the floating-point flags that bit-closeness needs, on every target of
#                         the model (kernels, core, io, app, the Fortran reference)
#   microimpact_warnings  the warning flags of our own C++ and Fortran sources
#   microimpact_safe      compare/ and tools that test for NaN and infinity: never fast-math

# Bit-close means identical floating-point code in both languages: no contraction into FMA,
# no fast-math, no -march=native (docs/model.md section 10, docs/toolchains.md).
set(MICROIMPACT_FP_FLAGS "-O2 -ffp-contract=off -fno-fast-math" CACHE STRING
    "Optimisation and floating-point flags of the model's C++ and Fortran code (a space-separated list)")
separate_arguments(_microimpact_fp_flags UNIX_COMMAND "${MICROIMPACT_FP_FLAGS}")

add_library(microimpact_numerics INTERFACE)
target_compile_options(microimpact_numerics INTERFACE
  "$<$<COMPILE_LANGUAGE:CXX,Fortran>:${_microimpact_fp_flags}>")

add_library(microimpact_warnings INTERFACE)
target_compile_options(microimpact_warnings INTERFACE
  "$<$<COMPILE_LANGUAGE:CXX>:-Wall;-Wextra;-Wpedantic>"
  "$<$<COMPILE_LANGUAGE:Fortran>:-std=f2008;-Wall;-fimplicit-none>")

add_library(microimpact_safe INTERFACE)
target_compile_options(microimpact_safe INTERFACE
  "$<$<COMPILE_LANGUAGE:CXX>:-O2;-fno-fast-math;-fno-finite-math-only;-ffp-contract=off;-Wall;-Wextra;-Wpedantic>")
