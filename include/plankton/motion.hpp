// SPDX-License-Identifier: MIT
/// @file motion.hpp
/// Umbrella header of the motion module: joint spaces, checker concepts, samplers, goals, nearest
/// neighbours, RRT-Connect, BIT*, path simplification, time parameterisation and Cartesian moves.
#pragma once

#include <plankton/core.hpp>
#include <plankton/motion/bit_star.hpp>
#include <plankton/motion/bit_star_settings.hpp>
#include <plankton/motion/cartesian.hpp>
#include <plankton/motion/checker.hpp>
#include <plankton/motion/goal.hpp>
#include <plankton/motion/nearest.hpp>
#include <plankton/motion/path_simplify.hpp>
#include <plankton/motion/result.hpp>
#include <plankton/motion/rrt_connect.hpp>
#include <plankton/motion/rrt_connect_settings.hpp>
#include <plankton/motion/sampler.hpp>
#include <plankton/motion/space.hpp>
#include <plankton/motion/time_parameterization.hpp>
