# A user of the installed package (scripts/check-install.sh): built against PREFIX with
# CMAKE_PREFIX_PATH, and without -march=native, unlike the libraries.
cmake_minimum_required(VERSION 3.22)
project(freefloat_consumer LANGUAGES CXX)

find_package(freefloat 0.1 REQUIRED)

add_executable(consumer main.cpp)
# C++20 comes with the targets (cxx_std_20), as do the include directory and Eigen's alignment.
target_link_libraries(consumer PRIVATE freefloat::io freefloat::scenario)
target_compile_definitions(consumer PRIVATE FREEFLOAT_DATA_DIR="${freefloat_DATA_DIR}")
