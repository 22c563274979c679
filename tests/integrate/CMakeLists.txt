# Tests of layer integrate.
freefloat_test(integrate_tests
  integrator_test.cpp
  accuracy_test.cpp
  dormand_prince_test.cpp
  conservation_test.cpp
  mimic_conservation_test.cpp
  stiff_test.cpp)
target_link_libraries(integrate_tests PRIVATE freefloat_integrate)
# Its own executable: it replaces the global operator new to count allocations.
freefloat_test(integrate_no_allocation_tests
  no_allocation_test.cpp)
target_link_libraries(integrate_no_allocation_tests PRIVATE freefloat_integrate)
