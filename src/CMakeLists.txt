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
  multibody/mimic.cpp
  multibody/model.cpp
  multibody/model_builder.cpp
  multibody/body_scaling.cpp
  multibody/momentum.cpp
  multibody/passive_forces.cpp
  multibody/rnea.cpp
  multibody/sample_models.cpp)
# Every layer's PUBLIC include/ is this tree's; cmake/package.cmake exports the installed one.
target_include_directories(freefloat_multibody PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_multibody PUBLIC Eigen3::Eigen $<BUILD_INTERFACE:freefloat_tuning>
                                          PRIVATE freefloat_warnings)
target_compile_features(freefloat_multibody PUBLIC cxx_std_20)
# Eigen's ABI: the alignment of fixed-size members and of heap blocks (Eigen frees with the
# scheme it allocated with) follows the instruction set unless fixed. Fixed here, on the
# libraries and on everything that uses them, in the tree and installed, to 64, what AVX-512
# (-march=native here) gives and the most any target gives: then code built with or without
# -march=native, on either side, agrees. 16 would not do: Eigen still aligns heap blocks to
# what the instruction set wants when that is more (EIGEN_DEFAULT_ALIGN_BYTES). docs/install.md.
target_compile_definitions(freefloat_multibody PUBLIC EIGEN_MAX_ALIGN_BYTES=64 EIGEN_MAX_STATIC_ALIGN_BYTES=64)
add_library(freefloat::multibody ALIAS freefloat_multibody)

# Layer io: URDF in (liburdfdom, with tinyxml2 for line numbers and extensions).
add_library(freefloat_io
  io/urdf_compose.cpp
  io/urdf_loader.cpp
  io/urdf_writer.cpp)
target_include_directories(freefloat_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_io PUBLIC freefloat_multibody
                                   PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 freefloat_warnings)
add_library(freefloat::io ALIAS freefloat_io)

# Layers actuation, sensing, plant, integrate, control, sim, script (docs/architecture.md), each with its own list.
add_subdirectory(actuation)
add_subdirectory(sensing)
add_subdirectory(plant)
add_subdirectory(integrate)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(script)

# Layer io, scenario files (YAML, yaml-cpp): they assemble plants, so they come after them.
add_library(freefloat_scenario
  io/config_reader.cpp
  io/config_tree.cpp
  io/controller_reader.cpp
  io/excitation_reader.cpp
  io/instruments_reader.cpp
  io/scenario_loader.cpp
  io/scenario_simulation.cpp
  io/script_reader.cpp)
target_include_directories(freefloat_scenario PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_scenario PUBLIC freefloat_io freefloat_sim freefloat_control freefloat_script
                                         PRIVATE yaml-cpp ${LUA_LIBRARIES} freefloat_warnings)
target_include_directories(freefloat_scenario SYSTEM PRIVATE ${LUA_INCLUDE_DIR})
add_library(freefloat::scenario ALIAS freefloat_scenario)
# Layer station: above the scenario files (STATION.yaml names one).
add_subdirectory(station)
add_subdirectory(experiment)
