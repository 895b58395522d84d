# The Python package microimpact (docs/python.md): the extension module microimpact._core, a
# pybind11 binding over core and io at the level of the command line (no physics here), and
# the pure-Python layer microimpact/__init__.py. In the build tree both go to
# <build>/python/microimpact, so PYTHONPATH=<build>/python imports it.
pybind11_add_module(microimpact_python NO_EXTRAS
  module.cpp
  py_case.cpp
  py_checks.cpp
  py_run.cpp
  py_sweep.cpp
  py_scatter.cpp
  py_fit.cpp
  py_reproduce.cpp
  interruptible.cpp)
set_target_properties(microimpact_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${MICROIMPACT_PYTHON_BUILD_DIR}/microimpact)
target_link_libraries(microimpact_python PRIVATE microimpact_study microimpact_io fmt::fmt Threads::Threads
                                                 microimpact_numerics microimpact_warnings)
target_compile_definitions(microimpact_python PRIVATE MICROIMPACT_VERSION="${PROJECT_VERSION}")

# The pure-Python package with its type stubs (PEP 561: py.typed, *.pyi), as the wheel
# (pyproject.toml) and cmake --install (cmake/install.cmake) ship it.
set(MICROIMPACT_PYTHON_PACKAGE_FILES microimpact/__init__.py microimpact/_scatter.py microimpact/_fit.py
    microimpact/_records.py microimpact/_results.py microimpact/_fit_records.py microimpact/_keys.py
    microimpact/_progress.py
    microimpact/__init__.pyi microimpact/_core.pyi microimpact/py.typed CACHE INTERNAL "")
set(_package_sources ${MICROIMPACT_PYTHON_PACKAGE_FILES})
set(_package_copies "")
foreach(f IN LISTS _package_sources)
  add_custom_command(OUTPUT ${MICROIMPACT_PYTHON_BUILD_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${f}
                             ${MICROIMPACT_PYTHON_BUILD_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND _package_copies ${MICROIMPACT_PYTHON_BUILD_DIR}/${f})
endforeach()
add_custom_target(microimpact_python_package ALL DEPENDS ${_package_copies})
add_dependencies(microimpact_python microimpact_python_package)
