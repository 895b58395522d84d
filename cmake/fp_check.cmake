# The floating-point flags, checked at configure time (docs/toolchains.md, "Flags that are
# refused"). Two kinds of flag change the numbers:
#   unsafe   the compiler may assume there are no infinities and NaNs (-ffast-math, -Ofast,
#            -ffinite-math-only, clang's -fno-honor-nans/-infinities). Both programs test for
#            them (the validity checks of docs/model.md section 4.3, nulls in the tables) and
#            compare/ classifies cells by them: such a build could print a wrong number as a
#            valid one. Refused, unless MICROIMPACT_ALLOW_UNSAFE_MATH is ON (for measuring it).
#   inexact  IEEE arithmetic rounded differently: contraction into FMA, x87 excess precision,
#            reassociation, reciprocals. The bits change, the physics does not: the
#            cross-validation is then held at the physical tier (MICROIMPACT_XVAL_TIER).
# Each is detected twice: from the flag text (later flags win, as on a compiler's command
# line), and by running a probe (cmake/fp_probe.cpp, cmake/fp_probe.f90) compiled the way the
# model is, which catches what comes from elsewhere (a toolchain file, a compiler default).

# The flags on a compile line of LANG in this build: CMAKE_<LANG>_FLAGS, those of the build
# type, then the target flags.
function(_microimpact_compile_flags var lang)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  separate_arguments(base UNIX_COMMAND "${CMAKE_${lang}_FLAGS} ${CMAKE_${lang}_FLAGS_${config}}")
  set(${var} ${base} ${ARGN} PARENT_SCOPE)
endfunction()

# What the flags ARGN do, later flags overriding earlier ones: UNSAFE_VAR gets the flag that
# assumes away infinities and NaNs (empty if none), INEXACT_VAR the flags that change rounding.
function(_microimpact_scan_fp_flags unsafe_var inexact_var)
  set(finite "")
  set(ofast "")
  set(assoc "")
  set(contract "")
  set(x87 "")
  foreach(flag IN LISTS ARGN)
    if(flag STREQUAL "-ffast-math")
      set(finite ${flag})
      set(assoc ${flag})
    elseif(flag STREQUAL "-fno-fast-math")
      set(finite "")
      set(ofast "")
      set(assoc "")
    elseif(flag STREQUAL "-Ofast")
      set(ofast ${flag})
    elseif(flag MATCHES "^-O")
      set(ofast "")
    elseif(flag MATCHES "^-(ffinite-math-only|fno-honor-nans|fno-honor-infinities)$")
      set(finite ${flag})
    elseif(flag MATCHES "^-(fno-finite-math-only|fhonor-nans|fhonor-infinities)$")
      set(finite "")
    elseif(flag MATCHES "^-(funsafe-math-optimizations|fassociative-math|freciprocal-math)$")
      set(assoc ${flag})
    elseif(flag MATCHES "^-fno-(unsafe-math-optimizations|associative-math|reciprocal-math)$")
      set(assoc "")
    elseif(flag MATCHES "^-ffp-contract=(fast|on)$")
      set(contract ${flag})
    elseif(flag MATCHES "^-ffp-contract=off$")
      set(contract "")
    elseif(flag MATCHES "^-mfpmath=.*387")
      set(x87 ${flag})
    elseif(flag MATCHES "^-mfpmath=")
      set(x87 "")
    endif()
  endforeach()
  if(finite STREQUAL "")
    set(finite ${ofast})
  endif()
  if(assoc STREQUAL "")
    set(assoc ${ofast})
  endif()
  set(${unsafe_var} "${finite}" PARENT_SCOPE)
  set(${inexact_var} ${assoc} ${contract} ${x87} PARENT_SCOPE)
endfunction()

