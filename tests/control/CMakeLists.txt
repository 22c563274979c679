# Tests of layer control.
freefloat_test(control_tests
  pid_test.cpp
  controllers_test.cpp)
target_link_libraries(control_tests PRIVATE freefloat_scenario freefloat_control)
