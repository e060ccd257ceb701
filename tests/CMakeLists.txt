# SPDX-License-Identifier: MIT
# Test executables: one per folder under tests/unit/ (plankton-tests-<module>) plus tests/laws and
# tests/integration. Sources are globbed, so adding a test file needs no CMake edit.
find_package(Catch2 2 REQUIRED)
include(Catch)
find_package(Python3 COMPONENTS Interpreter)

plankton_pch_target(test _pch)
add_library(plankton_catch_main OBJECT main.cpp)
target_link_libraries(plankton_catch_main PRIVATE Catch2::Catch2 plankton_all)
plankton_target_defaults(plankton_catch_main)

# Modules that need optional dependencies.
set(_needs_collision collision tamp)
set(_needs_keva keva tamp viewer)
set(_needs_learning learning)
set(_needs_mujoco physics)
set(_needs_yaml moveit)
# Modules whose tests build or verify structures: they link plankton_compiled (tamp/compiled.hpp).
set(_builds_structures tamp physics)

function(plankton_test_dir dir name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${dir}/*.cpp")
  if(NOT srcs)
    return()
  endif()
  set(compiled)
  if(name IN_LIST _builds_structures)
    set(compiled COMPILED)
  endif()
  plankton_add_executable(NAME plankton-tests-${name} FLAVOUR test UNITY_BATCH 0 ${compiled}
    SOURCES ${srcs} $<TARGET_OBJECTS:plankton_catch_main> LIBS Catch2::Catch2)
  # *_standalone.cpp: a TU of its own (include order or macros that must not leak into the unity TU)
  foreach(src IN LISTS srcs)
    if(src MATCHES "_standalone\\.cpp$")
      set_source_files_properties("${src}" PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endforeach()
  target_include_directories(plankton-tests-${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  set_target_properties(plankton-tests-${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
  # --warn NoTests: a test name that ctest mangles (e.g. one containing ';') fails instead of passing empty
  catch_discover_tests(plankton-tests-${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
    PROPERTIES ENVIRONMENT "PLANKTON_BIN=${PROJECT_BINARY_DIR}/bin")
endfunction()

file(GLOB _unit_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/unit/*")
foreach(dir IN LISTS _unit_dirs)
  if(NOT IS_DIRECTORY "${dir}")
    continue()
  endif()
  get_filename_component(mod "${dir}" NAME)
  if(mod IN_LIST _needs_collision AND NOT PLANKTON_HAS_FCL)
    message(STATUS "plankton: skipping tests/unit/${mod} (no FCL)")
    continue()
  endif()
  if(mod IN_LIST _needs_yaml AND NOT PLANKTON_HAS_YAML)
    message(STATUS "plankton: skipping tests/unit/${mod} (no yaml-cpp)")
    continue()
  endif()
  if(mod IN_LIST _needs_keva AND NOT PLANKTON_HAS_KEVA)
    message(STATUS "plankton: skipping tests/unit/${mod} (no keva dependencies)")
    continue()
  endif()
  if(mod IN_LIST _needs_learning AND NOT PLANKTON_HAS_LEARNING)
    message(STATUS "plankton: skipping tests/unit/${mod} (no nlohmann-json)")
    continue()
  endif()
  if(mod IN_LIST _needs_mujoco AND NOT PLANKTON_HAS_MUJOCO)
    message(STATUS "plankton: skipping tests/unit/${mod} (no MuJoCo)")
    continue()
  endif()
  plankton_test_dir("${dir}" ${mod})
endforeach()
foreach(group laws integration)
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${group}")
    plankton_test_dir("${CMAKE_CURRENT_SOURCE_DIR}/${group}" ${group})
  endif()
endforeach()

# --- repository checks -------------------------------------------------------
if(Python3_FOUND)
  add_test(NAME "repo: single_include in sync" COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tools/amalgamate.py" --check)
  add_test(NAME "repo: module dependency rule" COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tools/check_deps.py")
  add_test(NAME "repo: no test name contains a semicolon" COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tools/check_test_names.py")
endif()

# --- public headers compile on their own (target built by .ci/run, not by ALL) ----------
# PLANKTON_HEADER_CHECK=all: every public header (about 100 TUs, ~12 CPU-min); modules: the umbrella of each
# module plus every header of the light modules (core, symbolic, pddl), which CI uses to stay fast.
set(PLANKTON_HEADER_CHECK "all" CACHE STRING "plankton_header_check scope: all | modules")
set_property(CACHE PLANKTON_HEADER_CHECK PROPERTY STRINGS all modules)
file(GLOB_RECURSE _public_headers RELATIVE "${PROJECT_SOURCE_DIR}/include" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/include/plankton/*.hpp")
set(_hc_sources)
foreach(h IN LISTS _public_headers)
  if(h MATCHES "/detail/")
    continue()
  endif()
  if(PLANKTON_HEADER_CHECK STREQUAL "modules" AND NOT h MATCHES "^plankton/[a-z_]+\\.hpp$"
     AND NOT h MATCHES "^plankton/(core|symbolic|pddl)/")
    continue()
  endif()
  if(h MATCHES "^plankton/(collision|tamp)" AND NOT PLANKTON_HAS_FCL)
    continue()
  endif()
  if(h MATCHES "^plankton/(keva|tamp|viewer)" AND NOT PLANKTON_HAS_KEVA)
    continue()
  endif()
  if(h MATCHES "^plankton/learning" AND NOT PLANKTON_HAS_LEARNING)
    continue()
  endif()
  if(h MATCHES "^plankton/physics" AND NOT PLANKTON_HAS_MUJOCO)
    continue()
  endif()
  string(MAKE_C_IDENTIFIER "${h}" id)
  set(src "${PROJECT_BINARY_DIR}/header_check/${id}.cpp")
  file(CONFIGURE OUTPUT "${src}" CONTENT "#include <${h}>\n#include <${h}>\nint plankton_header_check_${id}() { return 0; }\n")
  list(APPEND _hc_sources "${src}")
endforeach()
add_library(plankton_header_check OBJECT EXCLUDE_FROM_ALL ${_hc_sources})
target_link_libraries(plankton_header_check PRIVATE plankton_all)
plankton_target_defaults(plankton_header_check)

# --- consumer projects: find_package from a non-default prefix, and single_include alone ----
if(PLANKTON_INSTALL)
  set(_prefix "${PROJECT_BINARY_DIR}/consumer-install")
  add_test(NAME "cmake: install to a non-default prefix"
           COMMAND ${CMAKE_COMMAND} --install "${PROJECT_BINARY_DIR}" --prefix "${_prefix}")
  set_tests_properties("cmake: install to a non-default prefix" PROPERTIES FIXTURES_SETUP plankton_installed)
  add_test(NAME "cmake: find_package consumer"
           COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/cmake/find_package
                   -DBIN=${PROJECT_BINARY_DIR}/consumer-find-package -DPREFIX=${_prefix}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_consumer.cmake)
  set_tests_properties("cmake: find_package consumer" PROPERTIES FIXTURES_REQUIRED plankton_installed)
endif()
add_test(NAME "cmake: single_include consumer"
         COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/cmake/single_header
                 -DBIN=${PROJECT_BINARY_DIR}/consumer-single-header
                 -DEXTRA=-DPLANKTON_SINGLE_INCLUDE_DIR=${PROJECT_SOURCE_DIR}/single_include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_consumer.cmake)

# --- viewer: browser test (node + playwright-core + Debian chromium; exit 77 = skipped, with the reason) --------
if(PLANKTON_HAS_APPS AND PLANKTON_HAS_KEVA AND PLANKTON_HAS_FCL)
  find_program(PLANKTON_NODE node)
  if(PLANKTON_NODE)
    add_test(NAME "viewer: browser test (plankton build pi, viewer.html in headless chromium)"
             COMMAND ${PLANKTON_NODE} "${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer_test.mjs" --plankton $<TARGET_FILE:plankton_cli>
                     --out "${PROJECT_BINARY_DIR}/browser-test")
  else()
    add_test(NAME "viewer: browser test (plankton build pi, viewer.html in headless chromium)"
             COMMAND sh -c "echo 'SKIP: node not found (run scripts/setup_browser.sh)'; exit 77")
  endif()
  set_tests_properties("viewer: browser test (plankton build pi, viewer.html in headless chromium)" PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 1500)
  if(Python3_FOUND)
    add_test(NAME "repo: docs/cli.md matches --help"
             COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tools/check_cli_docs.py" --plankton $<TARGET_FILE:plankton_cli>)
  endif()
endif()
# --- docs: every snippet under docs/snippets/ compiles (not run) ----
if(PLANKTON_HAS_KEVA AND PLANKTON_HAS_FCL)
  file(GLOB _doc_snippets CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/snippets/*.cpp")
  if(_doc_snippets)
    add_library(plankton_doc_snippets OBJECT ${_doc_snippets})
    target_link_libraries(plankton_doc_snippets PRIVATE plankton_all)
    plankton_target_defaults(plankton_doc_snippets)
  endif()
endif()
