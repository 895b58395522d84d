# The lammps label: pair_style microimpact in LAMMPS against `microimpact run` (head-on
# impacts of two spheres, the same case files), on 1, 2 and 4 MPI ranks, newton on and off,
# restart files, atoms migrating between ranks in mid-contact, every way of loading the
# plugin, and the input errors. docs/lammps.md says what each bound is and why.
#
# /usr/bin/python3 first: python3-lammps (the module route) is in Debian's dist-packages,
# which another python3 on PATH (pyenv) does not see; any python >= 3.11 (tomllib) runs the rest.
find_program(MICROIMPACT_LAMMPS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MICROIMPACT_LAMMPS_PYTHON)
  find_package(Python3 3.11 COMPONENTS Interpreter)
  set(MICROIMPACT_LAMMPS_PYTHON ${Python3_EXECUTABLE})
endif()
find_program(MICROIMPACT_MPIRUN NAMES mpirun)
find_program(MICROIMPACT_STOCK_LMP NAMES lmp)

set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(WORK ${CMAKE_CURRENT_BINARY_DIR})
set(SPHERES ${PROJECT_SOURCE_DIR}/cases/spheres)
set(VELOCITIES 0.01,0.1,0.3,1,5,20,50)  # the paper's range, a handful of points

# headon(<test name> <check> <case file> [arguments of headon.py ...])
function(headon name check case)
  add_test(NAME lammps.${name}
           COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/headon.py ${check} ${case} ${ARGN}
                   --microimpact $<TARGET_FILE:microimpact> --lmp $<TARGET_FILE:lmp_microimpact>
                   --work ${WORK}/${name})
  set_tests_properties(lammps.${name} PROPERTIES LABELS "lammps" TIMEOUT 300)
endfunction()

# Agreement with `microimpact run`, per case (bounds: docs/lammps.md "Validation").
# Undamped: the same scheme, same dt, only rounding differs: 1e-9 on the COR.
headon(agree.silica_pair agree ${SPHERES}/cor_silica_pair.toml --v0 ${VELOCITIES} --bound 1e-9)
headon(agree.small_on_large agree ${SPHERES}/cor_small_on_large.toml --v0 ${VELOCITIES} --bound 1e-9)
headon(agree.small_on_frozen_large agree ${HERE}/cases/small_on_fixed_large.toml --v0 ${VELOCITIES} --bound 1e-9)
headon(agree.silica_pair_elastic agree ${HERE}/cases/pair_elastic_d000.toml --v0 ${VELOCITIES} --bound 1e-9)
# Two atom types, the unlike pair mixed (E* of both, w12 = 2 sqrt(gamma1 gamma2), the softer
# p_f), against the two-sphere case of the mixed keys: undamped, the same 1e-9.
headon(agree.mixture agree ${HERE}/cases/mix_pair.toml --v0 ${VELOCITIES} --bound 1e-9
       --types ${HERE}/cases/mix_type1.toml,${HERE}/cases/mix_type2.toml)
# Damped, LAMMPS's half-step velocity in the damping: first order in dt, 1e-4.
headon(agree.silica_pair_d035 agree ${HERE}/cases/pair_pf500_d035.toml --v0 ${VELOCITIES} --bound 1e-4)
headon(agree.silica_pair_elastic_d015 agree ${HERE}/cases/pair_elastic_d015.toml --v0 ${VELOCITIES} --bound 1e-4)
headon(agree.small_on_large_d035 agree ${HERE}/cases/small_on_large_d035.toml --v0 ${VELOCITIES} --bound 1e-4)
# Damped with microimpact's predictor v* = v + a dt: the reference scheme again, 1e-9.
headon(agree.silica_pair_d035_predictor agree ${HERE}/cases/pair_pf500_d035.toml --v0 ${VELOCITIES}
       --bound 1e-9 --pstyle "damping_velocity predictor")
headon(agree.silica_pair_elastic_d015_predictor agree ${HERE}/cases/pair_elastic_d015.toml --v0 ${VELOCITIES}
       --bound 1e-9 --pstyle "damping_velocity predictor")
