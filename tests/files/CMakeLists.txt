# Nothing left behind (label `validity`, tests named files.*; issue 11): signals during a
# long trace, the O_TMPFILE path and its named fallback, replacing outputs, streamed sweeps
# identical to the rows written before streaming, --trace-every, and write errors (/dev/full,
# a full tmpfs) in both programs. Inputs in data/; data/expected/stream_sweep.csv holds the
# table rows the program wrote before sweeps streamed (`microimpact sweep stream_sweep.toml
# --out ...`, its # header lines removed: the header is the provenance, tested in cli/).
set(MI $<TARGET_FILE:microimpact>)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
set(EXPECT_FAILURE ${PROJECT_SOURCE_DIR}/tests/cmake/expect_failure.cmake)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
file(MAKE_DIRECTORY ${OUT})

# ---- signals during `run --trace`: no trace, no temporary ---------------------------------
# unnamed: the O_TMPFILE file, even SIGKILL leaves nothing; named: the fallback where the
# filesystem refuses O_TMPFILE, forced by MICROIMPACT_NO_O_TMPFILE=1, removed by the handler.
foreach(run unnamed:TERM unnamed:INT unnamed:KILL named:TERM named:INT named:HUP)
  string(REPLACE ":" ";" run "${run}")
  list(GET run 0 mode)
  list(GET run 1 sig)
  string(TOLOWER "${sig}" lower)
  add_test(NAME files.kill_trace.${mode}_sig${lower}
           COMMAND sh ${HERE}/kill_during_trace.sh ${MI} ${DATA}/long_trace.toml
                     ${OUT}/kill_${mode}_${lower} ${sig} ${mode})
endforeach()
foreach(sig TERM INT)
  string(TOLOWER "${sig}" lower)
  add_test(NAME files.kill_reproduce_gnuplot.sig${lower}
           COMMAND sh ${HERE}/kill_during_gnuplot.sh ${MI} ${DATA}/reproduce_cases ${OUT}/gnuplot_${lower} ${sig})
endforeach()

# ---- outputs replaced, links kept, a failed write leaves nothing, in both modes ------------
foreach(mode unnamed named)
  set(env "")
  if(mode STREQUAL "named")
    set(env MICROIMPACT_NO_O_TMPFILE=1)
  endif()
  add_test(NAME files.replace_output.${mode}
           COMMAND ${CMAKE_COMMAND} -E env ${env} ${CMAKE_COMMAND} -DMI=${MI}
                 -DCASE=${PROJECT_SOURCE_DIR}/tests/cli/data/tiny.toml -DDIR=${OUT}/replace_${mode}
                 -P ${HERE}/replace_output.cmake)
  add_test(NAME files.write_fails_halfway.${mode}
           COMMAND ${CMAKE_COMMAND} -E env ${env} ${CMAKE_COMMAND} -DMI=${MI}
                 -DCASE=${MICROIMPACT_CASES_DIR}/cor_elastic_d000.toml -DDIR=${OUT}/halfway_${mode}
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/write_fails_halfway.cmake)
endforeach()

# ---- outputs on one file, or on an input: refused however named; descriptors in place ------
add_test(NAME files.output_identity
         COMMAND sh ${HERE}/output_identity.sh ${MI} ${PROJECT_SOURCE_DIR}/tests/cli/data/tiny.toml
                 ${PROJECT_SOURCE_DIR}/examples/fit/data.csv ${OUT}/identity)
add_test(NAME files.stdout_in_place
         COMMAND sh ${HERE}/stdout_in_place.sh ${MI} ${PROJECT_SOURCE_DIR}/tests/cli/data/tiny.toml ${OUT}/in_place)

# ---- a set of files is one result: killed at seeded random moments, old set or new set ----
add_test(NAME files.kill_set.scatter
         COMMAND sh ${HERE}/kill_set.sh ${MI} ${OUT}/set_scatter scatter 9 ${PROJECT_SOURCE_DIR}/tests/cli/data/tiny.toml)
add_test(NAME files.kill_set.fit
         COMMAND sh ${HERE}/kill_set.sh ${MI} ${OUT}/set_fit fit 9 ${PROJECT_SOURCE_DIR}/examples/fit)
add_test(NAME files.kill_set.reproduce
         COMMAND sh ${HERE}/kill_set.sh ${MI} ${OUT}/set_reproduce reproduce 9 ${DATA}/reproduce_cases)

# ---- rows arrive as they are computed: read from a pipe (a file) while the sweep runs ------
foreach(mode pipe file)
  add_test(NAME files.rows_as_computed.${mode}
           COMMAND sh ${HERE}/rows_as_computed.sh ${MI} ${DATA}/slow_sweep.toml ${OUT}/rows_${mode} ${mode})
endforeach()

# ---- streamed sweeps: the rows written before streaming, for any --jobs -------------------
foreach(jobs 1 3)
  add_test(NAME files.sweep_streamed_as_before.jobs${jobs}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};sweep;stream_sweep.toml;--jobs;${jobs};--out;${OUT}/stream_${jobs}.csv"
                 -DWORKDIR=${DATA} -DEXPECTED=${DATA}/expected/stream_sweep.csv -DROWS_ONLY=1 -DOUT=${OUT}/stream_${jobs}.csv
                 -P ${HERE}/same_as_file.cmake)
endforeach()
add_test(NAME files.sweep_streamed_as_before.stdout_jobs3
         COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};sweep;stream_sweep.toml;--jobs;3" -DWORKDIR=${DATA}
                 -DEXPECTED=${DATA}/expected/stream_sweep.csv -DROWS_ONLY=1 -P ${HERE}/same_as_file.cmake)

