# Input and output: case files (their language, the reader, the Fortran deck; toml++'s second
# opinion on the lexer is test-only: tests/support), files of velocities, numbers as text (the
# Fortran's forms in messages), CSV and JSON tables, all-or-nothing output files and directories, what an output path is.
# Static; installed with its headers under microimpact::study, the application layer over it.
add_library(microimpact_io STATIC
  src/case_syntax.cpp
  src/case_value_syntax.cpp
  src/case_settings.cpp
  src/case_file.cpp
  src/case_deck.cpp
  src/velocity_list.cpp
  src/messages.cpp
  src/number_text.cpp
  src/tables.cpp
  src/columns.cpp
  src/impact_columns.cpp
  src/scatter_tables.cpp
  src/cor_data.cpp
  src/fit_tables.cpp
  src/atomic_file.cpp
  src/output_path.cpp
  src/staged_directory.cpp
  src/pending_file.cpp
  src/fd_streambuf.cpp
  src/signal_cleanup.cpp)
add_library(microimpact::io ALIAS microimpact_io)
target_sources(microimpact_io PUBLIC FILE_SET HEADERS BASE_DIRS include FILES
  include/microimpact/io/atomic_file.hpp
  include/microimpact/io/case_deck.hpp
  include/microimpact/io/case_file.hpp
  include/microimpact/io/case_syntax.hpp
  include/microimpact/io/columns.hpp
  include/microimpact/io/cor_data.hpp
  include/microimpact/io/fit_tables.hpp
  include/microimpact/io/impact_columns.hpp
  include/microimpact/io/messages.hpp
  include/microimpact/io/number_text.hpp
  include/microimpact/io/output_path.hpp
  include/microimpact/io/scatter_tables.hpp
  include/microimpact/io/signal_cleanup.hpp
  include/microimpact/io/staged_directory.hpp
  include/microimpact/io/tables.hpp
  include/microimpact/io/velocity_list.hpp)
target_link_libraries(microimpact_io
  PUBLIC microimpact_core microimpact_fit
  PRIVATE fmt::fmt $<BUILD_INTERFACE:microimpact_numerics> $<BUILD_INTERFACE:microimpact_warnings>)
set_target_properties(microimpact_io PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME io)
target_compile_definitions(microimpact_io PRIVATE MICROIMPACT_VERSION="${PROJECT_VERSION}")
