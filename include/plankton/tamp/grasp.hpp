// SPDX-License-Identifier: MIT
/// @file tamp/grasp.hpp
/// Grasp candidates for box-shaped parts (planks) and the gripper poses they induce (thesis 2.2).
///
/// A grasp is the TCP pose in the object frame, `object_T_tcp`. With the object at `world_T_object`, the
/// gripper goes to `world_T_tcp = world_T_object * object_T_tcp`; this is the thesis' `G_R = R_OR^-1 * O_OR`
/// written with right-multiplied transforms: `O_OR` is the object's pose in the robot frame and
/// `R_OR = tcp_T_object` the object's pose relative to the gripper, so `G_R = O_OR * R_OR^-1`.
///
/// Candidates come from the box's symmetry: the fingers close across a dimension that fits between the jaws,
/// the gripper approaches along one of the two other axes from either side, both finger assignments (a flip
/// about the approach axis), and several offsets along the remaining axis; so a grasp that collides with
/// already placed planks can be swapped for another one.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include <plankton/core/pose.hpp>

namespace plankton::tamp {

/// Geometry of a parallel-jaw gripper relative to its TCP frame.
struct GripperSpec {
  Vec3 approach_axis{0, 0, 1};  ///< unit axis of the TCP frame pointing from the palm towards the object
  Vec3 closing_axis{1, 0, 0};   ///< unit axis of the TCP frame along which the fingers close
  double max_opening = 0.050;   ///< widest jaw gap (m)
  double finger_tip = 0.0217;   ///< distance from the TCP to the fingertips along the approach axis (m)
  double pad_length = 0.052;    ///< finger length in contact range, tip backwards (m)
  double clearance = 0.012;     ///< extra opening beyond the part's width when approaching (m): the fitted finger
                                ///< primitives stand a few mm proud of the pads
  double tip_margin = 0.0025;   ///< keep the fingertips this far inside the far face (m; above the planner's
                                ///< obstacle margin, so tips over a support at a put-down stay clear of it)
  double palm_margin = 0.003;   ///< keep the part's near face this far in front of the palm (the pads' back end, m)