# ---- --trace-every -------------------------------------------------------------------------
add_test(NAME files.trace_every
         COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DCASE=${MICROIMPACT_CASES_DIR}/traj_pf500_d000_v1.toml
                 -DDIR=${OUT}/trace_every -DN=7 -P ${HERE}/trace_every.cmake)
add_test(NAME files.trace_every_zero
         COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};run;${DATA}/long_trace.toml;--trace;${OUT}/every0.csv;--trace-every;0"
                 -DEXPECT_RC=2 "-DEXPECT_REGEX=^microimpact: error: --trace-every: must be an integer from 1 to 9223372036854775807 \\(got 0\\)$"
                 -DNO_FILES=${OUT}/every0.csv -P ${EXPECT_FAILURE})
add_test(NAME files.trace_every_needs_trace
         COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};run;${DATA}/long_trace.toml;--trace-every;5" -DEXPECT_RC=2
                   "-DEXPECT_REGEX=^microimpact: error: run: --trace-every requires --trace" -P ${EXPECT_FAILURE})

# ---- write errors: exit status 2, the same one-line message in both programs ---------------
set(full "/dev/full: cannot write: No space left on device$")
set(tiny ${PROJECT_SOURCE_DIR}/tests/cli/data/tiny.toml)
# fail_cleanly(<name> <program name> <no-file path or -> <command>...)
function(fail_cleanly name program no_file)
  if(no_file STREQUAL "-")
    set(no_file "")
  endif()
  add_test(NAME files.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" -DEXPECT_RC=2 -DALLOW_WARNINGS=1
                             "-DEXPECT_REGEX=^${program}: error: ${full}" -DNO_FILES=${no_file} -P ${EXPECT_FAILURE})
endfunction()
fail_cleanly(cpp_sweep_dev_full_streamed microimpact - ${MI} sweep ${DATA}/stream_sweep.toml --jobs 3 --out /dev/full)
fail_cleanly(cpp_run_trace_dev_full microimpact ${OUT}/cpp_report.csv
             ${MI} run ${tiny} --v0 1 --trace /dev/full --out ${OUT}/cpp_report.csv)
fail_cleanly(cpp_run_report_dev_full microimpact ${OUT}/cpp_trace.csv
             ${MI} run ${tiny} --v0 1 --trace ${OUT}/cpp_trace.csv --out /dev/full)
set(f90_arg -)
if(MICROIMPACT_WITH_FORTRAN)
  set(F90 $<TARGET_FILE:microimpact_f90>)
  set(f90_arg ${F90})
  set(deck ${MICROIMPACT_DECKS_DIR}/cor_elastic_d000.nml)
  set(traj ${MICROIMPACT_DECKS_DIR}/traj_pf500_d000_v1.nml)
  fail_cleanly(fortran_sweep_dev_full microimpact_f90 - ${F90} sweep ${deck} /dev/full)
  fail_cleanly(fortran_thresholds_dev_full microimpact_f90 - ${F90} thresholds ${deck} /dev/full)
  fail_cleanly(fortran_run_trace_dev_full microimpact_f90 ${OUT}/f90_report.txt
               ${F90} run ${traj} - ${OUT}/f90_report.txt /dev/full)
  fail_cleanly(fortran_run_report_dev_full microimpact_f90 ${OUT}/f90_trace.txt
               ${F90} run ${traj} - /dev/full ${OUT}/f90_trace.txt)
  # Standard output and standard error: written through write(2) too, never a Fortran unit
  # (flang 19 hangs at exit flushing a unit whose write failed). Stdout on a full device is an
  # error, as in the C++ program; stderr on one is nowhere to report, so the run goes on.
  set(stdout_full "^microimpact_f90: error: standard output: cannot write: No space left on device$")
  foreach(mode check help)
    set(args check ${deck})
    if(mode STREQUAL "help")
      set(args --help)
    endif()
    add_test(NAME files.fortran_${mode}_stdout_dev_full
             COMMAND ${CMAKE_COMMAND} "-DCMD=sh;-c;exec \"$0\" \"$@\" > /dev/full;${F90};${args}" -DEXPECT_RC=2
                     "-DEXPECT_REGEX=${stdout_full}" -P ${EXPECT_FAILURE})
  endforeach()
  # OUT or TRACE on the deck or on each other refused however named; descriptors appended to.
  add_test(NAME files.fortran_outputs
           COMMAND sh ${HERE}/fortran_outputs.sh ${F90} ${MICROIMPACT_DECKS_DIR}/cor_pf500_d035.nml
                   ${MICROIMPACT_DECKS_DIR}/traj_pf500_d035_v1.nml ${OUT}/fortran_outputs)
  add_test(NAME files.fortran_warning_stderr_dev_full
           COMMAND sh -c "exec \"$0\" check \"$1\" 2> /dev/full" ${F90} ${MICROIMPACT_DECKS_DIR}/cor_pf500_d035.nml)
  set_tests_properties(files.fortran_warning_stderr_dev_full PROPERTIES PASS_REGULAR_EXPRESSION "^valid\n$")
endif()
set(decks_dir -)
if(DEFINED MICROIMPACT_DECKS_DIR)
  set(decks_dir ${MICROIMPACT_DECKS_DIR})
endif()
add_test(NAME files.full_disk
         COMMAND sh ${HERE}/full_disk.sh ${MI} ${f90_arg} ${MICROIMPACT_CASES_DIR} ${decks_dir}
                             ${OUT}/full_disk ${PROJECT_SOURCE_DIR}/examples/fit)
set_tests_properties(files.full_disk PROPERTIES SKIP_RETURN_CODE 77)

get_property(_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_tests} PROPERTIES LABELS validity TIMEOUT 120)
