# The application layer (microimpact::study): one call per use case (check, run, sweep,
# thresholds, scatter, fit, reproduce) shared by the command line and the Python module, over core, fit and io. The
# checks, limits and messages of the use cases live here once; the front ends render.
add_library(microimpact_study
  src/study.cpp
  src/check.cpp
  src/run.cpp
  src/sweep.cpp
  src/scatter.cpp
  src/fit.cpp
  src/fit_report.cpp
  src/reproduce.cpp)
add_library(microimpact::study ALIAS microimpact_study)
target_sources(microimpact_study PUBLIC FILE_SET HEADERS BASE_DIRS include FILES
  include/microimpact/study/study.hpp
  include/microimpact/study/check.hpp
  include/microimpact/study/run.hpp
  include/microimpact/study/sweep.hpp
  include/microimpact/study/scatter.hpp
  include/microimpact/study/fit.hpp
  include/microimpact/study/fit_report.hpp
  include/microimpact/study/reproduce.hpp)
target_link_libraries(microimpact_study
  PUBLIC microimpact_core microimpact_fit microimpact_io
  PRIVATE fmt::fmt Threads::Threads $<BUILD_INTERFACE:microimpact_numerics> $<BUILD_INTERFACE:microimpact_warnings>)
set_target_properties(microimpact_study PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME study)
