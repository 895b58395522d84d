# The microimpact command line (label `cli`): bad case files, bad flags and unwritable outputs
# fail with exit status 2, one line on stderr naming the file/key/flag and no output file
# left behind; good runs print what they promise. Test inputs are in data/.
set(MI $<TARGET_FILE:microimpact>)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
set(EXPECT_FAILURE ${PROJECT_SOURCE_DIR}/tests/cmake/expect_failure.cmake)
set(EXPECT_OUTPUT ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake)
file(MAKE_DIRECTORY ${OUT})

# cli_failure(NAME <test> REGEX <stderr regex> [NO_FILE <path>] [INPUT <stdin file>] COMMAND <args of microimpact>...)
function(cli_failure)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;REGEX;NO_FILE;INPUT" "COMMAND")
  string(REPLACE ";" "\\;" regex "^microimpact: error: ${arg_REGEX}")
  add_test(NAME cli.${arg_NAME}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};${arg_COMMAND}" -DEXPECT_RC=2
                   "-DEXPECT_REGEX=${regex}" "-DNO_FILES=${arg_NO_FILE}" "-DINPUT=${arg_INPUT}" -P ${EXPECT_FAILURE})
endfunction()

# cli_output(NAME <test> REGEX <stdout regex> [FILE <path> FILE_REGEX <regex>] [INPUT <stdin file>] COMMAND ...)
function(cli_output)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;REGEX;FILE;FILE_REGEX;INPUT" "COMMAND")
  set(file_args "")
  if(arg_FILE)
    set(file_args "-DFILE=${arg_FILE}" "-DFILE_REGEX=${arg_FILE_REGEX}")
  endif()
  add_test(NAME cli.${arg_NAME}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};${arg_COMMAND}" "-DEXPECT_REGEX=${arg_REGEX}"
                   ${file_args} "-DINPUT=${arg_INPUT}" -P ${EXPECT_OUTPUT})
endfunction()

# ---- case files that are not in the case-file language (docs/model.md section 1.3) -----
# name | the message (after "microimpact: error: ")
set(bad_files
  "unknown_key|.*unknown_key.toml:2:1: radius_um: unknown key \\(expected one of: radius, mass, "
  "wrong_type|.*wrong_type.toml:2:10: radius: expected a number, got a string$"
  "real_for_integer|.*real_for_integer.toml:2:12: n_points: expected an integer, got a floating-point number$"
  "syntax_error|.*syntax_error.toml:2:17: radius: unexpected text after the value$"
  "duplicate_key|.*duplicate_key.toml:3:1: radius: duplicate key, first set at line 1$"
  "table|.*table.toml:2:1: table headers are not allowed \\(a case file holds `key = value` lines only\\)$"
  "array|.*array.toml:1:18: yield_strength: expected a number, got an array \\(only velocities takes one\\)$"
  "binary_junk|.*binary_junk.toml:1:1: control character .x7f"
  # Found by fuzz/fuzz_case_reader: a debug assertion and undefined behaviour in toml++ 3.3.
  # The lexer refuses them before toml++ sees them.
  "fuzz_bracket_equals|.*fuzz_bracket_equals.toml:1:1: table headers are not allowed"
  "fuzz_non_ascii_value|.*fuzz_non_ascii_value.toml:1:10: non-ASCII character \\(case files are ASCII"
  "fuzz_hash_in_string|.*fuzz_hash_in_string.toml:2:42: non-ASCII character \\(case files are ASCII"
  "fuzz_multiline_string|.*fuzz_multiline_string.toml:1:23: non-ASCII character \\(case files are ASCII")
foreach(entry IN LISTS bad_files)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  cli_failure(NAME bad_file.${name} REGEX "${regex}" NO_FILE ${OUT}/bad_${name}.csv
              COMMAND sweep ${DATA}/${name}.toml --out ${OUT}/bad_${name}.csv)
endforeach()

