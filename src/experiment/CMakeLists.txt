# Layer experiment: excitation sets, the campaigns, metrics and reports (docs/architecture.md).
add_library(freefloat_experiment
  body_errors.cpp
  emulation_quality.cpp
  envelope.cpp
  excitation_sets.cpp
  distribution.cpp
  monte_carlo.cpp
  monte_carlo_file.cpp
  monte_carlo_report.cpp
  planar_campaign.cpp
  planar_campaign_file.cpp
  planar_report.cpp
  planar_lab.cpp
  spatial_campaign.cpp
  spatial_campaign_file.cpp
  spatial_report.cpp)
target_include_directories(freefloat_experiment PUBLIC ${PROJECT_SOURCE_DIR}/include)
# nlohmann_json is header-only: nothing of it to link, so not named in the installed package.
target_link_libraries(freefloat_experiment PUBLIC freefloat_scenario freefloat_control
                                           PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> freefloat_warnings)
add_library(freefloat::experiment ALIAS freefloat_experiment)
