# The installed package (docs/install.md). `cmake --install BUILD --prefix PREFIX` puts:
#   lib/libfreefloat_*.a            the libraries (static)
#   include/freefloat/              their headers
#   bin/freefloat                   the command line
#   share/freefloat/{models,scenarios,experiments,stations}/   its data (apps/data_directory.hpp)
#   lib/cmake/freefloat/            freefloatConfig.cmake: find_package(freefloat) gives the
#                                   libraries under their in-tree names, freefloat::io, ...
include(CMakePackageConfigHelpers)

set(_freefloat_layers multibody io actuation sensing plant integrate control sim script station scenario experiment)
set(_freefloat_libraries "")
foreach(_layer IN LISTS _freefloat_layers)
  set(_target freefloat_${_layer})
  if(NOT TARGET freefloat::${_layer})
    message(FATAL_ERROR "freefloat::${_layer} should be an ALIAS of ${_target}: the name used in the tree and installed")
  endif()
  get_target_property(_aliased freefloat::${_layer} ALIASED_TARGET)
  if(NOT _aliased STREQUAL _target)
    message(FATAL_ERROR "freefloat::${_layer} is an ALIAS of ${_aliased}; expected ${_target}")
  endif()
  # Exported as freefloat::${_layer}, like its ALIAS. The layers' lists give PUBLIC
  # ${PROJECT_SOURCE_DIR}/include, which is also what they compile with; users outside the
  # tree get the installed include/ instead.
  set_target_properties(${_target} PROPERTIES
    EXPORT_NAME ${_layer}
    INTERFACE_INCLUDE_DIRECTORIES
      "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  list(APPEND _freefloat_libraries ${_target})
endforeach()
# Each library links it PRIVATE, which a static library's export still names
# ($<LINK_ONLY:freefloat::warnings>); its options are BUILD_INTERFACE only, so it is empty there.
set_target_properties(freefloat_warnings PROPERTIES EXPORT_NAME warnings)

install(TARGETS ${_freefloat_libraries} freefloat_warnings EXPORT freefloatTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS freefloat RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/freefloat DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
set(FREEFLOAT_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/freefloat)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/experiments
                  ${PROJECT_SOURCE_DIR}/stations
  DESTINATION ${FREEFLOAT_DATA_INSTALL_DIR})

set(_freefloat_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/freefloat)
install(EXPORT freefloatTargets NAMESPACE freefloat:: DESTINATION ${_freefloat_config_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/freefloatConfig.cmake.in
  ${PROJECT_BINARY_DIR}/freefloatConfig.cmake
  INSTALL_DESTINATION ${_freefloat_config_dir}
  PATH_VARS FREEFLOAT_DATA_INSTALL_DIR)
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/freefloatConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/freefloatConfig.cmake ${PROJECT_BINARY_DIR}/freefloatConfigVersion.cmake
  DESTINATION ${_freefloat_config_dir})
