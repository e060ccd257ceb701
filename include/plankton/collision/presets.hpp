// SPDX-License-Identifier: MIT
/// @file collision/presets.hpp
/// Checker presets for the robots plankton ships (YuMi single-arm views, Fetch): the tuck pose of the idle
/// YuMi arm and the one allowed-collision addition the compiled collision fits still need.
///
/// **YuMi tuck pose** = kinematics::yumi_tuck_configuration (collision-free with both arms tucked).
///
/// **Allowed pair (a limit of the fits, not a property of the robot).** The multi-primitive fits of
/// detail/yumi_data.hpp (tools/gen_robot_data.py) bound the official collision meshes; with them, every SRDF-checked
/// pair collides at rates near the mesh rates (2000 random left-arm configurations, right arm at the calibration
/// pose, FCL on the fits vs FCL on the meshes, no configuration where a mesh pair collides and its fit pair does
/// not: `yumi_body`-`yumi_link_2_l` 3.4% vs 0.9% (65% with the previous fits), `yumi_link_2_l`-`yumi_link_4_l`
/// 2.4% vs 0.2% (16%), `yumi_link_5_l`-`gripper_l_base` 52% vs 9.1% (still conservative), any pair 62% vs 23%)
/// except one: `yumi_link_5_*` vs `yumi_link_7_*` (the wrist fork
/// and the flange, 3.4-4.3 mm apart on the meshes for every q5 >= -0.5 rad) collides in 91% of configurations
/// with the fits, including ABB's calibration pose, against 9.8% with the meshes. That pair (two per robot) is
/// not checked. In the same 2000 configurations, each of the 196 where the meshes of link 5 and link 7 touch is
/// still reported invalid by another fit pair (mostly `yumi_link_5_*`-`gripper_*_base`, 7 mm behind the flange).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <plankton/collision/checker.hpp>
#include <plankton/collision/world.hpp>
#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/yumi.hpp>

namespace plankton::collision {

/// The configuration (chain order) at which plankton holds an idle YuMi arm (kinematics::yumi_tuck_configuration).
[[nodiscard]] inline Eigen::Matrix<double, 7, 1> yumi_tuck_pose(kinematics::Arm arm) noexcept {
  return kinematics::yumi_tuck_configuration(arm);
}

/// Checker settings for YuMi models: adds `yumi_link_5_*`-`yumi_link_7_*` (both arms) to the allowed pairs.
[[nodiscard]] inline CheckerSettings yumi_checker_settings(CheckerSettings s = {}) {
  for (const char* side : {"l", "r"}) {
    const std::string x(side);
    s.allowed_pairs.emplace_back("yumi_link_5_" + x, "yumi_link_7_" + x);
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
