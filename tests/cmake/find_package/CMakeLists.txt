# SPDX-License-Identifier: MIT
# A downstream project using an installed plankton via find_package.
cmake_minimum_required(VERSION 3.25)
project(plankton_consumer LANGUAGES CXX)
find_package(plankton 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE plankton::plankton)
if(TARGET plankton::collision)
  target_link_libraries(consumer PRIVATE plankton::collision)
endif()
if(TARGET plankton::keva)
  target_link_libraries(consumer PRIVATE plankton::keva)
endif()
