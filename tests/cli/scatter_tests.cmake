# ---- microimpact scatter (docs/model.md section 11), included by CMakeLists.txt -------------
set(SC ${DATA}/scatter)
set(sc_small ${SC}/small.toml)
set(sc_vary --vary yield_strength=lognormal:500e6:0.3 --vary damping=uniform:0.25:0.45)

# Reproducible by seed, the same for any --jobs; another seed gives other samples.
add_test(NAME cli.scatter_same_for_any_jobs
         COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DCASE=${sc_small} -DOUT=${OUT}/scatter_jobs
                 "-DARGS=${sc_vary};--samples;8" "-DRUNS=jobs1:1:3;jobs2:2:3;jobs3:3:3;seed4:2:4"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/scatter_reproducible.cmake)
# No spread: the percentiles are the sweep's COR (reference integrator).
add_test(NAME cli.scatter_without_spread_is_the_sweep
         COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DCASE=${sc_small} -DOUT=${OUT}/scatter_degenerate
                 -DVARY=damping=normal:0.35:0 -P ${CMAKE_CURRENT_SOURCE_DIR}/scatter_degenerate.cmake)

# The outputs: provenance with the sampling, the columns, the JSON's shape.
cli_output(NAME scatter_bands_csv FILE ${OUT}/scatter_out/bands.csv
           FILE_REGEX "^# microimpact scatter\n# program: microimpact [0-9.]+, C\\+\\+ port, adaptive integrator\n# case: [^\n]*small.toml\n# vary: yield_strength=lognormal:5e\\+08:0.3 damping=uniform:0.25:0.45\n# seed: 3\n# generator: gsl_rng_mt19937\n# samples: 6\n# draws: 10000 \\(0 outside the valid range, drawn again\\)\n# input: radius.*\nv0\\[m/s\\],samples_used,unfinished,failed,cor_p05\\[-\\],cor_p25\\[-\\],cor_p50\\[-\\],cor_p75\\[-\\],cor_p95\\[-\\],p_stick\\[-\\],p_stick_se\\[-\\],nominal_cor\\[-\\]\n1\\.00000000000000002e-02,6,0,0,0\\.0+e\\+00,0\\.0+e\\+00,0\\.0+e\\+00,0\\.0+e\\+00,0\\.0+e\\+00,1\\.0+e\\+00,0\\.0+e\\+00,0\\.0+e\\+00\n"
           COMMAND scatter ${sc_small} ${sc_vary} --samples 6 --seed 3 --out ${OUT}/scatter_out --no-figures)
cli_output(NAME scatter_thresholds_csv FILE ${OUT}/scatter_out2/thresholds.csv
           FILE_REGEX "\nthreshold,samples,located,below_grid,none_on_grid,undetermined,further_transitions,p05\\[m/s\\],p25\\[m/s\\],p50\\[m/s\\],p75\\[m/s\\],p95\\[m/s\\],nominal\\[m/s\\],nominal_status\nv_c,6,6,0,0,0,[0-6],[0-9.]+e-0[0-9],[0-9.]+e-0[0-9],[0-9.]+e-0[0-9],[0-9.]+e-0[0-9],[0-9.]+e-0[0-9],7\\.[0-9]+e-02,located\nv_Y,6,6,0,0,0,,[0-9.]+e-0[0-9],[0-9.]+e-0[0-9],[0-9.]+e-0[0-9],[0-9.]+e-0[0-9],[0-9.]+e-0[0-9],1\\.[0-9]+e-01,located\n$"
           COMMAND scatter ${sc_small} ${sc_vary} --samples 6 --seed 3 --out ${OUT}/scatter_out2 --no-figures)
cli_output(NAME scatter_samples_csv FILE ${OUT}/scatter_out3/samples.csv
           FILE_REGEX "\nsample,yield_strength\\[Pa\\],damping\\[-\\],v_c\\[m/s\\],v_c_status,transitions,v_Y\\[m/s\\],v_Y_status,unfinished,failed\n0,[0-9.]+e\\+08,[0-9.]+e-01,[0-9.]+e-0[0-9],located,[0-9]+,[0-9.]+e-0[0-9],located,0,0\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n5,[^\n]+\n$"
           COMMAND scatter ${sc_small} ${sc_vary} --samples 6 --seed 3 --out ${OUT}/scatter_out3 --no-figures)
cli_output(NAME scatter_json
           REGEX "^{\n  \"bands\": \\[\n    {\"v0\": 0.01, \"samples_used\": 6, \"unfinished\": 0, \"failed\": 0, \"cor\": {\"p05\": 0, \"p25\": 0, \"p50\": 0, \"p75\": 0, \"p95\": 0}, \"p_stick\": 1, \"p_stick_se\": 0, \"nominal_cor\": 0},\n.*\n  \\],\n  \"thresholds\": {\n    \"v_c\": {\"located\": 6, \"below_grid\": 0, \"none_on_grid\": 0, \"undetermined\": 0, \"further_transitions\": [0-6], \"percentiles\": {\"p05\": [0-9.e-]+, .*\"nominal_status\": \"located\"},\n    \"v_Y\": {\"located\": 6, .*\n  \"provenance\": {\n.*    \"command\": \"scatter\",\n.*    \"integrator\": \"adaptive\",\n    \"vary\": \\[\"yield_strength=lognormal:5e\\+08:0.3\", \"damping=uniform:0.25:0.45\"\\],\n    \"seed\": 3,\n    \"generator\": \"gsl_rng_mt19937\",\n    \"samples\": 6,\n    \"draws\": {\"made\": 10000, \"rejected\": 0},\n    \"inputs\": {\n.*}\n$"
           COMMAND scatter ${sc_small} ${sc_vary} --samples 6 --seed 3 --json)
