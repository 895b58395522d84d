# Compares the committed figure numbers with a fresh `microimpact reproduce --out FRESH`:
#   cmake -DCOMPARE=<microimpact-compare> -DCOMMITTED=<docs/figures> -DFRESH=<dir> -P check_committed.cmake
# Committed: thresholds.csv and thresholds.md (FRESH/ has them at its top), <fig>.csv,
# <fig>.marks.csv, <fig>.gp and <fig>.png (FRESH/figures/). Every committed CSV must agree
# with its fresh counterpart (microimpact-compare exit 0), thresholds.md and the scripts must
# be the same text, and every table and script the fresh run writes must be committed, each
# figure with its picture.
#
# Drift mode, to show that the check can fail: with
#   -DPERTURB=<microimpact-perturb> -DDRIFT_DIR=<dir> -DDRIFT_FILE=<name> -DDRIFT_ROW=<n> -DDRIFT_COLUMN=<col>
# the committed files are copied to DRIFT_DIR with one real of DRIFT_FILE moved by 3 ULP, and
# the check passes only when exactly that file is reported as differing (exit status 1).
foreach(var COMPARE COMMITTED FRESH)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_committed.cmake: -D${var}=... is required")
  endif()
endforeach()

if(DEFINED DRIFT_FILE)
  foreach(var PERTURB DRIFT_DIR DRIFT_ROW DRIFT_COLUMN)
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "check_committed.cmake: drift mode needs -D${var}=...")
    endif()
  endforeach()
  file(REMOVE_RECURSE "${DRIFT_DIR}")
  file(MAKE_DIRECTORY "${DRIFT_DIR}")
  file(GLOB _all "${COMMITTED}/*.csv" "${COMMITTED}/*.md" "${COMMITTED}/*.gp" "${COMMITTED}/*.png")
  file(COPY ${_all} DESTINATION "${DRIFT_DIR}")
  execute_process(COMMAND "${PERTURB}" "${COMMITTED}/${DRIFT_FILE}" "${DRIFT_ROW}" "${DRIFT_COLUMN}" 3
                          "${DRIFT_DIR}/${DRIFT_FILE}" RESULT_VARIABLE _status)
  if(NOT _status EQUAL 0)
    message(FATAL_ERROR "microimpact-perturb ${DRIFT_FILE} ${DRIFT_ROW} ${DRIFT_COLUMN}: exit status ${_status}")
  endif()
  set(COMMITTED "${DRIFT_DIR}")
endif()

# Where the fresh run writes a committed file.
function(fresh_path name out)
  if(name MATCHES "^thresholds\\.")
    set(${out} "${FRESH}/${name}" PARENT_SCOPE)
  else()
    set(${out} "${FRESH}/figures/${name}" PARENT_SCOPE)
  endif()
endfunction()

file(GLOB _committed_csv RELATIVE "${COMMITTED}" "${COMMITTED}/*.csv")
list(SORT _committed_csv)
if(NOT _committed_csv)
  message(FATAL_ERROR "${COMMITTED}: no committed CSV files")
endif()

set(_problems "")   # files missing on one side
set(_drifted "")    # name:status of every table that differs
foreach(name IN LISTS _committed_csv)
  fresh_path(${name} fresh)
  if(NOT EXISTS "${fresh}")
    list(APPEND _problems "${name}: the fresh run wrote no ${fresh} (a figure gone? remove it from docs/figures)")
    continue()
  endif()
  execute_process(COMMAND "${COMPARE}" "${COMMITTED}/${name}" "${fresh}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(status STREQUAL "0")
    message(STATUS "current: ${name}")
  else()
    message("${name} differs from ${fresh} (microimpact-compare exit status ${status}):\n${out}${err}")
    list(APPEND _drifted "${name}:${status}")
  endif()
endforeach()

# Text files, the same bytes: the rounded table and the gnuplot scripts (a changed figure
# definition means the committed pictures are stale).
file(GLOB _committed_text RELATIVE "${COMMITTED}" "${COMMITTED}/*.md" "${COMMITTED}/*.gp")
list(REMOVE_ITEM _committed_text README.md)
foreach(name IN LISTS _committed_text)
  fresh_path(${name} fresh)
  if(NOT EXISTS "${fresh}")
    list(APPEND _problems "${name}: the fresh run wrote no ${fresh}")
    continue()
  endif()
  file(READ "${COMMITTED}/${name}" committed_text)
  file(READ "${fresh}" fresh_text)
  if(committed_text STREQUAL fresh_text)
    message(STATUS "current: ${name}")
  else()
    message("${name} differs from ${fresh}")
    list(APPEND _drifted "${name}:text")
  endif()
endforeach()

# Everything the fresh run writes is committed, each figure with its picture.
file(GLOB _fresh_files RELATIVE "${FRESH}/figures" "${FRESH}/figures/*.csv" "${FRESH}/figures/*.gp")
list(APPEND _fresh_files thresholds.csv thresholds.md)
foreach(name IN LISTS _fresh_files)
  if(NOT EXISTS "${COMMITTED}/${name}")
    list(APPEND _problems "${name}: written by reproduce but not committed in docs/figures")
  endif()
  if(name MATCHES "\\.csv$" AND NOT name MATCHES "(\\.marks\\.csv|^thresholds\\.csv)$")
    string(REGEX REPLACE "\\.csv$" ".png" png "${name}")
    if(NOT EXISTS "${COMMITTED}/${png}")
      list(APPEND _problems "${png}: the picture of ${name} is not committed in docs/figures")
    endif()
  endif()
endforeach()

if(_problems)
  string(REPLACE ";" "\n  " _text "${_problems}")
  message(FATAL_ERROR "docs/figures does not match the fresh reproduction:\n  ${_text}")
endif()
if(DEFINED DRIFT_FILE)
  if(NOT _drifted STREQUAL "${DRIFT_FILE}:1")
    message(FATAL_ERROR "expected exactly ${DRIFT_FILE} to differ (exit status 1), got: '${_drifted}'")
  endif()
  message(STATUS "the 3-ULP change of ${DRIFT_FILE} was detected, and nothing else")
elseif(_drifted)
  string(REPLACE ";" ", " _text "${_drifted}")
  message(FATAL_ERROR "committed figure numbers are not current: ${_text}\n"
                      "Regenerate docs/figures (docs/figures/README.md) if the change is intended.")
endif()
