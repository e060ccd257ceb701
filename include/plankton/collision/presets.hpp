// SPDX-License-Identifier: MIT
/// @file collision/presets.hpp
/// Checker presets for the robots plankton ships (YuMi single-arm views, Fetch): the tuck pose of the idle
/// YuMi arm and the allowed-collision additions the compiled collision fits need.
///
/// **YuMi tuck pose.** ABB's calibration pose (kinematics::yumi_calibration_pose) puts the arm's link 3 and 4
/// into the body's fitted boxes, so the idle arm is held at the nearest collision-free configuration on a
/// 0.05 rad grid around it (found by a seeded search; 1.2 mm self-clearance with the fits of `48679a4`):
/// left (0.05, -2.2, 2.3, 0.5, 0, 0.7, 0), right (0, -2.25, -2.35, 0.5, 0, 0.7, 0), chain order.
///
/// **Allowed pairs (a workaround for conservative fits, not a property of the robot).** With the compiled
/// capsule/box fits, three pairs per arm that the MoveIt SRDF checks with the real meshes collide far more
/// often than the robot does (first violation over 5000 random left-arm configurations): `yumi_body` vs
/// `yumi_link_2_*` 65% (the body's top box covers the shoulder; includes the calibration pose), `yumi_link_5_*`
/// vs `gripper_*_base` 42% (across the two short wrist links), `yumi_link_2_*` vs `yumi_link_4_*` 16% (across
/// link 3). With them checked, RRT-Connect failed 8 of 10 random queries in 2 s: the free space falls apart
/// into thin slices. They are not checked until the fits are tightened (docs/collision.md).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <plankton/collision/checker.hpp>
#include <plankton/collision/world.hpp>
#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/yumi.hpp>

namespace plankton::collision {

/// The configuration (chain order) at which plankton holds an idle YuMi arm.
[[nodiscard]] inline Eigen::Matrix<double, 7, 1> yumi_tuck_pose(kinematics::Arm arm) noexcept {
  Eigen::Matrix<double, 7, 1> q;
  if (arm == kinematics::Arm::left)
    q << 0.05, -2.2, 2.3, 0.5, 0.0, 0.7, 0.0;
  else
    q << 0.0, -2.25, -2.35, 0.5, 0.0, 0.7, 0.0;
  return q;
}

/// Checker settings for YuMi models (adds the shoulder/body pairs to the allowed-collision matrix).
[[nodiscard]] inline CheckerSettings yumi_checker_settings(CheckerSettings s = {}) {
  for (const char* side : {"l", "r"}) {
    const std::string x(side);
    s.allowed_pairs.emplace_back("yumi_body", "yumi_link_2_" + x);
    s.allowed_pairs.emplace_back("yumi_link_2_" + x, "yumi_link_4_" + x);
    s.allowed_pairs.emplace_back("yumi_link_5_" + x, "gripper_" + x + "_base");
  }
  return s;
}

/// Single-arm YuMi planning view with the other arm at its tuck pose.
[[nodiscard]] inline kinematics::YumiArm yumi_planning_arm(kinematics::Arm arm, double gripper_opening = 0.0) {
  kinematics::YumiArm y(arm, gripper_opening);
  y.set_other_arm(yumi_tuck_pose(arm == kinematics::Arm::left ? kinematics::Arm::right : kinematics::Arm::left));
  return y;
}

/// A checker for one YuMi arm (other arm tucked) in `world`.
[[nodiscard]] inline RobotChecker<kinematics::YumiArm> yumi_checker(kinematics::Arm arm, World world,
                                                                     CheckerSettings s = {}) {
  return RobotChecker<kinematics::YumiArm>(yumi_planning_arm(arm), std::move(world), yumi_checker_settings(std::move(s)));
}

/// A checker for Fetch (8 DOF: torso + arm) in `world`.
[[nodiscard]] inline RobotChecker<kinematics::Fetch> fetch_checker(World world, CheckerSettings s = {}) {
  return RobotChecker<kinematics::Fetch>(kinematics::Fetch(), std::move(world), std::move(s));
}

}  // namespace plankton::collision
