# Layer experiment: excitation sets, the planar campaign, metrics and reports (DESIGN.md).
add_library(freefloat_experiment
  excitation_sets.cpp
  planar_campaign.cpp
  planar_campaign_file.cpp
  campaign_report.cpp
  planar_lab.cpp
  spatial_campaign.cpp
  spatial_campaign_file.cpp
  spatial_report.cpp)
target_include_directories(freefloat_experiment PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_experiment PUBLIC freefloat_scenario freefloat_control
                                           PRIVATE nlohmann_json::nlohmann_json freefloat_warnings)
add_library(freefloat::experiment ALIAS freefloat_experiment)
