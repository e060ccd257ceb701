# SPDX-License-Identifier: MIT
# A downstream project that uses only single_include/plankton/plankton.hpp (plus Eigen).
cmake_minimum_required(VERSION 3.25)
project(plankton_single_header_consumer LANGUAGES CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_20)
target_include_directories(consumer PRIVATE "${PLANKTON_SINGLE_INCLUDE_DIR}")
target_link_libraries(consumer PRIVATE Eigen3::Eigen)
