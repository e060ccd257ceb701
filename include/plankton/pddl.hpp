// SPDX-License-Identifier: MIT
/// @file pddl.hpp
/// Umbrella header of the pddl module.
#pragma once

#include <plankton/core.hpp>
