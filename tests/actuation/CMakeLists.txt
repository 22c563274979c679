# Tests of layer actuation.
freefloat_test(actuation_tests
  actuation_test.cpp)
target_link_libraries(actuation_tests PRIVATE freefloat_actuation)
