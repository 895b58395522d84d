# The microimpact command line: one file per subcommand, progress, the paper's figure table,
# figure scripts (text) and running gnuplot (a process) apart.
add_executable(microimpact
  main.cpp
  cli_support.cpp
  progress.cpp
  cmd_run.cpp
  trace_output.cpp
  cmd_sweep.cpp
  cmd_thresholds.cpp
  cmd_scatter.cpp
  scatter_summary.cpp
  cmd_reproduce.cpp
  cmd_check.cpp
  cmd_deck.cpp
  cmd_fit.cpp
  fit_report.cpp
  fit_figure.cpp
  reproduce.cpp
  thresholds_summary.cpp
  paper_figures.cpp
  gnuplot_text.cpp
  cor_figure.cpp
  case_figure.cpp
  scatter_figure.cpp
  trajectory_figure.cpp
  gnuplot.cpp)
target_link_libraries(microimpact PRIVATE microimpact_io CLI11::CLI11 fmt::fmt
                                          microimpact_numerics microimpact_warnings)
set_target_properties(microimpact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(microimpact PRIVATE
  MICROIMPACT_DEFAULT_CASES_DIR="${MICROIMPACT_CASES_DIR}"
  MICROIMPACT_VERSION="${PROJECT_VERSION}")
