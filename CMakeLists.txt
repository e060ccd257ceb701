# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(plankton VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only C++20 toolkit for hierarchical task and motion planning")

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PLANKTON_TOP_LEVEL ON)
else()
  set(PLANKTON_TOP_LEVEL OFF)
endif()

option(PLANKTON_BUILD_TESTS "Build the Catch2 test suite" ${PLANKTON_TOP_LEVEL})
option(PLANKTON_BUILD_EXAMPLES "Build the examples" ${PLANKTON_TOP_LEVEL})
option(PLANKTON_BUILD_APPS "Build the plankton command-line program" ${PLANKTON_TOP_LEVEL})
option(PLANKTON_BUILD_BENCH "Build the benchmarks (bench/)" OFF)
option(PLANKTON_BUILD_FUZZ "Build the libFuzzer harnesses (tests/fuzz/; clang only, scripts/fuzz.sh)" OFF)
option(PLANKTON_INSTALL "Generate install rules" ${PLANKTON_TOP_LEVEL})
option(PLANKTON_UNITY_BUILD "Compile each test executable and the plankton program as unity TUs (one parse of the heavy headers per target instead of per file; about 4x less compile CPU)" ON)
option(PLANKTON_SANITIZE "Build our code with -fsanitize=address,undefined" OFF)
option(PLANKTON_SINGLE_HEADER "Point plankton::plankton at single_include/ instead of include/" OFF)
option(PLANKTON_WITH_FCL "Build the collision module (needs FCL and libccd)" ON)
option(PLANKTON_WITH_KEVA "Build the Keva module (needs pugixml, nlohmann-json, GLPK)" ON)
option(PLANKTON_WITH_URDF "Build the runtime URDF loader (needs pugixml)" ON)
option(PLANKTON_WITH_LEARNING "Build the learning module, Learn and Link (needs nlohmann-json)" ON)
option(PLANKTON_WITH_MUJOCO "Build the physics module (plankton simulate; needs MuJoCo, Debian libmujoco-dev)" ON)
option(PLANKTON_WITH_YAML "Build the YAML readers: robot configurations, MoveIt scenes and requests (needs yaml-cpp)" ON)
option(PLANKTON_WITH_ASSIMP "Read collision meshes for robots loaded from files (needs Open Asset Import Library)" ON)
option(PLANKTON_WITH_TORCH "Build Learn-and-Link training/inference (plankton learn train|predict; needs libtorch)" ON)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(PlanktonHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# ---------------------------------------------------------------------------
# plankton::plankton — core, symbolic, pddl, kinematics, motion (Eigen only)
# ---------------------------------------------------------------------------
add_library(plankton INTERFACE)
add_library(plankton::plankton ALIAS plankton)
target_compile_features(plankton INTERFACE cxx_std_20)
if(PLANKTON_SINGLE_HEADER)
  set(_plankton_inc "${PROJECT_SOURCE_DIR}/single_include")
else()
  set(_plankton_inc "${PROJECT_SOURCE_DIR}/include")
endif()
target_include_directories(plankton INTERFACE
  $<BUILD_INTERFACE:${_plankton_inc}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(plankton INTERFACE Eigen3::Eigen)

# ---------------------------------------------------------------------------
# plankton::collision — FCL-backed collision checking (defines PLANKTON_WITH_FCL)
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_FCL OFF)
if(PLANKTON_WITH_FCL)
  find_package(fcl QUIET)
  find_package(nlohmann_json 3.9 QUIET)  # scene files (collision/scene.hpp)
  if(fcl_FOUND AND nlohmann_json_FOUND)
    add_library(plankton_collision INTERFACE)
    add_library(plankton::collision ALIAS plankton_collision)
    set_target_properties(plankton_collision PROPERTIES EXPORT_NAME collision)
    target_link_libraries(plankton_collision INTERFACE plankton fcl nlohmann_json::nlohmann_json)
    target_compile_definitions(plankton_collision INTERFACE PLANKTON_WITH_FCL=1)
    set(PLANKTON_HAS_FCL ON)
    message(STATUS "plankton: collision module ON (FCL ${fcl_VERSION})")
  else()
    message(WARNING "plankton: FCL or nlohmann-json not found; the collision module, motion CLI and TAMP are disabled. "
                    "Install it with: apt-get install libfcl-dev libccd-dev nlohmann-json3-dev (or run scripts/setup.sh)")
  endif()
endif()

# ---------------------------------------------------------------------------
# plankton::urdf — runtime URDF loader for robots plankton does not know (pugixml)
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_URDF OFF)
if(PLANKTON_WITH_URDF)
  find_package(pugixml QUIET)
  if(pugixml_FOUND)
    add_library(plankton_urdf INTERFACE)
    add_library(plankton::urdf ALIAS plankton_urdf)
    set_target_properties(plankton_urdf PROPERTIES EXPORT_NAME urdf)
    target_link_libraries(plankton_urdf INTERFACE plankton pugixml::pugixml)
    target_compile_definitions(plankton_urdf INTERFACE PLANKTON_WITH_URDF=1)
    set(PLANKTON_HAS_URDF ON)
  else()
    message(WARNING "plankton: pugixml not found; the URDF loader is disabled. Install: apt-get install libpugixml-dev")
  endif()
