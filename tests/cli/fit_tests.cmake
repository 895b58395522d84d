# Command-line tests of `microimpact fit` (docs/model.md section 12), included by CMakeLists.txt:
# every refused data file and flag (exit 2, one line, no DIR/fit.json left), the report, JSON,
# the reference integrator, a degenerate fit, the --out files and --jobs independence. Data
# files in data/fit/ (good.csv and sticks.csv made by microimpact-synthetic-data).
set(FIT ${DATA}/fit)
set(fit_start ${FIT}/start.toml)
# Bad data files: name | the message after "microimpact: error: .../NAME.csv"
set(fit_bad_data
  "missing_cor|:1: cor: missing column \\(the header needs one of cor, e, e_n, restitution, in any case, with an optional unit. found \"v0,sigma\"\\)$"
  "missing_v0|:1: v0: missing column \\(the header needs one of v0, v_0, v, v_i, v_in, velocity, in any case"
  "unit_mm|:1: v0: \"v0 \\[mm/s\\]\": unit mm/s, but v0 is read in m/s \\(convert the column\\)$"
  "cor_percent|:1: cor: \"cor \\[%\\]\": unit %, but cor is read as a fraction \\(\\[-\\], \\[1\\] or no unit\\) \\(convert the column\\)$"
  "ambiguous|:1: v0: two columns: \"v\" \\(column 1\\) and \"v_i\" \\(column 2\\)$"
  "tab_row|:3: the row is not comma-separated as the header \\(line 1\\) is: \"1\t0\\.3\"$"
  "decimal_comma|:3: the row is not tab-separated as the header \\(line 1\\) is: \"1\t0,3\"$"
  "not_number|:2: cor: not a number: \"abc\"$"
  "v0_zero|:4: v0: must be a finite number > 0 \\(got 0\\)$"
  "cor_above_two|:2: cor: must be <= 2 \\(got 2\\.5\\): a particle leaving with more than 4 times the energy it came with is no measurement of a COR$"
  "cor_negative|:2: cor: must be a finite number >= 0 \\(got -0\\.1\\): 0 is a stick$"
  "cor_nan|:2: cor: must be a finite number >= 0 \\(got nan\\)"
  "v0_tiny|:2: v0: must be >= 1e-100 m/s: below, E_in = m v0\\^2/2 leaves the range of doubles \\(got 1e-200\\)$"
  "sigma_tiny|:2: sigma: must be >= 1e-100 \\(got 1e-320\\): below, the residuals and chi-square leave the range of doubles$"
  "sigma_negative|:3: sigma: must be a finite number > 0 \\(got -0\\.01\\)$"
  "sigma_zero|:2: sigma: must be a finite number > 0 \\(got 0\\)$"
  "empty|: no header and no data \\(empty, or comments only\\)$"
  "comments_only|: no header and no data \\(empty, or comments only\\)$"
  "header_only|: no data rows after the header$"
  "duplicate_column|:1: v0: two columns: \"v0\" \\(column 1\\) and \"v0\\[m/s\\]\" \\(column 3\\)$"
  "short_row|:2: v0: missing field \\(the row has 1 fields\\)$"
  "two_points|: 2 data points for 2 free keys: at least 3 are needed$"
  "v0_too_fast|: v0: an impact at 1e\\+06 m/s would overlap by about .* > R/2"
  "no_such_file|: cannot open: No such file or directory$")
foreach(entry IN LISTS fit_bad_data)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  cli_failure(NAME fit_data.${name} REGEX ".*${name}\\.csv${regex}" NO_FILE ${OUT}/fit_bad_${name}/fit.json
              COMMAND fit ${fit_start} --data ${FIT}/${name}.csv --free yield_strength,damping
                      --out ${OUT}/fit_bad_${name})
