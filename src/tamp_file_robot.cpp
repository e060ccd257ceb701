// SPDX-License-Identifier: MIT
// plankton::compiled: the TAMP pipeline instantiated for robots described in files (tamp/file_robot.hpp;
// include/plankton/tamp/compiled.hpp). Empty without the robot-file loader (yaml-cpp, pugixml).
#define PLANKTON_COMPILED_LIBRARY_SOURCE
#include <plankton/tamp.hpp>

PLANKTON_TAMP_INSTANTIATE_FILE_ROBOT();