endif()

# ---------------------------------------------------------------------------
# plankton::yaml — yaml-cpp for YAML inputs (robot configurations: kinematics/robot_config.hpp; MoveIt PlanningScene /
# MotionPlanRequest: plankton/moveit/)
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_YAML OFF)
if(PLANKTON_WITH_YAML)
  find_package(yaml-cpp QUIET)
  if(yaml-cpp_FOUND)
    add_library(plankton_yaml INTERFACE)
    add_library(plankton::yaml ALIAS plankton_yaml)
    set_target_properties(plankton_yaml PROPERTIES EXPORT_NAME yaml)
    target_link_libraries(plankton_yaml INTERFACE plankton yaml-cpp)
    target_compile_definitions(plankton_yaml INTERFACE PLANKTON_WITH_YAML=1)
    set(PLANKTON_HAS_YAML ON)
    message(STATUS "plankton: YAML readers ON (yaml-cpp ${yaml-cpp_VERSION})")
  else()
    message(WARNING "plankton: yaml-cpp not found; robot configurations (YAML) and MoveIt YAML input (plankton/moveit/, plankton motion --scene-yaml, plankton-bench-mbm) are disabled. "
                    "Install: apt-get install libyaml-cpp-dev (or run scripts/setup.sh)")
  endif()
endif()

# ---------------------------------------------------------------------------
# plankton::mesh — Open Asset Import Library for collision meshes (kinematics/mesh.hpp)
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_ASSIMP OFF)
if(PLANKTON_WITH_ASSIMP)
  find_package(assimp QUIET)
  if(assimp_FOUND)
    add_library(plankton_mesh INTERFACE)
    add_library(plankton::mesh ALIAS plankton_mesh)
    set_target_properties(plankton_mesh PROPERTIES EXPORT_NAME mesh)
    target_link_libraries(plankton_mesh INTERFACE plankton assimp::assimp)
    target_compile_definitions(plankton_mesh INTERFACE PLANKTON_WITH_ASSIMP=1)
    set(PLANKTON_HAS_ASSIMP ON)
    message(STATUS "plankton: mesh reader ON (assimp ${assimp_VERSION})")
  else()
    message(WARNING "plankton: Open Asset Import Library not found; robots from files get no collision meshes "
                    "(loading one that has meshes fails with plankton.kinematics.mesh.reader_unavailable). "
                    "Install: apt-get install libassimp-dev (or run scripts/setup.sh)")
  endif()
endif()

# ---------------------------------------------------------------------------
# SIMD of the sphere checker (plankton/spheres/) in *our* targets (tests, apps, benchmarks). The installed
# package config adds no machine flags: a consumer compiles the headers with its own (-mavx2 or not).
# ---------------------------------------------------------------------------
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                      PLANKTON_HOST_HAS_AVX2)
unset(CMAKE_REQUIRED_FLAGS)
set(PLANKTON_SIMD_DEFAULT generic)
if(PLANKTON_HOST_HAS_AVX2)
  set(PLANKTON_SIMD_DEFAULT avx2)
