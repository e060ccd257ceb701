// SPDX-License-Identifier: MIT
/// @file kinematics.hpp
/// Umbrella header of the kinematics module.
#pragma once

#include <plankton/core.hpp>
