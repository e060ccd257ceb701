// SPDX-License-Identifier: MIT
// plankton::compiled: the TAMP pipeline instantiated for Fetch (include/plankton/tamp/compiled.hpp).
#define PLANKTON_COMPILED_LIBRARY_SOURCE
#include <plankton/tamp.hpp>

PLANKTON_TAMP_INSTANTIATE(, ::plankton::kinematics::Fetch, ::plankton::kinematics::Fetch);
