add_executable(freefloat
  freefloat_main.cpp
  arguments.cpp
  campaign_command.cpp
  data_directory.cpp
  eval_command.cpp
  run_command.cpp)
# No path is compiled in but this relative one: the binary finds its data from where it runs
# (data_directory.hpp), PREFIX/share/freefloat once installed, else the source tree above it.
file(RELATIVE_PATH _data_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/freefloat")
target_compile_definitions(freefloat PRIVATE FREEFLOAT_VERSION="${PROJECT_VERSION}"
                                            FREEFLOAT_DATA_FROM_BINDIR="${_data_from_bindir}")
target_link_libraries(freefloat PRIVATE freefloat_scenario freefloat_experiment nlohmann_json::nlohmann_json
                                        freefloat_warnings)
