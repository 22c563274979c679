# Tests of layer control.
freefloat_test(control_tests
  pid_test.cpp
  controllers_test.cpp)
target_link_libraries(control_tests PRIVATE freefloat_scenario freefloat_control)
# Its own executable: it replaces the global operator new to count allocations.
freefloat_test(control_no_allocation_tests
  no_allocation_test.cpp)
target_link_libraries(control_no_allocation_tests PRIVATE freefloat_scenario freefloat_control)
