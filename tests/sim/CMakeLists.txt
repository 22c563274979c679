# Tests of layer sim.
freefloat_test(sim_tests
  property_tree_test.cpp
  csv_logger_test.cpp
  limit_monitor_test.cpp)
target_link_libraries(sim_tests PRIVATE freefloat_sim GTest::gmock)
# Its own executable: it replaces the global operator new to count allocations.
freefloat_test(sim_no_allocation_tests
  no_allocation_test.cpp)
target_link_libraries(sim_no_allocation_tests PRIVATE freefloat_sim)
