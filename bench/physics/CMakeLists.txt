# SPDX-License-Identifier: MIT
# plankton-bench-physics: physics replays of seeded builds and structures alone (CSV on stdout).
if(TARGET plankton::physics AND TARGET plankton::collision)
  plankton_add_executable(NAME plankton-bench-physics FLAVOUR app COMPILED SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/bench_physics.cpp")
  set_target_properties(plankton-bench-physics PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()
