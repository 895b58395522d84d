# Tests, by label:
#   fortran  the legacy reference runs every case; bad decks fail cleanly
#   compare  the comparison tool passes equal tables and rejects perturbed ones
#   unit     Boost.Test unit and physics tests of the C++ library
#   cli      the microimpact command line: outputs, errors, exit statuses
#   xval     cross-validation C++ against Fortran on every paper curve (strict tier)
#   figures  the committed figure numbers are current
foreach(dir fortran compare unit cli xval figures)
  if(dir STREQUAL "fortran" AND NOT MICROIMPACT_WITH_FORTRAN)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