# compute pair microimpact's plastic and adhesive work (c_ID[10], c_ID[11]) against microimpact
# run's W_plastic, W_adhesion (rebounds with yield, detached flattened at 20 m/s), with the
# predictor: the same history to rounding, 1e-9 E_in; the budget closes within 2e-5 E_in
# (run's closed form 1e-5 E_in and the damping quadrature 1e-5 E_in, docs/lammps.md).
headon(budget.silica_pair_d035 budget ${HERE}/cases/pair_pf500_d035.toml --v0 0.3,1,5,20 --bound 1e-9
       --closure 2e-5 --pstyle "damping_velocity predictor")
headon(damping_velocity_dt dtconv ${HERE}/cases/pair_pf500_d035.toml --v0 5 --ratio 1.7)

if(MICROIMPACT_MPIRUN)
  # The same COR, to the bit, on 1, 2 and 4 ranks (the atoms on different ranks), newton on/off.
  headon(ranks.silica_pair_d035 ranks ${HERE}/cases/pair_pf500_d035.toml --v0 1 --bound 1e-4)
  headon(ranks.small_on_frozen_large ranks ${HERE}/cases/small_on_fixed_large.toml --v0 1 --bound 1e-9)
  # The plastic and adhesive works with the atoms on 2 ranks, newton on and off: those of 1 rank.
  headon(ranks.budget_silica_pair_d035 budget ${HERE}/cases/pair_pf500_d035.toml --v0 1,20 --bound 1e-9
         --closure 2e-5 --pstyle "damping_velocity predictor" --ranks)
  # Restart files written in mid-contact (loading, unloading, tail), read on 1 or 2 ranks.
  headon(restart.silica_pair_d035 restart ${HERE}/cases/pair_pf500_d035.toml --v0 1 --at 0.1,0.25,0.6)
  headon(restart.silica_pair_d035_predictor restart ${HERE}/cases/pair_pf500_d035.toml --v0 1 --at 0.25
         --pstyle "damping_velocity predictor")
  # A pair drifting at 256 m/s: atom 2 changes rank while unloading; its history goes with it.
  headon(migration.silica_pair_d035 drift ${HERE}/cases/pair_pf500_d035.toml --v0 1 --at 0.3 --bound 1e-9)
endif()

# fix wall/microimpact: the paper's sphere (cases/cor_pf500_d035.toml) on a zplane wall against
# `microimpact run` on the plane at a stick, a rebound without yield, a stick after yield and
# two rebounds after yield (docs/lammps.md "Walls": the bounds as for two spheres).
function(wall name check)
  add_test(NAME lammps.${name}
           COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/wall.py ${check} ${PROJECT_SOURCE_DIR}/cases/cor_pf500_d035.toml
                   ${ARGN} --microimpact $<TARGET_FILE:microimpact> --lmp $<TARGET_FILE:lmp_microimpact>
                   --work ${WORK}/${name})
  set_tests_properties(lammps.${name} PROPERTIES LABELS "lammps" TIMEOUT 300)
endfunction()
set(WALL_VELOCITIES 0.05,0.1,0.2,1,5)
# The Tsuji damping work f_ID[4] against W_damping: two quadratures of the same integral (first
# order in dt with the half-step velocity, second with the predictor).
wall(wall.agree agree --v0 ${WALL_VELOCITIES} --bound 1e-4 --work-bound 1e-3)
wall(wall.agree_predictor agree --v0 ${WALL_VELOCITIES} --bound 1e-9 --work-bound 1e-5
     --fstyle "damping_velocity predictor")
# The fix's plastic and adhesive work (f_ID[10], f_ID[11]) against microimpact run's W_plastic,
# W_adhesion (rebounds with yield; 20 m/s detaches flattened), with the predictor: 1e-9 E_in; the
# budget closes within 2e-5 E_in, as for two spheres (budget.silica_pair_d035).
wall(wall.budget budget --v0 0.3,1,5,20 --bound 1e-9 --closure 2e-5 --fstyle "damping_velocity predictor")
# The hi wall, xplane and yplane: the mirrored impact, the same bits.
wall(wall.mirror mirror --v0 1)
# Inside a zcylinder of radius 2 R, out along x: the xplane wall's COR to the bit (curvature not counted).
wall(wall.cylinder cylinder --v0 1)
if(MICROIMPACT_MPIRUN)
  # The atom crosses the boundary of 2 ranks while unloading; restart files in mid-contact.
  wall(wall.ranks ranks --v0 1 --at 0.3)
  wall(wall.restart restart --v0 1 --at 0.1,0.25,0.6)
  # Four atoms at once, sorted every step, passing each other and the ranks' boundary in contact.
  wall(wall.row row --v0 0.3,1,3,1)
  wall(wall.restart_predictor restart --v0 1 --at 0.25 --fstyle "damping_velocity predictor")