cli_output(NAME scatter_readable REGEX "^scatter of [^\n]*small.toml: 6 samples, reference integrator. 12 velocities from 0.01 to 20 m/s\ndrawn with gsl_rng_mt19937, seed 3: 10000 draws, 0 outside .*\n  0.01 +6 +0 +0 +0 +0 +0 +1 \\+- 0 +0\n.*v_c, rebound onset: located in 6 of 6 samples"
           COMMAND scatter ${sc_small} ${sc_vary} --samples 6 --seed 3 --integrator reference)
# Unfinished impacts are left out of the bands and counted; the command succeeds.
cli_output(NAME scatter_counts_unfinished FILE ${OUT}/scatter_unfinished/bands.csv
           FILE_REGEX "\n1\\.00000000000000000e\\+00,[1-9][0-9]*,[1-9][0-9]*,0,[^\n]+\n2\\.00000000000000000e\\+00,[1-9][0-9]*,[1-9][0-9]*,0,"
           COMMAND scatter ${SC}/unfinished.toml --vary damping=uniform:0:1.9 --samples 20 --seed 1
                   --integrator reference --out ${OUT}/scatter_unfinished --no-figures)
# Failed impacts: counted, left out, the outputs written, exit status 3.
add_test(NAME cli.scatter_failures_exit_3
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=${MI};scatter;${SC}/failing.toml;--vary;damping=uniform:0:0.1;--samples;10;--seed;1;--integrator;reference;--out;${OUT}/scatter_failing;--no-figures"
                 -DEXPECT_RC=3 "-DEXPECT_REGEX=\n  0.0122284 +9 .*0 unfinished, 1 failed\n"
                 -DFILE=${OUT}/scatter_failing/bands.csv "-DFILE_REGEX=\n1\\.22284454499385197e-02,9,0,1,"
                 -P ${EXPECT_OUTPUT})