# ---- the language at its edges (data/language/): every form that TOML or a Fortran namelist
# reads and the language does not has a message of its own; values at the edges of what both
# programs read alike are value errors with the same text (the numbers in the shortest form
# that reads back as the double read). Each file is also a validity.* test: the reader, the converter and the Fortran
# agree on it. (No semicolon or closing bracket in an entry: "." stands for them.)
set(language_refused
  "hex_integer|:2:12: n_points: hexadecimal integers \\(0x\\) are not allowed: write the number in decimal$"
  "octal_integer|:2:12: n_points: octal integers \\(0o\\) are not allowed: write the number in decimal$"
  "binary_integer|:2:12: n_points: binary integers \\(0b\\) are not allowed: write the number in decimal$"
  "digit_separator|:2:13: n_points: digit separators \\(_\\) are not allowed in a number$"
  "leading_zeros|:2:12: n_points: leading zeros are not allowed in a number$"
  "integer_too_large|:2:13: max_steps: integer out of the 64-bit range \\(-9223372036854775808 to 9223372036854775807\\)$"
  "integer_most_negative|: n_hertz: must be an integer >= 50 \\(got -9223372036854775808\\): fewer steps"
  "integer_negative_zero|: mass: must be a finite number > 0 \\(got -0\\)$"
  "capitalised_inf|:2:18: yield_strength: infinity and NaN are written inf and nan, in lower case$"
  "capitalised_nan|:2:11: damping: infinity and NaN are written inf and nan, in lower case$"
  "plus_inf|: yield_strength: must be a finite number > 0 \\(got inf\\)$"
  "minus_nan|: damping: must be a finite number >= 0 \\(got nan\\)$"
  "plus_nan|: hamaker: must be a finite number >= 0 \\(got nan\\)$"
  "float_overflow|:2:18: yield_strength: beyond the range of a double \\(the largest is 1\\.7976931348623157e308\\)$"
  "float_underflow|:2:11: hamaker: too small for a double: it would round to 0 \\(the smallest is 4\\.9e-324\\)$"
  "below_half_smallest_subnormal|:2:11: hamaker: too small for a double: it would round to 0"
  "above_half_smallest_subnormal|: hamaker: must be a finite number >= 0 \\(got -5e-324\\)$"
  "smallest_subnormal|: hamaker: must be a finite number >= 0 \\(got -5e-324\\)$"
  "subnormal|: hamaker: must be a finite number >= 0 \\(got -1e-320\\)$"
  "largest_double|: young: must be a finite number > 0 \\(got -1\\.7976931348623157e\\+308\\)$"
  "long_mantissa|: radius: must be a finite number > 0 \\(got -6e-07\\)$"
  "mantissa_near_halfway|: radius: must be a finite number > 0 \\(got -6\\.000000000000001e-07\\)$"
  "number_too_long|:2:10: radius: a number of more than 64 characters$"
  "leading_dot|:2:11: damping: a number needs a digit before the decimal point \\(0\\.5, not \\.5\\)$"
  "trailing_dot|:2:12: damping: a number needs a digit after the decimal point \\(5\\.0, not 5\\.\\)$"
  "fortran_d_exponent|:2:11: damping: `0\\.5d0` is not a value \\(numbers are written as 120, "
  "escape_sequence|:3:19: adhesion_law: escape sequences \\(.\\) are not allowed in a string$"
  "literal_string|:2:16: adhesion_law: literal strings \\('...'\\) are not allowed: write the string in double quotes$"
  "multiline_string|:2:16: adhesion_law: multi-line strings are not allowed in a case file$"
  "trailing_blank_string|:2:16: adhesion_law: a string may not begin or end with a blank$"
  "leading_blank_string|:2:16: adhesion_law: a string may not begin or end with a blank$"
  "long_string|:2:16: adhesion_law: a string of more than 64 characters$"
  "string_of_64|: adhesion_law: unknown value \"x+\" \\(expected \"tomas\" or \"plastic-core\"\\)$"
  "empty_string|: adhesion_law: unknown value \"\" \\(expected \"tomas\" or \"plastic-core\"\\)$"
  "namelist_characters_in_string|: adhesion_law: unknown value \"a/b&c!d,e.f'g\\$h\" \\(expected "
  "hash_in_string|: adhesion_law: unknown value \"tomas#x\" \\(expected "
  "doubled_quote|:2:20: adhesion_law: unexpected text after the value$"
  "tab_in_string|:2:22: adhesion_law: tabs are not allowed in a string$"
  "bare_word|:2:16: adhesion_law: `tomas` is not a value \\(numbers are written as "
  "quoted_key|:2:1: quoted keys are not allowed: write the key bare \\(radius = \\.\\.\\.\\)$"
  "dotted_key|:2:9: particle: dotted keys are not allowed \\(a case file is flat\\)$"
  "upper_case_key|:2:1: Radius: unknown key \\(keys are lower case: radius\\)$"
  "keys_differing_in_case|:3:1: RADIUS: unknown key \\(keys are lower case: radius\\)$"
  "key_without_value|:2:10: damping: missing value after `=`$"
  "key_without_equals|:2:9: damping: expected `=` after the key$"
  "value_without_key|:2:1: expected a key \\(a name such as radius\\), a comment \\(#\\) or a blank line$"
  "namelist_group|:2:1: expected a key "
  "trailing_text|:2:15: damping: unexpected text after the value$"
  "namelist_slash|:2:15: damping: unexpected text after the value$"
  "fortran_comment|:2:15: damping: unexpected text after the value \\(comments start with #\\)$"
  "repeat_count|:2:12: damping: unexpected text after the value$"
  "null_value|:2:11: damping: expected a value: a number, or a string in double quotes$"
  "two_per_line|:2:14: damping: unexpected text after the value$"
  "lone_cr|:2:14: control character .x0d \\(a case file holds printable text, blanks and tabs\\)$"
  "nul_byte|:2:14: control character .x00 "
  "byte_order_mark|:1:1: non-ASCII character \\(case files are ASCII"
  "non_ascii_trailing_comment|:2:18: non-ASCII character \\(case files are ASCII"
  "invalid_utf8_comment|:1:3: invalid UTF-8 in a comment$"
  "boolean|:2:11: damping: booleans are not allowed$"
  "date|:2:6: v0: dates and times are not allowed$"
  "inline_table|:2:10: radius: inline tables are not allowed \\(a case file is flat\\)$"
  # Arrays, for the key velocities only (a "." stands for a bracket).
  "array_unterminated|:2:14: velocities: unterminated array \\(the closing . is missing\\)$"
  "array_empty|:2:14: velocities: empty arrays are not allowed \\(a list holds at least 2 velocities\\)$"
  "array_nested|:2:15: velocities: nested arrays are not allowed$"
  "array_string|:2:20: velocities: an array holds numbers only \\(velocities = .0\\.1, 0\\.5, 2.\\)$"
  "array_missing_comma|:2:19: velocities: expected `,` or `.` after a number in an array$"
  "array_double_comma|:2:19: velocities: expected a number before `,`$"
  "array_repeat_count|:2:16: velocities: expected `,` or `.` after a number in an array$"
  "array_trailing_text|:2:23: velocities: unexpected text after the value$"
  "array_non_ascii_comment|:3:5: non-ASCII character \\(case files are ASCII, and inside an array its comments too\\)$"
  "velocities_scalar|:2:14: velocities: expected an array of velocities \\(velocities = .0\\.1, 0\\.5, 2.\\), got a floating-point number$")
foreach(entry IN LISTS language_refused)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  cli_failure(NAME language.${name} REGEX ".*language/${name}.toml${regex}"
              COMMAND check ${DATA}/language/${name}.toml)
endforeach()
foreach(name signs_and_exponents crlf comments_and_blanks non_ascii_comment_line array_multiline)
  cli_output(NAME language.${name} REGEX "^valid\n$" COMMAND check ${DATA}/language/${name}.toml)
endforeach()

cli_failure(NAME missing_case_file REGEX ".*no_such_case.toml: cannot open: No such file or directory$"
            NO_FILE ${OUT}/missing.csv COMMAND sweep ${DATA}/no_such_case.toml --out ${OUT}/missing.csv)
cli_failure(NAME case_file_is_directory REGEX ".*data: cannot open: is a directory$"
            COMMAND run ${DATA} --v0 1)