endif()
set(PLANKTON_SIMD "${PLANKTON_SIMD_DEFAULT}" CACHE STRING
    "SIMD of our own targets: avx2 (-mavx2 -mfma), generic (GCC vector extensions lowered to SSE2), scalar (lane loops)")
set_property(CACHE PLANKTON_SIMD PROPERTY STRINGS avx2 generic scalar)
message(STATUS "plankton: sphere checker SIMD = ${PLANKTON_SIMD}")

# ---------------------------------------------------------------------------
# plankton::keva — structures (pugixml for Collada, nlohmann-json, GLPK for stability)
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_KEVA OFF)
if(PLANKTON_WITH_KEVA)
  find_package(pugixml QUIET)
  find_package(nlohmann_json 3.9 QUIET)
  find_package(GLPK QUIET)
  if(pugixml_FOUND AND nlohmann_json_FOUND AND GLPK_FOUND)
    add_library(plankton_keva INTERFACE)
    add_library(plankton::keva ALIAS plankton_keva)
    set_target_properties(plankton_keva PROPERTIES EXPORT_NAME keva)
    target_link_libraries(plankton_keva INTERFACE plankton pugixml::pugixml nlohmann_json::nlohmann_json GLPK::GLPK)
    target_compile_definitions(plankton_keva INTERFACE PLANKTON_WITH_KEVA=1)
    set(PLANKTON_HAS_KEVA ON)
    message(STATUS "plankton: keva module ON")
  else()
    message(WARNING "plankton: keva module disabled (pugixml: ${pugixml_FOUND}, nlohmann_json: ${nlohmann_json_FOUND}, "
                    "GLPK: ${GLPK_FOUND}). Install: apt-get install libpugixml-dev nlohmann-json3-dev libglpk-dev")
  endif()
endif()

# ---------------------------------------------------------------------------
# plankton::learning — Learn and Link (Eigen; nlohmann-json for its environment files; defines
# PLANKTON_WITH_LEARNING). Its libtorch part is plankton::learning_torch below.
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_LEARNING OFF)
if(PLANKTON_WITH_LEARNING)
  find_package(nlohmann_json 3.9 QUIET)
  if(nlohmann_json_FOUND)
    add_library(plankton_learning INTERFACE)
    add_library(plankton::learning ALIAS plankton_learning)
    set_target_properties(plankton_learning PROPERTIES EXPORT_NAME learning)
    target_link_libraries(plankton_learning INTERFACE plankton nlohmann_json::nlohmann_json)
    target_compile_definitions(plankton_learning INTERFACE PLANKTON_WITH_LEARNING=1)
    set(PLANKTON_HAS_LEARNING ON)
  else()
    message(WARNING "plankton: nlohmann-json not found; the learning module (plankton learn) is disabled. "
                    "Install it with: apt-get install nlohmann-json3-dev (or run scripts/setup.sh)")
  endif()
endif()

# ---------------------------------------------------------------------------
# plankton::physics — MuJoCo replay of builds and structures (defines PLANKTON_WITH_MUJOCO; needs keva)
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_MUJOCO OFF)
if(PLANKTON_WITH_MUJOCO)
  find_package(mujoco CONFIG QUIET)
  if(mujoco_FOUND AND PLANKTON_HAS_KEVA)
    add_library(plankton_physics INTERFACE)
    add_library(plankton::physics ALIAS plankton_physics)
    set_target_properties(plankton_physics PROPERTIES EXPORT_NAME physics)
    target_link_libraries(plankton_physics INTERFACE plankton_keva mujoco::mujoco)
    target_compile_definitions(plankton_physics INTERFACE PLANKTON_WITH_MUJOCO=1)
    set(PLANKTON_HAS_MUJOCO ON)
    message(STATUS "plankton: physics module ON (MuJoCo ${mujoco_VERSION})")
  elseif(NOT mujoco_FOUND)
    message(WARNING "plankton: MuJoCo not found; the physics module is disabled ('plankton simulate', "
                    "'plankton structure simulate' and --simulate exit with error plankton.physics.unavailable). "
                    "Install it with: apt-get install libmujoco-dev (or run scripts/setup.sh)")
  else()
    message(WARNING "plankton: the physics module needs the keva module, which is disabled; 'plankton simulate' "
                    "exits with error plankton.physics.unavailable")
  endif()
