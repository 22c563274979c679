# freefloat_bench: freefloat's dynamics timed beside MuJoCo's on the same trees, with a
# startup cross-check of both engines (docs/benchmarks.md).
find_package(benchmark REQUIRED)

# MuJoCo 2.2.2 from Debian. Its CMake config lists /usr/include/libqhull_r/ as an include
# directory that libmujoco-dev does not ship, and CMake rejects an imported target with a
# missing include path, so keep only the directories that exist. Without a config, search.
find_package(mujoco CONFIG QUIET)
if(TARGET mujoco::mujoco)
  get_target_property(_ff_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_ff_mujoco_existing "")
  foreach(_dir IN LISTS _ff_mujoco_includes)
    if(EXISTS "${_dir}")
      list(APPEND _ff_mujoco_existing "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_ff_mujoco_existing}")
else()
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
  find_library(MUJOCO_LIBRARY mujoco REQUIRED)
  add_library(mujoco::mujoco UNKNOWN IMPORTED)
  set_target_properties(mujoco::mujoco PROPERTIES
    IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
endif()

add_executable(freefloat_bench
  dynamics_bench.cpp
  bench_models.cpp
  mjcf_writer.cpp
  mujoco_twin.cpp)
target_compile_definitions(freefloat_bench PRIVATE FREEFLOAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Imported targets' include directories are SYSTEM already: -Werror stays on our code only.
target_link_libraries(freefloat_bench PRIVATE freefloat_io benchmark::benchmark mujoco::mujoco freefloat_warnings)

# freefloat_plant_bench: the plant layer's dynamics(x, u) beside ABA alone.
add_executable(freefloat_plant_bench plant_bench.cpp)
target_compile_definitions(freefloat_plant_bench PRIVATE FREEFLOAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(freefloat_plant_bench PRIVATE freefloat_scenario benchmark::benchmark freefloat_warnings)

# freefloat_integrator_study: stable steps, errors and speeds of the integrators (docs/plant.md).
add_executable(freefloat_integrator_study integrator_study.cpp)
target_compile_definitions(freefloat_integrator_study PRIVATE FREEFLOAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(freefloat_integrator_study PRIVATE freefloat_scenario freefloat_warnings)

# freefloat_campaign_bench: the campaigns' throughput, simulated s per wall s (docs/benchmarks.md).
add_executable(freefloat_campaign_bench campaign_bench.cpp)
target_compile_definitions(freefloat_campaign_bench PRIVATE FREEFLOAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(freefloat_campaign_bench PRIVATE freefloat_experiment benchmark::benchmark freefloat_warnings)

# freefloat_script_bench: a Lua controller's cost per tick beside the C++ one (docs/benchmarks.md).
add_executable(freefloat_script_bench script_bench.cpp)
target_compile_definitions(freefloat_script_bench PRIVATE FREEFLOAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(freefloat_script_bench PRIVATE freefloat_script benchmark::benchmark freefloat_warnings)
