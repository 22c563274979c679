# Layer actuation: DC motors, transmissions, thrusters (docs/architecture.md).
add_library(freefloat_actuation
  dc_motor.cpp
  thrusters.cpp)
target_include_directories(freefloat_actuation PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_actuation PUBLIC freefloat_multibody PRIVATE freefloat_warnings)
add_library(freefloat::actuation ALIAS freefloat_actuation)
