# SPDX-License-Identifier: MIT
# plankton-bench-planner DIR...: every domain/problem pair under the folders, every search configuration, CSV.
plankton_add_executable(NAME plankton-bench-planner FLAVOUR app SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/bench_planner.cpp")
set_target_properties(plankton-bench-planner PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