endif()
# Friction at the wall (docs/lammps.md "Friction at the wall"): oblique impacts of the spinning
# sphere with every friction term against microimpact run (its normal is fixed, as the wall's),
# against fix wall/gran granular in the non-adhesive, non-yielding limit, the energy budget per
# mechanism, restart files and rank changes in mid-contact.
function(wall_friction name check)
  add_test(NAME lammps.${name}
           COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/wall_friction.py ${check}
                   ${PROJECT_SOURCE_DIR}/cases/cor_pf500_d035.toml ${ARGN} --microimpact $<TARGET_FILE:microimpact>
                   --lmp $<TARGET_FILE:lmp_microimpact> --work ${WORK}/${name})
  set_tests_properties(lammps.${name} PROPERTIES LABELS "lammps" TIMEOUT 300)
endfunction()
set(WALL_ANGLES 10,20,30,45,60,70,80)
wall_friction(wall.friction_run run --angles ${WALL_ANGLES} --bound 1e-9 --fstyle "damping_velocity predictor")
wall_friction(wall.friction_run_half_step run --angles ${WALL_ANGLES} --bound 1e-3)
wall_friction(wall.friction_granular granular --angles ${WALL_ANGLES} --bound 1e-12)
wall_friction(wall.friction_budget budget --angles 45)
if(MICROIMPACT_MPIRUN)
  wall_friction(wall.friction_restart restart --angles 45 --at 0.1,0.25)
endif()
add_test(NAME lammps.wall.errors
         COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/wall_errors.py $<TARGET_FILE:lmp_microimpact> ${HERE}/in.wall_errors
                 ${WORK}/wall_errors)
set_tests_properties(lammps.wall.errors PROPERTIES LABELS "lammps" TIMEOUT 300)
# A wall restart file of layout 1 (cases/wall_layout*.restart, written by the build of layout 1:
# wall_layout.py write): without friction read and run on as this build's, with friction refused.
add_test(NAME lammps.wall.restart_layout
         COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/wall_layout.py $<TARGET_FILE:lmp_microimpact> ${HERE}
                 ${WORK}/wall_layout)
set_tests_properties(lammps.wall.restart_layout PROPERTIES LABELS "lammps" TIMEOUT 300)

# Oblique impacts with the friction keywords (docs/lammps.md, "Tangential, rolling and twisting
# contact"): LAMMPS's own pair granular as the oracle in the non-adhesive, non-yielding,
# undamped limit (bound h_max/R: the lever arm R - h/2 of its torques, ours R), single() for
# compute pair/local, the energy budget per mechanism (1e-3 E_in), restart files written in
# mid-contact.
function(oblique name check)
  add_test(NAME lammps.${name}
           COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/oblique.py ${check} ${ARGN}
                   --lmp $<TARGET_FILE:lmp_microimpact> --work ${WORK}/${name})
  set_tests_properties(lammps.${name} PROPERTIES LABELS "lammps" TIMEOUT 300)
endfunction()
oblique(oblique.granular_oracle oracle --angles 10,20,30,45,60,70,80)
oblique(oblique.granular_cluster cluster --angles 30)
# With adhesion and yield: against microimpact run's oblique impact of the same two spheres.
oblique(oblique.against_run run --angles 20,45,70 --microimpact $<TARGET_FILE:microimpact>)
oblique(oblique.pair_local single --angles 45)
oblique(oblique.budget budget --angles 45)
if(MICROIMPACT_MPIRUN)
  oblique(oblique.restart restart --angles 45 --at 0.2,0.6)
  # A drifting pair: atom 2 changes rank in mid-contact; its friction history is seen from atom 1.
  oblique(oblique.migration drift --angles 45)
endif()

if(MICROIMPACT_MPIRUN AND MICROIMPACT_STOCK_LMP)
  # lmp_microimpact, Debian's lmp with the `python` command, the python3-lammps module.
  headon(routes routes ${HERE}/cases/pair_pf500_d035.toml --v0 1 --bound 1e-4
         --loader $<TARGET_FILE:lmp_plugin_loader> --plugin $<TARGET_FILE:microimpactplugin>
         --stock-lmp ${MICROIMPACT_STOCK_LMP})
