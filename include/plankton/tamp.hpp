// SPDX-License-Identifier: MIT
/// @file tamp.hpp
/// Umbrella header of the tamp module: work scenes, pose generators, plan refinement with backtracking and
/// error-guided replanning, timed trajectories, result.json and its independent verification.
#pragma once

#include <plankton/core.hpp>
#include <plankton/tamp/generator.hpp>
#include <plankton/tamp/grasp.hpp>
#include <plankton/tamp/scene.hpp>
#include <plankton/tamp/robots.hpp>
#include <plankton/tamp/generators.hpp>
#include <plankton/tamp/trajectory.hpp>
#include <plankton/tamp/failures.hpp>
#include <plankton/tamp/refine.hpp>
#include <plankton/tamp/timing.hpp>
#include <plankton/tamp/build.hpp>
#include <plankton/tamp/result_format.hpp>
#include <plankton/tamp/result.hpp>
#include <plankton/tamp/verify.hpp>
#include <plankton/tamp/file_robot.hpp>  // empty unless PLANKTON_WITH_YAML and PLANKTON_WITH_URDF
#include <plankton/tamp/structure_input.hpp>
#include <plankton/tamp/compiled.hpp>  // extern template declarations when plankton::compiled is linked