# Bad requests: one line naming the flag, exit status 2, no output directory.
set(scatter_refused
  "unknown_key|--vary radius_um=normal:1:0.1|--vary radius_um=normal:1:0.1: unknown key \"radius_um\" \\(a scatter varies the real keys: radius, mass, density, "
  "word_key|--vary adhesion_law=uniform:0:1|--vary adhesion_law=uniform:0:1: adhesion_law is not a real-valued key \\(a scatter varies"
  "integer_key|--vary n_hertz=normal:2000:10|--vary n_hertz=normal:2000:10: n_hertz is not a real-valued key"
  "grid_key|--vary v_max=normal:50:1|--vary v_max=normal:50:1: v_max sets the velocity grid, which all samples share: it cannot vary$"
  "v0_key|--vary v0=normal:1:0.1|--vary v0=normal:1:0.1: v0 is not used by a scatter: its velocities are the case's grid$"
  "no_equals|--vary damping|--vary damping: expected KEY=DIST, e.g. yield_strength=lognormal:500e6:0.3$"
  "unknown_distribution|--vary damping=gauss:0.1:0.01|--vary damping=gauss:0.1:0.01: unknown distribution \"gauss\" \\(expected normal:MEAN:SD, lognormal:MEDIAN:SIGMA or uniform:LO:HI\\)$"
  "one_number|--vary damping=normal:0.1|--vary damping=normal:0.1: normal takes two numbers: normal:MEAN:SD$"
  "three_numbers|--vary damping=uniform:0:0.1:0.2|--vary damping=uniform:0:0.1:0.2: uniform takes two numbers: uniform:LO:HI$"
  "not_a_number|--vary damping=uniform:0.1:x|--vary damping=uniform:0.1:x: HI: not a number: \"x\"$"
  "lo_not_below_hi|--vary damping=uniform:0.4:0.2|--vary damping=uniform:0.4:0.2: LO must be < HI \\(got 0.4 >= 0.2\\)$"
  "lo_equals_hi|--vary damping=uniform:0.4:0.4|--vary damping=uniform:0.4:0.4: LO must be < HI \\(got 0.4 >= 0.4\\)$"
  "sd_negative|--vary damping=normal:0.1:-0.01|--vary damping=normal:0.1:-0.01: SD must be >= 0 \\(got -0.01\\)$"
  "median_zero|--vary yield_strength=lognormal:0:0.3|--vary yield_strength=lognormal:0:0.3: MEDIAN must be > 0 \\(got 0\\)$"
  "sigma_negative|--vary yield_strength=lognormal:5e8:-0.3|--vary yield_strength=lognormal:5e8:-0.3: SIGMA must be >= 0 \\(got -0.3\\)$"
  "mean_nan|--vary damping=normal:nan:0.1|--vary damping=normal:nan:0.1: MEAN must be a finite number \\(got nan\\)$"
  "varied_twice|--vary damping=normal:0.1:0.01 --vary damping=uniform:0:1|--vary damping=uniform:0:1: damping is varied twice$"
  "samples_zero|--samples 0|--samples: must be an integer from 1 to 1000000 \\(got 0\\)$"
  "samples_too_many|--samples 1000001|--samples: must be an integer from 1 to 1000000 \\(got 1000001\\)$"
  "samples_not_a_number|--samples many|--samples: must be an integer from 1 to 1000000 \\(got \"many\"\\)$"
  "seed_zero|--seed 0|--seed: must be an integer from 1 to 4294967295 \\(gsl_rng_mt19937 uses 32 bits of the seed and takes 0 as its default 4357. got 0\\)$"
  "seed_too_large|--seed 4294967296|--seed: must be an integer from 1 to 4294967295 \\(.* got 4294967296\\)$"
  "seed_negative|--seed -1|--seed: must be an integer from 1 to 4294967295 \\(gsl_rng_mt19937 .* got -1\\)$"
  "seed_not_a_number|--seed abc|--seed: must be an integer from 1 to 4294967295 \\(gsl_rng_mt19937 .* got \"abc\"\\)$"
  "seed_beyond_64_bits|--seed 18446744073709551616|--seed: must be an integer from 1 to 4294967295 \\(gsl_rng_mt19937 .* got 18446744073709551616\\)$"
  "too_many_rejected|--vary yield_strength=normal:200e6:100e6|.*small.toml: --vary: [0-9]+ of [0-9]+ draws \\([0-9.]+ %\\) outside the valid range of the case, more than the 1 % a truncation may remove. the first: yield_strength: kappa_p = p_vdW/p_f = [0-9.]+ must be < 2/3 for adhesion_law \"tomas\". valid with yield_strength > 67466525\\.3[0-9]+ Pa, or hamaker < [0-9.e-]+ J(, or adhesion_law = \"plastic-core\" \\(which needs kappa_p < 1\\))?$"
  "every_draw_rejected|--vary density2=uniform:1000:2000|.*small.toml: --vary: 101 of 101 draws \\(100.0 %\\) outside .* the first: density2: "
  "jobs_negative|--jobs -1|--jobs: must be an integer from 0 \\(all cores\\) to [0-9]+ \\(got -1\\)$"
  "unknown_integrator|--integrator rk4|scatter: --integrator: rk4 not in")
foreach(entry IN LISTS scatter_refused)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 flags)
  list(GET parts 2 regex)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  # Defaults for the flags not under test.
  set(defaults "")
  foreach(flag_default "--vary;damping=uniform:0.3:0.4" "--samples;4" "--seed;1")
    list(GET flag_default 0 flag)
    if(NOT flags MATCHES "${flag}")
      list(APPEND defaults ${flag_default})
    endif()
  endforeach()
  cli_failure(NAME scatter_refuses.${name} REGEX "${regex}" NO_FILE ${OUT}/scatter_refused_${name}
              COMMAND scatter ${sc_small} ${defaults} ${flags} --out ${OUT}/scatter_refused_${name})
endforeach()
cli_failure(NAME scatter_refuses.too_many_impacts
            REGEX "--samples: 100001 samples x 1000 velocities are more than the 1e8 impacts a scatter keeps \\(16 bytes each\\): fewer samples or a smaller n_points$"
            NO_FILE ${OUT}/scatter_refused_impacts
            COMMAND scatter ${SC}/fine_grid.toml --vary damping=uniform:0:0.1 --samples 100001 --seed 1
                    --out ${OUT}/scatter_refused_impacts)
cli_failure(NAME scatter_refuses.missing_vary REGEX "scatter: --vary is required" COMMAND scatter ${sc_small} --samples 4 --seed 1)
cli_failure(NAME scatter_refuses.missing_seed REGEX "scatter: --seed is required"
            COMMAND scatter ${sc_small} --vary damping=uniform:0:1 --samples 4)
cli_failure(NAME scatter_refuses.unwritable_out REGEX "/proc/microimpact-scatter: cannot create the directory"
            COMMAND scatter ${sc_small} --vary damping=uniform:0.3:0.4 --samples 2 --seed 1 --no-figures
                    --out /proc/microimpact-scatter)
# Without gnuplot, a figure is refused before any work, with the way out (exit status 1).
add_test(NAME cli.scatter_refuses.no_gnuplot
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=${CMAKE_COMMAND};-E;env;PATH=${CMAKE_CURRENT_BINARY_DIR}/no_such_dir;${MI};scatter;${sc_small};--vary;damping=uniform:0.3:0.4;--samples;2;--seed;1;--out;${OUT}/scatter_no_gnuplot"
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=^microimpact: error: gnuplot not found in PATH.*--no-figures$"
                 -DNO_FILES=${OUT}/scatter_no_gnuplot -P ${EXPECT_FAILURE})
