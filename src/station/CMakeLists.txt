# Layer station: the control station's device drivers and their emulators (docs/station.md).
add_library(freefloat_station
  netft_rdt.cpp
  netft_emulator.cpp
  dynamixel_protocol.cpp
  dynamixel_bus.cpp
  dynamixel_emulator.cpp)
target_include_directories(freefloat_station PUBLIC ${PROJECT_SOURCE_DIR}/include)
# libutil: openpty for the Dynamixel bus emulator (in glibc's libc since 2.34; the name still links).
target_link_libraries(freefloat_station PUBLIC freefloat_control PRIVATE util freefloat_warnings)
add_library(freefloat::station ALIAS freefloat_station)
