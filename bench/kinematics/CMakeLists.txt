# SPDX-License-Identifier: MIT
# plankton-bench-kinematics (always) and plankton-bench-kinematics-kdl (when Debian's liborocos-kdl-dev and
# libkdl-parser-dev are installed: `scripts/setup.sh --bench`, or apt-get install liborocos-kdl-dev libkdl-parser-dev).
plankton_add_executable(NAME plankton-bench-kinematics FLAVOUR app SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/bench_kinematics.cpp")
set_target_properties(plankton-bench-kinematics PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

# Plain find_path/find_library: Debian's kdl_parserConfig.cmake pulls in ament and fails hard without it.
find_path(PLANKTON_KDL_INCLUDE kdl/chainiksolverpos_nr_jl.hpp)
find_path(PLANKTON_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp)
find_library(PLANKTON_KDL_LIB orocos-kdl)
find_library(PLANKTON_KDL_PARSER_LIB kdl_parser)
find_library(PLANKTON_URDF_LIB urdf)
if(PLANKTON_KDL_INCLUDE AND PLANKTON_KDL_PARSER_INCLUDE AND PLANKTON_KDL_LIB AND PLANKTON_KDL_PARSER_LIB)
  plankton_add_executable(NAME plankton-bench-kinematics-kdl FLAVOUR app
    SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/bench_kinematics.cpp")
  target_compile_definitions(plankton-bench-kinematics-kdl PRIVATE PLANKTON_BENCH_KDL=1
    PLANKTON_SHARED_ROBOTS="${PROJECT_SOURCE_DIR}/../shared/robots")
  target_include_directories(plankton-bench-kinematics-kdl SYSTEM PRIVATE ${PLANKTON_KDL_INCLUDE} ${PLANKTON_KDL_PARSER_INCLUDE})
  target_link_libraries(plankton-bench-kinematics-kdl PRIVATE ${PLANKTON_KDL_PARSER_LIB} ${PLANKTON_KDL_LIB})
  if(PLANKTON_URDF_LIB)
    target_link_libraries(plankton-bench-kinematics-kdl PRIVATE ${PLANKTON_URDF_LIB})
  endif()
  set_target_properties(plankton-bench-kinematics-kdl PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
  message(STATUS "plankton: KDL benchmark ON (plankton-bench-kinematics-kdl)")
else()
  message(STATUS "plankton: KDL benchmark OFF (install liborocos-kdl-dev libkdl-parser-dev)")
endif()
