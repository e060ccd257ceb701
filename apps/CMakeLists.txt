# SPDX-License-Identifier: MIT
# The `plankton` command-line program: main.cpp + one cmd_*.cpp per subcommand (self-registering).
file(GLOB _plankton_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/plankton/*.cpp")
plankton_add_executable(NAME plankton_cli FLAVOUR app SOURCES ${_plankton_cli_sources})
set_target_properties(plankton_cli PROPERTIES OUTPUT_NAME plankton RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
if(PLANKTON_INSTALL)
  install(TARGETS plankton_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