  /// YuMi Smart Gripper with servo fingers: TCP = gripper_*_base + 0.1142 z, fingers close along x, tips at
  /// 0.1359 (KINEMATICS.md §1.3). The usable pad length ends where the gripper base's collision box ends
  /// (z = 0.0931, KINEMATICS.md §3.1: the finger rails), not at the finger root (0.0837): 0.1359 - 0.0931.
  [[nodiscard]] static GripperSpec yumi() noexcept {
    GripperSpec g;
    g.pad_length = 0.1359 - 0.0931;
    return g;
  }
  /// Fetch gripper: TCP = gripper_link, approach +x, closing along y, pads x in [-0.029, 0.031], gap <= 0.10 m
  /// (KINEMATICS.md §2.3).
  [[nodiscard]] static GripperSpec fetch() noexcept {
    GripperSpec g;
    g.approach_axis = Vec3(1, 0, 0);
    g.closing_axis = Vec3(0, 1, 0);
    g.max_opening = 0.100;
    g.finger_tip = 0.031;
    g.pad_length = 0.060;
    return g;
  }
};

/// Which grasp variants to generate.
struct GraspSampling {
  int offsets = 3;            ///< number of positions along the free axis (1 = centre only)
  double offset_span = 0.5;   ///< offsets cover this fraction of the free half-length (0..1)
  double min_contact = 0.004; ///< minimum overlap of the finger pads with the part along the approach (m)
};

/// One grasp of a box: the TCP pose in the object frame plus how it was built.
struct BoxGrasp {
  Pose object_T_tcp = Pose::Identity();  ///< TCP pose in the object frame
  int closing_axis = 0;                  ///< object axis the fingers squeeze (0 x, 1 y, 2 z)
  int approach_axis = 2;                 ///< object axis the gripper approaches along
  int approach_side = 1;                 ///< +1: from the object's +axis side, -1: from the - side
  int flip = 0;                          ///< 0/1: finger assignment (rotation by pi about the approach axis)
  double offset = 0;                     ///< TCP offset along the free axis (m)
  double opening = 0;                    ///< jaw gap when holding the part (m) = its size along closing_axis
  double approach_opening = 0;           ///< jaw gap while approaching (opening + clearance, capped)
};

/// All grasps of a box with full sizes `dims` (object frame centred on the box) for a gripper.
/// Deterministic order: closing axis, approach axis, side, flip, offset.
[[nodiscard]] inline std::vector<BoxGrasp> box_grasps(const Vec3& dims, const GripperSpec& g,
                                                      const GraspSampling& s = {}) {
  std::vector<BoxGrasp> out;
  // canonical gripper frame (x = closing, y = z cross x, z = approach) expressed in the TCP frame
  Eigen::Matrix3d tcp_R_can;
  tcp_R_can.col(0) = g.closing_axis.normalized();
  tcp_R_can.col(2) = g.approach_axis.normalized();
  tcp_R_can.col(1) = tcp_R_can.col(2).cross(tcp_R_can.col(0));
  for (int c = 0; c < 3; ++c) {
    if (dims[c] > g.max_opening) continue;
    for (int a = 0; a < 3; ++a) {
      if (a == c) continue;
      const int r = 3 - a - c;
      // TCP offset u along the approach direction from the centre (the part spans [-u - d/2, -u + d/2] ahead
      // of the TCP): centred unless the tips would poke out of the far face, and never so deep that the near
      // face reaches the palm (a long axis is held by its end, the rest sticking out beyond the tips).
      const double u = std::min({0.0, dims[a] / 2 - g.tip_margin - g.finger_tip,
                                 g.pad_length - g.finger_tip - dims[a] / 2 - g.palm_margin});
      const double contact = std::min(u + g.finger_tip, dims[a] / 2) - std::max(u + g.finger_tip - g.pad_length, -dims[a] / 2);
      if (contact < s.min_contact) continue;
      const double half_free = dims[r] / 2;
      for (int side : {1, -1}) {
        for (int flip = 0; flip < 2; ++flip) {
          for (int k = 0; k < std::max(1, s.offsets); ++k) {
            const double frac = s.offsets <= 1 ? 0.0 : -1.0 + 2.0 * k / (s.offsets - 1);
            const double offset = frac * s.offset_span * half_free;
            Vec3 approach = Vec3::Zero();
            approach[a] = -side;  // gripper sits on the +side and moves towards -side
            Vec3 closing = Vec3::Zero();
            closing[c] = flip ? -1.0 : 1.0;
            Eigen::Matrix3d obj_R_can;
            obj_R_can.col(0) = closing;
            obj_R_can.col(2) = approach;
            obj_R_can.col(1) = approach.cross(closing);
            BoxGrasp b;
            b.object_T_tcp.linear() = obj_R_can * tcp_R_can.transpose();
            Vec3 p = u * approach;
            p[r] += offset;
            b.object_T_tcp.translation() = p;
            b.closing_axis = c;
            b.approach_axis = a;
            b.approach_side = side;
            b.flip = flip;
            b.offset = offset;
            b.opening = dims[c];
            b.approach_opening = std::min(g.max_opening, dims[c] + g.clearance);
            out.push_back(b);
          }
        }
      }
    }
  }
  return out;
}

/// The TCP pose that holds an object at `world_T_object` with `grasp` (G_R = O_OR * R_OR^-1).
[[nodiscard]] inline Pose gripper_pose(const Pose& world_T_object, const BoxGrasp& grasp) noexcept {
  return world_T_object * grasp.object_T_tcp;
}

/// The object pose held by a TCP at `world_T_tcp` with `grasp` (inverse of gripper_pose).
[[nodiscard]] inline Pose held_object_pose(const Pose& world_T_tcp, const BoxGrasp& grasp) noexcept {
  return world_T_tcp * grasp.object_T_tcp.inverse();
}

/// Unit approach direction of a TCP pose in the world (the gripper spec's approach axis, rotated).
[[nodiscard]] inline Vec3 approach_direction(const Pose& world_T_tcp, const GripperSpec& g) noexcept {
  return world_T_tcp.linear() * g.approach_axis.normalized();
}

/// Pose `distance` metres back along the approach direction (pre-grasp, pre-put-down, post-put-down retreat).
[[nodiscard]] inline Pose backed_off(const Pose& world_T_tcp, const GripperSpec& g, double distance) noexcept {
  Pose T = world_T_tcp;
  T.translation() -= distance * approach_direction(world_T_tcp, g);
  return T;
}

/// Pose lifted `distance` metres along world +z (post-grasp lift).
[[nodiscard]] inline Pose lifted(const Pose& world_T_tcp, double distance) noexcept {
  Pose T = world_T_tcp;
  T.translation().z() += distance;
  return T;
}

}  // namespace plankton::tamp
