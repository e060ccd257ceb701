// SPDX-License-Identifier: MIT
/// @file kinematics.hpp
/// Umbrella header of the kinematics module: the Robot concept, SerialChain, the YuMi and Fetch models and IK.
#pragma once

#include <plankton/core.hpp>
#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/fetch_ik.hpp>
#include <plankton/kinematics/ik.hpp>
#include <plankton/kinematics/robot.hpp>
#include <plankton/kinematics/serial_chain.hpp>
#include <plankton/kinematics/shape.hpp>
#include <plankton/kinematics/urdf.hpp>  // empty unless PLANKTON_WITH_URDF (target plankton::urdf)
#include <plankton/kinematics/yumi.hpp>
#include <plankton/kinematics/yumi_ik.hpp>