# ---- valid TOML, invalid values: the rules and messages of docs/model.md section 1.4
# The numbers in the shortest form that reads back as the values in the files (docs/model.md section 1.4). (No "]" or ";" in an entry: CMake
# would not split the list after it.)
set(invalid_cases
  "radius_negative|radius: must be a finite number > 0 \\(got -1e-06\\)$"
  "radius_too_large|radius: must be <= 1e-3 m: the contact model is for micro-particles \\(got 1\\)$"
  "radius_nan|radius: must be a finite number > 0 \\(got nan\\)$"
  "mass_zero|mass: must be a finite number > 0 \\(got 0\\)$"
  "poisson_too_large|poisson: must be in \\(-1, 0\\.5\\) \\(got 0\\.5\\)$"
  "substrate_poisson_small|substrate_poisson: must be in \\(-1, 0\\.5\\) \\(got -1\\)$"
  "substrate_young_inf|substrate_young: must be a finite number > 0 \\(got -inf\\)$"
  "adhesion_force_negative|adhesion_force: must be a finite number >= 0 \\(got "
  "hamaker_negative|hamaker: must be a finite number >= 0 \\(got "
  "damping_negative|damping: must be a finite number >= 0 \\(got -0\\.15\\)$"
  "yield_strength_zero|yield_strength: must be a finite number > 0 \\(got 0\\)$"
  "tail_eps_zero|tail_eps: must be in \\(0, 1. \\(got 0\\)$"
  "tail_eps_large|tail_eps: must be in \\(0, 1. \\(got 1\\.5\\)$"
  "n_hertz_too_coarse|n_hertz: must be an integer >= 50 \\(got 49\\): fewer steps per Hertz contact time cannot resolve the contact$"
  "max_steps_negative|max_steps: must be an integer >= 1 \\(got -5\\)$"
  "n_points_one|n_points: must be an integer >= 2 \\(got 1\\)$"
  "v_range_reversed|v_max: must be greater than v_min \\(got 0\\.01 <= 50\\)$"
  "v0_negative|v0: must be a finite number > 0 \\(got -1\\)$"
  "adhesion_law_unknown|adhesion_law: unknown value \"johnson\" \\(expected \"tomas\" or \"plastic-core\"\\)$"
  "v_max_absurd|v_max: an impact at 1e\\+06 m/s would overlap by about [0-9.]+e-0[0-9] m > R/2 = 3e-07 m. the contact model needs h << R$"
  "v_max_absurd_plastic|v_max: an impact at 2000 m/s would overlap by about [0-9.]+e-0[0-9] m > R/2 = 3e-07 m"
  "two_errors|radius: must be a finite number > 0"
  # The law's remedies (docs/model.md section 1.4), one file per branch: yield_strength above
  # 1.5 p_vdW (p_vdW for "plastic-core"), hamaker or the surface energy that set it below the
  # bound, "plastic-core" where kappa_p < 1, no yield strength beyond 1e12 Pa.
  "kappa_tomas|yield_strength: kappa_p = p_vdW/p_f = 44\\.977683578805745 must be < 2/3 for adhesion_law \"tomas\". valid with yield_strength > 67466525\\.36820862 Pa, or hamaker < 4\\.766808402312407e-22 J$"
  "kappa_plastic_core|yield_strength: kappa_p = p_vdW/p_f = 1\\.1244420894701437 must be < 1 for adhesion_law \"plastic-core\". valid with yield_strength > 44977683\\.578805745 Pa, or hamaker < 2\\.8600850413874446e-20 J$"
  "kappa_tomas_plastic_core_named|yield_strength: kappa_p = p_vdW/p_f = 0\\.7496280596467624 must be < 2/3 for adhesion_law \"tomas\". valid with yield_strength > 67466525\\.36820862 Pa, or hamaker < 2\\.8600850413874446e-20 J, or adhesion_law = \"plastic-core\" \\(which needs kappa_p < 1\\)$"
  "kappa_surface_energy|yield_strength: kappa_p = p_vdW/p_f = 5\\.9523809523809526 must be < 2/3 for adhesion_law \"tomas\". valid with yield_strength > 892857142\\.8571429 Pa, or surface_energy < 0\\.005599999999999999 J/m\\^2$"
  "kappa_work_of_adhesion|yield_strength: kappa_p = p_vdW/p_f = 2\\.9761904761904763 must be < 2/3 for adhesion_law \"tomas\". valid with yield_strength > 446428571\\.42857146 Pa, or work_of_adhesion < 0\\.011199999999999998 J/m\\^2$"
  "kappa_hamaker_given|yield_strength: kappa_p = p_vdW/p_f = 1\\.3985598127738104 must be < 2/3 for adhesion_law \"tomas\". valid with yield_strength > 209783971\\.91607156 Pa, or hamaker < 4\\.7668084023124075e-20 J$"
  "kappa_no_yield_strength|yield_strength: kappa_p = p_vdW/p_f = 530516\\.4769729846 must be < 2/3 for adhesion_law \"tomas\". valid with hamaker < 1\\.256637061435917e-23 J$"
  # The valid ranges beyond "> 0" (docs/model.md section 1.4).
  "radius_tiny|radius: must be >= 1e-9 m: below a nanometre the continuum contact model does not hold \\(got 1e-10\\)$"
  "density_light|density: must be >= 1 kg/m\\^3: lighter than any solid \\(got 0\\.5\\)$"
  "density_heavy|density: must be <= 1e5 kg/m\\^3: denser than any solid \\(got 2e\\+05\\)$"
  "radius2_large|radius2: must be <= 1 m: for a larger body give no radius2 \\(a plane\\) \\(got 2\\)$"
  "mass2_light|mass2: implies a density of 2\\.387[0-9]*e-13 kg/m\\^3 for a radius of 1e-06 m, outside the range of solids"
  "young_soft|young: must be >= 1e3 Pa: softer than any solid \\(got 100\\)$"
  "substrate_young_stiff|substrate_young: must be <= 1e13 Pa: stiffer than any solid"
  "a0_small|a0: must be >= 1e-11 m: a0 is an atomic distance"
  "a0_large|a0: must be <= 1e-8 m: a0 is an atomic distance"
  "hamaker_large|hamaker: must be <= 1e-17 J: Hamaker constants of solids are 1e-21 to 1e-18 J"
  "yield_strength_large|yield_strength: must be <= 1e12 Pa: stronger than any solid"
  "damping_large|damping: must be <= 2: with stronger Tsuji damping the contact does not end"
  "tail_eps_tiny|tail_eps: must be >= 1e-4: a tail reaching beyond 99 a0 has no physical basis"
  "n_hertz_huge|n_hertz: must be an integer <= 100000000: finer steps only cost time \\(got 200000000\\)$"
  "n_gap_huge|n_gap: must be an integer <= 100000000: finer steps only cost time \\(got 200000000\\)$"
  "max_steps_huge|max_steps: must be an integer <= 1000000000000: a longer impact runs for days \\(got 2000000000000\\)$"
  "max_steps_int64_max|max_steps: must be an integer <= 1000000000000: a longer impact runs for days \\(got 9223372036854775807\\)$"
  "n_points_huge|n_points: must be an integer <= 1000000: a longer sweep runs for days \\(got 2000000\\)$"
  "v_min_tiny|v_min: must be >= 1e-100 m/s: below, E_in = m v0\\^2/2 leaves the range of doubles"
  "v0_tiny|v0: must be >= 1e-100 m/s: below, E_in = m v0\\^2/2 leaves the range of doubles"
  # The velocity grids (docs/model.md section 6.1); a list's velocity i is velocities[i] ("." for a bracket).
  "velocities_descending|velocities.3.: must be greater than the velocity before it \\(got 0\\.2 <= 0\\.5\\)$"
  "velocities_repeated|velocities.3.: must be greater than the velocity before it \\(got 0\\.5 <= 0\\.5\\)$"
  "velocities_one|velocities: must hold at least 2 velocities \\(got 1\\)$"
  "velocities_negative|velocities.1.: must be a finite number > 0 \\(got -0\\.5\\)$"
  "velocities_tiny|velocities.1.: must be >= 1e-100 m/s: below, E_in = m v0\\^2/2 leaves the range of doubles \\(got 1e-101\\)$"
  "velocities_inf|velocities.2.: must be a finite number > 0 \\(got inf\\)$"
  "velocities_absurd|velocities.3.: an impact at 1e\\+06 m/s would overlap by about [0-9.]+e-0[0-9] m > R/2 = 3e-07 m. the contact model needs h << R$"
  "velocities_with_v_min|velocities: cannot be given together with v_min: a list is the whole grid$"
  "velocities_with_v_max|velocities: cannot be given together with v_max: a list is the whole grid$"
  "velocities_with_n_points|velocities: cannot be given together with n_points: a list is the whole grid$"
  "velocities_with_grid|velocities: cannot be given together with grid: a list is the whole grid$"
  "grid_unknown|grid: unknown value \"geometric\" \\(expected \"log\" or \"linear\"\\)$"
  "grid_linear_empty_range|v_max: must be greater than v_min \\(got 1 <= 1\\)$"
  # The literature's keys (docs/model.md section 1.5): refused with the keys they replace.
  "effective_modulus_with_young|effective_modulus: cannot be given together with young: E_star = 2 effective_modulus replaces young, poisson, substrate_young and substrate_poisson$"
  "effective_modulus_with_substrate_poisson|effective_modulus: cannot be given together with substrate_poisson: E_star = 2 effective_modulus replaces"
  "effective_modulus_small|effective_modulus: must be >= 1e3 Pa: softer than any solid \\(got 10\\)$"
  "surface_energy_with_adhesion_force|surface_energy: cannot be given together with adhesion_force: the pull_off rule sets adhesion_force from it$"
  "work_of_adhesion_with_adhesion_force|work_of_adhesion: cannot be given together with adhesion_force: the pull_off rule sets adhesion_force from it$"
  "work_of_adhesion_with_surface_energy|work_of_adhesion: cannot be given together with surface_energy: w = 2 gamma$"
  "pull_off_without_energy|pull_off: needs surface_energy or work_of_adhesion$"
  "surface_energy_without_pull_off|surface_energy: needs pull_off \\(\"dmt\", \"jkr\" or \"tomas\"\\)$"
  "pull_off_unknown|pull_off: unknown value \"JKR\" \\(expected \"dmt\", \"jkr\" or \"tomas\"\\)$"
  "surface_energy_negative|surface_energy: must be a finite number >= 0 \\(got -0\\.004\\)$"
  "work_of_adhesion_large|work_of_adhesion: must be <= 20 J/m\\^2: twice the surface energy of a solid \\(0\\.01 to 5 J/m\\^2\\) \\(got 30\\)$"
  "restitution_with_damping|restitution: cannot be given together with damping: it sets damping to the alpha_d of that COR$"
  "restitution_small|restitution: must be >= 0\\.001867442731708021, the COR of damping = 2: a smaller one needs a damping beyond its valid range \\(docs/model\\.md section 3\\.4\\) \\(got 0\\.001\\)$"
  "restitution_zero|restitution: must be in \\(0, 1. \\(got 0\\)$"
  "surface_energy_implied_hamaker|surface_energy: implies hamaker = 24 pi a0\\^2 gamma > 1e-17 J, beyond the Hamaker constants of solids \\(give hamaker\\) \\(got 5\\)$")
