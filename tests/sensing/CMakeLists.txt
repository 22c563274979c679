# Tests of layer sensing.
freefloat_test(sensing_tests
  gauge_calibration_test.cpp
  imperfections_test.cpp
  encoder_test.cpp)
target_link_libraries(sensing_tests PRIVATE freefloat_sensing)
# Its own executable: it replaces the global operator new to count allocations.
freefloat_test(sensing_no_allocation_tests
  no_allocation_test.cpp)
target_link_libraries(sensing_no_allocation_tests PRIVATE freefloat_sensing)
