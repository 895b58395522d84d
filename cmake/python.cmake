# The Python module `microimpact` (cpp/python/, docs/python.md): built where Python 3 with its
# development files (Debian python3-dev) and pybind11 (pybind11-dev) are found.
#   MICROIMPACT_WITH_PYTHON         ON where both are found (not in sanitizer or fuzz builds,
#                                   whose runtime a Python interpreter would have to preload)
#   Python3_EXECUTABLE              the interpreter: /usr/bin/python3 where it exists, the one
#                                   Debian's python3-numpy, python3-pytest and pybind11 are
#                                   for; a pyenv shim or a virtualenv earlier in PATH would be
#                                   found first otherwise. Give another with -DPython3_EXECUTABLE=
#   MICROIMPACT_PYTHON_INSTALL_DIR  where `cmake --install` puts the package, relative to the
#                                   prefix (or absolute): the interpreter's own scheme, on
#                                   Debian lib/python3.X/dist-packages, which the interpreter
#                                   searches for the prefix /usr/local
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_Development.Module_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python3_Development.Module_FOUND AND pybind11_FOUND AND NOT MICROIMPACT_SANITIZE AND NOT MICROIMPACT_FUZZ)
  set(_python_default ON)
else()
  set(_python_default OFF)
endif()
option(MICROIMPACT_WITH_PYTHON "Build the Python module microimpact (pybind11)" ${_python_default})
if(MICROIMPACT_WITH_PYTHON AND NOT (Python3_Development.Module_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "MICROIMPACT_WITH_PYTHON needs Python 3 with its development files and pybind11 "
                      "(Debian: apt-get install python3-dev pybind11-dev), found: Python3 ${Python3_VERSION} "
                      "(development files: ${Python3_Development.Module_FOUND}), pybind11: ${pybind11_FOUND}")
endif()
if(NOT MICROIMPACT_WITH_PYTHON)
  if(Python3_Development.Module_FOUND AND pybind11_FOUND)
    message(STATUS "Python module: not built (MICROIMPACT_WITH_PYTHON is OFF); its tests report SKIP")
  else()
    message(STATUS "Python module: not built (needs Python 3 development files and pybind11: "
                   "apt-get install python3-dev pybind11-dev, or scripts/install-deps.sh); its tests report SKIP")
  endif()
  return()
endif()
message(STATUS "Python module: built for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

# The package's folder in the build tree: PYTHONPATH=<build>/python.
set(MICROIMPACT_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c [[
import os, sysconfig
local = "posix_local" in sysconfig.get_scheme_names()  # Debian: /usr/local is the prefix's root
path = sysconfig.get_path("platlib", "posix_local" if local else "posix_prefix", vars={"base": "/B", "platbase": "/B"})
print(os.path.relpath(path, "/B/local" if local else "/B"), end="")
]]
  OUTPUT_VARIABLE _python_scheme_dir RESULT_VARIABLE _python_rc)
if(NOT _python_rc STREQUAL "0" OR _python_scheme_dir STREQUAL "")
  set(_python_scheme_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(MICROIMPACT_PYTHON_INSTALL_DIR ${_python_scheme_dir} CACHE PATH
    "Where cmake --install puts the Python package microimpact (relative to the prefix, or absolute)")