endif()

# The standard `plugin load` needs a LAMMPS with the PLUGIN package, built as a shared library,
# which Debian's is not. scripts/test-lammps-plugin.sh builds one from Debian's source package
# (9 minutes of CPU, 28 minutes on 2 busy cores: too long for the default run) and runs this test with it. Without one
# given, the test is not registered at all, so the default run skips nothing.
set(MICROIMPACT_LMP_WITH_PLUGIN "" CACHE FILEPATH "An lmp with the PLUGIN package, for the test lammps.plugin_load")
if(MICROIMPACT_LMP_WITH_PLUGIN)
  if(NOT EXISTS ${MICROIMPACT_LMP_WITH_PLUGIN})
    message(FATAL_ERROR "MICROIMPACT_LMP_WITH_PLUGIN: no such file: ${MICROIMPACT_LMP_WITH_PLUGIN}")
  endif()
  if(NOT MICROIMPACT_MPIRUN)
    message(FATAL_ERROR "MICROIMPACT_LMP_WITH_PLUGIN given, but lammps.plugin_load also runs on 2 ranks: no mpirun found")
  endif()
  headon(plugin_load routes ${HERE}/cases/pair_pf500_d035.toml --v0 1 --bound 1e-4
         --loader $<TARGET_FILE:lmp_plugin_loader> --plugin $<TARGET_FILE:microimpactplugin>
         --plugin-lmp ${MICROIMPACT_LMP_WITH_PLUGIN})
  message(STATUS "lammps.plugin_load: plugin load in ${MICROIMPACT_LMP_WITH_PLUGIN}")
else()
  message(STATUS "lammps.plugin_load (the real `plugin load`) not registered: it needs an lmp with the PLUGIN "
                 "package; scripts/test-lammps-plugin.sh builds one and runs it (-DMICROIMPACT_LMP_WITH_PLUGIN=<lmp>)")
endif()

# fix pour of spheres larger than any atom present at the start: the cutoff must cover them.
# 1 % of Ri + Rj: the pairs at rest, pressed by adhesion after impacts at a few m/s, overlap
# by < 0.1 %; without the poured radius in the cutoff they pass through each other (52 %).
add_test(NAME lammps.pour_cutoff
         COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/pour.py $<TARGET_FILE:lmp_microimpact> ${HERE}/in.pour
                 ${WORK}/pour 0.01)
# With a surface energy each contact's pull-off follows its effective radius (three pairs of
# different radii in one run, to rounding).
add_test(NAME lammps.pull_off_radius
         COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/pull_off.py $<TARGET_FILE:lmp_microimpact> ${HERE}/in.pull_off
                 ${WORK}/pull_off)
# In four parts (lammps.errors.1 ... .4), each its own work directory: about 50 LAMMPS starts, of up
# to 10 s each on a bare machine (Open MPI's start; 0.5 s here), would not fit one test's timeout.
foreach(part 1 2 3 4)
  add_test(NAME lammps.errors.${part}
           COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/lammps_errors.py $<TARGET_FILE:lmp_microimpact>
                   ${HERE}/in.errors ${WORK}/errors${part} ${part}/4)
  set_tests_properties(lammps.errors.${part} PROPERTIES LABELS "lammps" TIMEOUT 300)
endforeach()
# An MPI_Finalize that crashes (error->all calls it before exit(); Open MPI 4.1's does now and
# then) keeps the banner and the ERROR line on stdout: lmp_microimpact writes it line by line.
add_library(crash_in_finalize MODULE crash_in_finalize.c)
set_target_properties(crash_in_finalize PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${WORK})
add_dependencies(lmp_microimpact crash_in_finalize)  # built with the program it tests (--target lmp_microimpact)
add_test(NAME lammps.errors_crash_in_finalize
         COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/crash_in_finalize.py $<TARGET_FILE:lmp_microimpact>
                 $<TARGET_FILE:crash_in_finalize> ${HERE}/in.errors ${WORK}/crash_in_finalize)
