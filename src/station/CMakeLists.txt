# Layer station: the control station's device drivers, their emulators, the lossless record
# log and the operator console (docs/station.md).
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
  dynamixel_servos.cpp
  station_file.cpp
  console.cpp)
target_include_directories(freefloat_station PUBLIC ${PROJECT_SOURCE_DIR}/include)
# freefloat_scenario: STATION.yaml and the scenario it names (its controllers, and the plant of
# the sim backend), with sim and control below it (docs/architecture.md). libutil: openpty for
# the Dynamixel bus emulator (in glibc's libc since 2.34; the name still links).
target_link_libraries(freefloat_station PUBLIC freefloat_scenario PRIVATE util freefloat_warnings)
add_library(freefloat::station ALIAS freefloat_station)
# The operator console's terminal (ncurses). curses.h's macros must not reach the other sources
# of a unity translation unit.
find_package(Curses REQUIRED)
target_include_directories(freefloat_station PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(freefloat_station PRIVATE ${CURSES_LIBRARIES})
set_source_files_properties(console.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
