# Layer integrate: see docs/integrate.md. Targets are added by this layer's own list.
add_library(freefloat_integrate
  integrator.cpp
  dormand_prince.cpp
  rosenbrock.cpp
  runge_kutta4.cpp)
target_include_directories(freefloat_integrate PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(freefloat_integrate PUBLIC freefloat_multibody PRIVATE freefloat_warnings)
add_library(freefloat::integrate ALIAS freefloat_integrate)
