# Layer sim: the property tree, the CSV logger and the run loop (docs/architecture.md).
add_library(freefloat_sim
  property_tree.cpp
  csv_logger.cpp
  run_spec.cpp
  limit_monitor.cpp
  simulation.cpp)
target_include_directories(freefloat_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_sim PUBLIC freefloat_plant freefloat_integrate freefloat_control PRIVATE freefloat_warnings)
add_library(freefloat::sim ALIAS freefloat_sim)
