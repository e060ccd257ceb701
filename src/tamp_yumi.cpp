// SPDX-License-Identifier: MIT
// plankton::compiled: the TAMP pipeline instantiated for YuMi (include/plankton/tamp/compiled.hpp).
#define PLANKTON_COMPILED_LIBRARY_SOURCE
#include <plankton/tamp.hpp>

PLANKTON_TAMP_INSTANTIATE(, ::plankton::tamp::YumiPlanningArm, ::plankton::kinematics::Yumi);
