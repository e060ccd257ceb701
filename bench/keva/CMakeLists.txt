# SPDX-License-Identifier: MIT
# plankton-bench-keva: generate + ground + solve the abstract problem of 100-plank structures (CSV on stdout).
if(TARGET plankton::keva)
  plankton_add_executable(NAME plankton-bench-keva FLAVOUR app SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/bench_keva.cpp")
  set_target_properties(plankton-bench-keva PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()