endforeach()
# Bad flags: name | the message | the flags after CASE --data good.csv (blank-separated)
set(fit_bad_flags
  "unknown_key|--free: radius_um: unknown key \\(the keys that can be fitted: radius, |--free radius_um"
  "integer_key|--free: n_points: not a real-valued key: only real material keys can be fitted$|--free n_points"
  "law_key|--free: adhesion_law: not a real-valued key|--free adhesion_law"
  "grid_key|--free: v_max: a velocity of the grid or of one impact, not of the material|--free v_max"
  "key_twice|--free: yield_strength: given twice$|--free yield_strength,yield_strength"
  "bounds_reversed|--bounds: damping: LO must be below HI \\(LO = 1, HI = 0\\.5\\)$|--free damping --bounds damping=1:0.5"
  "bounds_equal|--bounds: damping: LO must be below HI \\(LO = 0\\.5, HI = 0\\.5\\)$|--free damping --bounds damping=0.5:0.5"
  "bounds_invalid|--bounds: damping: LO = -1 is outside the key's valid range: damping: must be a finite number >= 0|--free damping --bounds damping=-1:1"
  "bounds_too_high|--bounds: damping: HI = 3 is outside the key's valid range: damping: must be <= 2|--free damping --bounds damping=0:3"
  "bounds_log_zero|--bounds: yield_strength: must be > 0: the key is fitted on a log scale|--free yield_strength --bounds yield_strength=0:1e9"
  "bounds_infinite|--bounds: yield_strength: must be finite numbers \\(LO = 1e\\+08, HI = inf\\)$|--free yield_strength --bounds yield_strength=1e8:inf"
  "bounds_not_free|--bounds: damping: not a free key \\(name it in --free\\)$|--free yield_strength --bounds damping=0:1"
  "bounds_form|--bounds: \"yield_strength=1e8\": expected KEY=LO:HI$|--free yield_strength --bounds yield_strength=1e8"
  "bounds_not_number|--bounds: \"yield_strength=a:1e9\": LO and HI must be numbers \\(KEY=LO:HI\\)$|--free yield_strength --bounds yield_strength=a:1e9"
  "bounds_twice|--bounds: yield_strength: given twice$|--free yield_strength --bounds yield_strength=1e8:1e9 --bounds yield_strength=1e8:2e9"
  "integrator|--integrator: \"rk4\": expected reference or adaptive$|--free damping --integrator rk4"
  "starts_zero|--starts: must be an integer from 1 to 1000 \\(got 0\\)$|--free damping --starts 0"
  "seed_negative|--seed: must be an integer from 0 to 9223372036854775807 \\(got -3\\)$|--free damping --seed -3"
  "seed_too_large|--seed: must be an integer from 0 to 9223372036854775807 \\(got 18446744073709551616\\)$|--free damping --seed 18446744073709551616"
  "seed_text|--seed: must be an integer from 0 to 9223372036854775807 \\(got \"1e3\"\\)$|--free damping --seed 1e3"
  "max_iterations_zero|--max-iterations: must be an integer from 1 to 100000 \\(got 0\\)$|--free damping --max-iterations 0"
  "jobs_negative|--jobs: must be an integer from 0 \\(all cores\\) to [0-9]+ \\(got -1\\)$|--free damping --jobs -1"
  "free_missing|fit: --free is required|--bounds damping=0:1")
foreach(entry IN LISTS fit_bad_flags)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(GET parts 2 flags_text)
  separate_arguments(flags UNIX_COMMAND "${flags_text}")
  cli_failure(NAME fit_flag.${name} REGEX "${regex}" NO_FILE ${OUT}/fit_flag_${name}/fit.json
              COMMAND fit ${fit_start} --data ${FIT}/good.csv ${flags} --out ${OUT}/fit_flag_${name})
endforeach()
# A key the case does not set (an elastic case has no yield_strength) needs its bounds.
cli_failure(NAME fit_flag.no_value REGEX "--free: yield_strength: has no value in the case: give it there, or give its bounds$"
            COMMAND fit ${tiny} --data ${FIT}/good.csv --free yield_strength)
