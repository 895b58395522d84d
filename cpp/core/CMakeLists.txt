# The model: parameters, the reference and adaptive integrators, the impact report, sweeps
# and thresholds (fitting a case to COR data is cpp/fit, over this; what only the tools and
# tests use, cpp/tools). Depends on the kernels,
# GSL and the C++ standard library only.
add_library(microimpact_core
  src/case.cpp
  src/case_keys.cpp
  src/impact_report.cpp
  src/impact_checks.cpp
  src/integrator.cpp
  src/oblique.cpp
  src/oblique_integrator.cpp
  src/reference_integrator.cpp
  src/run_error.cpp
  src/lanes.cpp
  src/adaptive/phase_integrator.cpp
  src/adaptive/rk8pd_lanes.cpp
  src/adaptive_integrator.cpp
  src/adaptive_lanes.cpp
  src/parallel.cpp
  src/scatter.cpp
  src/scatter_sampling.cpp
  src/sweep.cpp
  src/thresholds.cpp)
add_library(microimpact::core ALIAS microimpact_core)
target_sources(microimpact_core PUBLIC FILE_SET HEADERS BASE_DIRS include FILES
  include/microimpact/core/case.hpp
  include/microimpact/core/case_keys.hpp
  include/microimpact/core/impact_report.hpp
  include/microimpact/core/impact_checks.hpp
  include/microimpact/core/integrator.hpp
  include/microimpact/core/oblique.hpp
  include/microimpact/core/reference_integrator.hpp
  include/microimpact/core/run_error.hpp
  include/microimpact/core/adaptive_integrator.hpp
  include/microimpact/core/parallel.hpp
  include/microimpact/core/scatter.hpp
  include/microimpact/core/sweep.hpp
  include/microimpact/core/thresholds.hpp)
target_link_libraries(microimpact_core
  PUBLIC microimpact_kernels
  PRIVATE GSL::gsl Threads::Threads $<BUILD_INTERFACE:microimpact_numerics> $<BUILD_INTERFACE:microimpact_warnings>)
set_target_properties(microimpact_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
