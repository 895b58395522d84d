# The layers point down only (docs/port-map.md): fails when a source of a layer includes or
# uses what that layer must not.
#   cmake -DROOT=<source dir> -P check_layers.cmake
set(failures "")

# check(<glob> <regex> <why>): every file matching <glob> under ROOT must not match <regex>.
function(check glob regex why)
  file(GLOB_RECURSE files ${ROOT}/${glob})
  if(NOT files)
    set(failures "${failures}\n  no files match ${glob}" PARENT_SCOPE)
    return()
  endif()
  foreach(f IN LISTS files)
    file(STRINGS ${f} hits REGEX "${regex}")
    if(hits)
      file(RELATIVE_PATH rel ${ROOT} ${f})
      list(GET hits 0 first)
      string(STRIP "${first}" first)
      set(failures "${failures}\n  ${rel}: ${why}: ${first}")  # every file, not only the last
    endif()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

set(io_headers "<(iostream|fstream|sstream|ostream|istream|cstdio|filesystem|unistd\\.h|spawn\\.h|fcntl\\.h|sys/)")
set(io_libraries "<(fmt/|toml\\+\\+/|CLI/)")
# C++ kernels: the standard library only, no I/O; C++ core: + GSL, no I/O, no formatting.
check("cpp/kernels/*" "#include[ \t]*(<gsl/|\"microimpact/(core|fit|io)/)" "kernels use only the standard library")
check("cpp/kernels/*" "#include[ \t]*${io_headers}" "no I/O in the kernels")
check("cpp/kernels/*" "#include[ \t]*${io_libraries}" "no formatting or file libraries in the kernels")
check("cpp/core/*" "#include[ \t]*\"microimpact/io/" "core must not use io")
check("cpp/core/*" "#include[ \t]*${io_headers}" "no I/O, streams or processes in the core")
check("cpp/core/*" "#include[ \t]*${io_libraries}" "no fmt, toml++ or CLI11 in the core")
# The fit (microimpact::fit) is a layer over the core: the core never includes it; the fit, like
# the core, does no I/O and uses no io.
check("cpp/core/*" "#include[ \t]*\"microimpact/fit/" "core must not use the fit")
check("cpp/fit/*" "#include[ \t]*\"microimpact/io/" "the fit must not use io")
check("cpp/fit/*" "#include[ \t]*${io_headers}" "no I/O, streams or processes in the fit")
check("cpp/fit/*" "#include[ \t]*${io_libraries}" "no fmt, toml++ or CLI11 in the fit")
check("cpp/io/*" "#include[ \t]*(<CLI/|\"(cli_support|commands|progress|gnuplot)\\.hpp\")" "io must not use the app")
# Tools-only code (cpp/tools: microimpact_tools, synthetic data and the scatter comparison) is
# for the study programs and the tests: no installed library and no front end builds on it.
foreach(layer kernels core fit io study app python)
  check("cpp/${layer}/*" "#include[ \t]*\"microimpact/tools/" "only cpp/tools and the tests use the tools-only library")
endforeach()
# The application layer (cpp/study, microimpact::study) is over core, fit and io: none of them
# includes it, and it holds no front end's vocabulary (CLI11, Python, the app's files).
foreach(layer kernels core fit io)
  check("cpp/${layer}/*" "#include[ \t]*\"microimpact/study/" "${layer} must not use study")
endforeach()
check("cpp/study/*" "#include[ \t]*(<CLI/|<pybind11/|<Python\\.h|\"(cli_support|commands|progress|gnuplot|py_[a-z_]*)\\.hpp\")"
      "study is no front end")
