# Layer station: the control station's device drivers, their emulators and the lossless record
# log (docs/station.md).
add_library(freefloat_station
  netft_rdt.cpp
  netft_emulator.cpp
  dynamixel_protocol.cpp
  dynamixel_bus.cpp
  dynamixel_emulator.cpp
  record_log.cpp
  lifecycle.cpp
  loop_timing.cpp
  safety.cpp
  sim_testbed.cpp
  station.cpp
  netft_sensor.cpp
  station_file.cpp)
target_include_directories(freefloat_station PUBLIC ${PROJECT_SOURCE_DIR}/include)
# freefloat_scenario: STATION.yaml and the scenario it names (its controllers, and the plant of
# the sim backend), with sim and control below it (docs/architecture.md). libutil: openpty for the Dynamixel bus emulator (in glibc's
# libc since 2.34; the name still links).
target_link_libraries(freefloat_station PUBLIC freefloat_scenario PRIVATE util freefloat_warnings)
add_library(freefloat::station ALIAS freefloat_station)
