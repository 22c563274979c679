# The commands as a library, so that the argument parsers' fuzz target links them too.
add_library(freefloat_cli STATIC
  arguments.cpp
  campaign_command.cpp
  montecarlo_command.cpp
  slurm_script.cpp
  data_directory.cpp
  eval_command.cpp
  run_command.cpp
  station_command.cpp)
target_include_directories(freefloat_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(freefloat freefloat_main.cpp)
# No path is compiled in but this relative one: the binary finds its data from where it runs
# (data_directory.hpp), PREFIX/share/freefloat once installed, else the source tree above it.
file(RELATIVE_PATH _data_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/freefloat")
target_compile_definitions(freefloat_cli PRIVATE FREEFLOAT_DATA_FROM_BINDIR="${_data_from_bindir}")
target_compile_definitions(freefloat PRIVATE FREEFLOAT_VERSION="${PROJECT_VERSION}")
target_link_libraries(freefloat_cli PUBLIC freefloat_scenario freefloat_experiment freefloat_station nlohmann_json::nlohmann_json
                                    PRIVATE freefloat_warnings)
target_link_libraries(freefloat PRIVATE freefloat_cli freefloat_warnings)
