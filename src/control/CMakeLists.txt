# Layer control: the Controller interface and the emulation controllers (docs/architecture.md).
add_library(freefloat_control
  controller.cpp
  pid.cpp
  com_estimate.cpp
  force_feedback.cpp
  reference_trajectory.cpp
  computed_torque.cpp
  joint_pd.cpp
  space_robot_gravity.cpp
  joint_gravity_compensation.cpp
  spatial_force_feedback.cpp
  controller_spec.cpp
  controller_set.cpp)
target_include_directories(freefloat_control PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_control PUBLIC freefloat_plant PRIVATE freefloat_warnings)
add_library(freefloat::control ALIAS freefloat_control)