else()
  message(STATUS "plankton: physics module OFF (PLANKTON_WITH_MUJOCO=OFF): 'plankton simulate', 'plankton structure "
                 "simulate' and --simulate exit with error plankton.physics.unavailable")
endif()

# ---------------------------------------------------------------------------
# the command-line programs (apps/) parse their command lines with CLI11 (header-only)
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_APPS OFF)
if(PLANKTON_BUILD_APPS)
  find_package(CLI11 2 CONFIG QUIET)
  find_package(nlohmann_json 3.9 QUIET)  # JSON output (plan --json, motion --json, structure info --json)
  if(CLI11_FOUND AND nlohmann_json_FOUND)
    set(PLANKTON_HAS_APPS ON)
  else()
    message(WARNING "plankton: CLI11 or nlohmann-json not found; the plankton programs are not built. "
                    "Install them with: apt-get install libcli11-dev nlohmann-json3-dev (or run scripts/setup.sh)")
  endif()
endif()

# plankton_compiled: the optional compiled library (src/, include/plankton/tamp/compiled.hpp): the TAMP pipeline
# instantiated once for YuMi, Fetch and robots from files. Our programs and tests that build or verify link it, so
# they do not re-instantiate the pipeline per translation unit; the headers stay header-only for everyone else.
option(PLANKTON_COMPILED_LIBRARY "Build the compiled TAMP library our programs, tests and examples link (extern templates)" ON)
if(PLANKTON_COMPILED_LIBRARY AND PLANKTON_HAS_FCL AND PLANKTON_HAS_KEVA
   AND (PLANKTON_BUILD_TESTS OR PLANKTON_HAS_APPS OR PLANKTON_BUILD_EXAMPLES OR PLANKTON_BUILD_BENCH))
  plankton_make_all_target()
  add_library(plankton_compiled STATIC src/tamp_yumi.cpp src/tamp_fetch.cpp src/tamp_file_robot.cpp)
  target_link_libraries(plankton_compiled PUBLIC plankton_all)
  target_compile_definitions(plankton_compiled PUBLIC PLANKTON_COMPILED_LIBRARY=1)
  plankton_target_defaults(plankton_compiled)
  plankton_pch_target(app _pch)  # the programs' precompiled header (Eigen, FCL, the standard library)
  target_precompile_headers(plankton_compiled REUSE_FROM ${_pch})
  message(STATUS "plankton: compiled TAMP library ON (PLANKTON_COMPILED_LIBRARY; -DPLANKTON_COMPILED_LIBRARY=OFF "
                 "builds everything header-only)")
endif()

if(PLANKTON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLANKTON_HAS_APPS)
  add_subdirectory(apps)
