# Tests of layer plant.
freefloat_test(plant_tests
  plant_test.cpp
  instruments_test.cpp
  plant_dynamics_test.cpp
  limit_stops_test.cpp)
target_link_libraries(plant_tests PRIVATE freefloat_scenario)
# Its own executable: it replaces the global operator new to count allocations.
freefloat_test(plant_no_allocation_tests
  no_allocation_test.cpp)
target_link_libraries(plant_no_allocation_tests PRIVATE freefloat_scenario)
