# Tests of layer station, named station.* (ctest -R station). The drivers run against their
# emulators' threads and the record log has a writer thread, so the executable is labelled
# `parallel` (ThreadSanitizer in CI).
set(FREEFLOAT_TEST_PREFIX "station.")
freefloat_parallel_test(station_tests
  netft_rdt_test.cpp
  netft_driver_test.cpp
  dynamixel_protocol_test.cpp
  dynamixel_bus_test.cpp
  dynamixel_servos_test.cpp
  record_log_test.cpp
  console_test.cpp
  station_test.cpp
  station_file_test.cpp)
# util: forkpty, for the console's pseudo-terminal test.
target_link_libraries(station_tests PRIVATE freefloat_station util)
# Its own executable: it replaces the global operator new to count allocations. Not labelled
# `parallel`: ThreadSanitizer's runtime replaces operator new itself, so it cannot link there.
freefloat_test(station_no_allocation_tests
  no_allocation_test.cpp)
target_link_libraries(station_no_allocation_tests PRIVATE freefloat_station)
# Hardware in the loop without hardware, paced in real time: its own executable, outside the
# ThreadSanitizer run (a plant slowed tenfold cannot keep a 1 kHz loop).
# Run alone (RUN_SERIAL): another test's load would delay the emulated devices' threads and the
# loop alike. Labelled `long`, so left to the release run: under ASan the plant keeps real time
# only just, and its code paths are the station tests'.
set(FREEFLOAT_TEST_RUN_SERIAL ON)
freefloat_long_test(station_hil_tests
  hil_test.cpp)
unset(FREEFLOAT_TEST_RUN_SERIAL)
target_link_libraries(station_hil_tests PRIVATE freefloat_station)

