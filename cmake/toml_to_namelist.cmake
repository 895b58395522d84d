# Turn a flat case file (cases/*.toml: `key = value` lines, `#` comments) into the
# Fortran namelist deck `&case ... /` that the legacy reference reads.
# Mechanical on purpose: same keys, same values, nothing computed here.
#   cmake -DIN=cases/x.toml -DOUT=x.nml -P cmake/toml_to_namelist.cmake
# Only the flat subset of TOML is accepted (no tables, arrays or multi-line values); the
# C++ reader checks the full TOML grammar, names and values of the same file.
if(NOT DEFINED IN OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DIN=case.toml -DOUT=deck.nml -P toml_to_namelist.cmake")
endif()
file(STRINGS "${IN}" lines ENCODING UTF-8)
set(deck "! generated from ${IN} by cmake/toml_to_namelist.cmake; do not edit\n&case\n")
set(lineno 0)
foreach(line IN LISTS lines)
  math(EXPR lineno "${lineno} + 1")
  string(REGEX REPLACE "#.*$" "" line "${line}")
  string(STRIP "${line}" line)
  if(line STREQUAL "")
    continue()
  endif()
  if(NOT line MATCHES "^([A-Za-z_][A-Za-z0-9_]*)[ \t]*=[ \t]*([^=]+)$")
    message(FATAL_ERROR "${IN}:${lineno}: not a flat `key = value` line: ${line}")
  endif()
  set(key "${CMAKE_MATCH_1}")
  string(STRIP "${CMAKE_MATCH_2}" value)
  if(value MATCHES "^[\\[{]" OR value MATCHES "^\"\"\"")
    message(FATAL_ERROR "${IN}:${lineno}: `${key}`: only plain numbers and strings are allowed")
  endif()
  string(APPEND deck "  ${key} = ${value}\n")
endforeach()
string(APPEND deck "/\n")
# Write next to the target and rename, so a failed run never leaves half a deck.
file(WRITE "${OUT}.tmp" "${deck}")
file(RENAME "${OUT}.tmp" "${OUT}")
