add_executable(freefloat
  freefloat_main.cpp
  eval_command.cpp)
target_compile_definitions(freefloat PRIVATE FREEFLOAT_VERSION="${PROJECT_VERSION}")
target_link_libraries(freefloat PRIVATE freefloat_io nlohmann_json::nlohmann_json freefloat_warnings)