foreach(entry IN LISTS invalid_cases)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  cli_failure(NAME invalid_case.${name} REGEX ".*invalid/${name}.toml: ${regex}"
              NO_FILE ${OUT}/invalid_${name}.csv
              COMMAND sweep ${DATA}/invalid/${name}.toml --out ${OUT}/invalid_${name}.csv)
endforeach()

# The same files through the Fortran reference (decks generated from them): the same words
# and the same numbers as values (message_values.py: the Fortran writes ES24.16E3 and ES10.3,
# the C++ the shortest form). The comparer's own test: one number or one word off fails.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.message_values_comparer
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/message_values.py --self-test)
else()
  add_test(NAME cli.message_values_comparer COMMAND ${CMAKE_COMMAND} -E echo "SKIP: no python3")
  set_tests_properties(cli.message_values_comparer PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP")
endif()
if(MICROIMPACT_WITH_FORTRAN)
  file(MAKE_DIRECTORY ${OUT}/same_message)
  foreach(entry IN LISTS invalid_cases)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 name)
    add_test(NAME cli.same_message_as_fortran.${name}
             COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DF90=$<TARGET_FILE:microimpact_f90> -DPYTHON=${Python3_EXECUTABLE}
                     -DCASE=${DATA}/invalid/${name}.toml -DWORK=${OUT}/same_message
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/same_message.cmake)
    if(NOT Python3_Interpreter_FOUND)
      set_tests_properties(cli.same_message_as_fortran.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP")
    endif()
  endforeach()
endif()

# ---- check and deck: a verdict without simulating; the Fortran's deck of a case file ------
cli_output(NAME check_valid REGEX "^valid\n$" COMMAND check ${MICROIMPACT_CASES_DIR}/traj_pf500_d000_v1.toml)
# --keys: the key table (python.case checks it against _core.KEYS), no case.
cli_output(NAME check_keys REGEX "^# key\tunit\tdefault\tvalid\tmeaning\nradius\tm\t6e-07\t\\[1e-9, 1e-3\\]\t[^\t\n]+\n.*\nrestitution\t-\tabsent\t\\[0\\.00186744273170[0-9]*, 1\\]; .*\ntwisting_marshall\t"
           COMMAND check --keys)
cli_failure(NAME check_keys_with_case REGEX "check: CASE excludes --keys" COMMAND check --keys ${DATA}/tiny.toml)
cli_failure(NAME check_without_case REGEX "check: CASE is required \\(or --keys\\)$" COMMAND check)
# What the literature's keys set (docs/model.md section 1.5): E_star = 2 * 38.6e9; F_H0 = 2 pi R w.
cli_output(NAME check_literature_derived
           REGEX "^valid\n  E_star = 7\\.72000000000000000e\\+10 Pa \\(2 effective_modulus\\)\n  adhesion_force = 3\\.0159289474462[0-9]+e-08 N \\(pull_off \"dmt\": 2 pi R w\\)\n  hamaker = [0-9.e+-]+ J \\(24 pi a0\\^2 gamma\\)\n  gamma = (4\\.0000000000000|3\\.9999999999999)[0-9]+e-03 J/m\\^2 [^\n]+\n  kappa_p = [0-9.e+-]+ - \\(p_vdW / p_f\\)\n$"
           COMMAND check ${MICROIMPACT_CASES_DIR}/literature/cor_dmt_pf500_d015.toml)
cli_failure(NAME check_v0_guard REGEX ".*v0_absurd.toml: v0: an impact at 1e\\+06 m/s would overlap"
            COMMAND check ${DATA}/v0_absurd.toml)
cli_failure(NAME check_v_max_guard REGEX ".*v_max_absurd.toml: v_max: an impact at 1e\\+06 m/s"
            COMMAND check ${DATA}/invalid/v_max_absurd.toml)
cli_output(NAME deck_to_stdout
           REGEX "^! generated from [^\n]*cor_pf500_d035.toml by microimpact deck. do not edit\n&case\n  yield_strength = 500e6\n  damping = 0\\.35\n/\n$"
           COMMAND deck ${MICROIMPACT_CASES_DIR}/cor_pf500_d035.toml)
# The value texts as written, nothing computed (gfortran reads each form as the C++ does).
cli_output(NAME deck_copies_value_texts FILE ${OUT}/signs_and_exponents.nml
           FILE_REGEX "\n&case\n  damping = \\+0\\.15\n  n_points = \\+12\n  yield_strength = \\+5E\\+08\n  radius = 6e-07\n  max_steps = \\+1000000000000\n/\n$"
           COMMAND deck ${DATA}/language/signs_and_exponents.toml --out ${OUT}/signs_and_exponents.nml)
cli_output(NAME deck_copies_strings FILE ${OUT}/namelist_characters.nml
           FILE_REGEX "\n  adhesion_law = \"a/b&c!d,e.f'g\\$h\"\n/\n$"
           COMMAND deck ${DATA}/language/namelist_characters_in_string.toml --out ${OUT}/namelist_characters.nml)
# Values are the Fortran's to check: a negative radius makes a deck.
cli_output(NAME deck_does_not_check_values REGEX "\n  radius = -1e-6\n/\n$"
           COMMAND deck ${DATA}/invalid/radius_negative.toml)
cli_failure(NAME deck_refuses_what_the_reader_refuses
            REGEX ".*hex_integer.toml:2:12: n_points: hexadecimal integers \\(0x\\) are not allowed"
            NO_FILE ${OUT}/hex_integer.nml COMMAND deck ${DATA}/language/hex_integer.toml --out ${OUT}/hex_integer.nml)
cli_failure(NAME deck_out_missing_directory REGEX ".*/no_such_dir/x.nml: cannot write: directory "
            NO_FILE ${OUT}/no_such_dir/x.nml COMMAND deck ${DATA}/tiny.toml --out ${OUT}/no_such_dir/x.nml)

# ---- valid case files ----------------------------------------------------------------
cli_output(NAME empty_case_runs REGEX "\"outcome\": \"rebound\""
           COMMAND run ${DATA}/empty.toml --v0 1 --json)
cli_output(NAME integers_accepted_for_reals REGEX "\"outcome\": \"rebound\""
           COMMAND run ${DATA}/integers_for_reals.toml --v0 1 --json)
# E* = E / (1 - nu^2) = 150e9 / 0.9711 = 1.5446400988569663e11 when the substrate follows
# the overridden particle (it would be 1.03 e11 with the default substrate).
cli_output(NAME substrate_follows_particle FILE ${OUT}/young_override.csv
           FILE_REGEX "\n# E_star\\[Pa\\] = 1\\.5446400988569[0-9]+e\\+11\n"
           COMMAND sweep ${DATA}/young_override.toml --out ${OUT}/young_override.csv)
cli_output(NAME run_traj_json REGEX "^{\n.*\"outcome\": \"rebound\",\n.*\"W_adhesion\": [-0-9.e]+,\n  \"failure\": null,\n  \"provenance\": {\n    \"program\": \"microimpact\",\n    \"version\": \"[0-9.]+\",\n.*\"inputs\": {\n      \"radius\": 6e-07,\n.*\"v0\": 1\n    }\n  }\n}\n$"
           COMMAND run ${MICROIMPACT_CASES_DIR}/traj_pf500_d000_v1.toml --json)
cli_output(NAME run_readable REGEX "outcome +rebound\n.*COR +0\\.69[0-9]+.*E_in +9e-16 J"
           COMMAND run ${MICROIMPACT_CASES_DIR}/traj_pf500_d000_v1.toml)
cli_output(NAME run_trace FILE ${OUT}/trace.csv
           FILE_REGEX "\nstep,t\\[s\\],h\\[m\\],v\\[m/s\\],F\\[N\\],F_d\\[N\\],branch\n0,0\\.00000000000000000e\\+00,0\\.00000000000000000e\\+00,1\\.00000000000000000e\\+00,-5\\.0[0-9]+e-09,0\\.00000000000000000e\\+00,A\n"
           COMMAND run ${DATA}/empty.toml --v0 1 --trace ${OUT}/trace.csv)
cli_output(NAME thresholds_json REGEX "\"yield_velocity\": 0\\.1[0-9]+,"
           COMMAND thresholds ${DATA}/small.toml --json --jobs 2)
# Every impact's warning in the JSON (stderr: their summary), here 2 of the 3 of the grid.
cli_output(NAME thresholds_json_warnings
           REGEX "\"warnings\": \\[\n    {\"kind\": \"large_overlap\", \"v0\": 22\\.36[0-9]+, \"value\": 3\\.09[0-9]+e-08, \"limit\": 3e-08},\n    {\"kind\": \"large_overlap\", \"v0\": 50, \"value\": 6\\.9[0-9]+e-08, \"limit\": 3e-08}\n  \\],\n  \"provenance\""
           COMMAND thresholds ${PROJECT_SOURCE_DIR}/tests/guards/data/paper_fast.toml --json)
cli_output(NAME thresholds_csv FILE ${OUT}/thresholds.csv
           FILE_REGEX "\nkind,v0\\[m/s\\],coincides_with_yield,from,to\nyield,1\\.[0-9]+e-01,0,elastic,yielded\nsticking,[0-9.]+e-0[0-9],0,stick,rebound\n$"
           COMMAND thresholds ${DATA}/small.toml --out ${OUT}/thresholds.csv)
# Every paper curve's thresholds with at most a third of the bisection's impacts, each within
# 1e-6 relative of the bisection's (issue 23; the table in docs/performance.md).
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.thresholds_impacts
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_threshold_impacts.py ${MI}
                   ${MICROIMPACT_CASES_DIR})