# The plugin exports the standard entry point of LAMMPS's `plugin load` (always run; the real
# load by LAMMPS's PLUGIN package is lammps.plugin_load above, docs/lammps.md "Validation").
add_test(NAME lammps.plugin_entry_point
         COMMAND ${CMAKE_COMMAND} -DPLUGIN=$<TARGET_FILE:microimpactplugin> -P ${HERE}/entry_point.cmake)
# A restart file of this build is read mid-contact; one of a build before history layout 2
# (cases/layout1_contact.restart) is refused with one ERROR.
add_test(NAME lammps.restart_layout
         COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/restart_layout.py $<TARGET_FILE:lmp_microimpact>
                 ${HERE}/in.restart_layout ${WORK}/restart_layout)
# A pair_coeff between runs applies to the contacts that exist (in.coeff_change: the RESULT
# of the build that derived each contact's material at every step, to the bit).
file(MAKE_DIRECTORY ${WORK}/coeff_change)
add_test(NAME lammps.coeff_change
         COMMAND $<TARGET_FILE:lmp_microimpact> -in ${HERE}/in.coeff_change -log none -echo none -nocite
         WORKING_DIRECTORY ${WORK}/coeff_change)
set_tests_properties(lammps.coeff_change PROPERTIES PASS_REGULAR_EXPRESSION
                     "RESULT attached=0 vrel=0.021713442741801502 h=-4.5320622956515203e-09")
# Radii changed by fix adapt within a run: the contact's material follows them (in.adapt: the
# RESULT of the build that derived it at every step, to the bit).
file(MAKE_DIRECTORY ${WORK}/adapt)
add_test(NAME lammps.adapt
         COMMAND $<TARGET_FILE:lmp_microimpact> -in ${HERE}/in.adapt -log none -echo none -nocite
         WORKING_DIRECTORY ${WORK}/adapt)
set_tests_properties(lammps.adapt PROPERTIES PASS_REGULAR_EXPRESSION
                     "RESULT attached=1 vrel=0.119995536057542 h=1.3812124073238799e-10")
if(MICROIMPACT_MPIRUN)
  # The polydisperse benchmark (lammps/bench/bench.sh, a small packing): every style keeps the
  # same contacts at every step, on 1 and 2 ranks (like with like; the speeds are not tested).
  add_test(NAME lammps.bench_held
           COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/bench_held.py ${PROJECT_SOURCE_DIR}/lammps/bench/bench.sh
                   $<TARGET_FILE:lmp_microimpact>)
  set_tests_properties(lammps.bench_held PROPERTIES LABELS "lammps" TIMEOUT 300)
endif()
set_tests_properties(lammps.errors_crash_in_finalize lammps.plugin_entry_point lammps.pour_cutoff
                     lammps.pull_off_radius lammps.restart_layout lammps.coeff_change lammps.adapt
                     PROPERTIES LABELS "lammps" TIMEOUT 300)

# The deposition example (lammps/examples/deposit, docs/lammps.md "Example: deposition and an
# agglomerate") at its test size, 200 + 20 spheres, 900 000 steps, 1 rank: the energy budget
# (kinetic + counted works <= input + adhesion of the end's contacts), overlaps <= 1 % of
# Ri + Rj, >= 80 % of the agglomerate's spheres in contact with the deposit (a few are knocked
# off). deposit: the normal law only; deposit_friction: with tangential mindlin and rolling sds.
function(deposit name)
  add_test(NAME lammps.${name}
           COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/deposit.py $<TARGET_FILE:lmp_microimpact>
                   ${PROJECT_SOURCE_DIR}/lammps/examples/deposit ${WORK}/${name} ${ARGN})
  set_tests_properties(lammps.${name} PROPERTIES LABELS "lammps" TIMEOUT 300)
endfunction()
deposit(deposit --var friction off)
deposit(deposit_friction --var friction on)

# Friction on adhesive contacts at rest (at_rest.py, in.at_rest): three spheres in a triangle,
# no contact slips by symmetry; every friction keyword line must leave the run of the normal law
# alone (friction works at rounding, the same kinetic energy), on 1 rank and 2 with newton off.
add_test(NAME lammps.friction_at_rest
         COMMAND ${MICROIMPACT_LAMMPS_PYTHON} ${HERE}/at_rest.py $<TARGET_FILE:lmp_microimpact> ${WORK}/friction_at_rest)
set_tests_properties(lammps.friction_at_rest PROPERTIES LABELS "lammps" TIMEOUT 300)