# The front ends (app, python) leave the use cases' checks, tallies and limits to study: each is
# written once (issue 21), a front end only parses, calls and renders.
set(study_calls "(^|[^:a-z_])(check_sweep|check_impact|sweep_warnings|impact_warnings|count_yielded_stick|sticks_after_yield|validate_samples|validate_seed|validate_speed|validate_free_keys|default_free_key|parse_variation|stream_sweep|sweep_in_lanes|run_scatter|fit_band)\\(")
foreach(front app python)
  check("cpp/${front}/*.?pp" "${study_calls}" "the checks and tallies of the use cases are study's")
  check("cpp/${front}/*.?pp" "constexpr[^;]*max_jobs" "the limit of --jobs is study's")
  check("cpp/${front}/*.?pp" "must be an integer from" "the range of an integer argument is study's")
  check("cpp/${front}/*.?pp" "not given, and" "the impact velocity of run is study's (impact_velocity)")
  check("cpp/${front}/*.?pp" "only available with" "the trace's integrator is study's (trace_argument)")
endforeach()
check("cpp/python/microimpact/*.py" "MAX_JOBS[ \t]*=" "the limit of jobs is study's (_core.MAX_JOBS)")
# Nor do they simulate: run (cmd_run.cpp, trace_output.cpp, py_run.cpp) and reproduce
# (reproduce.cpp) are study calls like the others, the core's impacts, sweeps and threshold
# searches are made in study only.
set(core_simulations "(^|[^:a-z_])(simulate_impact|simulate_impact_adaptive|simulate_with|simulate_oblique_impact|simulate_all|run_sweep|find_thresholds|impact_function)\\(")
foreach(front app python)
  check("cpp/${front}/*.?pp" "${core_simulations}" "a front end calls study, not the core's simulations")
endforeach()
check("cpp/python/microimpact/*.py" "must be an integer from" "the range of an integer argument is study's")
# The Python module's arrays come from io's column table (impact_columns.hpp), not from the CSV
# header the program prints.
check("cpp/python/*.?pp" "write_impact_header" "the Python module takes the impact table's columns from io's column table")
# The Python module (cpp/python) is an app beside the command line: only it includes pybind11
# or Python, and it does not build on the command line's own files.
set(python_headers "<(pybind11/|Python\\.h)")
foreach(layer kernels core fit io app)
  check("cpp/${layer}/*" "#include[ \t]*${python_headers}" "only cpp/python binds to Python")
endforeach()
check("cpp/python/*"
      "#include[ \t]*(<CLI/|\"(\\.\\./app/|cli_support|commands|progress|gnuplot|trace_output|paper_|reproduce|figure_))"
      "the Python module uses core and io, not the command line's files")
# The LAMMPS pair style (lammps/): the kernels only, never the core or io (GSL is GPL-3.0, LAMMPS GPL-2.0).
check("lammps/src/*" "#include[ \t]*[<\"](microimpact/(core|fit|io)/|gsl/)" "the LAMMPS pair style uses only the kernels")
check("lammps/CMakeLists.txt" "^[^#]*(microimpact(::|_)(core|fit|io)|GSL)" "the LAMMPS plugin links only the kernels")
# Fortran: kernels use no other layer; core no io; neither reads or writes anything.
check("legacy_fortran/kernels/*.f90" "^[ \t]*use[ \t]+(case_data|impact|sweep|case_input|messages|report_io|output_files)"
      "kernels use no other layer")
check("legacy_fortran/core/*.f90" "^[ \t]*use[ \t]+(case_input|messages|report_io|output_files)" "core must not use io")
check("legacy_fortran/kernels/*.f90" "^[ \t]*(write|read|open|close|print)[ \t]*[(*]" "no I/O in the kernels")
check("legacy_fortran/core/*.f90" "^[ \t]*(write|read|open|close|print)[ \t]*[(*]" "no I/O in the core")

if(failures)
  message(FATAL_ERROR "layering broken:${failures}")
endif()
message(STATUS "layers: kernels use only the standard library, core no I/O nor the fit, the fit no I/O, io not the app, in both languages; "
               "study is under the front ends and makes their checks, tallies and simulations; "
               "only cpp/python binds to Python, the LAMMPS pair style only the kernels, only cpp/tools and the tests the tools-only library")
