# Oblique impacts (docs/model.md section 13), C++ only: `run` reports them, the head-on report
# keeps its bytes, the energy budget closes per mechanism, the gross-sliding closed form holds;
# bad oblique keys, flags and commands are refused; the Fortran refuses the keys clearly.
set(OBLIQUE ${DATA}/oblique)
if(Python3_EXECUTABLE)
  foreach(check IN ITEMS head_on budget sliding spheres)
    add_test(NAME cli.oblique.${check}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/oblique_checks.py ${MI} ${DATA}
                     ${MICROIMPACT_CASES_DIR} ${check})
  endforeach()
endif()
cli_output(NAME oblique.report
           REGEX "oblique impact [^\n]*\n  v_n in  +0\\.5 m/s[^\n]*\n  v_t in / out  +0\\.8660254038 m/s / 0\\.7660254038 m/s[^\n]*\n  tangential COR +0\\.884529946[0-9]*[^\n]*\n  rebound angle +56\\.8667[0-9]* deg"
           COMMAND run ${OBLIQUE}/elastic_sliding.toml)
cli_output(NAME oblique.check_valid REGEX "^valid\n$" COMMAND check ${OBLIQUE}/adhesive_all.toml)

# Bad keys: name | --set | the message after "microimpact: error: --set ...: " ("." for a bracket:
# a bracket would join the list's entries)
set(oblique_bad
  "friction_negative|friction=-0.1|friction: must be in .0, 10.: friction coefficients of solids are 0 to about 1 \\(got -0\\.1\\)$"
  "angle_90|impact_angle=90|impact_angle: must be in .0, 90\\) degrees from the normal: at 90 the sphere does not reach the surface \\(got 90\\)$"
  "angle_negative|impact_angle=-5|impact_angle: must be in .0, 90\\) degrees"
  "angle_nan|impact_angle=nan|impact_angle: must be in .0, 90\\) degrees"
  "tangential_velocity_negative|tangential_velocity=-1|tangential_velocity: must be a finite number >= 0"
  "spin_inf|spin=inf|spin: must be a finite number \\(got inf\\)$"
  "friction_adhesion_half|friction_adhesion=0.5|friction_adhesion: needs friction"
  "tangential_damping_without_friction|tangential_damping=0.5|tangential_damping: needs friction"
  "rolling_without_stiffness|rolling_friction=0.01|rolling_friction: needs rolling_stiffness$"
  "rolling_stiffness_alone|rolling_stiffness=10|rolling_stiffness: needs rolling_friction$"
  "twisting_without_friction|twisting_marshall=1|twisting_marshall: needs friction")
foreach(entry IN LISTS oblique_bad)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 set)
  list(GET parts 2 regex)
  cli_failure(NAME oblique.bad.${name} REGEX "--set ${set}: ${regex}"
              COMMAND run ${MICROIMPACT_CASES_DIR}/traj_pf500_d000_v1.toml --set ${set})
endforeach()
# Rules between keys, on the file's keys.
cli_failure(NAME oblique.bad.switch_not_0_or_1 REGEX "--set friction_adhesion=0.5: friction_adhesion: must be 0 or 1 \\(off or on\\)"
            COMMAND run ${OBLIQUE}/elastic_sliding.toml --set friction_adhesion=0.5)
cli_failure(NAME oblique.bad.tangential_damping_large REGEX "--set tangential_damping=3: tangential_damping: must be in .0, 2., as damping"
            COMMAND run ${OBLIQUE}/elastic_sliding.toml --set tangential_damping=3)
cli_failure(NAME oblique.bad.angle_and_tangential_velocity
            REGEX "--set tangential_velocity=1: impact_angle: cannot be given together with tangential_velocity: the angle sets it$"
            COMMAND run ${OBLIQUE}/elastic_sliding.toml --set tangential_velocity=1)
cli_failure(NAME oblique.bad.friction_with_effective_modulus
            REGEX "--set effective_modulus=38e9: friction: cannot be given together with effective_modulus: the shear modulus needs young and poisson$"
            COMMAND run ${OBLIQUE}/elastic_sliding.toml --set effective_modulus=38e9)
# Flags run does not take for an oblique impact, commands that simulate head-on impacts only.
cli_failure(NAME oblique.no_trace REGEX "--trace: not available for an oblique impact$" NO_FILE ${OUT}/oblique_trace.csv
            COMMAND run ${OBLIQUE}/elastic_sliding.toml --trace ${OUT}/oblique_trace.csv)
cli_failure(NAME oblique.no_out REGEX "--out: not available for an oblique impact \\(use --json\\)$" NO_FILE ${OUT}/oblique_out.csv
            COMMAND run ${OBLIQUE}/elastic_sliding.toml --out ${OUT}/oblique_out.csv)
cli_failure(NAME oblique.no_adaptive REGEX "--integrator: an oblique impact has the reference scheme only$"
            COMMAND run ${OBLIQUE}/elastic_sliding.toml --integrator adaptive)
cli_failure(NAME oblique.sweep_refused
            REGEX ".*elastic_sliding.toml: impact_angle: an oblique impact key: only `microimpact run` simulates oblique impacts \\(docs/model.md section 13\\) \\(got 60\\)$"
            NO_FILE ${OUT}/oblique_sweep.csv COMMAND sweep ${OBLIQUE}/elastic_sliding.toml --out ${OUT}/oblique_sweep.csv)
# A trajectory of reproduce is a head-on impact: its oblique key is refused, not ignored.
cli_failure(NAME oblique.reproduce_trajectory_refused
            REGEX ".*traj_oblique.toml: impact_angle: an oblique impact key: only `microimpact run` simulates oblique impacts \\(docs/model.md section 13\\) \\(got 30\\)$"
            NO_FILE ${OUT}/reproduce_oblique
            COMMAND reproduce --no-figures --cases ${DATA}/reproduce_oblique --out ${OUT}/reproduce_oblique)
cli_failure(NAME oblique.thresholds_refused REGEX ".*elastic_sliding.toml: impact_angle: an oblique impact key"
            COMMAND thresholds ${OBLIQUE}/elastic_sliding.toml)
if(MICROIMPACT_WITH_FORTRAN)
  file(MAKE_DIRECTORY ${OUT}/oblique_fortran)
  add_test(NAME cli.oblique.fortran_refuses
           COMMAND ${CMAKE_COMMAND} -DMI=${MI} -DF90=$<TARGET_FILE:microimpact_f90> -DCASE=${OBLIQUE}/elastic_sliding.toml
                   -DKEY=impact_angle -DWORK=${OUT}/oblique_fortran -P ${CMAKE_CURRENT_SOURCE_DIR}/oblique_fortran.cmake)
endif()
# check tests an oblique impact at its normal speed, as run does (v0 cos 89 deg here, not v0).
cli_output(NAME oblique.check_normal_speed REGEX "^valid\n$"
           COMMAND check ${OBLIQUE}/elastic_sliding.toml --set impact_angle=89 --set v0=2e4)
