# Tests of microimpact-compare (label `compare`): it must pass what agrees and fail, with the
# right exit status and report, what does not. Fixtures: data/impact_fortran.txt and
# data/impact_cpp.csv hold the same table in the two formats (nulls, an outcome word column,
# integer steps/yielded columns); make_fixtures.cmake derives altered copies at test time
# with microimpact-perturb, and expect_exit.cmake checks each exit status and output.
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set(_compare $<TARGET_FILE:microimpact-compare>)
set(_fortran ${_data}/impact_fortran.txt)
set(_csv ${_data}/impact_cpp.csv)

add_test(NAME compare.make_fixtures
         COMMAND ${CMAKE_COMMAND} -DPERTURB=$<TARGET_FILE:microimpact-perturb> -DDATA=${_data}
                 -DOUT=${_work} -P ${CMAKE_CURRENT_SOURCE_DIR}/make_fixtures.cmake)
set_tests_properties(compare.make_fixtures PROPERTIES FIXTURES_SETUP microimpact_compare_data)

# Agreement: exit 0.
add_test(NAME compare.same_table_fortran_vs_csv
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=worst real: row 1, column v0\\[m/s\\]: A = 0.01, B = 0.01, 0 ulp.*verdict: PASS"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_csv})
add_test(NAME compare.same_table_csv_vs_fortran
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=A: .*impact_cpp.csv \\(csv, 5 rows, 17 columns\\).*B: .*\\(fortran, 5 rows"
                 -P ${_expect} -- ${_compare} ${_csv} ${_fortran})
add_test(NAME compare.same_file_fortran
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=verdict: PASS" -P ${_expect} -- ${_compare} ${_fortran} ${_fortran})
add_test(NAME compare.same_file_csv
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=verdict: PASS" -P ${_expect} -- ${_compare} ${_csv} ${_csv})
add_test(NAME compare.columns_in_other_order
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=verdict: PASS"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_data}/impact_cpp_reordered.csv)
add_test(NAME compare.no_data_rows
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=worst real: none.*verdict: PASS"
                 -P ${_expect} -- ${_compare} ${_work}/fortran_no_rows.txt ${_work}/cpp_no_rows.csv)

# Reals: 2 ULP is within the strict tier, 3 ULP is not.
add_test(NAME compare.real_plus2ulp_passes
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=worst real: row 3, column cor\\[-\\]: A = 0.50051318566625724, B = 0.50051318566625747, 2 ulp"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_cor_plus2ulp.csv)
add_test(NAME compare.real_minus2ulp_across_binade_passes
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=worst real: row 3, column v0\\[m/s\\]: A = 0.99999999999999978, B = 1, 2 ulp"
                 -P ${_expect} -- ${_compare} ${_work}/fortran_v0_minus2ulp.txt ${_csv})
add_test(NAME compare.real_zero_plus1ulp_passes
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=worst real: row 1, column cor\\[-\\]: A = 0, B = 4.9406564584124654e-324, 1 ulp"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_zero_plus1ulp.csv)
add_test(NAME compare.negative_zero_equals_zero
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=verdict: PASS"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_negative_zero.csv)
add_test(NAME compare.real_plus3ulp_fails
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=cor\\[-\\] +real +FAIL +max 3 ulp at row 3.*worst real: row 3, column cor\\[-\\]: A = 0.50051318566625724, B = 0.50051318566625758, 3 ulp, rel err 6.65e-16.*verdict: FAIL"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_cor_plus3ulp.csv)
add_test(NAME compare.real_minus3ulp_negative_value_fails
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=worst real: row 4, column W_damping\\[J\\]: A = -9.4956280313228255e-16, B = -9.4956280313228196e-16, 3 ulp"
                 -P ${_expect} -- ${_compare} ${_work}/fortran_wdamping_minus3ulp.txt ${_csv})
add_test(NAME compare.max_ulp_3_accepts_3ulp
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=verdict: PASS \\(custom tier \\(--max-ulp 3\\)"
                 -P ${_expect} -- ${_compare} --max-ulp 3 ${_fortran} ${_work}/cpp_cor_plus3ulp.csv)
add_test(NAME compare.max_ulp_0_rejects_2ulp
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=verdict: FAIL"
                 -P ${_expect} -- ${_compare} --max-ulp=0 ${_fortran} ${_work}/cpp_cor_plus2ulp.csv)
add_test(NAME compare.informational_reports_but_exits_0
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=3 ulp.*verdict: FAIL .*\\[informational: exit 0\\]"
                 -P ${_expect} -- ${_compare} --informational ${_fortran} ${_work}/cpp_cor_plus3ulp.csv)
add_test(NAME compare.quiet_prints_failing_columns_only
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=^  cor\\[-\\] +real +FAIL[^\n]*\nworst real: row 3"
                 -P ${_expect} -- ${_compare} --quiet ${_fortran} ${_work}/cpp_cor_plus3ulp.csv)

# Exact columns, nulls and NaN: any difference fails.
add_test(NAME compare.outcome_word_flipped_fails
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=outcome +word +FAIL +1 of 5 differ, first at row 3: rebound vs stick.*first exact mismatch: row 3, column outcome: A = rebound, B = stick"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_outcome_stick.csv)
add_test(NAME compare.integer_steps_changed_fails
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=steps +integer +FAIL +1 of 5 differ, first at row 1: 48931 vs 48932"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_steps_changed.csv)
add_test(NAME compare.null_replaced_by_number_fails
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=first exact mismatch: row 5, column cor\\[-\\]: A = 5.00000000000000000E-001, B = null"
                 -P ${_expect} -- ${_compare} ${_work}/fortran_null_to_number.txt ${_csv})
add_test(NAME compare.nan_never_matches
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=first exact mismatch: row 2, column cor\\[-\\]: A = NaN, B = nan"
                 -P ${_expect} -- ${_compare} ${_work}/fortran_nan.txt ${_work}/cpp_nan.csv)

# Nothing comparable: exit 2 with a one-line reason naming the file (and line).
add_test(NAME compare.row_count_differs
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: row counts differ: .*impact_fortran.txt has 5 data rows \\(last at line 15\\), .*cpp_one_row_short.csv has 4 data rows \\(last at line 14\\)"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_one_row_short.csv)
add_test(NAME compare.binary_file
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: .*microimpact-compare:1: not a text table \\(control byte 0x7f at offset 0\\)"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_compare})
add_test(NAME compare.empty_file
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: .*empty.txt: no table: the file is empty"
                 -P ${_expect} -- ${_compare} ${_work}/empty.txt ${_csv})
add_test(NAME compare.comments_only
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: .*comments_only.csv: no table"
                 -P ${_expect} -- ${_compare} ${_csv} ${_work}/comments_only.csv)
add_test(NAME compare.ragged_row
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: .*cpp_ragged.csv:12: ragged row: 18 fields, but 17 columns \\(line 10\\)"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_ragged.csv)
add_test(NAME compare.column_missing
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: columns differ: .*cpp_renamed_column.csv:10 lacks h_A\\[m\\]; .*impact_fortran.txt:10 lacks h_X\\[m\\]"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_renamed_column.csv)
add_test(NAME compare.prose_is_not_a_table
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: columns differ"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/prose.txt)
add_test(NAME compare.missing_file
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: .*does_not_exist.csv: cannot open file"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/does_not_exist.csv)
add_test(NAME compare.directory
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=is a directory"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_data})

# Usage.
add_test(NAME compare.usage_no_files
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=error: expected two files, got 0 \\(try --help\\)"
                 -P ${_expect} -- ${_compare})
add_test(NAME compare.usage_bad_max_ulp
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=--max-ulp needs a non-negative integer, not '-1'"
                 -P ${_expect} -- ${_compare} --max-ulp -1 ${_fortran} ${_csv})
add_test(NAME compare.usage_unknown_option
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=unknown option '--loose'"
                 -P ${_expect} -- ${_compare} --loose ${_fortran} ${_csv})
add_test(NAME compare.help
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=usage: microimpact-compare.*Exit status:"
                 -P ${_expect} -- ${_compare} --help)

# The physical tier (--physical): what rounding can do passes, what physics would notice fails.
set(_th ${_data}/thresholds_fortran.txt)
# phys(NAME EXPECT REGEX ARGS...): microimpact-compare --physical ARGS, exit status EXPECT.
function(phys name expect regex)
  add_test(NAME compare.physical.${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect} "-DREGEX=${regex}"
                   -P ${_expect} -- ${_compare} --physical ${ARGN})
endfunction()
phys(same_table 0 "tolerance: physical tier: state reals within 1e-9 relative.*verdict: PASS \\(physical tier: 85 cells"
     ${_fortran} ${_csv})
phys(cor_1e-10_passes 0 "cor\\[-\\] +real +ok +max [0-9]+ ulp at row 3 .*state: err 1e-10 at row 3 \\(tolerance 1e-9 of own value\\).*verdict: PASS"
     ${_fortran} ${_work}/cpp_cor_rel1e-10.csv)
phys(cor_2e-9_fails 1 "cor\\[-\\] +real +FAIL .*err 2e-09 at row 3.*1 of 4 > 1e-9.*worst real: row 3, column cor\\[-\\]:.*verdict: FAIL \\(physical tier: 1 of 85 cells outside tolerance: 1 real > their class's tolerance"
     ${_fortran} ${_work}/cpp_cor_rel2e-9.csv)
phys(energy_against_e_in_passes 0 "W_contact\\[J\\] +real +ok .*energy: err 7.0[0-9]*e-11 at row 3 \\(tolerance 1e-9 of E_in\\)"
     ${_fortran} ${_work}/cpp_wcontact_self1e-7.csv)
phys(energy_against_e_in_fails 1 "W_contact\\[J\\] +real +FAIL .*energy: err 7.0[0-9]*e-09 at row 3"
     ${_fortran} ${_work}/cpp_wcontact_self1e-5.csv)
phys(passes_zero_against_column_passes 0 "h_A\\[m\\] +real +ok .*passes zero: err 4.1[0-9]*e-10 at row 1 \\(tolerance 1e-9 of column's largest value\\)"
     ${_fortran} ${_work}/cpp_ha_self5e-9.csv)
phys(passes_zero_against_column_fails 1 "h_A\\[m\\] +real +FAIL .*passes zero: err 4.1[0-9]*e-09 at row 1"
     ${_fortran} ${_work}/cpp_ha_self5e-8.csv)
phys(outcome_flip_fails_without_thresholds 1 "outcome +word +FAIL +1 of 5 differ, first at row 2: rebound vs stick"
     ${_fortran} ${_work}/cpp_outcome_near_threshold.csv)
phys(outcome_flip_near_threshold_reported 0 "outcome +word +ok +identical; 1 difference in rows near a threshold \\(reported, not counted\\).*near a threshold: row 2, v0 = 0.10000000000000001, within 1e-6 of the threshold 0.10000001:.*near a threshold: 1 of 5 rows within 1e-6 of one of 2 thresholds.*verdict: PASS"
     --thresholds ${_th} ${_fortran} ${_work}/cpp_outcome_near_threshold.csv)
phys(outcome_flip_far_from_threshold_fails 1 "near a threshold: 0 of 5 rows.*verdict: FAIL"
     --thresholds ${_data}/thresholds_far.txt ${_fortran} ${_work}/cpp_outcome_near_threshold.csv)
phys(threshold_5e-7_passes 0 "v0\\[m/s\\] +real +ok .*threshold: err 5e-07 at row 2 \\(tolerance 1e-6 of own value\\)"
     ${_th} ${_work}/thresholds_rel5e-7.txt)
phys(threshold_2e-6_fails 1 "v0\\[m/s\\] +real +FAIL .*threshold: err 2e-06 at row 2"
     ${_th} ${_work}/thresholds_rel2e-6.txt)
phys(not_with_max_ulp 2 "--physical and --max-ulp are two tiers: give one" --max-ulp 3 ${_fortran} ${_csv})
phys(thresholds_not_a_thresholds_table 2 "impact_fortran.txt: --thresholds: not a thresholds table"
     --thresholds ${_fortran} ${_fortran} ${_csv})
add_test(NAME compare.physical.thresholds_needs_physical
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=--thresholds goes with --physical"
                 -P ${_expect} -- ${_compare} --thresholds ${_th} ${_fortran} ${_csv})
# The same changes fail the strict tier: the physical tier is the looser one.
add_test(NAME compare.physical.strict_rejects_cor_1e-10
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DREGEX=verdict: FAIL \\(strict tier"
                 -P ${_expect} -- ${_compare} ${_fortran} ${_work}/cpp_cor_rel1e-10.csv)

# The helper refuses what it cannot do rather than writing a wrong fixture.
add_test(NAME compare.perturb_refuses_null
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2 "-DREGEX=impact_fortran.txt:15: cell 'cor\\[-\\]' is not a finite real: 'null'"
                 -P ${_expect} -- $<TARGET_FILE:microimpact-perturb> ${_fortran} 5 cor[-] 1 ${_work}/unused.txt)

get_property(_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_tests} PROPERTIES LABELS compare)
list(REMOVE_ITEM _tests compare.make_fixtures)
set_tests_properties(${_tests} PROPERTIES FIXTURES_REQUIRED microimpact_compare_data)
