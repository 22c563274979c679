cmake_minimum_required(VERSION 3.22)
project(freefloat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FREEFLOAT_NATIVE "Tune for this machine's processor (-march=native)" ON)
option(FREEFLOAT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FREEFLOAT_BUILD_DOC_EXAMPLES "Build and test the README's and docs/' C++ examples" ON)
option(FREEFLOAT_BUILD_BENCH "Build the Google Benchmark programs (needs libmujoco-dev)" ON)
option(FREEFLOAT_WERROR "Treat warnings in the project's own code as errors" ON)
option(FREEFLOAT_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; the `fuzz` preset)" OFF)
option(FREEFLOAT_BUILD_PYTHON "Build the Python module (python/, pybind11; docs/python.md)" ON)
set(FREEFLOAT_SANITIZE "" CACHE STRING "Sanitizers for every target: 'address,undefined' or 'thread'")
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Lua 5.4 EXACT REQUIRED)

# Warnings for the project's own code only: dependencies come in as SYSTEM includes. In the
# installed package too (a static library's PRIVATE links are named there), but empty.
add_library(freefloat_warnings INTERFACE)
target_compile_options(freefloat_warnings INTERFACE "$<BUILD_INTERFACE:\
-Wall;-Wextra;-Wpedantic;-Wshadow;-Wconversion;-Wno-sign-conversion;-Wnon-virtual-dtor;\
-Wold-style-cast;-Woverloaded-virtual;-Wnull-dereference;-Wdouble-promotion;\
$<$<BOOL:${FREEFLOAT_WERROR}>:-Werror>>")

if(FREEFLOAT_SANITIZE)
  # Applied to everything we build, so no report is lost at a library boundary; any report
  # aborts the test that caused it (-fno-sanitize-recover).
  add_compile_options(-fsanitize=${FREEFLOAT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${FREEFLOAT_SANITIZE})
endif()

# Speed for everything built here (freefloat_multibody passes it on inside the build tree
# only): an installed package's consumer is not made -march=native (docs/install.md).
add_library(freefloat_tuning INTERFACE)
target_compile_options(freefloat_tuning INTERFACE
  $<$<CONFIG:Release>:-O3>
  $<$<BOOL:${FREEFLOAT_NATIVE}>:-march=native>)

# The Python module is a shared object that links the static libraries: they must be PIC.
if(FREEFLOAT_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
add_subdirectory(src)
add_subdirectory(apps)
# `cmake --install`: libraries, headers, the binary, its data and freefloatConfig.cmake.
include(cmake/package.cmake)

if(FREEFLOAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(FREEFLOAT_BUILD_DOC_EXAMPLES)
    include(cmake/doc_examples.cmake)
    freefloat_doc_examples()
  endif()
endif()
if(FREEFLOAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FREEFLOAT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FREEFLOAT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
