# Toolchains (label `toolchain`, docs/toolchains.md):
#   - the strict cross-validation of a second compiler pair, flang-new-19 + clang++-19, in a
#     build of its own (only the xval targets), beside the default pair's; SKIP where those
#     compilers are missing;
#   - a deliberately wrong port (damping d^0.5 instead of d^0.25) fails the physical tier;
#   - flags that assume away infinities and NaNs are refused at configure time, from the flag
#     text and, for flags that come from elsewhere, by the probe cmake/fp_probe; flags that
#     only change the rounding configure, with the cross-validation at the physical tier.
# The full matrix of compilers and flags is scripts/toolchain-matrix.sh, not a test.
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(WORK ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME toolchain.flang_clang.xval
         COMMAND sh ${HERE}/pair_xval.sh ${PROJECT_SOURCE_DIR} ${WORK}/flang-clang flang-new-19 clang++-19 clang-19)
add_test(NAME toolchain.wrong_port_fails_physical_tier
         COMMAND sh ${HERE}/wrong_port.sh ${PROJECT_SOURCE_DIR} ${WORK}/wrong-port $<TARGET_FILE:microimpact-compare>)
# Each builds with -j2: counted as two processors, so that ctest -j2 runs nothing beside them.
set_tests_properties(toolchain.flang_clang.xval toolchain.wrong_port_fails_physical_tier PROPERTIES
  LABELS "toolchain" SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 1800)

# toolchain_configure(NAME EXPECT REGEX [WRAP_CXX compiler flags] ARGS -D...)
function(toolchain_configure name expect regex)
  cmake_parse_arguments(T "" "" "WRAP_CXX;ARGS" ${ARGN})
  set(wrap "")
  if(T_WRAP_CXX)
    list(POP_FRONT T_WRAP_CXX compiler)
    string(JOIN " " flags ${T_WRAP_CXX})
    set(wrap "-DWRAP_CXX=${compiler}" "-DWRAP_FLAGS=${flags}")
  endif()
  add_test(NAME toolchain.${name}
           COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${WORK}/configure-${name}
                   "-DARGS=${T_ARGS}" -DEXPECT=${expect} "-DREGEX=${regex}" ${wrap}
                   -P ${HERE}/configure_outcome.cmake)
  set_tests_properties(toolchain.${name} PROPERTIES LABELS "toolchain" TIMEOUT 600)
endfunction()

set(assume "lets the C\\+\\+ compiler assume there are no infinities and NaNs")
toolchain_configure(fast_math_refused refused
  "MICROIMPACT_FP_FLAGS: -ffast-math ${assume}.*MICROIMPACT_ALLOW_UNSAFE_MATH=ON"
  ARGS "-DMICROIMPACT_FP_FLAGS=-O2 -ffast-math")
toolchain_configure(ofast_refused refused "MICROIMPACT_FP_FLAGS: -Ofast ${assume}"
  ARGS "-DMICROIMPACT_FP_FLAGS=-Ofast")
toolchain_configure(finite_math_in_cxx_flags_refused refused "-ffinite-math-only ${assume}"
  ARGS "-DCMAKE_CXX_FLAGS=-ffinite-math-only" "-DMICROIMPACT_FP_FLAGS=-O2 -ffp-contract=off")
toolchain_configure(probe_catches_fast_math_from_a_wrapper refused
  "the C\\+\\+ compiler [^ ]*wrapped-c\\+\\+ with '-O2 -ffp-contract=off -fno-fast-math' assumes there are no infinities and NaNs \\(the probe cmake/fp_probe found: NaN == NaN is true, isnan\\(NaN\\) is false"
  WRAP_CXX g++ -ffast-math)
toolchain_configure(fma_held_at_physical_tier configured
  "not bit-close \\(-ffp-contract=fast\\); the cross-validation holds the physical tier"
  ARGS "-DMICROIMPACT_FP_FLAGS=-O2 -march=native -ffp-contract=fast" -DMICROIMPACT_WITH_FORTRAN=OFF)
if(MICROIMPACT_WITH_FORTRAN)
  toolchain_configure(finite_math_in_fortran_refused refused
    "MICROIMPACT_Fortran_FP_FLAGS: -ffinite-math-only lets the Fortran compiler assume there are no infinities and NaNs"
    ARGS "-DMICROIMPACT_Fortran_FP_FLAGS=-O2 -ffinite-math-only")
endif()
