// SPDX-License-Identifier: MIT
/// @file kinematics/robot.hpp
/// The `Robot` concept every planner is templated over: an immutable kinematic model (DOF, joint names and
/// limits, link list with collision shapes, allowed-collision pairs) plus a per-query `Workspace` that `fk`
/// fills with the pose of every link. `assert_robot<R>()` checks the concept one requirement at a time so a
/// model that misses something fails with a message naming it.
#pragma once

#include <concepts>
#include <type_traits>

#include <Eigen/Core>

#include <plankton/core/pose.hpp>
#include <plankton/kinematics/shape.hpp>

namespace plankton::kinematics {

/// A robot model usable by the planners (see docs/kinematics.md for the semantics of each member).
///
/// - `R::dof`: compile-time DOF of `R::Config` (`Eigen::Dynamic` for runtime chains; then `r.num_dof()` gives it);
/// - `R::Config`: `Eigen::Matrix<double, dof, 1>`; `R::Workspace`: per-query scratch (link poses);
/// - `joint_names()`, `lower()`, `upper()`, `max_velocity()`, `max_acceleration()`: per configuration entry;
/// - `link_count()`, `link(i)`: every link with its collision shapes; `fk(q, ws)` fills `ws.link_pose(i)`;
/// - `tcp(q)`, `jacobian(q)` (6 x dof, rows linear then angular, base frame), `tcp_link()`, `tcp_offset()`;
/// - `allowed_collision(i, j)`: SRDF `disable_collisions` pairs and adjacent links; `gripper_links()`.
template <class R>
concept Robot = requires(const R& r, const typename R::Config& q, typename R::Workspace& ws) {
  { R::dof } -> std::convertible_to<int>;
  typename R::Config;
  typename R::Workspace;
  { r.make_workspace() } -> std::same_as<typename R::Workspace>;
  { r.joint_names() };
  { r.lower() } -> std::convertible_to<typename R::Config>;
  { r.upper() } -> std::convertible_to<typename R::Config>;
  { r.max_velocity() } -> std::convertible_to<typename R::Config>;
  { r.max_acceleration() } -> std::convertible_to<typename R::Config>;
  { r.link_count() } -> std::convertible_to<int>;
  { r.link(0) } -> std::convertible_to<const LinkInfo&>;
  { r.fk(q, ws) } noexcept;
  { ws.link_pose(0) } -> std::convertible_to<const Pose&>;
  { r.tcp(q) } -> std::convertible_to<Pose>;
  { r.jacobian(q) };
  { r.allowed_collision(0, 1) } -> std::convertible_to<bool>;
  { r.tcp_link() } -> std::convertible_to<int>;
  { r.tcp_offset() } -> std::convertible_to<Pose>;
  { r.gripper_links() };
};

/// Compile-time check with one readable message per missing requirement; returns true so it can be used in
/// `static_assert(assert_robot<R>())` or just called.
template <class R>
constexpr bool assert_robot() {
  static_assert(requires { { R::dof } -> std::convertible_to<int>; },
                "plankton Robot: R::dof (static constexpr int: DOF of the configuration) is missing");
  static_assert(requires { typename R::Config; }, "plankton Robot: R::Config (Eigen::Matrix<double, dof, 1>) is missing");
  static_assert(requires { typename R::Workspace; }, "plankton Robot: R::Workspace (per-query link poses) is missing");
  static_assert(requires(const R& r) { { r.make_workspace() } -> std::same_as<typename R::Workspace>; },
                "plankton Robot: r.make_workspace() returning R::Workspace is missing");
  static_assert(requires(const R& r) { r.joint_names(); }, "plankton Robot: r.joint_names() is missing");
  static_assert(requires(const R& r) {
    { r.lower() } -> std::convertible_to<typename R::Config>;
    { r.upper() } -> std::convertible_to<typename R::Config>;
  }, "plankton Robot: r.lower() / r.upper() (position limits as R::Config) are missing");
  static_assert(requires(const R& r) {
    { r.max_velocity() } -> std::convertible_to<typename R::Config>;
    { r.max_acceleration() } -> std::convertible_to<typename R::Config>;
  }, "plankton Robot: r.max_velocity() / r.max_acceleration() (as R::Config) are missing");
  static_assert(requires(const R& r) {
    { r.link_count() } -> std::convertible_to<int>;
    { r.link(0) } -> std::convertible_to<const LinkInfo&>;
  }, "plankton Robot: r.link_count() / r.link(i) -> const LinkInfo& are missing");
  static_assert(requires(const R& r, const typename R::Config& q, typename R::Workspace& ws) { { r.fk(q, ws) } noexcept; },
                "plankton Robot: r.fk(q, ws) must exist and be noexcept");
  static_assert(requires(typename R::Workspace& ws) { { ws.link_pose(0) } -> std::convertible_to<const Pose&>; },
                "plankton Robot: ws.link_pose(i) -> const Pose& is missing");
  static_assert(requires(const R& r, const typename R::Config& q) {
    { r.tcp(q) } -> std::convertible_to<Pose>;
    r.jacobian(q);
  }, "plankton Robot: r.tcp(q) -> Pose / r.jacobian(q) (6 x dof) are missing");
  static_assert(requires(const R& r) { { r.allowed_collision(0, 1) } -> std::convertible_to<bool>; },
                "plankton Robot: r.allowed_collision(i, j) -> bool is missing");
  static_assert(requires(const R& r) {
    { r.tcp_link() } -> std::convertible_to<int>;
    { r.tcp_offset() } -> std::convertible_to<Pose>;
    r.gripper_links();
  }, "plankton Robot: r.tcp_link() / r.tcp_offset() / r.gripper_links() are missing");
  static_assert(Robot<R>, "plankton Robot: R does not model plankton::kinematics::Robot");
  return true;
}

/// Runtime DOF of a robot: `R::dof` when fixed, `r.num_dof()` for `Eigen::Dynamic` chains.
template <class R>
[[nodiscard]] int dof_of(const R& r) noexcept {
  if constexpr (R::dof == Eigen::Dynamic) {
    return r.num_dof();
  } else {
    (void)r;
    return R::dof;
  }
}

}  // namespace plankton::kinematics
