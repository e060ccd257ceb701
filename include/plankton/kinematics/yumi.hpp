// SPDX-License-Identifier: MIT
/// @file kinematics/yumi.hpp
/// ABB YuMi (IRB 14000): the whole robot (14 arm joints + 2 grippers) and the single-arm planning view.
///
/// Base frame `yumi_body`. Joint order per arm is the URDF chain order (ABB axes 1, 2, 7, 3, 4, 5, 6). The TCP is
/// ABB's default finger tool frame, `gripper_*_base` + 0.1142 m along z (KINEMATICS.md §1.3). Joint data from
/// `OrebroUniversity/yumi` @ `fb7f57df` (see detail/yumi_data.hpp); the URDF is used as published (no elbow-offset
/// correction, KINEMATICS.md §1.5). Position and velocity limits are the URDF's. **Acceleration limits are not in
/// the URDF or the MoveIt config; plankton uses the velocity limit per second (3.1416 rad/s² for axes 1, 2, 7, 3,
/// 6.9813 rad/s² for axes 4, 5, 6, 2 m/s² for the fingers): a conservative choice of ours, not an ABB value.**
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <plankton/kinematics/detail/yumi_data.hpp>
#include <plankton/kinematics/serial_chain.hpp>

namespace plankton::kinematics {

/// Which YuMi arm.
enum class Arm : std::uint8_t {
  left,   ///< ROB_L, joints `*_l`
  right,  ///< ROB_R, joints `*_r`
};

/// TCP offset along z of `gripper_*_base` (ABB `SG_FRAME_FINGERS`, 114.2 mm).
inline constexpr double yumi_tcp_z = 0.1142;
/// Finger travel per finger (m): `gripper_*_joint` in [0, 0.025].
inline constexpr double yumi_finger_max = 0.025;

namespace detail {

/// "l" or "r".
[[nodiscard]] inline std::string yumi_side(Arm a) { return a == Arm::left ? "l" : "r"; }

/// The 7 joint names of one arm in chain order.
[[nodiscard]] inline std::array<std::string, 7> yumi_arm_joints(Arm a) {
  const std::string s = yumi_side(a);
  return {"yumi_joint_1_" + s, "yumi_joint_2_" + s, "yumi_joint_7_" + s, "yumi_joint_3_" + s,
          "yumi_joint_4_" + s, "yumi_joint_5_" + s, "yumi_joint_6_" + s};
}

/// Left-arm name of a right-arm link of the fit table (same meshes, same link frames).
[[nodiscard]] inline std::string yumi_mirror_name(std::string n) {
  if (n.rfind("gripper_r_", 0) == 0) return "gripper_l_" + n.substr(10);
  if (n.size() > 2 && n.compare(n.size() - 2, 2, "_r") == 0 && n.rfind("yumi_link_", 0) == 0)
    return n.substr(0, n.size() - 2) + "_l";
  return n;
}

/// Joints, shapes, allowed pairs of the whole robot (configuration left to the caller).
[[nodiscard]] inline ChainSpec yumi_spec() {
  ChainSpec s;
  s.base = "yumi_body";
  for (const auto& r : yumi_data::joints) {
    JointSpec j = to_spec(r);
    const bool big = j.name.find("joint_4") != std::string::npos || j.name.find("joint_5") != std::string::npos ||
                     j.name.find("joint_6") != std::string::npos;
    j.acceleration = j.type == JointType::prismatic ? 2.0 : (big ? 6.9813 : 3.1416);
    s.joints.push_back(std::move(j));
  }
  // Multi-primitive fit of the collision meshes (detail/yumi_data.hpp `shapes`, tools/gen_robot_data.py): 53 boxes
  // for the body, 1-3 boxes/capsules/cylinders per arm link, each bounding its part of the mesh.
  for (const auto& r : yumi_data::shapes) {
    const Shape sh = to_shape(r);
    s.shapes.emplace_back(r.link, sh);
    if (std::string_view(r.link) != "yumi_body") s.shapes.emplace_back(yumi_mirror_name(r.link), sh);
  }
  for (const auto& p : yumi_data::disabled_pairs) s.allowed_pairs.emplace_back(p.a, p.b);
  return s;
}

}  // namespace detail

/// ABB's calibration / sync pose of one arm in chain order (j2 = -130 deg, j7 = +-135 deg, j3 = 30 deg, j5 = 40 deg).
[[nodiscard]] inline Eigen::Matrix<double, 7, 1> yumi_calibration_pose(Arm a) noexcept {
  Eigen::Matrix<double, 7, 1> q;
  q << 0.0, -2.2689280275926285, (a == Arm::left ? 1.0 : -1.0) * 2.356194490192345, 0.5235987755982988, 0.0,
      0.6981317007977318, 0.0;
  return q;
}

/// plankton's tucked configuration of one arm (chain order), where an idle arm waits: ABB's calibration pose
/// moved to the collision-free configuration with the largest self-clearance (4.0 mm, closest pair
/// `yumi_link_5_*`/`gripper_*_base`) among 4000 seeded samples on a 0.01 rad grid around it, with both arms tucked
/// (mirror images: joints 1, 7, 4, 6 change sign) and the TCP beside the body (left TCP at (0.127, 0.257, 0.264)
/// in `yumi_body`). Checked against the body and the other tucked arm with the compiled fits, the SRDF pairs and
/// `collision::yumi_checker_settings()` (tests/unit/collision/test_fits.cpp).
[[nodiscard]] inline Eigen::Matrix<double, 7, 1> yumi_tuck_configuration(Arm a) noexcept {
  const double s = a == Arm::left ? 1.0 : -1.0;
  Eigen::Matrix<double, 7, 1> q;
  q << s * 0.04, -1.85, s * 1.90, 0.58, s * 0.04, 1.25, s * -0.24;
  return q;
}

/// Whole YuMi: configuration = left arm (7, chain order), right arm (7), `gripper_l_joint`, `gripper_r_joint`.
/// `tcp()`/`jacobian()` refer to the left TCP; `tcp(q, arm)` gives either.
class Yumi : public SerialChain<16> {
 public:
  /// Build the model (all data compiled in).
  Yumi() : SerialChain<16>(make_spec()) {}
  using SerialChain<16>::tcp;
  /// TCP of `arm` in `yumi_body`.
  [[nodiscard]] Pose tcp(const Config& q, Arm arm) const noexcept {
    Workspace ws = make_workspace();
    fk(q, ws);
    return ws.link_pose(link_index(arm == Arm::left ? "gripper_l_base" : "gripper_r_base")) * tcp_offset();
  }

