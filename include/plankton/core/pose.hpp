// SPDX-License-Identifier: MIT
/// @file core/pose.hpp
/// Rigid transforms (SE(3) over Eigen) and the conversions every module needs:
/// `[x y z qx qy qz qw]` vectors (ROS/Eigen quaternion order) and URDF `xyz` + `rpy` (R = Rz(yaw) Ry(pitch) Rx(roll)).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace plankton {

/// A rigid transform T_parent_child (rotation + translation), double precision.
using Pose = Eigen::Isometry3d;
/// 3-vector.
using Vec3 = Eigen::Vector3d;
/// Unit quaternion (x, y, z, w storage as Eigen).
using Quat = Eigen::Quaterniond;

/// Rotation matrix from URDF roll/pitch/yaw: R = Rz(yaw) * Ry(pitch) * Rx(roll).
[[nodiscard]] inline Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) noexcept {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

/// Pose from URDF `origin xyz` and `rpy`.
[[nodiscard]] inline Pose pose_from_xyz_rpy(const Vec3& xyz, const Vec3& rpy) noexcept {
  Pose T = Pose::Identity();
  T.linear() = rotation_from_rpy(rpy.x(), rpy.y(), rpy.z());
  T.translation() = xyz;
  return T;
}

/// Pose from translation and quaternion (the quaternion is normalised).
[[nodiscard]] inline Pose pose_from_translation_quat(const Vec3& p, const Quat& q) noexcept {
  Pose T = Pose::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = p;
  return T;
}

/// Pose from `[x, y, z, qx, qy, qz, qw]` (quaternion normalised).
[[nodiscard]] inline Pose pose_from_array(const std::array<double, 7>& a) noexcept {
  return pose_from_translation_quat(Vec3(a[0], a[1], a[2]), Quat(a[6], a[3], a[4], a[5]));
}

/// `[x, y, z, qx, qy, qz, qw]` of a pose, with qw >= 0 (canonical sign).
[[nodiscard]] inline std::array<double, 7> pose_to_array(const Pose& T) noexcept {
  Quat q(T.rotation());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 p = T.translation();
  return {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()};
}

/// Pure translation.
[[nodiscard]] inline Pose translation(double x, double y, double z) noexcept {
  Pose T = Pose::Identity();
  T.translation() = Vec3(x, y, z);
  return T;
}

/// Rotation by `angle` about a unit `axis`.
[[nodiscard]] inline Pose rotation(const Vec3& axis, double angle) noexcept {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return T;
}

/// Angle (rad, in [0, pi]) of the relative rotation between two poses.
[[nodiscard]] inline double rotation_distance(const Pose& a, const Pose& b) noexcept {
  const Eigen::Matrix3d R = a.linear().transpose() * b.linear();
  const double c = std::clamp((R.trace() - 1.0) * 0.5, -1.0, 1.0);
  return std::acos(c);
}

/// Euclidean distance between the origins of two poses.
[[nodiscard]] inline double translation_distance(const Pose& a, const Pose& b) noexcept {
  return (a.translation() - b.translation()).norm();
}

}  // namespace plankton
