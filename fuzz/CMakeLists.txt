# libFuzzer targets (clang only), built by the `fuzz` preset and run by scripts/run-fuzzers.sh.
# The preset instruments everything for coverage (-fsanitize=fuzzer-no-link) under ASan + UBSan;
# only these targets link libFuzzer's main. Target NAME_fuzz reads seeds from corpus/NAME/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FREEFLOAT_BUILD_FUZZ needs clang (libFuzzer); use the `fuzz` preset")
endif()

# `cmake --build --preset fuzz` builds this target, hence every fuzz target.
add_custom_target(fuzz)

# freefloat_fuzz_target(NAME SOURCE [LIBRARIES...]): LIBRARIES default to freefloat_io, which
# brings urdfdom and tinyxml2 with it.
function(freefloat_fuzz_target name source)
  set(libraries ${ARGN})
  if(NOT libraries)
    set(libraries freefloat_io)
  endif()
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${libraries} freefloat_warnings)
  add_dependencies(fuzz ${name})
endfunction()

freefloat_fuzz_target(urdf_fuzz urdf_loader_fuzz.cpp)
freefloat_fuzz_target(scenario_fuzz scenario_loader_fuzz.cpp freefloat_scenario)
target_compile_definitions(scenario_fuzz PRIVATE FREEFLOAT_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
freefloat_fuzz_target(arguments_fuzz arguments_fuzz.cpp freefloat_cli)
freefloat_fuzz_target(station_fuzz station_fuzz.cpp freefloat_station)