else()
  add_test(NAME cli.thresholds_impacts COMMAND ${CMAKE_COMMAND} -E echo "SKIP: no python3")
  set_tests_properties(cli.thresholds_impacts PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP")
endif()
cli_output(NAME sweep_csv FILE ${OUT}/sweep.csv
           FILE_REGEX "^# microimpact sweep\n# program: microimpact [0-9.]+, C\\+\\+ port, reference integrator\n# case: [^\n]*tiny.toml\n(# input: [a-z_0-9]+(\\[[^]\n]+\\])? = [^\n]+\n)+# E_star\\[Pa\\] = [^\n]+\n(# [^\n]+\n)*v0\\[m/s\\],cor\\[-\\],outcome,yielded,h_U\\[m\\],F_U\\[N\\],F_HA\\[N\\],h_A\\[m\\],contact_time\\[s\\],steps,E_in\\[J\\],E_out\\[J\\],W_damping\\[J\\],W_contact\\[J\\],W_contact_closed_form\\[J\\],W_plastic\\[J\\],W_adhesion\\[J\\]\n5\\.00000000000000000e-01,[^\n]+\n1\\.00000000000000000e\\+00,[^\n]+\n$"
           COMMAND sweep ${DATA}/tiny.toml --out ${OUT}/sweep.csv)
add_test(NAME cli.sweep_jobs_do_not_change_results
         COMMAND ${CMAKE_COMMAND} "-DCMD_A=${MI};sweep;${DATA}/small.toml;--jobs;1"
                 "-DCMD_B=${MI};sweep;${DATA}/small.toml;--jobs;3"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_output.cmake)

# ---- the command line itself ---------------------------------------------------------
cli_output(NAME help REGEX "Subcommands:\n +run +[^\n]+\n +sweep +[^\n]+\n +thresholds +[^\n]+\n +reproduce +.*docs/"
           COMMAND --help)
foreach(sub run sweep thresholds reproduce check deck scatter fit)
  cli_output(NAME help_${sub} REGEX "Usage: microimpact ${sub} .*Exit status" COMMAND ${sub} --help)
endforeach()
cli_output(NAME version REGEX "^microimpact ${PROJECT_VERSION}\n$" COMMAND --version)

set(tiny ${DATA}/tiny.toml)
# The range of --v0 is study's check_impact, the key v0's rule (validate_speed), named --v0.
foreach(v0 fast 0 -1 nan inf 1e-101)
  if(v0 STREQUAL "fast")
    set(regex "--v0: not a number: \"fast\"$")
  elseif(v0 STREQUAL "1e-101")
    set(regex ".*tiny.toml: --v0: must be >= 1e-100 m/s: below, E_in = m v0\\^2/2 leaves the range of doubles \\(got 1e-101\\)$")
  else()
    set(regex ".*tiny.toml: --v0: must be a finite number > 0 \\(got ${v0}\\)$")
  endif()
  cli_failure(NAME bad_v0_${v0} REGEX "${regex}" NO_FILE ${OUT}/v0_${v0}.csv
              COMMAND run ${tiny} --v0 ${v0} --out ${OUT}/v0_${v0}.csv)
endforeach()
# --v0 is a number of the case-file language, as V0 of the Fortran (tests/fortran).
foreach(entry IN LISTS MICROIMPACT_V0_NOT_NUMBERS)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 text)
  literal_regex("${text}" regex)
  cli_failure(NAME v0_text.${name} REGEX "--v0: not a number: \"${regex}\"$" NO_FILE ${OUT}/v0_text.csv
              COMMAND run ${tiny} --v0 "${text}" --out ${OUT}/v0_text.csv)
