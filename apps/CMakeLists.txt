# SPDX-License-Identifier: MIT
# The `plankton` command-line program: main.cpp + one cmd_*.cpp per subcommand (self-registering).
file(GLOB _plankton_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/plankton/*.cpp")
plankton_add_executable(NAME plankton_cli FLAVOUR app UNITY_BATCH 5 SOURCES ${_plankton_cli_sources})
set_target_properties(plankton_cli PROPERTIES OUTPUT_NAME plankton RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
if(PLANKTON_INSTALL)
  install(TARGETS plankton_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# viewer: embed three.js (three's build/three.cjs from npm, scripts/setup_browser.sh) into the program so that
# `plankton build` / `plankton view` write a self-contained viewer.html, also when installed.
set(PLANKTON_THREE_JS "${PROJECT_SOURCE_DIR}/tests/browser/node_modules/three/build/three.cjs" CACHE FILEPATH
    "three.js CommonJS build embedded into the plankton program (viewer.html)")
if(TARGET plankton::keva AND EXISTS "${PLANKTON_THREE_JS}")
  set(_gen "${PROJECT_BINARY_DIR}/generated/plankton_three_js.hpp")
  add_custom_command(OUTPUT "${_gen}"
    COMMAND ${CMAKE_COMMAND} -DIN=${PLANKTON_THREE_JS} -DOUT=${_gen} -P "${PROJECT_SOURCE_DIR}/apps/plankton/embed_three_js.cmake"
    DEPENDS "${PLANKTON_THREE_JS}" "${PROJECT_SOURCE_DIR}/apps/plankton/embed_three_js.cmake" VERBATIM)
  target_sources(plankton_cli PRIVATE "${_gen}")
  target_include_directories(plankton_cli PRIVATE "${PROJECT_BINARY_DIR}/generated")
  target_compile_definitions(plankton_cli PRIVATE PLANKTON_EMBEDDED_THREE_JS=1)
  message(STATUS "plankton: viewer embeds ${PLANKTON_THREE_JS}")
elseif(TARGET plankton::keva)
  message(STATUS "plankton: three.js not found (${PLANKTON_THREE_JS}); run scripts/setup_browser.sh and re-run cmake, "
                 "else `plankton view` needs PLANKTON_THREE_JS at run time")
endif()
