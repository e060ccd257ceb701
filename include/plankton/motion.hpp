// SPDX-License-Identifier: MIT
/// @file motion.hpp
/// Umbrella header of the motion module.
#pragma once

#include <plankton/core.hpp>
#include <plankton/motion/checker.hpp>
#include <plankton/motion/space.hpp>