# Every start invalid (the reference scheme cannot finish an impact in 1500 steps).
cli_failure(NAME fit_no_valid_start REGEX ".*good.csv: no start gives a valid model. the case's values: the impact at v0 = 0\\.3 m/s is unfinished$"
            NO_FILE ${OUT}/fit_no_start/fit.json
            COMMAND fit ${DATA}/tiny_budget.toml --data ${FIT}/good.csv --free damping --integrator reference
                    --out ${OUT}/fit_no_start)
cli_failure(NAME fit_data_missing REGEX "fit: --data is required" COMMAND fit ${fit_start} --free damping)
cli_failure(NAME fit_out_under_a_file REGEX ".*start.toml/x: cannot create the directory: Not a directory$"
            COMMAND fit ${fit_start} --data ${FIT}/good.csv --free damping --out ${fit_start}/x)
# Good fits: the truth of good.csv is p_f = 300 MPa, alpha_d = 0.15 (data/fit/truth.toml).
cli_output(NAME fit_report REGEX "yield_strength +3\\.[0-9]+e\\+08 .*damping +0\\.1[0-9]+ .*degenerate: no .*solver: "
           COMMAND fit ${fit_start} --data ${FIT}/good.csv --free yield_strength,damping --jobs 2)
cli_output(NAME fit_json REGEX "^{\n  \"parameters\": {\n    \"yield_strength\": {\"value\": [0-9.e+]+, \"stderr\": [0-9.e+]+, \"ci95\": \\[[0-9.e+]+, [0-9.e+]+\\].*\"degenerate\": false,.*\"provenance\": {"
           COMMAND fit ${fit_start} --data ${FIT}/good.csv --free yield_strength --json --jobs 2)
cli_output(NAME fit_reference REGEX "reference integrator\n.*yield_strength +3\\.[0-9]+e\\+08 .*damping +0\\.1[0-9]+ "
           COMMAND fit ${fit_start} --data ${FIT}/good.csv --free yield_strength,damping --integrator reference --jobs 2)
# Only sticks: nothing in the data sees the damping; it is reported as such, not as a number.
cli_output(NAME fit_degenerate REGEX "\"damping\": {\"value\": [0-9.e+-]+, \"stderr\": null, \"ci95\": null, \"determined\": false.*\"degenerate\": true,\n  \"undetermined\": \\[\"damping\"\\]"
           COMMAND fit ${fit_start} --data ${FIT}/sticks.csv --free damping --json)
cli_output(NAME fit_out FILE ${OUT}/fit_out/fit.csv
           FILE_REGEX "^# microimpact fit\n.*# data: [^\n]*good.csv\n# free: yield_strength = [^\n]+\n.*\nv0\\[m/s\\],cor\\[-\\],sigma\\[-\\],model\\[-\\],residual\\[-\\],outcome,yielded,stuck_both,near_yield_jump,at_sticking_threshold\n(2\\.99999999999999989e-01,[^\n]+\n)"
           COMMAND fit ${fit_start} --data ${FIT}/good.csv --free yield_strength --out ${OUT}/fit_out --jobs 2)
add_test(NAME cli.fit_out_files
         COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DCASE=${fit_start} -DDATA=${FIT}/good.csv -DDIR=${OUT}/fit_files
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/fit_out_files.cmake)
add_test(NAME cli.fit_jobs_do_not_change_results
         COMMAND ${CMAKE_COMMAND} "-DCMD_A=${MI};fit;${fit_start};--data;${FIT}/good.csv;--free;yield_strength,damping;--json;--jobs;1"
                 "-DCMD_B=${MI};fit;${fit_start};--data;${FIT}/good.csv;--free;yield_strength,damping;--json;--jobs;2"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_output.cmake)
# "KEY, KEY" (a blank after the comma) names the same keys as "KEY,KEY".
cli_output(NAME fit_free_with_blanks REGEX "\n  yield_strength +3\\.[0-9]+e\\+08 .*\n  damping +0\\.1[0-9]+ "
           COMMAND fit ${fit_start} --data ${FIT}/good.csv "--free" "yield_strength, damping" --jobs 2)
