# Layer sensing: see docs/sensing.md. The signal chain of the force-torque sensor and encoders.
add_library(freefloat_sensing
  channel_chain.cpp
  encoder.cpp
  gauge_calibration.cpp
  gauge_decoder.cpp
  gauge_sampler.cpp
  mini40.cpp
  wrench_reading.cpp
  wrench_sampler.cpp)
target_include_directories(freefloat_sensing PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_sensing PUBLIC freefloat_multibody PRIVATE freefloat_warnings)
add_library(freefloat::sensing ALIAS freefloat_sensing)
