# SPDX-License-Identifier: MIT
# plankton-bench-motion: plankton's RRT-Connect / BIT* vs OMPL 1.5's RRTConnect / BITstar with the same checker.
# OMPL is optional (Debian libompl-dev, installed by `scripts/setup.sh --bench`); without it only plankton rows print.
# plankton-bench-motion-toy: planners on toy C-space worlds and nearest-neighbour timings (motion module only).
plankton_add_executable(NAME plankton-bench-motion-toy FLAVOUR app SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/bench_toy.cpp")
set_target_properties(plankton-bench-motion-toy PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
if(NOT TARGET plankton::collision)
  message(STATUS "plankton: motion benchmark OFF (needs the collision module)")
  return()
endif()
plankton_add_executable(NAME plankton-bench-motion FLAVOUR app SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/bench_motion.cpp")
set_target_properties(plankton-bench-motion PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
find_package(ompl QUIET)
if(OMPL_FOUND)
  target_compile_definitions(plankton-bench-motion PRIVATE PLANKTON_BENCH_OMPL=1)
  target_include_directories(plankton-bench-motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(plankton-bench-motion PRIVATE ${OMPL_LIBRARIES})
  message(STATUS "plankton: motion benchmark with OMPL ${OMPL_VERSION}")
else()
  message(STATUS "plankton: motion benchmark without OMPL (install libompl-dev: scripts/setup.sh --bench)")
endif()