 private:
  static ChainSpec make_spec() {
    ChainSpec s = detail::yumi_spec();
    for (const auto& n : detail::yumi_arm_joints(Arm::left)) s.config.push_back(n);
    for (const auto& n : detail::yumi_arm_joints(Arm::right)) s.config.push_back(n);
    s.config.push_back("gripper_l_joint");
    s.config.push_back("gripper_r_joint");
    s.tcp_link = "gripper_l_base";
    s.tcp_offset = translation(0, 0, yumi_tcp_z);
    s.gripper_links = {"gripper_l_finger_r", "gripper_l_finger_l", "gripper_r_finger_r", "gripper_r_finger_l"};
    return s;
  }
};

/// Single-arm planning view of YuMi (7 DOF, chain order). `fk` also places the body, the other arm (held at a
/// configuration stored in the view, default: ABB calibration pose) and both grippers (opening stored in the view).
class YumiArm : public SerialChain<7> {
 public:
  /// View of `arm`; the other arm at its calibration pose, both grippers at `gripper_opening` per finger.
  explicit YumiArm(Arm arm, double gripper_opening = 0.0) : SerialChain<7>(make_spec(arm)), arm_(arm) {
    set_other_arm(yumi_calibration_pose(other()));
    set_gripper(gripper_opening);
    set_other_gripper(gripper_opening);
  }
  /// The planning arm.
  [[nodiscard]] Arm arm() const noexcept { return arm_; }
  /// The other arm.
  [[nodiscard]] Arm other() const noexcept { return arm_ == Arm::left ? Arm::right : Arm::left; }
  /// Opening of this arm's gripper, per finger (m, clamped to [0, 0.025]; jaw gap = 2x).
  void set_gripper(double q) { set_frozen("gripper_" + detail::yumi_side(arm_) + "_joint", clamp_finger(q)); }
  /// Current finger opening of this arm's gripper.
  [[nodiscard]] double gripper() const noexcept { return frozen(arm_ == Arm::left ? "gripper_l_joint" : "gripper_r_joint"); }
  /// Opening of the other arm's gripper, per finger.
  void set_other_gripper(double q) { set_frozen("gripper_" + detail::yumi_side(other()) + "_joint", clamp_finger(q)); }
  /// Configuration (chain order) at which the other arm is held.
  void set_other_arm(const Eigen::Matrix<double, 7, 1>& q) {
    const auto names = detail::yumi_arm_joints(other());
    for (int i = 0; i < 7; ++i) set_frozen(names[static_cast<std::size_t>(i)], q[i]);
  }
  /// Configuration at which the other arm is held.
  [[nodiscard]] Eigen::Matrix<double, 7, 1> other_arm() const {
    const auto names = detail::yumi_arm_joints(other());
    Eigen::Matrix<double, 7, 1> q;
    for (int i = 0; i < 7; ++i) q[i] = frozen(names[static_cast<std::size_t>(i)]);
    return q;
  }

 private:
  static double clamp_finger(double q) noexcept { return std::clamp(q, 0.0, yumi_finger_max); }
  static ChainSpec make_spec(Arm arm) {
    ChainSpec s = detail::yumi_spec();
    for (const auto& n : detail::yumi_arm_joints(arm)) s.config.push_back(n);
    const std::string side = detail::yumi_side(arm);
    s.tcp_link = "gripper_" + side + "_base";
    s.tcp_offset = translation(0, 0, yumi_tcp_z);
    s.gripper_links = {"gripper_" + side + "_finger_r", "gripper_" + side + "_finger_l"};
    return s;
  }
  Arm arm_;
};

}  // namespace plankton::kinematics