endforeach()
# The velocity guard of docs/model.md also applies to the impact velocity of `run`.
cli_failure(NAME v0_absurd_flag REGEX ".*tiny.toml: --v0: an impact at 1e\\+06 m/s would overlap by about .* > R/2"
            COMMAND run ${tiny} --v0 1e6)
cli_failure(NAME v0_absurd_key REGEX ".*v0_absurd.toml: v0: an impact at 1e\\+06 m/s would overlap by about .* > R/2"
            COMMAND run ${DATA}/v0_absurd.toml)
cli_failure(NAME v0_missing REGEX "--v0: not given, and .*tiny.toml has no v0 key$" COMMAND run ${tiny})
cli_failure(NAME unknown_flag REGEX "run: .*--frobnicate" COMMAND run ${tiny} --v0 1 --frobnicate)
cli_failure(NAME unknown_subcommand REGEX "unknown subcommand \"swep\"" COMMAND swep ${tiny})
cli_failure(NAME no_subcommand REGEX "A subcommand is required" COMMAND)
cli_failure(NAME missing_case_argument REGEX "sweep: CASE is required" COMMAND sweep)
cli_failure(NAME unknown_integrator REGEX "run: --integrator: rk4 not in" COMMAND run ${tiny} --v0 1 --integrator rk4)
cli_failure(NAME trace_needs_reference REGEX "--trace: only available with --integrator reference \\(the trace is of the fixed-step scheme\\)$"
            NO_FILE ${OUT}/adaptive_trace.csv
            COMMAND run ${tiny} --v0 1 --integrator adaptive --trace ${OUT}/adaptive_trace.csv)
cli_failure(NAME jobs_negative REGEX "--jobs: must be an integer from 0 \\(all cores\\) to [0-9]+ \\(got -1\\)$"
            COMMAND sweep ${tiny} --jobs -1)
cli_failure(NAME jobs_not_a_number REGEX "--jobs: must be an integer from 0 \\(all cores\\) to 1024 \\(got \"many\"\\)$"
            COMMAND sweep ${tiny} --jobs many)
