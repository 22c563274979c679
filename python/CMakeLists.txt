# The Python module `freefloat` (docs/python.md): the compiled part freefloat/_freefloat*.so
# beside freefloat/__init__.py in this build folder, so PYTHONPATH=build/release/python imports
# it from the build tree.

# A sanitized extension cannot load into an uninstrumented interpreter.
if(FREEFLOAT_SANITIZE)
  message(STATUS "freefloat: the Python module is not built under FREEFLOAT_SANITIZE")
  return()
endif()

# Debian's interpreter, which scripts/setup.sh gives numpy, pytest and matplotlib; a python3
# earlier on PATH (pyenv's) may lack them. -DPython_EXECUTABLE=... chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation or stripping, which need a linker plugin clang may lack.
pybind11_add_module(freefloat_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/dynamics.cpp
  src/scenario_run.cpp
  src/campaigns.cpp)
set_target_properties(freefloat_python PROPERTIES
  OUTPUT_NAME _freefloat
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/freefloat)
target_compile_definitions(freefloat_python PRIVATE FREEFLOAT_VERSION="${PROJECT_VERSION}")
target_link_libraries(freefloat_python PRIVATE freefloat_scenario freefloat_experiment freefloat_warnings)
# The pure-Python layer, copied again whenever it changes (configure_file tracks it).
foreach(_file __init__.py)
  configure_file(freefloat/${_file} ${CMAKE_CURRENT_BINARY_DIR}/freefloat/${_file} COPYONLY)
endforeach()

if(FREEFLOAT_BUILD_TESTS)
  # One ctest entry per test file, so that `ctest -j` spreads them.
  foreach(_test dynamics scenario campaign errors example)
    add_test(NAME python_${_test}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${_test}.py
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${_test} PROPERTIES
      LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FREEFLOAT_CLI=$<TARGET_FILE:freefloat>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