# Only E* enters the model: young and substrate_young are not determined one by one, and the
# report names the product the data determine instead of giving each an interval.
cli_output(NAME fit_degenerate_moduli
           REGEX "  young +[0-9.e+]+ +- +- \\(not determined\\).*degenerate: YES: the data do not determine young, substrate_young .*what the data determine: young\\^[0-9.]+ \\* substrate_young\\^1 is determined to [0-9.]+ %"
           COMMAND fit ${FIT}/two_moduli.toml --data ${FIT}/good.csv --free young,substrate_young,yield_strength --jobs 2)
# young and poisson: only E* again, a correlation of -1 that the SVD's noise floor misses;
# the combination is a sum (poisson is fitted linearly).
cli_output(NAME fit_degenerate_young_poisson
           REGEX "degenerate: YES: the data do not determine young, poisson .*\n  young: [^\n]*correlation -1 with poisson.*what the data determine: [0-9.]+ ln\\(young\\) \\+ 1 poisson is determined to \\+- [0-9.]+"
           COMMAND fit ${FIT}/start.toml --data ${FIT}/good.csv --free young,poisson --jobs 2)
# A fit stopped by the iteration limit exits with status 4 and says so, with the best point.
add_test(NAME cli.fit_not_converged
         COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};fit;${fit_start};--data;${FIT}/good.csv;--free;yield_strength,damping;--starts;1;--max-iterations;1;--json"
                 -DEXPECT_RC=4 "-DEXPECT_REGEX=\"yield_strength\": {\"value\": [0-9.e+]+.*\"converged\": false,\n  \"stop_reason\": \"iteration_limit\""
                 -P ${EXPECT_OUTPUT})