# Runs the probe of LANG compiled with the flags ARGN (and the build's own); RESULT_VAR gets
# its exit status, a bit mask (1: inf <= DBL_MAX, 2: NaN == NaN, 4: isnan(NaN) false,
# 8: a*b + c contracted or in excess precision, 16: fast-math macros), "skipped" when it
# cannot run here (cross-compiling), or "compile-error: <first error line>". Cached until a
# compiler, a flag or the probe changes.
function(_microimpact_run_fp_probe result_var lang)
  if(lang STREQUAL "CXX")
    set(source ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/fp_probe.cpp)
    set(standard CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  else()
    set(source ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/fp_probe.f90)
    set(standard "")
  endif()
  file(MD5 ${source} source_md5)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  string(MD5 key "${CMAKE_${lang}_COMPILER};${CMAKE_${lang}_COMPILER_VERSION};${CMAKE_${lang}_FLAGS};${CMAKE_${lang}_FLAGS_${config}};${ARGN};${source_md5}")
  if(DEFINED MICROIMPACT_FP_PROBE_${lang} AND "${MICROIMPACT_FP_PROBE_${lang}_KEY}" STREQUAL "${key}")
    set(${result_var} "${MICROIMPACT_FP_PROBE_${lang}}" PARENT_SCOPE)
    return()
  endif()
  if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
    set(${result_var} "skipped" PARENT_SCOPE)
    return()
  endif()
  set(CMAKE_TRY_COMPILE_CONFIGURATION "${CMAKE_BUILD_TYPE}")
  try_run(run_status compiled ${CMAKE_BINARY_DIR}/CMakeFiles/microimpact_fp_probe_${lang} ${source}
          COMPILE_DEFINITIONS ${ARGN} ${standard}
          COMPILE_OUTPUT_VARIABLE compile_output)
  if(NOT compiled)
    string(REGEX MATCH "[^\n]*error[^\n]*" first_error "${compile_output}")
    set(run_status "compile-error: ${first_error}")
  endif()
  set(MICROIMPACT_FP_PROBE_${lang} "${run_status}" CACHE INTERNAL "exit status of cmake/fp_probe")
  set(MICROIMPACT_FP_PROBE_${lang}_KEY "${key}" CACHE INTERNAL "what it was run with")
  set(${result_var} "${run_status}" PARENT_SCOPE)
endfunction()

# Words for the probe's bit mask.
function(_microimpact_probe_findings var status)
  set(found "")
  foreach(bit_text IN ITEMS "1:infinity compares as finite" "2:NaN == NaN is true"
                            "4:isnan(NaN) is false" "8:a*b + c is not rounded after the product (FMA or x87)"
                            "16:__FAST_MATH__ or __FINITE_MATH_ONLY__ is defined")
    string(REGEX MATCH "^[0-9]+" bit "${bit_text}")
    string(REGEX REPLACE "^[0-9]+:" "" text "${bit_text}")
    math(EXPR set "(${status} / ${bit}) % 2")
    if(set)
      list(APPEND found "${text}")
    endif()
  endforeach()
  list(JOIN found ", " found)
  set(${var} "${found}" PARENT_SCOPE)
endfunction()

# One language: refuses an unsafe build (FATAL_ERROR) and appends to the parent's
# _microimpact_inexact what makes the build inexact.
function(_microimpact_check_language lang name variable)
  _microimpact_compile_flags(flags ${lang} ${ARGN})
  _microimpact_scan_fp_flags(unsafe inexact ${flags})
  _microimpact_run_fp_probe(status ${lang} ${ARGN})
  set(problem "")
  if(status MATCHES "^compile-error")
    message(FATAL_ERROR "microimpact: ${variable}: the ${name} compiler (${CMAKE_${lang}_COMPILER}) "
                        "cannot build a program with '${ARGN}': ${status}")
  elseif(status MATCHES "^[0-9]+$")
    _microimpact_probe_findings(findings ${status})
    math(EXPR ieee_bits "${status} % 8 + (${status} / 16) % 2")
    if(ieee_bits AND unsafe STREQUAL "")
      set(unsafe "probe")
    endif()
    math(EXPR rounding_bit "(${status} / 8) % 2")
    if(rounding_bit AND NOT inexact)
      set(inexact "contraction or excess precision from a default or a flag from elsewhere")
    endif()
  elseif(NOT status STREQUAL "skipped")
    message(WARNING "microimpact: the floating-point probe of the ${name} compiler did not run (${status}); "
                    "only the flag text is checked")
  endif()
  if(unsafe STREQUAL "probe")
    # Not in the flags this project was given: a toolchain file, a compiler wrapper or
    # environment, or the compiler's own default.
    string(REPLACE ";" " " flag_text "${flags}")
    set(text "microimpact: the ${name} compiler ${CMAKE_${lang}_COMPILER} with '${flag_text}' "
             "assumes there are no infinities and NaNs (the probe cmake/fp_probe found: ${findings}), "
             "from flags added outside ${variable} or a default of the compiler, but the programs "
             "test for them (the validity checks of docs/model.md section 4.3, nulls in the tables), "
             "so this build could print a wrong number as a valid one. Remove what adds them "
             "(docs/toolchains.md)")
    set(unsafe "flags from outside ${variable}")
  elseif(NOT unsafe STREQUAL "")
    set(text "microimpact: ${variable}: ${unsafe} lets the ${name} compiler assume there are no "
             "infinities and NaNs, but the programs test for them (the validity checks of "
             "docs/model.md section 4.3, nulls in the tables), so this build could print a wrong "
             "number as a valid one. Remove the flag (docs/toolchains.md)")
  endif()
  if(NOT unsafe STREQUAL "")
    if(MICROIMPACT_ALLOW_UNSAFE_MATH)
      message(WARNING ${text} "; built anyway because MICROIMPACT_ALLOW_UNSAFE_MATH is ON: "
                      "its numbers are not to be trusted.")
      list(APPEND inexact ${unsafe})
    else()
      message(FATAL_ERROR ${text} ", or set MICROIMPACT_ALLOW_UNSAFE_MATH=ON only to measure what it does.")
    endif()
  endif()
  set(_microimpact_inexact ${_microimpact_inexact} ${inexact} PARENT_SCOPE)
  set(_microimpact_probe_${lang} "${status}" PARENT_SCOPE)
endfunction()

# Checks both languages and sets MICROIMPACT_XVAL_TIER: strict (bit-close flags) or physical.
function(microimpact_check_fp_flags)
  set(_microimpact_inexact "")
  _microimpact_check_language(CXX "C++" MICROIMPACT_FP_FLAGS ${_microimpact_fp_flags})
  set(summary "C++ '${_microimpact_fp_flags}' (probe: ${_microimpact_probe_CXX})")
  if(CMAKE_Fortran_COMPILER_LOADED)
    set(variable MICROIMPACT_Fortran_FP_FLAGS)
    if(MICROIMPACT_Fortran_FP_FLAGS STREQUAL "")
      set(variable MICROIMPACT_FP_FLAGS)
    endif()
    _microimpact_check_language(Fortran "Fortran" ${variable} ${_microimpact_fortran_fp_flags})
    string(APPEND summary ", Fortran '${_microimpact_fortran_fp_flags}' (probe: ${_microimpact_probe_Fortran})")
  endif()
  list(REMOVE_DUPLICATES _microimpact_inexact)
  string(REPLACE ";" " " summary "${summary}")
  if(_microimpact_inexact)
    list(JOIN _microimpact_inexact ", " why)
    set(MICROIMPACT_XVAL_TIER physical PARENT_SCOPE)
    message(STATUS "microimpact: floating-point flags ${summary}: not bit-close (${why}); "
                   "the cross-validation holds the physical tier (docs/validation.md)")
  else()
    set(MICROIMPACT_XVAL_TIER strict PARENT_SCOPE)
    message(STATUS "microimpact: floating-point flags ${summary}: IEEE, no contraction; "
                   "the cross-validation holds the strict tier")
  endif()
endfunction()
