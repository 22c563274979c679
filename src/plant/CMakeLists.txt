# Layer plant: a Model with its drives, thrusters and sensor as dynamics(x, u) (docs/architecture.md).
add_library(freefloat_plant
  plant.cpp
  limit_stops.cpp
  instruments.cpp)
target_include_directories(freefloat_plant PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_plant PUBLIC freefloat_actuation freefloat_sensing PRIVATE freefloat_warnings)
add_library(freefloat::plant ALIAS freefloat_plant)