endif()
if(PLANKTON_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PLANKTON_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PLANKTON_BUILD_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_subdirectory(tests/fuzz)
  else()
    message(WARNING "plankton: PLANKTON_BUILD_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}; the fuzz "
                    "harnesses are disabled. Configure with -DCMAKE_CXX_COMPILER=clang++ (apt-get install clang "
                    "libclang-rt-14-dev, or run scripts/setup.sh), or use scripts/fuzz.sh")
  endif()
endif()

# ---------------------------------------------------------------------------
# plankton::learning_torch — libtorch for the learning module's encoder-decoder (learning/torch/).
# The rest of learning/ is header-only (Eigen). The torch headers are very heavy, so they are compiled
# in exactly one source per executable (apps/plankton/cmd_learn.cpp in plankton-learn, tests/unit/learning/test_torch.cpp),
# which alone gets PLANKTON_WITH_TORCH and the torch include directories; those executables link torch. The
# plankton program does not: `plankton learn` runs plankton-learn, so the other commands start in milliseconds.
# ---------------------------------------------------------------------------
set(PLANKTON_HAS_TORCH OFF)
if(PLANKTON_WITH_TORCH AND NOT PLANKTON_HAS_LEARNING)
  message(STATUS "plankton: learning module off, so no libtorch part either")
elseif(PLANKTON_WITH_TORCH AND PLANKTON_SANITIZE)
  message(STATUS "plankton: learning without torch in the sanitizer build (libtorch is not instrumented)")
elseif(PLANKTON_WITH_TORCH)
  find_package(Torch QUIET)
  if(Torch_FOUND)
    add_library(plankton_learning_torch INTERFACE)
    add_library(plankton::learning_torch ALIAS plankton_learning_torch)
    target_link_libraries(plankton_learning_torch INTERFACE plankton_learning ${TORCH_LIBRARIES})
    target_compile_definitions(plankton_learning_torch INTERFACE PLANKTON_WITH_TORCH=1)
    set(PLANKTON_HAS_TORCH ON)
    message(STATUS "plankton: learning with torch ON (libtorch ${Torch_VERSION})")
    set(_torch_isystem ${TORCH_INCLUDE_DIRS})
    list(FILTER _torch_isystem EXCLUDE REGEX "^/usr(/local)?/include/?$")  # already system dirs (-isystem breaks #include_next)
    list(TRANSFORM _torch_isystem PREPEND "-isystem")
    set(_torch_units "plankton_learn|${PROJECT_SOURCE_DIR}/apps/plankton/cmd_learn.cpp"
                     "plankton-tests-learning|${PROJECT_SOURCE_DIR}/tests/unit/learning/test_torch.cpp")
    foreach(unit IN LISTS _torch_units)
      string(REPLACE "|" ";" unit "${unit}")
      list(GET unit 0 _tgt)
      list(GET unit 1 _src)
      if(TARGET ${_tgt} AND EXISTS "${_src}")
        foreach(_lib IN LISTS TORCH_LIBRARIES)
          target_link_libraries(${_tgt} PRIVATE $<LINK_ONLY:${_lib}>)
        endforeach()
        set_source_files_properties("${_src}" TARGET_DIRECTORY ${_tgt} PROPERTIES
          COMPILE_DEFINITIONS PLANKTON_WITH_TORCH=1 COMPILE_OPTIONS "${_torch_isystem}")
      endif()
    endforeach()
  else()
    message(WARNING "plankton: libtorch not found; 'plankton learn train|predict|evaluate' and the torch test are disabled "
                    "(the rest of the learning module is built). Install it with: apt-get install libtorch-dev "
                    "(or run scripts/setup.sh)")
  endif()
endif()

# ---------------------------------------------------------------------------
# install + package config
# ---------------------------------------------------------------------------
if(PLANKTON_INSTALL)
  include(CMakePackageConfigHelpers)
  set(PLANKTON_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/cmake/plankton")
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES cmake/FindGLPK.cmake DESTINATION ${PLANKTON_CMAKE_DIR})
  set(_targets plankton)
  if(PLANKTON_HAS_FCL)
    list(APPEND _targets plankton_collision)
  endif()
  if(PLANKTON_HAS_KEVA)
    list(APPEND _targets plankton_keva)
  endif()
  if(PLANKTON_HAS_URDF)
    list(APPEND _targets plankton_urdf)
  endif()
  if(PLANKTON_HAS_LEARNING)
    list(APPEND _targets plankton_learning)
  endif()
  if(PLANKTON_HAS_MUJOCO)
    list(APPEND _targets plankton_physics)
  endif()
  if(PLANKTON_HAS_YAML)
    list(APPEND _targets plankton_yaml)
  endif()
  if(PLANKTON_HAS_ASSIMP)
    list(APPEND _targets plankton_mesh)
  endif()
  install(TARGETS ${_targets} EXPORT planktonTargets)
  install(EXPORT planktonTargets NAMESPACE plankton:: DESTINATION ${PLANKTON_CMAKE_DIR})
  configure_package_config_file(cmake/planktonConfig.cmake.in
    "${PROJECT_BINARY_DIR}/planktonConfig.cmake" INSTALL_DESTINATION ${PLANKTON_CMAKE_DIR})
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/planktonConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES "${PROJECT_BINARY_DIR}/planktonConfig.cmake" "${PROJECT_BINARY_DIR}/planktonConfigVersion.cmake"
          DESTINATION ${PLANKTON_CMAKE_DIR})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/plankton)
endif()
