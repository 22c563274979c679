# Layers spatial + multibody: the engine, with no dependency but Eigen.
add_library(freefloat_multibody
  multibody/aba.cpp
  multibody/center_of_mass.cpp
  multibody/configuration.cpp
  multibody/crba.cpp
  multibody/data.cpp
  multibody/energy.cpp
  multibody/forward_dynamics.cpp
  multibody/jacobian.cpp
  multibody/kinematics.cpp
  multibody/model.cpp
  multibody/model_builder.cpp
  multibody/model_error.cpp
  multibody/momentum.cpp
  multibody/passive_forces.cpp
  multibody/rnea.cpp
  multibody/sample_models.cpp)
target_include_directories(freefloat_multibody PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_multibody PUBLIC Eigen3::Eigen freefloat_tuning PRIVATE freefloat_warnings)
add_library(freefloat::multibody ALIAS freefloat_multibody)

# Layer io: URDF in (liburdfdom, with tinyxml2 for line numbers and extensions).
add_library(freefloat_io
  io/urdf_compose.cpp
  io/urdf_loader.cpp
  io/urdf_writer.cpp)
target_include_directories(freefloat_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(freefloat_io SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(freefloat_io PUBLIC freefloat_multibody PRIVATE ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 freefloat_warnings)
add_library(freefloat::io ALIAS freefloat_io)

# Layers actuation, sensing, plant, integrate (DESIGN.md), each with its own list.
add_subdirectory(actuation)
add_subdirectory(sensing)
add_subdirectory(plant)
add_subdirectory(integrate)
add_subdirectory(control)
add_subdirectory(sim)

# Layer io, scenario files (YAML, yaml-cpp): they assemble plants, so they come after them.
add_library(freefloat_scenario
  io/config_reader.cpp
  io/config_tree.cpp
  io/controller_reader.cpp
  io/excitation_reader.cpp
  io/scenario_loader.cpp)
target_include_directories(freefloat_scenario PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_scenario PUBLIC freefloat_io freefloat_sim freefloat_control
                                         PRIVATE yaml-cpp freefloat_warnings)
add_library(freefloat::scenario ALIAS freefloat_scenario)
add_subdirectory(experiment)
