add_executable(freefloat
  freefloat_main.cpp
  arguments.cpp
  campaign_command.cpp
  eval_command.cpp
  run_command.cpp
  simulate_command.cpp)
target_compile_definitions(freefloat PRIVATE FREEFLOAT_VERSION="${PROJECT_VERSION}"
                                            FREEFLOAT_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                            FREEFLOAT_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/experiments")
target_link_libraries(freefloat PRIVATE freefloat_scenario freefloat_experiment nlohmann_json::nlohmann_json
                                        freefloat_warnings)
