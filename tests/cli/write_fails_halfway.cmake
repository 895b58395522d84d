# A write that fails halfway (a file size limit, as on a full disk) must leave nothing in
# the output directory: neither the file nor the temporary file it was written to.
#   cmake -DMI=microimpact -DCASE=x.toml -DDIR=empty-dir -P write_fails_halfway.cmake
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
# 4 blocks of 512 bytes: less than a 120-point sweep; SIGXFSZ ignored so write() fails.
execute_process(COMMAND sh -c "ulimit -f 4 && trap '' XFSZ && exec \"$0\" sweep \"$1\" --out \"$2\""
                        ${MI} ${CASE} ${DIR}/sweep.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
string(STRIP "${err}" err)
if(NOT rc STREQUAL "2" OR NOT err MATCHES "^microimpact: error: .*sweep.csv: cannot write: File too large$")
  message(FATAL_ERROR "exit status ${rc}, expected 2 and a 'File too large' message:\n${err}")
endif()
file(GLOB left LIST_DIRECTORIES true "${DIR}/*" "${DIR}/.*")
if(left)
  message(FATAL_ERROR "left behind: ${left}")
endif()
message(STATUS "failed cleanly: ${err}")
