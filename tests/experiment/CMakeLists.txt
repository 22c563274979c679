# Tests of layer experiment. The threaded ones are labelled `parallel` (ThreadSanitizer in CI).
freefloat_parallel_test(parallel_tests
  parallel_test.cpp)
target_link_libraries(parallel_tests PRIVATE freefloat_experiment)
freefloat_test(spatial_testbed_tests
  spatial_test.cpp
  metrics_test.cpp
  emulation_quality_test.cpp)
target_link_libraries(spatial_testbed_tests PRIVATE freefloat_experiment)
freefloat_long_test(spatial_long_tests
  spatial_long_test.cpp)
target_link_libraries(spatial_long_tests PRIVATE freefloat_experiment)
freefloat_test(figure_tests
  envelope_test.cpp
  monte_carlo_test.cpp)
target_link_libraries(figure_tests PRIVATE freefloat_experiment)
