# Makes the altered copies of the fixture tables that the compare tests need, at test time:
#   cmake -DPERTURB=<microimpact-perturb> -DDATA=<tests/compare/data> -DOUT=<dir> -P make_fixtures.cmake
# Each copy differs from data/impact_fortran.txt or data/impact_cpp.csv in one thing only.
foreach(var PERTURB DATA OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "make_fixtures.cmake: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT}")
set(fortran "${DATA}/impact_fortran.txt")
set(csv "${DATA}/impact_cpp.csv")

# microimpact-perturb IN ROW COLUMN ULPS OUT | --set TEXT IN ROW COLUMN OUT; must succeed.
macro(perturb)
  execute_process(COMMAND "${PERTURB}" ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "microimpact-perturb ${ARGN}: exit status ${status}")
  endif()
endmacro()

# Reals moved by a few ULPs (row 3 cor[-] = 0.5005..., row 4 W_damping[J] < 0,
# row 3 v0[m/s] = 1.0 exactly, so -2 ULP crosses into the binade below).
perturb("${csv}" 3 "cor[-]" 3 "${OUT}/cpp_cor_plus3ulp.csv")
perturb("${csv}" 3 "cor[-]" 2 "${OUT}/cpp_cor_plus2ulp.csv")
perturb("${fortran}" 4 "W_damping[J]" -3 "${OUT}/fortran_wdamping_minus3ulp.txt")
perturb("${fortran}" 3 "v0[m/s]" -2 "${OUT}/fortran_v0_minus2ulp.txt")
perturb("${csv}" 1 "cor[-]" 1 "${OUT}/cpp_zero_plus1ulp.csv")

# Exact columns and nulls.
perturb(--set stick "${csv}" 3 outcome "${OUT}/cpp_outcome_stick.csv")
perturb(--set 48932 "${csv}" 1 steps "${OUT}/cpp_steps_changed.csv")
perturb(--set 5.00000000000000000E-001 "${fortran}" 5 "cor[-]" "${OUT}/fortran_null_to_number.txt")
perturb(--set -0.00000000000000000e+00 "${csv}" 1 "cor[-]" "${OUT}/cpp_negative_zero.csv")
perturb(--set NaN "${fortran}" 2 "cor[-]" "${OUT}/fortran_nan.txt")
perturb(--set nan "${csv}" 2 "cor[-]" "${OUT}/cpp_nan.csv")

# The physical tier: reals moved by a relative amount, an energy judged against E_in (row 3:
# E_in = 9e-16 J, W_contact = 6.3e-19 J), a quantity that passes zero against its column's
# largest value (h_A: 9.8e-10 m in row 3, 8.2e-11 m in row 1), an outcome flipped at a grid
# point near a threshold (row 2, v0 = 0.1; data/thresholds_fortran.txt has one at 0.1000001),
# thresholds moved by 5e-7 and 2e-6 relative.
perturb(--set 5.00513185716308540e-01 "${csv}" 3 "cor[-]" "${OUT}/cpp_cor_rel1e-10.csv")
perturb(--set 5.00513186667283616e-01 "${csv}" 3 "cor[-]" "${OUT}/cpp_cor_rel2e-9.csv")
perturb(--set 6.32252781465334747e-19 "${csv}" 3 "W_contact[J]" "${OUT}/cpp_wcontact_self1e-7.csv")
perturb(--set 6.32259040767245342e-19 "${csv}" 3 "W_contact[J]" "${OUT}/cpp_wcontact_self1e-5.csv")
perturb(--set 8.17119242094269516e-11 "${csv}" 1 "h_A[m]" "${OUT}/cpp_ha_self5e-9.csv")
perturb(--set 8.17119278864635249e-11 "${csv}" 1 "h_A[m]" "${OUT}/cpp_ha_self5e-8.csv")
perturb(--set stick "${csv}" 2 outcome "${OUT}/cpp_outcome_near_threshold.csv")
perturb(--set 1.00000060000005012E-001 "${DATA}/thresholds_fortran.txt" 2 "v0[m/s]" "${OUT}/thresholds_rel5e-7.txt")
perturb(--set 1.00000210000020004E-001 "${DATA}/thresholds_fortran.txt" 2 "v0[m/s]" "${OUT}/thresholds_rel2e-6.txt")

# Shapes and junk.
perturb(--set "4.0e-01,4.0e-01" "${csv}" 2 "cor[-]" "${OUT}/cpp_ragged.csv")
file(READ "${csv}" text)
string(REGEX REPLACE "[^\n]*\n$" "" short "${text}")  # drop the last row
file(WRITE "${OUT}/cpp_one_row_short.csv" "${short}")
string(REPLACE "h_A[m]" "h_X[m]" renamed "${text}")
file(WRITE "${OUT}/cpp_renamed_column.csv" "${renamed}")
# Header only, no data rows: each file cut after its column line.
macro(cut_after_line text line_start out_file)
  string(FIND "${text}" "${line_start}" newline)
  math(EXPR begin "${newline} + 1")
  string(SUBSTRING "${text}" ${begin} -1 rest)
  string(FIND "${rest}" "\n" length)
  math(EXPR cut "${begin} + ${length} + 1")
  string(SUBSTRING "${text}" 0 ${cut} head)
  file(WRITE "${out_file}" "${head}")
endmacro()
cut_after_line("${text}" "\nv0[m/s]," "${OUT}/cpp_no_rows.csv")
file(READ "${fortran}" text)
cut_after_line("${text}" "\n# columns:" "${OUT}/fortran_no_rows.txt")
file(WRITE "${OUT}/empty.txt" "")
file(WRITE "${OUT}/comments_only.csv" "# microimpact sweep (aborted before the header)\n")
file(WRITE "${OUT}/prose.txt" "This is not a table.\nIt only looks like text.\n")