# An integer flag beyond 64 bits (name|message|value|arguments): the project's line with the
# flag, its range and the digits as given (CLI11 clamped --jobs and --samples to 2^63 - 1 and
# said so in the message, took --trace-every 1e20 as 2^63 - 1 and ran, and refused --starts
# in words of its own).
set(beyond_64_bits 99999999999999999999)
set(integer_flags
  "jobs|--jobs: must be an integer from 0 \\(all cores\\) to 1024|${beyond_64_bits}|sweep ${tiny} --jobs"
  "jobs_negative|--jobs: must be an integer from 0 \\(all cores\\) to 1024|-${beyond_64_bits}|sweep ${tiny} --jobs"
  "thresholds_jobs|--jobs: must be an integer from 0 \\(all cores\\) to 1024|${beyond_64_bits}|thresholds ${tiny} --jobs"
  "reproduce_jobs|--jobs: must be an integer from 0 \\(all cores\\) to 1024|${beyond_64_bits}|reproduce --no-figures --out ${OUT}/beyond_64_bits --jobs"
  "samples|--samples: must be an integer from 1 to 1000000|${beyond_64_bits}|scatter ${tiny} --vary damping=uniform:0.1:0.2 --seed 1 --samples"
  "scatter_jobs|--jobs: must be an integer from 0 \\(all cores\\) to 1024|${beyond_64_bits}|scatter ${tiny} --vary damping=uniform:0.1:0.2 --seed 1 --samples 3 --jobs"
  "trace_every|--trace-every: must be an integer from 1 to 9223372036854775807|${beyond_64_bits}|run ${tiny} --v0 1 --trace ${OUT}/beyond_64_bits.csv --trace-every"
  "fit_starts|--starts: must be an integer from 1 to 1000|${beyond_64_bits}|fit ${tiny} --data ${DATA}/fit/above_vc.csv --free damping --starts"
  "fit_max_iterations|--max-iterations: must be an integer from 1 to 100000|${beyond_64_bits}|fit ${tiny} --data ${DATA}/fit/above_vc.csv --free damping --max-iterations"
  "fit_jobs|--jobs: must be an integer from 0 \\(all cores\\) to 1024|${beyond_64_bits}|fit ${tiny} --data ${DATA}/fit/above_vc.csv --free damping --jobs")
foreach(entry IN LISTS integer_flags)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(GET parts 2 value)
  list(GET parts 3 args)
  separate_arguments(args)
  cli_failure(NAME beyond_64_bits.${name} REGEX "${regex} \\(got ${value}\\)$"
              NO_FILE ${OUT}/beyond_64_bits.csv COMMAND ${args} ${value})
endforeach()

# ---- inputs that must not hang or crash ----------------------------------------------
cli_failure(NAME truncated_number REGEX ".*truncated_number.toml:2:13: radius: an exponent needs digits \\(1e-6, not 1e\\)$"
            COMMAND run ${DATA}/truncated_number.toml --v0 1)
cli_failure(NAME truncated_string REGEX ".*truncated_string.toml:3:16: adhesion_law: unterminated string \\(the closing \" must be on the same line\\)$"
            COMMAND run ${DATA}/truncated_string.toml --v0 1)
cli_failure(NAME case_is_dev_zero REGEX "/dev/zero: cannot read: larger than [0-9]+ bytes, not a case file$"
            COMMAND run /dev/zero --v0 1)
# A budget too small to finish: the outcome is unfinished and there is no COR, never a number.
cli_output(NAME unfinished_has_no_cor REGEX "\"cor\": null,\n  \"outcome\": \"unfinished\""
           COMMAND run ${DATA}/tiny_budget.toml --v0 1 --json)

# ---- outputs that cannot be written ----------------------------------------------------
cli_failure(NAME out_is_directory REGEX ".*/out: cannot write: is a directory$" COMMAND sweep ${tiny} --out ${OUT})
cli_failure(NAME out_missing_directory REGEX ".*/no_such_dir/x.csv: cannot write: directory .*/no_such_dir does not exist$"
            NO_FILE ${OUT}/no_such_dir/x.csv COMMAND sweep ${tiny} --out ${OUT}/no_such_dir/x.csv)
cli_failure(NAME out_dev_full REGEX "/dev/full: cannot write: No space left on device$"
            COMMAND sweep ${tiny} --out /dev/full)
cli_failure(NAME trace_dev_full REGEX "/dev/full: cannot write: No space left on device$"
            COMMAND run ${tiny} --v0 1 --trace /dev/full)
cli_failure(NAME thresholds_dev_full REGEX "/dev/full: cannot write: No space left on device$"
            COMMAND thresholds ${tiny} --json --out /dev/full)
cli_failure(NAME empty_out_name REGEX "sweep: --out: .*missing" COMMAND sweep ${tiny} "--out=")
cli_failure(NAME out_unwritable_directory REGEX "/proc/microimpact.csv: cannot write: "
            NO_FILE /proc/microimpact.csv COMMAND sweep ${tiny} --out /proc/microimpact.csv)
# One overlap warning for all the sweeps of reproduce (2 + 2 impacts of two cases), not one per case.
add_test(NAME cli.reproduce_one_overlap_warning
         COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};reproduce;--no-figures;--cases;${DATA}/reproduce_fast;--out;${OUT}/reproduce_fast"
                 "-DABOUT=overlaps? more than"
                 "-DEXPECT_REGEX=^microimpact: warning: [^ ]*/reproduce_fast: the sweeps of its 2 cor_\\*\\.toml cases \\(the worst in cor_pf300_fast\\): 4 impacts overlap more than 0\\.05 R = 3e-08 m \\(the largest about [0-9.]+e-08 m, at 50 m/s\\): Hertz theory holds only for h << R$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/one_warning.cmake)
# A trajectory is one impact: failed (exit 3) or unfinished (exit 1) it is no result, and no
# set is written (was exit 0, the set written, the failure not said at all); a sweep's
# unfinished impacts are said as `sweep` says them (were not said).
foreach(stop IN ITEMS "failed|3|traj_failed.toml: numerical failure of the impact at v0 = 0\\.015 m/s: E_out = "
                      "unfinished|1|traj_budget.toml: the impact at v0 = 1 m/s is unfinished after max_steps = 1500 steps: no COR \\(raise max_steps\\)$")
  string(REPLACE "|" ";" parts "${stop}")
  list(GET parts 0 outcome)
  list(GET parts 1 rc)
  list(GET parts 2 regex)
  add_test(NAME cli.reproduce_${outcome}_trajectory
           COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};reproduce;--no-figures;--cases;${DATA}/reproduce_${outcome};--out;${OUT}/reproduce_${outcome}"
                   -DEXPECT_RC=${rc} "-DEXPECT_REGEX=^microimpact: error: [^ ]*/reproduce_${outcome}/${regex}"
                   -DALLOW_WARNINGS=1 -DALLOW_PROGRESS=1 -DNO_FILES=${OUT}/reproduce_${outcome} -P ${EXPECT_FAILURE})
endforeach()
add_test(NAME cli.reproduce_tallies_unfinished
         COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};reproduce;--no-figures;--cases;${DATA}/reproduce_tally;--out;${OUT}/reproduce_tally"
                 "-DABOUT=unfinished"
                 "-DEXPECT_REGEX=^microimpact: warning: [^ ]*/reproduce_tally/cor_budget.toml: 3 of 6 impacts unfinished within max_steps = 4000$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/one_warning.cmake)
