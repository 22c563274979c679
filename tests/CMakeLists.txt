find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per layer keeps link times short on two cores. A label (optional) marks its
# tests for the presets: `parallel` (threaded code, which the tsan preset builds and runs) and
# `long` (a simulated minute, which the asan preset skips: its code paths are the short tests';
# under ASan + UBSan it would take minutes).
function(freefloat_labelled_test name label)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE freefloat_io GTest::gtest GTest::gtest_main freefloat_warnings)
  set(_properties ENVIRONMENT "FREEFLOAT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(label)
    list(APPEND _properties LABELS ${label})
  endif()
  # FREEFLOAT_TEST_RUN_SERIAL (a variable set around the call, optional): no other test beside.
  if(FREEFLOAT_TEST_RUN_SERIAL)
    list(APPEND _properties RUN_SERIAL TRUE)
  endif()
  # FREEFLOAT_TEST_PREFIX (a directory's variable, optional) prefixes its tests' ctest names.
  gtest_discover_tests(${name} TEST_PREFIX "${FREEFLOAT_TEST_PREFIX}" DISCOVERY_TIMEOUT 60 PROPERTIES ${_properties})
endfunction()
function(freefloat_test name)
  freefloat_labelled_test(${name} "" ${ARGN})
endfunction()
function(freefloat_parallel_test name)
  freefloat_labelled_test(${name} parallel ${ARGN})
endfunction()
function(freefloat_long_test name)
  freefloat_labelled_test(${name} long ${ARGN})
endfunction()

freefloat_test(spatial_tests
  spatial/spatial_algebra_test.cpp)
freefloat_test(multibody_tests
  multibody/algorithms_agree_test.cpp
  multibody/kinematics_test.cpp
  multibody/conservation_test.cpp
  multibody/analytic_test.cpp
  multibody/mimic_test.cpp
  multibody/sin_cos_test.cpp)
freefloat_test(io_tests
  io/urdf_loader_test.cpp
  io/urdf_mimic_test.cpp
  io/urdf_real_world_test.cpp
  io/urdf_writer_test.cpp)
freefloat_test(scenario_tests
  io/scenario_test.cpp
  io/config_limits_test.cpp)
target_link_libraries(scenario_tests PRIVATE freefloat_scenario GTest::gmock)
# Its own executable: it replaces the global operator new to count allocations.
freefloat_test(no_allocation_tests
  multibody/no_allocation_test.cpp)
# The command line, run as a user runs it.
freefloat_test(apps_tests
  apps/eval_command_test.cpp
  apps/run_inputs_test.cpp
  apps/controller_scenarios_test.cpp
  apps/run_command_test.cpp
  apps/campaign_command_test.cpp
  apps/montecarlo_command_test.cpp
  apps/station_command_test.cpp)
# The campaigns' physics, from their command line: minutes under ASan, where apps_tests runs
# the same commands shorter.
freefloat_long_test(apps_long_tests
  apps/campaign_long_test.cpp
  apps/montecarlo_long_test.cpp)
foreach(_cli apps_tests apps_long_tests)
  target_link_libraries(${_cli} PRIVATE GTest::gmock nlohmann_json::nlohmann_json)
  target_compile_definitions(${_cli} PRIVATE FREEFLOAT_BINARY="$<TARGET_FILE:freefloat>"
                                             FREEFLOAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${_cli} freefloat)
endforeach()

add_subdirectory(actuation)
add_subdirectory(sensing)
add_subdirectory(plant)
add_subdirectory(integrate)
add_subdirectory(sim)
add_subdirectory(control)
add_subdirectory(script)
add_subdirectory(station)
add_subdirectory(experiment)