# Data as they come (the shape of issue 20's file): headers v,e, tab-separated, repeated
# velocities, COR values above 1 taken as data with one warning.
add_test(NAME cli.fit_data.as_measured
         COMMAND ${CMAKE_COMMAND} "-DCMD=${MI};fit;${fit_start};--data;${FIT}/measured_v_e.tsv;--free;damping"
                 "-DABOUT=above 1"
                 "-DEXPECT_REGEX=^microimpact: warning: [^ ]*measured_v_e.tsv: 3 COR values above 1 \\(measurement scatter\\), the largest 1\\.03 at v0 = 1\\.34 m/s$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/one_warning.cmake)
cli_output(NAME fit_data.as_measured_json REGEX "\n  \"n\": 10,\n"
           COMMAND fit ${fit_start} --data ${FIT}/measured_v_e.tsv --free damping --json)
add_test(NAME cli.fit_reads_its_own_sweep
         COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DCASE=${FIT}/cor_above_one.toml -DDIR=${OUT}/fit_sweep
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/fit_reads_sweep.cmake)
# fit --out DIR writes DIR/fitted.toml, a case file that sweep, thresholds and scatter read.
add_test(NAME cli.fit_fitted_case
         COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DCASE=${fit_start} -DDATA=${FIT}/good.csv -DDIR=${OUT}/fit_fitted/out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/fit_fitted_case.cmake)
# The thresholds of the fitted curve with their 95 % intervals (delta method), and the note
# when the data stop short of v_c (above_vc.csv: from 0.6 m/s; the truth's v_c is 0.242 m/s).
cli_output(NAME fit_threshold_intervals
           REGEX "thresholds of the fitted curve: [^\n]*\n  v_c = [0-9.]+ m/s, 95 % interval \\[[0-9.]+, [0-9.]+\\] m/s \\(delta method\\)[^\n]*\n  v_Y = [0-9.]+ m/s, 95 % interval"
           COMMAND fit ${fit_start} --data ${FIT}/good.csv --free yield_strength,damping --jobs 2)
cli_output(NAME fit_threshold_extrapolated
           REGEX "\n  v_c = [0-9.]+ m/s, [^\n]*; EXTRAPOLATED: outside the data's velocities \\(0\\.6 to 10 m/s\\)\n"
           COMMAND fit ${fit_start} --data ${FIT}/above_vc.csv --free damping --jobs 2)
cli_output(NAME fit_threshold_intervals_json
           REGEX "\"intervals\": \\[\n    {\"threshold\": \"critical_sticking_velocity\", \"value\": [0-9.e+-]+, \"ci95\": \\[[0-9.e+-]+, [0-9.e+-]+\\], \"stderr_ln\": [0-9.e+-]+, \"extrapolated\": true, \"method\": \"delta\", \"gradient_ln\": {\"damping\": [0-9.e+-]+}, \"reason\": null}"
           COMMAND fit ${fit_start} --data ${FIT}/above_vc.csv --free damping --json --jobs 2)
# --sigma binned: the scatter per velocity bin (heteroscedastic.csv: 0.05 up to 1.2 m/s,
# 0.01 above), the bins in the report and the JSON; refused where it cannot bin.
cli_output(NAME fit_sigma_binned
           REGEX "\n  sigma binned: estimated per velocity bin [^\n]*\n    0\\.3 to [0-9.]+ m/s: [0-9]+ points, sigma = 0\\.0[3-7][0-9]*\n.*    [0-9.]+ to 20 m/s: [0-9]+ points, sigma = 0\\.0(0[7-9]|1[0-4])[0-9]*\n"
           COMMAND fit ${fit_start} --data ${FIT}/heteroscedastic.csv --free damping --sigma binned --jobs 2)
cli_output(NAME fit_sigma_binned_json
           REGEX "\n  \"sigma_source\": \"binned\",\n  \"sigma_bins\": \\[\n    {\"v0_range\": \\[0\\.3, [0-9.e+-]+\\], \"points\": [0-9]+, \"residuals\": [0-9]+, \"sigma\": [0-9.e+-]+, \"floored\": false}.*\"request\": {\"data\": [^,]*, \"sigma\": \"binned\""
           COMMAND fit ${fit_start} --data ${FIT}/heteroscedastic.csv --free damping --sigma binned --json --jobs 2)
cli_output(NAME fit_sigma_pooled_json REGEX "\n  \"sigma_source\": \"pooled\",\n  \"sigma_bins\": \\[\\],\n"
           COMMAND fit ${fit_start} --data ${FIT}/heteroscedastic.csv --free damping --json --jobs 2)
cli_failure(NAME fit_sigma_binned_too_few
            REGEX ".*good.csv: sigma: 10 rebound points are too few for 2 velocity bins of 8 points \\(at least 18\\): give sigma per point, or fit without --sigma binned \\(one pooled estimate\\)$"
            NO_FILE ${OUT}/fit_sigma_few/fit.json
            COMMAND fit ${fit_start} --data ${FIT}/good.csv --free damping --sigma binned --out ${OUT}/fit_sigma_few)
cli_failure(NAME fit_sigma_binned_with_column
            REGEX ".*sigma_column.csv: sigma: the data have a sigma column: --sigma binned estimates sigma for data without one \\(drop the flag or the column\\)$"
            NO_FILE ${OUT}/fit_sigma_column/fit.json
            COMMAND fit ${fit_start} --data ${FIT}/sigma_column.csv --free damping --sigma binned --out ${OUT}/fit_sigma_column)
cli_failure(NAME fit_flag.sigma_word REGEX "--sigma: \"robust\": expected binned \\(without --sigma: the data's sigma column, else one pooled estimate\\)$"
            NO_FILE ${OUT}/fit_flag_sigma/fit.json
            COMMAND fit ${fit_start} --data ${FIT}/good.csv --free damping --sigma robust --out ${OUT}/fit_flag_sigma)

# The synthetic data's `# truth:` line names the literature keys given and what they set (a
# damping set by restitution, not the case's unused damping key of 0).
add_test(NAME cli.synthetic_data_truth_names_derived_values
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:microimpact-synthetic-data>;${PROJECT_SOURCE_DIR}/examples/materials/start.toml;--set;restitution=0.8;--v0;0.5:1:2"
                 "-DEXPECT_REGEX=# truth:.* restitution = 0.8 damping = 0.158[0-9]+ \\(derived\\) adhesion_force = [0-9.e+-]+ \\(derived\\)"
                 -P ${EXPECT_OUTPUT})