# run: its warnings (the checks' and an unfinished impact's) come before the report they
# qualify, as sweep's come before its table (were after it, below a screen of report).
set(GUARD_DATA ${PROJECT_SOURCE_DIR}/tests/guards/data)
foreach(warned IN ITEMS "overlap|paper_fast.toml|50|the largest overlap of an impact at 50 m/s is about"
                        "unfinished|budget_1500.toml|1|the impact at v0 = 1 m/s is unfinished after max_steps = 1500")
  string(REPLACE "|" ";" parts "${warned}")
  list(GET parts 0 name)
  list(GET parts 1 case)
  list(GET parts 2 v0)
  list(GET parts 3 regex)
  add_test(NAME cli.run_warns_before_report.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=sh;-c;exec \"$0\" run \"$1\" --v0 \"$2\" 2>&1;${MI};${GUARD_DATA}/${case};${v0}"
                   "-DEXPECT_REGEX=^microimpact: warning: [^\n]*${case}: ${regex}[^\n]*\nmicroimpact run: "
                   -P ${EXPECT_OUTPUT})
endforeach()
# --out under a regular file (fails as root too: no permission is involved), for every
# subcommand that writes: one line naming the path, exit 2, nothing made.
set(under_file ${tiny}/out)
set(out_under_file
  "run|${under_file}/r.csv: cannot write: directory [^ ]*tiny.toml/out does not exist|run ${tiny} --v0 1 --out ${under_file}/r.csv"
  "run_trace|${under_file}/t.csv: cannot write: directory [^ ]*tiny.toml/out does not exist|run ${tiny} --v0 1 --trace ${under_file}/t.csv"
  "sweep|${tiny}/s.csv: cannot write: [^ ]*tiny.toml is not a directory|sweep ${tiny} --out ${tiny}/s.csv"
  "sweep_plot|--plot: ${under_file}/s.png: directory [^ ]*tiny.toml/out does not exist|sweep ${tiny} --plot ${under_file}/s.png"
  "thresholds|${tiny}/t.csv: cannot write: [^ ]*tiny.toml is not a directory|thresholds ${tiny} --out ${tiny}/t.csv"
  "deck|${tiny}/d.nml: cannot write: [^ ]*tiny.toml is not a directory|deck ${tiny} --out ${tiny}/d.nml"
  "scatter|${under_file}: cannot create the directory: Not a directory|scatter ${tiny} --vary damping=uniform:0.1:0.2 --samples 3 --seed 1 --no-figures --out ${under_file}"
  "fit|${under_file}: cannot create the directory: Not a directory|fit ${tiny} --data ${DATA}/fit/above_vc.csv --free damping --no-figures --out ${under_file}"
  "reproduce|${under_file}: cannot create the directory: Not a directory|reproduce --no-figures --cases ${DATA}/reproduce_fast --out ${under_file}")
foreach(entry IN LISTS out_under_file)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(GET parts 2 args)
  separate_arguments(args)
  cli_failure(NAME out_under_a_file.${name} REGEX "${regex}$" COMMAND ${args})
endforeach()
cli_failure(NAME reproduce_out_unwritable REGEX "/proc/microimpact-repro: cannot create the directory: "
            COMMAND reproduce --no-figures --out /proc/microimpact-repro)
# The report measures the figures' curves: it needs them drawn.
cli_failure(NAME reproduce_report_needs_figures REGEX "reproduce: --no-figures excludes --report"
            COMMAND reproduce --report --no-figures --out ${CMAKE_CURRENT_BINARY_DIR}/reproduce_report_no_figures)
# An output directory takes its place as a whole: never the working directory (the test's).
cli_failure(NAME set_out_working_directory
            REGEX "\\.: cannot create the directory: it holds the working directory, which is not replaced: give a directory of its own$"
            COMMAND scatter ${DATA}/tiny.toml --vary damping=uniform:0.1:0.2 --samples 3 --seed 1 --no-figures --out .)
# Standard output is checked too.
add_test(NAME cli.stdout_dev_full
         COMMAND ${CMAKE_COMMAND} "-DCMD=sh;-c;exec \"$0\" sweep \"$1\" > /dev/full;${MI};${tiny}" -DEXPECT_RC=2
                 "-DEXPECT_REGEX=^microimpact: error: standard output: cannot write: No space left on device$"
                 -P ${EXPECT_FAILURE})
add_test(NAME cli.write_fails_halfway
         COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DCASE=${MICROIMPACT_CASES_DIR}/cor_elastic_d000.toml
                 -DDIR=${OUT}/halfway -P ${CMAKE_CURRENT_SOURCE_DIR}/write_fails_halfway.cmake)

include(${CMAKE_CURRENT_SOURCE_DIR}/grids.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/scatter_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/fit_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/set_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/material_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/oblique_tests.cmake)


# The literature's keys (docs/model.md section 1.5) as free keys of fit and varied keys of
# scatter; a key they replace is refused, not silently left without effect.
set(literature_dmt ${MICROIMPACT_CASES_DIR}/literature/cor_dmt_pf500_d015.toml)
cli_failure(NAME fit_free_replaced_key
            REGEX "--free: young: the case gives effective_modulus, which replaces it$"
            COMMAND fit ${literature_dmt} --data ${DATA}/fit/good.csv --free young)
cli_failure(NAME scatter_vary_replaced_key
            REGEX ".*adhesion_force cannot vary: the case gives surface_energy, which replaces it$"
            COMMAND scatter ${literature_dmt} --vary adhesion_force=uniform:1e-9:2e-9 --samples 4 --seed 1)
cli_output(NAME scatter_vary_surface_energy REGEX "surface_energy"
           COMMAND scatter ${literature_dmt} --vary surface_energy=uniform:0.003:0.005
                   --vary effective_modulus=lognormal:38.6e9:0.1 --samples 4 --seed 1 --json)
# The experimentalist's --free surface_energy,restitution: both fitted and determined.
cli_output(NAME fit_free_literature_keys
           REGEX "\n  surface_energy +0\\.0021[0-9]+ .*\n  restitution +0\\.55[0-9]+ .*degenerate: no"
           COMMAND fit ${literature_dmt} --data ${DATA}/fit/good.csv --free surface_energy,restitution
                   --bounds restitution=0.5:1 --starts 1 --integrator reference)

# Every test of this directory, those above included, carries the label.
get_property(_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_tests} PROPERTIES LABELS cli)
