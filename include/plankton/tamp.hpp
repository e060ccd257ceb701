// SPDX-License-Identifier: MIT
/// @file tamp.hpp
/// Umbrella header of the tamp module: pose generators and the plan-refinement building blocks.
#pragma once

#include <plankton/core.hpp>
#include <plankton/tamp/generator.hpp>
#include <plankton/tamp/grasp.hpp>
